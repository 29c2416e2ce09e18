// When the daemon's frames start: the two clocks of frame.clock.
//
// realtime: frame n starts at t0 + sum of the periods before it on the
// monotonic clock (each deadline is the previous deadline plus the period,
// never "now plus the period", so sleep jitter does not accumulate as drift).
// A loop that falls more than one period behind skips the missed deadlines
// (they are counted) instead of running a burst of frames to catch up.
//
// driven: frames follow the aircraft's sim_time, as fast as the CPU allows.
// The site's time starts at the sim_time of the first AircraftState
// received; the frame that ends at site time t runs once every active
// aircraft (heard from within aircraft.timeout_s of wall time) has sent a
// state with sim_time >= t. With several aircraft the slowest one paces the
// site, so no aircraft is ever extrapolated forward in driven clock; a
// silent one stops pacing once it times out (wall clock: the only wall-time
// dependence of driven clock, a fault path). With no active aircraft no
// frame runs.
//
// Thread safety: not thread safe; the frame thread owns it.
#ifndef RW_SERVER_FRAME_CLOCK_H_
#define RW_SERVER_FRAME_CLOCK_H_

#include <cstdint>
#include <vector>

#include "rw/server/clock.h"

namespace rw::server {

// The realtime clock's deadlines.
class RealtimeFrameClock {
 public:
  explicit RealtimeFrameClock(Clock* clock) : clock_(clock) {}

  // Anchors the first frame at the current time.
  void Start();

  // Sleeps until the start of the next frame, whose predecessor had period
  // period_s (> 0), and returns the number of deadlines skipped because the
  // loop was more than one period late (0 when on time).
  int WaitNextFrame(double period_s);

  // Returns the deadline (s, monotonic) of the frame now starting.
  double frame_start_s() const { return next_s_; }
  // Returns the deadlines skipped so far.
  std::uint64_t skipped() const { return skipped_; }

 private:
  Clock* clock_;
  double next_s_ = 0.0;
  bool started_ = false;
  std::uint64_t skipped_ = 0;
};

// The driven clock's rule, on plain numbers.
class DrivenFrameClock {
 public:
  // Returns true if the frame ending at end_time_s may run: at least one
  // active aircraft, and every active aircraft's latest sim_time (s) has
  // reached end_time_s (within 1e-9 s, so keyframes written at exactly the
  // frame times count).
  static bool FrameReady(double end_time_s, const std::vector<double>& latest_sim_times_s);
};

}  // namespace rw::server

#endif  // RW_SERVER_FRAME_CLOCK_H_
