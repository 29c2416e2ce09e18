// The daemon's health: per-frame real-time fraction (compute time / frame
// period) with its 99th percentile over the last 1000 frames, overruns, the
// RUNNING / DEGRADED state, when ServerStatus is due (status rate and every
// state change), and the load shedder that answers overruns.
//
// Overload: a frame whose compute time exceeds its period is an overrun; it
// sets DEGRADED and raises the shed level by one (at most once per second):
//   level 1: WakeGeometry is no longer published;
//   level 2: HazardGrid is published at a quarter of output.hazard_grid_hz;
//   level 3: the frame loop may also skip deadlines (realtime clock).
// After 5 s without an overrun and with a p99 fraction below 0.8 the level
// drops by one; at level 0 with no overrun for 5 s the state is RUNNING
// again.
//
// Thread safety: not thread safe; the frame thread owns it.
#ifndef RW_SERVER_STATUS_H_
#define RW_SERVER_STATUS_H_

#include <cstdint>
#include <vector>

namespace rw::server {

// Life-cycle state (ICD ServerState).
enum class ServerStateKind { kStarting, kRunning, kDegraded, kStopping };

class StatusTracker {
 public:
  // window: frames of the p99 (the ICD: 1000).
  explicit StatusTracker(int window = 1000);

  // Records one frame's compute time and period (s) at wall time now_s;
  // returns true if it overran. Updates the state and the shed level.
  bool RecordFrame(double compute_s, double period_s, double now_s);

  // Sets the state (STARTING, RUNNING, STOPPING); returns true if it changed.
  bool SetState(ServerStateKind state);

  // Returns true if a ServerStatus is due at now_s: a state change since the
  // last one, or 1 / status_hz passed. MarkPublished records one.
  bool Due(double now_s, double status_hz) const;
  void MarkPublished(double now_s);

  ServerStateKind state() const { return state_; }
  double last_fraction() const { return last_fraction_; }
  // 99th percentile (nearest rank) of the fraction over the window (0 with no frames).
  double FractionP99() const;
  std::uint64_t overruns() const { return overruns_; }
  // 0..3, see the header comment.
  int shed_level() const { return shed_level_; }

 private:
  std::vector<double> ring_;
  mutable std::vector<double> scratch_;
  int count_ = 0;
  int next_ = 0;
  double last_fraction_ = 0.0;
  std::uint64_t overruns_ = 0;
  ServerStateKind state_ = ServerStateKind::kStarting;
  bool state_changed_ = true;
  double last_published_s_ = -1e300;
  double last_overrun_s_ = -1e300;
  double last_shed_change_s_ = -1e300;
  int shed_level_ = 0;
};

}  // namespace rw::server

#endif  // RW_SERVER_STATUS_H_
