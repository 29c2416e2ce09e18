// Frame health, state and load shedding (see status.h).
#include "rw/server/status.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace rw::server {
namespace {

constexpr double kShedStepS = 1.0;      // At most one shed-level rise per second.
constexpr double kRecoverS = 5.0;       // Quiet time before a level drops / RUNNING returns.
constexpr double kRecoverP99 = 0.8;     // ... and the p99 fraction must be below this.
constexpr int kMaxShedLevel = 3;

}  // namespace

StatusTracker::StatusTracker(int window) : ring_(window, 0.0), scratch_(window, 0.0) {
  assert(window > 0);
}

bool StatusTracker::RecordFrame(double compute_s, double period_s, double now_s) {
  last_fraction_ = period_s > 0.0 ? compute_s / period_s : 0.0;
  ring_[next_] = last_fraction_;
  next_ = (next_ + 1) % static_cast<int>(ring_.size());
  count_ = std::min(count_ + 1, static_cast<int>(ring_.size()));
  const bool overrun = compute_s > period_s;
  if (overrun) {
    ++overruns_;
    last_overrun_s_ = now_s;
    if (state_ == ServerStateKind::kRunning || state_ == ServerStateKind::kStarting) {
      SetState(ServerStateKind::kDegraded);
    }
    if (shed_level_ < kMaxShedLevel && now_s - last_shed_change_s_ >= kShedStepS) {
      ++shed_level_;
      last_shed_change_s_ = now_s;
    }
    return true;
  }
  const bool quiet = now_s - last_overrun_s_ >= kRecoverS;
  if (quiet && shed_level_ > 0 && now_s - last_shed_change_s_ >= kRecoverS &&
      FractionP99() < kRecoverP99) {
    --shed_level_;
    last_shed_change_s_ = now_s;
  }
  if (quiet && shed_level_ == 0 && state_ == ServerStateKind::kDegraded) {
    SetState(ServerStateKind::kRunning);
  }
  return false;
}

bool StatusTracker::SetState(ServerStateKind state) {
  if (state == state_) return false;
  state_ = state;
  state_changed_ = true;
  return true;
}

bool StatusTracker::Due(double now_s, double status_hz) const {
  return state_changed_ || now_s - last_published_s_ >= 1.0 / status_hz;
}

void StatusTracker::MarkPublished(double now_s) {
  state_changed_ = false;
  last_published_s_ = now_s;
}

double StatusTracker::FractionP99() const {
  if (count_ == 0) return 0.0;
  std::copy(ring_.begin(), ring_.begin() + count_, scratch_.begin());
  // Nearest rank: the ceil(0.99 n)-th smallest.
  const int rank = std::max(1, static_cast<int>(std::ceil(0.99 * count_))) - 1;
  std::nth_element(scratch_.begin(), scratch_.begin() + rank, scratch_.begin() + count_);
  return scratch_[rank];
}

}  // namespace rw::server
