// The station's SQLite recording (rotorwash-station --record FILE.sqlite):
// every sample received, with its receive time, in one file that sqlite3,
// Python's sqlite3 module or `rotorwash-station report` can query and that
// `rotorwash-station replay` publishes again.
//
// Schema (format "rotorwash-station recording", version 1):
//   samples(seq INTEGER PRIMARY KEY,   -- receive order over all topics
//           topic TEXT,                -- ICD short name: object_pose, event, ...
//           key TEXT,                  -- the instance key ("" for the event topic's
//                                      -- unkeyed samples: their key field)
//           state TEXT,                -- alive | disposed | no_writers
//           rt REAL, wall REAL,        -- receive time: s since the station started
//                                      -- (steady clock); s since the Unix epoch
//           sim_time REAL, frame INTEGER,  -- the sample's, NULL where the type has none
//           body TEXT,                 -- the ICD fields as JSON (recorder.h's names;
//                                      -- non-finite numbers as null)
//           cdr BLOB)                  -- the sample as received, XCDR1 encapsulated
//                                      -- (the fastddsgen type's serialization): exact
//   steps(seq, rt, wall, step, line, sim_time, what)  -- what the player did
//   meta(key TEXT PRIMARY KEY, value TEXT)  -- format, version, icd_version,
//        topics, started_wall, and at the end exit_code, message, received (JSON)
// Views object_pose, cable_state, hazard_grid, server_status, event,
// flow_result, aircraft_state give the common fields as columns.
//
// One samples table rather than one per topic: receive order over all topics
// is one scan (replay), one prepared insert serves thirteen types, and the
// per-topic fields are one json_extract (or a view) away.
//
// Thread safety: every method may be called from any thread; one mutex
// guards the connection. Rows are inserted in a transaction committed by
// Commit() (the recorder's Flush, about once a second) and at close.
#ifndef RW_STATION_SQLITE_RECORDER_H_
#define RW_STATION_SQLITE_RECORDER_H_

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "rw/core/status.h"
#include "rw/server/icd_topics.h"

struct sqlite3;
struct sqlite3_stmt;

namespace rw::station {

// The recording format's name and version, in meta.
inline constexpr const char* kRecordingFormat = "rotorwash-station recording";
inline constexpr int kRecordingVersion = 1;

// Returns true if path names an SQLite recording (ends in .sqlite or .db).
bool IsSqlitePath(const std::string& path);

// Returns the ICD short topic name ("object_pose") of topic.
std::string IcdShortName(server::IcdTopic topic);

// Returns json with bare NaN / Infinity / -Infinity (outside strings)
// replaced by null, so that SQLite's JSON functions accept it.
std::string JsonForSqlite(const std::string& json);

class SqliteRecorder {
 public:
  // Creates path (an existing file of that name is replaced) with the
  // schema; topics: the short names recorded (stored in meta). Fails naming
  // the file.
  static core::Result<std::unique_ptr<SqliteRecorder>> Create(const std::string& path,
                                                              const std::vector<std::string>& topics);
  // Commits and closes the file.
  ~SqliteRecorder();
  SqliteRecorder(const SqliteRecorder&) = delete;
  SqliteRecorder& operator=(const SqliteRecorder&) = delete;

  // Inserts one sample; sample points to the fastddsgen type of topic (for
  // a sample without data, one with only its key set). body: the JSON
  // fields (recorder.h's format).
  void Write(server::IcdTopic topic, const std::string& key, const std::string& state, double rt,
             double wall, std::optional<double> sim_time, std::optional<int64_t> frame,
             const std::string& body, const void* sample);
  // Inserts one row of steps.
  void LogStep(double rt, double wall, int step, int line, double sim_time, const std::string& what);
  // Sets meta[key] = value.
  void SetMeta(const std::string& key, const std::string& value);
  // Commits the rows inserted so far (and starts a new transaction).
  void Commit();
  // The first error met while writing ("" if none); writing goes on.
  std::string error() const;

 private:
  SqliteRecorder() = default;
  bool Exec(const char* sql);
  void Fail(const std::string& what);

  mutable std::mutex mutex_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_sample_ = nullptr;
  sqlite3_stmt* insert_step_ = nullptr;
  sqlite3_stmt* set_meta_ = nullptr;
  std::string path_;
  std::string error_;
  std::map<server::IcdTopic, eprosima::fastdds::dds::TypeSupport> types_;
  std::vector<unsigned char> buffer_;
};

}  // namespace rw::station

#endif  // RW_STATION_SQLITE_RECORDER_H_
