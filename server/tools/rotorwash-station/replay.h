// rotorwash-station replay: publishes the samples of an SQLite recording
// again, over DDS, with their original timing.
//
//   rotorwash-station replay FILE [--domain N] [--dds-profile FILE] [--rate X]
//                            [--inputs] [--wait-for-readers S]
//
// By default it publishes the recorded output topics (poses, cables, grids,
// personnel hazards, wake geometry, flow results, status, events) the way
// the daemon did, so that other stations (views, after-action review, a
// second recorder) are re-driven exactly: each sample is the recorded CDR
// bytes, deserialized and written unchanged, so it arrives bit for bit as
// recorded. Run it on a domain with no daemon. --inputs publishes the
// recorded input topics instead (aircraft states, objects, environment,
// persons, flow queries; recorded with --record-inputs), to drive a fresh
// daemon through the same sortie; that daemon computes the flow anew, so its
// outputs match the recording only as far as its timing does.
//
// Timing: sample i is written at (rt_i - rt_0) / X wall seconds after the
// start (X = --rate, default 1; 0: as fast as possible). Disposed instances
// are disposed, instances whose writers left are unregistered. Before the
// first sample it waits up to --wait-for-readers seconds (default 10) until
// every topic it will write has a matched reader, then 0.5 s more (the
// readers' side of the match follows one discovery message later).
//
// Exit codes: 0 done, 1 DDS or recording failure or a signal, 2 bad command
// line or not a recording.
#ifndef RW_STATION_REPLAY_H_
#define RW_STATION_REPLAY_H_

#include <atomic>
#include <string>
#include <vector>

namespace rw::station {

// Runs `replay` with the arguments after the command word; stop is set by a
// signal handler. Returns the exit code.
int RunReplay(const std::vector<std::string>& args, const std::atomic<bool>* stop);

}  // namespace rw::station

#endif  // RW_STATION_REPLAY_H_
