// Turns a frame's outputs (physics::FrameOutputs, the hazard grid, wake
// filaments) into the ICD's output samples and writes them, at the rates
// the daemon chooses: ObjectPose (every object, a cable's free end too),
// CableState, PersonnelHazard and FlowResult (of every standing query) every frame; HazardGrid and
// WakeGeometry when the caller says so. Hazard indices are computed here
// from the float forces and float thresholds that go on the wire, so every
// index a station receives agrees with the force_n and thresholds_n next to
// it; the thresholds can therefore change live (SIGHUP). Instances that
// disappear (objects removed, people disposed, aircraft dropped) are
// disposed; Shutdown disposes every instance published.
//
// The samples are members, reused every frame (their sequences keep their
// capacity).
//
// Thread safety: not thread safe; the frame thread owns it.
#ifndef RW_SERVER_OUTPUT_PUBLISHER_H_
#define RW_SERVER_OUTPUT_PUBLISHER_H_

#include <array>
#include <set>
#include <string>
#include <vector>

#include "rotorwash/rotorwash.h"
#include "rw/core/hazard.h"
#include "rw/physics/site.h"
#include "rw/server/dds_io.h"

namespace rw::server {

class OutputPublisher {
 public:
  // io must outlive the publisher.
  OutputPublisher(DdsIo* io, std::string site_id, std::string server_id);

  // Sets the thresholds (N) of the indices published from now on.
  void SetThresholds(const core::HazardThresholds& thresholds);

  // Publishes the every-frame outputs of out at site time sim_time_s (s).
  void PublishFrame(const physics::FrameOutputs& out, double sim_time_s);
  // Publishes the hazard grid of state.
  void PublishHazardGrid(const physics::SiteState& state, long long frame, double sim_time_s);
  // Publishes the wake geometry of each id in aircraft_ids.
  void PublishWakes(const physics::SiteState& state, const std::vector<std::string>& aircraft_ids,
                    long long frame);
  // Publishes one ServerStatus.
  void PublishStatus(const rotorwash::ServerStatus& status);
  // Publishes one event (strings cut to the ICD bounds).
  void PublishEvent(rotorwash::Severity severity, const std::string& source_topic,
                    const std::string& key, const std::string& message,
                    const std::string& detail, double sim_time_s);

  // Disposes the PersonnelHazard of a person / WakeGeometry of an aircraft.
  void DisposePerson(const std::string& person_id);
  void DisposeWake(const std::string& aircraft_id);
  // Disposes the FlowResult of a query.
  void DisposeQuery(const std::string& query_id);
  // Disposes every instance published except ServerStatus (STOPPING stays
  // its last sample).
  void DisposeAll();

  // Samples written that Fast DDS refused (never blocks: counted).
  std::uint64_t write_failures() const { return write_failures_; }

 private:
  void Write(IcdTopic topic, void* sample);
  void DisposeObjects(const physics::FrameOutputs& out);

  DdsIo* io_;
  std::string site_id_;
  std::string server_id_;
  core::HazardThresholds thresholds_;
  std::array<float, 3> thresholds_f_{};

  rotorwash::ObjectPose pose_;
  rotorwash::CableState cable_;
  rotorwash::PersonnelHazard person_;
  rotorwash::FlowResult flow_;
  rotorwash::HazardGrid grid_;
  rotorwash::WakeGeometry wake_;
  std::vector<physics::WakeFilamentOutput> filaments_;
  rotorwash::ServerEvent event_;

  std::set<std::string> objects_;   // ObjectPose instances alive.
  std::set<std::string> cables_;    // CableState instances alive.
  std::set<std::string> people_;
  std::set<std::string> queries_;
  std::set<std::string> wakes_;
  bool grid_published_ = false;
  bool status_published_ = false;
  std::uint64_t write_failures_ = 0;
};

}  // namespace rw::server

#endif  // RW_SERVER_OUTPUT_PUBLISHER_H_
