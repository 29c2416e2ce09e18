// Aircraft lifecycle and extrapolation (see aircraft_tracker.h).
#include "rw/server/aircraft_tracker.h"

#include <Eigen/Geometry>

#include "yaml_fields.h"

namespace rw::server {

core::Status AircraftTracker::Update(const physics::AircraftInput& input, double sim_time_s,
                                     double now_s) {
  auto it = entries_.find(input.aircraft_id);
  if (it != entries_.end() && sim_time_s < it->second.sim_time_s) {
    return core::Status::Error("sim_time went backwards: " + FormatNumber(sim_time_s) +
                               " s after " + FormatNumber(it->second.sim_time_s) + " s");
  }
  Entry& e = entries_[input.aircraft_id];
  e.input = input;
  e.sim_time_s = sim_time_s;
  e.received_s = now_s;
  e.silent = false;
  return core::Status::Ok();
}

bool AircraftTracker::Remove(const std::string& aircraft_id) {
  return entries_.erase(aircraft_id) != 0;
}

core::AircraftPose AircraftTracker::Extrapolate(const core::AircraftPose& pose, double dt_s) {
  core::AircraftPose p = pose;
  p.position += pose.velocity * dt_s;
  const double angle = pose.angular_velocity.norm() * dt_s;
  if (angle != 0.0) {
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(angle, pose.angular_velocity.normalized()));
    p.orientation = (dq * pose.orientation).normalized();
  }
  return p;
}

void AircraftTracker::Collect(bool driven, double now_s, double frame_wall_s, double frame_sim_s,
                              std::vector<physics::AircraftInput>* out,
                              std::vector<std::string>* newly_silent,
                              std::vector<std::string>* dropped) {
  out->clear();
  for (auto it = entries_.begin(); it != entries_.end();) {
    Entry& e = it->second;
    const double age = now_s - e.received_s;
    if (age >= timeout_s_ + hold_s_) {
      dropped->push_back(it->first);
      it = entries_.erase(it);
      continue;
    }
    if (age >= timeout_s_ && !e.silent) {
      e.silent = true;
      newly_silent->push_back(it->first);
    }
    double dt = 0.0;
    if (e.silent) {
      dt = driven ? 0.0 : timeout_s_;  // Held where it was when it went silent.
    } else {
      dt = driven ? frame_sim_s - e.sim_time_s : frame_wall_s - e.received_s;
    }
    out->push_back(e.input);
    out->back().pose = Extrapolate(e.input.pose, dt);
    ++it;
  }
}

void AircraftTracker::ActiveSimTimes(std::vector<double>* out) const {
  out->clear();
  for (const auto& [id, e] : entries_) {
    if (!e.silent) out->push_back(e.sim_time_s);
  }
}

}  // namespace rw::server
