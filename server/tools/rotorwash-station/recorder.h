// The station's recorder: every sample a station receives, written with its
// receive time either to one JSON-lines file per topic (DIR/<topic>.jsonl,
// e.g. DIR/object_pose.jsonl) or, for a path ending in .sqlite or .db, to
// one SQLite file (sqlite_recorder.h: the same JSON fields plus the sample's
// CDR bytes, for replay); and a summary of what was received that the
// player's wait conditions test (counts, latest server state, events).
//
// Each line is one JSON object: "rt" (receive time, s since the station
// started, steady clock), "wall" (receive time, s since the Unix epoch),
// "sample" ("alive", "disposed" or "no_writers"), then the ICD fields of the
// sample with their ICD names; Vec3 as [x, y, z], Quat as [w, x, y, z],
// enums by name. Non-finite numbers are written NaN / Infinity / -Infinity
// (Python's json module reads them). A sample without data (dispose,
// unregister) carries only its key field.
//
// Thread safety: the On* methods are called from Fast DDS listener threads,
// concurrently for different topics; everything is guarded by mutexes. Wait
// blocks the calling (player) thread.
#ifndef RW_STATION_RECORDER_H_
#define RW_STATION_RECORDER_H_

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "rotorwash/rotorwash.h"
#include "rw/core/status.h"
#include "rw/server/icd_topics.h"
#include "sqlite_recorder.h"

namespace rw::station {

// What the recorder has received so far (read under Recorder's lock).
struct Observed {
  std::map<std::string, int64_t> count;           // Samples per topic short name.
  std::map<std::string, int64_t> count_by_key;    // Samples per "topic/key".
  std::string status_state;                       // Latest ServerStatus.state ("" = none).
  double daemon_frame_rate_hz = 0.0;              // Latest ServerStatus.frame_rate_hz.
  std::optional<double> output_sim_time;          // Highest sim_time of a daemon output.
  struct Event {
    std::string key, message, source_topic, severity, detail;
  };
  std::vector<Event> events;                      // Every ServerEvent, in order.
};

class Recorder {
 public:
  // Writes the files under dir (created if missing; existing files of the
  // same names are replaced), or the SQLite file dir if IsSqlitePath(dir)
  // (replaced if it exists). skip: topic short names not written (still
  // counted). An empty dir records nothing to files.
  static core::Result<std::unique_ptr<Recorder>> Create(const std::string& dir,
                                                        std::vector<std::string> topics,
                                                        std::vector<std::string> skip);
  ~Recorder();

  // Record one received sample (valid: has data; else state names why not).
  void OnObjectPose(const rotorwash::ObjectPose& s, const std::string& state);
  void OnCableState(const rotorwash::CableState& s, const std::string& state);
  void OnHazardGrid(const rotorwash::HazardGrid& s, const std::string& state);
  void OnPersonnelHazard(const rotorwash::PersonnelHazard& s, const std::string& state);
  void OnWakeGeometry(const rotorwash::WakeGeometry& s, const std::string& state);
  void OnFlowResult(const rotorwash::FlowResult& s, const std::string& state);
  void OnServerStatus(const rotorwash::ServerStatus& s, const std::string& state);
  void OnEvent(const rotorwash::ServerEvent& s, const std::string& state);
  void OnAircraftState(const rotorwash::AircraftState& s, const std::string& state);
  void OnObjectSpec(const rotorwash::ObjectSpec& s, const std::string& state);
  void OnEnvironment(const rotorwash::Environment& s, const std::string& state);
  void OnPersonnelState(const rotorwash::PersonnelState& s, const std::string& state);
  void OnFlowQuery(const rotorwash::FlowQuery& s, const std::string& state);

  // Appends one line {"rt", "wall", "step", "line", "sim_time", "what"} to
  // DIR/station.jsonl: what the player did, for the tests to line up with.
  void LogStep(int step, int line, double sim_time, const std::string& what);

  // Blocks until pred(observed) is true (returns true) or until deadline
  // (returns false). Re-evaluated whenever a sample arrives.
  bool WaitUntil(const std::function<bool(const Observed&)>& pred,
                 std::chrono::steady_clock::time_point deadline);

  // Returns a copy of what was received so far.
  Observed Snapshot() const;

  // Writes buffered lines to the files.
  void Flush();

  // Writes DIR/summary.json (SQLite: the meta rows exit_code, message,
  // received): samples per topic, exit code and message.
  void WriteSummary(int exit_code, const std::string& message);

  // Sets a meta row of an SQLite recording (no-op for JSON lines).
  void SetMeta(const std::string& key, const std::string& value);

 private:
  Recorder() = default;
  // Appends the JSON object body to the topic's file and counts the sample.
  void Record(const std::string& topic, const std::string& key, const std::string& body,
              const std::string& state, const std::optional<double>& sim_time);
  std::string Prefix(const std::string& state) const;
  // True if samples of topic are written (to a file or to SQLite).
  bool Writes(const std::string& topic) const;
  // Inserts the sample into the SQLite recording, if there is one and topic
  // is not skipped.
  template <typename T>
  void Store(server::IcdTopic topic, const T& s, const std::string& key, const std::string& body,
             const std::string& state);

  struct File {
    std::mutex mutex;
    std::FILE* f = nullptr;
  };
  std::string dir_;
  std::map<std::string, std::unique_ptr<File>> files_;  // Fixed after Create.
  std::unique_ptr<SqliteRecorder> sqlite_;               // Set by Create for a .sqlite / .db path.
  std::vector<std::string> sqlite_topics_;               // Topics stored there (fixed after Create).
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  Observed observed_;
};

}  // namespace rw::station

#endif  // RW_STATION_RECORDER_H_
