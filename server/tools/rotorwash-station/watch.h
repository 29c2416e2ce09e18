// rotorwash-station watch: attaches to a running federation, records and
// prints what it sees, and publishes nothing (no DDS writer is created).
//
//   rotorwash-station watch [--record FILE|DIR] [--domain N] [--dds-profile FILE]
//                           [--duration S] [--skip TOPIC[,TOPIC...]]
//
// It reads every topic of the ICD: the daemon's outputs and the stations'
// inputs. Once a second it prints one line (server state, rate, real-time
// fraction, samples per topic so far) and every new ServerEvent. It runs
// until SIGINT / SIGTERM (exit 0, the recording closed cleanly) or for
// --duration wall seconds. --record and --skip as for `run`.
#ifndef RW_STATION_WATCH_H_
#define RW_STATION_WATCH_H_

#include <atomic>
#include <string>
#include <vector>

namespace rw::station {

// Runs `watch` with the arguments after the command word; stop is set by a
// signal handler (the first signal ends the watch with exit 0). Returns the
// exit code.
int RunWatch(const std::vector<std::string>& args, const std::atomic<bool>* stop);

}  // namespace rw::station

#endif  // RW_STATION_WATCH_H_
