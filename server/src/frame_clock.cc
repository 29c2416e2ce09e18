// The daemon's frame clocks (see frame_clock.h).
#include "rw/server/frame_clock.h"

#include <cassert>
#include <cmath>

namespace rw::server {

void RealtimeFrameClock::Start() {
  next_s_ = clock_->NowS();
  started_ = true;
}

int RealtimeFrameClock::WaitNextFrame(double period_s) {
  assert(started_ && period_s > 0.0);
  next_s_ += period_s;
  const double now = clock_->NowS();
  int skipped = 0;
  if (now > next_s_ + period_s) {
    // More than a whole period late: drop the missed deadlines, keep the phase.
    skipped = static_cast<int>(std::floor((now - next_s_) / period_s));
    next_s_ += skipped * period_s;
    skipped_ += static_cast<std::uint64_t>(skipped);
  }
  clock_->SleepUntilS(next_s_);
  return skipped;
}

bool DrivenFrameClock::FrameReady(double end_time_s, const std::vector<double>& latest) {
  if (latest.empty()) return false;
  constexpr double kSlackS = 1e-9;
  for (double t : latest) {
    if (t < end_time_s - kSlackS) return false;
  }
  return true;
}

}  // namespace rw::server
