// The daemon's side of systemd's notify protocol (sd_notify(3)) for a
// Type=notify service: READY=1, RELOADING=1, STOPPING=1, STATUS= and the
// service watchdog's WATCHDOG=1, sent as datagrams to $NOTIFY_SOCKET through
// libsystemd. Outside systemd (no NOTIFY_SOCKET) every call is a no-op that
// succeeds.
//
// Thread safety: after construction every method may be called from any
// thread concurrently (sd_notify opens a socket per call; the watchdog's
// last-ping time is an atomic). Construct it early in main, before other
// threads start: it reads the environment.
#ifndef RW_SERVER_SYSTEMD_NOTIFY_H_
#define RW_SERVER_SYSTEMD_NOTIFY_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <string_view>

#include "rw/core/status.h"

namespace rw::server {

// Sends the service's state changes and watchdog pings to systemd.
class SystemdNotifier {
 public:
  using Clock = std::chrono::steady_clock;

  // Reads NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID (sd_watchdog_enabled(3))
  // from the environment, once.
  SystemdNotifier();

  SystemdNotifier(const SystemdNotifier&) = delete;
  SystemdNotifier& operator=(const SystemdNotifier&) = delete;

  // Returns true if NOTIFY_SOCKET was set and non-empty at construction
  // (the process runs as a Type=notify service, or under a stand-in).
  bool enabled() const { return enabled_; }

  // Returns systemd's watchdog timeout for this process (WatchdogSec=, from
  // WATCHDOG_USEC when WATCHDOG_PID is unset or this process), or zero when
  // no watchdog is configured.
  std::chrono::microseconds WatchdogPeriod() const { return watchdog_period_; }

  // Sends READY=1: start-up is complete (DDS entities are up), or a reload
  // announced by Reloading() is finished. systemd's watchdog starts counting
  // at the first READY=1.
  core::Status Ready();

  // Sends RELOADING=1 with MONOTONIC_USEC= (CLOCK_MONOTONIC, microseconds;
  // systemd 253 and later require it for Type=notify-reload, older versions
  // ignore it). Call Ready() when the reload is done.
  core::Status Reloading();

  // Sends STOPPING=1: the service has begun its shutdown.
  core::Status Stopping();

  // Sends STATUS=text, the one-line state shown by `systemctl status`
  // (for example "17.2 Hz, real-time fraction 0.41, 1 aircraft, 100 objects").
  // Newlines in text are sent as spaces, as a newline would end the field.
  core::Status Status(std::string_view text);

  // Sends WATCHDOG=1 if a watchdog is configured and the last ping sent is at
  // least WatchdogPeriod() / 2 old (or none was sent yet); otherwise does
  // nothing. Meant to be called once per frame, only while frames are being
  // made, so that a stalled frame loop lets systemd restart the service.
  // Sets *sent (if not null) to whether a ping went out.
  core::Status Watchdog(bool* sent = nullptr);

  // Watchdog() with the current time given (for tests on virtual time).
  core::Status WatchdogAt(Clock::time_point now, bool* sent = nullptr);

 private:
  // Sends state (newline-separated assignments) with sd_notify; OK when
  // disabled.
  core::Status Send(const char* state) const;

  bool enabled_ = false;
  std::chrono::microseconds watchdog_period_{0};
  // Time of the last watchdog ping (Clock ticks since its epoch); kNoPing
  // before the first.
  static constexpr int64_t kNoPing = std::numeric_limits<int64_t>::min();
  std::atomic<int64_t> last_ping_ticks_{kNoPing};
};

}  // namespace rw::server

#endif  // RW_SERVER_SYSTEMD_NOTIFY_H_
