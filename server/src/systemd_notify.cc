// SystemdNotifier: sd_notify(3) and sd_watchdog_enabled(3) from libsystemd.
#include "rw/server/systemd_notify.h"

#include <systemd/sd-daemon.h>

#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

namespace rw::server {

SystemdNotifier::SystemdNotifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  enabled_ = socket != nullptr && socket[0] != '\0';
  uint64_t usec = 0;
  // unset_environment = 0: the variables stay, so a second notifier (tests)
  // sees the same; sd_watchdog_enabled checks WATCHDOG_PID, so a child that
  // inherits them does not ping for us.
  if (enabled_ && sd_watchdog_enabled(0, &usec) > 0) {
    watchdog_period_ = std::chrono::microseconds(usec);
  }
}

core::Status SystemdNotifier::Send(const char* state) const {
  if (!enabled_) return core::Status::Ok();
  const int r = sd_notify(0, state);
  if (r >= 0) return core::Status::Ok();
  std::string first_line(state, std::strcspn(state, "\n"));
  const char* socket = std::getenv("NOTIFY_SOCKET");
  return core::Status::Error("sd_notify(" + first_line + ") to NOTIFY_SOCKET=" +
                             (socket != nullptr ? socket : "") +
                             " failed: " + std::strerror(-r));
}

core::Status SystemdNotifier::Ready() { return Send("READY=1"); }

core::Status SystemdNotifier::Reloading() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  const unsigned long long usec = static_cast<unsigned long long>(ts.tv_sec) * 1000000ULL +
                                  static_cast<unsigned long long>(ts.tv_nsec) / 1000ULL;
  const std::string state = "RELOADING=1\nMONOTONIC_USEC=" + std::to_string(usec);
  return Send(state.c_str());
}

core::Status SystemdNotifier::Stopping() { return Send("STOPPING=1"); }

core::Status SystemdNotifier::Status(std::string_view text) {
  if (!enabled_) return core::Status::Ok();
  std::string state = "STATUS=";
  state.append(text);
  for (size_t i = 7; i < state.size(); ++i) {
    if (state[i] == '\n' || state[i] == '\r') state[i] = ' ';
  }
  return Send(state.c_str());
}

core::Status SystemdNotifier::Watchdog(bool* sent) { return WatchdogAt(Clock::now(), sent); }

core::Status SystemdNotifier::WatchdogAt(Clock::time_point now, bool* sent) {
  if (sent != nullptr) *sent = false;
  if (!enabled_ || watchdog_period_.count() <= 0) return core::Status::Ok();
  const int64_t now_ticks = now.time_since_epoch().count();
  const int64_t half_ticks =
      std::chrono::duration_cast<Clock::duration>(watchdog_period_).count() / 2;
  int64_t last = last_ping_ticks_.load(std::memory_order_relaxed);
  if (last != kNoPing && now_ticks - last < half_ticks) return core::Status::Ok();
  // Of threads racing here, only the one that moves the time on pings.
  if (!last_ping_ticks_.compare_exchange_strong(last, now_ticks, std::memory_order_relaxed)) {
    return core::Status::Ok();
  }
  core::Status status = Send("WATCHDOG=1");
  if (sent != nullptr) *sent = status.ok();
  return status;
}

}  // namespace rw::server
