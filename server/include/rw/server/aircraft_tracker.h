// The daemon's view of the aircraft: the latest accepted state of each,
// its silence timer, hold and hand-over to the site's fade-out, and the
// extrapolation of each state to the frame's time.
//
// Lifecycle of an aircraft id: a first state makes it active (the site
// starts its wake when the id appears in FrameInputs); no state for
// timeout_s makes it silent (the caller publishes one WARNING event); it is
// then held for hold_s at its pose extrapolated to the moment it went
// silent; after the hold it is no longer listed, so the site fades its wake
// out (SiteConfig::fade_out_s) and drops it. A disposed id is dropped at
// once (its wake fades). A later state restarts the id as a new aircraft.
//
// Extrapolation to the frame: realtime clock by the wall time since the
// sample was received (stations' sim clocks are not the daemon's); driven
// clock by the frame's time minus the sample's sim_time. Position by the
// velocity, attitude by the angular velocity (site frame).
//
// Thread safety: not thread safe; the frame thread owns it.
#ifndef RW_SERVER_AIRCRAFT_TRACKER_H_
#define RW_SERVER_AIRCRAFT_TRACKER_H_

#include <map>
#include <string>
#include <vector>

#include "rw/core/status.h"
#include "rw/physics/site.h"

namespace rw::server {

class AircraftTracker {
 public:
  // timeout_s > 0, hold_s >= 0.
  AircraftTracker(double timeout_s, double hold_s) : timeout_s_(timeout_s), hold_s_(hold_s) {}

  // Takes a validated state whose sample time is sim_time_s, received at
  // wall time now_s. Rejects (and ignores) a sim_time earlier than the
  // last accepted one of the same id.
  core::Status Update(const physics::AircraftInput& input, double sim_time_s, double now_s);

  // Drops an id (disposed); returns false if unknown.
  bool Remove(const std::string& aircraft_id);

  // Advances the timers to now_s and fills *out with every aircraft that is
  // active or held, extrapolated to the frame (see the header comment):
  // realtime: to wall time frame_wall_s; driven: to sim time frame_sim_s.
  // Appends to *newly_silent the ids that went silent since the last call
  // and to *dropped those whose hold ended (they are forgotten).
  void Collect(bool driven, double now_s, double frame_wall_s, double frame_sim_s,
               std::vector<physics::AircraftInput>* out, std::vector<std::string>* newly_silent,
               std::vector<std::string>* dropped);

  // Appends the latest sim_time of every active (not silent) aircraft to *out.
  void ActiveSimTimes(std::vector<double>* out) const;

  // Returns true if the id is active or held.
  bool Known(const std::string& aircraft_id) const { return entries_.count(aircraft_id) != 0; }
  // Returns the number of ids active or held.
  int size() const { return static_cast<int>(entries_.size()); }

  // Returns pose extrapolated by dt_s (s) with its velocities.
  static core::AircraftPose Extrapolate(const core::AircraftPose& pose, double dt_s);

 private:
  struct Entry {
    physics::AircraftInput input;  // At the sample's time.
    double sim_time_s = 0.0;
    double received_s = 0.0;       // Wall time of reception.
    bool silent = false;
  };
  double timeout_s_;
  double hold_s_;
  std::map<std::string, Entry> entries_;
};

}  // namespace rw::server

#endif  // RW_SERVER_AIRCRAFT_TRACKER_H_
