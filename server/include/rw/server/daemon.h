// rotorwashd's engine: the DDS entities, the site pipeline and the frame
// loop that joins them. Each frame: take every waiting input sample
// (validating it; a rejected sample gives one coalesced event and is
// dropped), list the aircraft extrapolated to the frame's time, run one
// physics::Step, publish the outputs, record the frame's health, and
// publish ServerStatus when due. The loop runs until a stop is requested,
// then publishes STOPPING, disposes its instances and returns.
//
// Thread safety: Run occupies the calling thread (the frame thread); the
// evaluation threads are the daemon's pool. RequestStop / RequestReload may
// be called from any thread (a signal handler sets the flags they read).
#ifndef RW_SERVER_DAEMON_H_
#define RW_SERVER_DAEMON_H_

#include <atomic>
#include <functional>
#include <memory>

#include "rw/core/status.h"
#include "rw/server/clock.h"
#include "rw/server/daemon_config.h"

namespace rw::server {

class SystemdNotifier;

// Requests from outside the frame loop (signal handlers set them).
struct DaemonSignals {
  std::atomic<int> stop{0};    // > 0: shut down.
  std::atomic<int> reload{0};  // Incremented per SIGHUP; the loop applies each once.
};

class Daemon {
 public:
  // Reloads the config (SIGHUP): returns the new config or why not.
  using ConfigLoader = std::function<core::Result<DaemonConfig>()>;

  // Builds the site and the DDS entities from config (profile file and
  // domain already resolved in it). clock: null for the steady clock;
  // notifier: null outside systemd. Fails naming the key, file or entity.
  static core::Result<std::unique_ptr<Daemon>> Create(const DaemonConfig& config,
                                                      Clock* clock = nullptr,
                                                      SystemdNotifier* notifier = nullptr);
  ~Daemon();

  // Runs frames until signals->stop > 0 (or max_frames > 0 frames ran), then
  // publishes STOPPING and disposes every instance. reload loads the config
  // when signals->reload changes.
  core::Status Run(DaemonSignals* signals, const ConfigLoader& reload, long long max_frames = 0);

  // Returns the frames stepped so far.
  long long frames() const;

 private:
  class Impl;
  explicit Daemon(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rw::server

#endif  // RW_SERVER_DAEMON_H_
