// The daemon's injected clock (LevelDB Env style): the frame loop, the event
// coalescing and the aircraft timeouts read time and sleep only through it,
// so tests run on virtual time.
//
// Thread safety: SteadyClock is stateless and thread safe; FakeClock is not
// (tests drive it from one thread).
#ifndef RW_SERVER_CLOCK_H_
#define RW_SERVER_CLOCK_H_

#include <chrono>
#include <thread>

namespace rw::server {

// Monotonic time in seconds since an arbitrary epoch.
class Clock {
 public:
  virtual ~Clock() = default;
  // Returns the monotonic time (s).
  virtual double NowS() const = 0;
  // Sleeps until NowS() >= t_s (returns at once if it already is).
  virtual void SleepUntilS(double t_s) = 0;
};

// std::chrono::steady_clock (CLOCK_MONOTONIC).
class SteadyClock : public Clock {
 public:
  double NowS() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  void SleepUntilS(double t_s) override {
    const auto target = std::chrono::steady_clock::time_point(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(t_s)));
    std::this_thread::sleep_until(target);
  }
};

// Virtual time for tests: NowS returns what was set; SleepUntilS jumps there.
class FakeClock : public Clock {
 public:
  explicit FakeClock(double t_s = 0.0) : t_s_(t_s) {}
  double NowS() const override { return t_s_; }
  void SleepUntilS(double t_s) override {
    if (t_s > t_s_) t_s_ = t_s;
  }
  // Moves time forward by dt_s (s).
  void Advance(double dt_s) { t_s_ += dt_s; }
  void Set(double t_s) { t_s_ = t_s; }

 private:
  double t_s_;
};

}  // namespace rw::server

#endif  // RW_SERVER_CLOCK_H_
