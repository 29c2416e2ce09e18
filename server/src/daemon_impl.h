// The daemon's state, shared by daemon.cc (creation, frame loop, shutdown,
// reload) and daemon_inputs.cc (samples to site inputs). Private to rw_server.
#ifndef RW_SERVER_DAEMON_IMPL_H_
#define RW_SERVER_DAEMON_IMPL_H_

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rw/physics/site.h"
#include "rw/server/aircraft_tracker.h"
#include "rw/server/daemon.h"
#include "rw/server/dds_io.h"
#include "rw/server/event_log.h"
#include "rw/server/frame_clock.h"
#include "rw/server/output_publisher.h"
#include "rw/server/status.h"
#include "rw/server/thread_pool.h"

namespace rw::server {

class Daemon::Impl {
 public:
  Impl(const DaemonConfig& config, Clock* clock, SystemdNotifier* notifier);

  core::Status Init();
  core::Status Run(DaemonSignals* signals, const ConfigLoader& reload, long long max_frames);

  // daemon_inputs.cc: takes every waiting sample of the input topics.
  void TakeInputs(double now_s);
  // Adds the objects that arrived since the last frame, in object_id order;
  // a stop request ends it early (a thousand objects take seconds to add).
  void AddArrivedObjects();
  // Reports a rejected sample (coalesced).
  void Reject(IcdTopic topic, const std::string& key, const std::string& problem);

  // The frame's pieces (daemon.cc). Returns false if a stop request cut the
  // frame short (nothing of it is published).
  bool RunFrame(double dt, double now_s, double frame_wall_s);
  // Publishes the events of aircraft gone silent and disposes dropped wakes.
  void HandleLifecycle();
  void PublishStatusIfDue(double now_s, bool force);
  void Shutdown();
  void ApplyReload(const ConfigLoader& reload);
  void Event(EventSeverity severity, const std::string& topic, const std::string& key,
             const std::string& message, const std::string& detail);
  double SimTime() const;
  // True once Run's signals ask for a stop.
  bool StopRequested() const;

  DaemonConfig config_;
  DaemonSignals* signals_ = nullptr;  // Run's; its stop request cancels a frame.
  SteadyClock steady_;
  Clock* clock_;
  SystemdNotifier* notifier_;
  std::unique_ptr<ThreadPool> pool_;
  std::unique_ptr<physics::SiteModel> model_;
  std::unique_ptr<physics::SiteState> state_;
  std::unique_ptr<DdsIo> io_;
  std::unique_ptr<OutputPublisher> publisher_;
  std::unique_ptr<EventLog> events_;
  StatusTracker status_;
  AircraftTracker aircraft_;
  RealtimeFrameClock realtime_;

  // Inputs held between frames.
  physics::FrameInputs inputs_;
  std::map<std::string, physics::PersonInput> people_;
  // The last accepted wire spec of each object (unchanged re-sends are ignored).
  std::map<std::string, rotorwash::ObjectSpec> object_specs_;
  // Standing flow queries: answered every frame until disposed (ICD).
  std::map<std::string, physics::FlowQueryInput> queries_;
  // Cables whose aircraft is not known yet, with the wall time they came.
  std::vector<std::pair<physics::ObjectSpec, double>> pending_cables_;
  // Objects accepted since the last frame, by object_id: AddArrivedObjects
  // adds them at the start of the next frame in object_id order, so a frame
  // does not depend on the order (or the batches) in which DDS delivered
  // them. `wire` is the spec to remember against unchanged re-sends (none
  // for a cable that waited for its aircraft).
  struct ArrivedObject {
    physics::ObjectSpec spec;
    std::optional<rotorwash::ObjectSpec> wire;
  };
  std::map<std::string, ArrivedObject> arrived_objects_;
  physics::FrameOutputs out_;

  // Driven clock: the sim_time of the site's time 0 (the first aircraft state).
  bool time_origin_set_ = false;
  double time_origin_s_ = 0.0;

  // Site time (s) of the last grid / wake publication (output rates are live).
  double last_grid_publish_s_ = -1e300;
  double last_wake_publish_s_ = -1e300;
  std::vector<std::string> wake_ids_;
  std::vector<std::string> newly_silent_;
  std::vector<std::string> dropped_;
  std::vector<double> sim_times_;
  std::vector<DdsNotice> notices_;
  int last_reload_ = 0;
  // Sums of the frames' timings (s), reported at the stop.
  physics::FrameTiming timing_sum_;
  double publish_sum_s_ = 0.0;
  // Sums of the world's work counts (World::last_step_stats), reported with
  // the timings: the work behind the world's time, whatever the machine's load.
  double rows_sum_ = 0.0;
  double contacts_sum_ = 0.0;
  double awake_sum_ = 0.0;
  long long timed_frames_ = 0;
  double last_frame_wall_s_ = -1e300;
};

}  // namespace rw::server

#endif  // RW_SERVER_DAEMON_IMPL_H_
