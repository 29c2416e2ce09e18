// Reading an SQLite recording of rotorwash-station (sqlite_recorder.h has the
// schema): opened read-only, the format checked, rows handed to a callback.
// Used by `replay` and `report`.
//
// Thread safety: one Recording is used from one thread.
#ifndef RW_STATION_RECORDING_H_
#define RW_STATION_RECORDING_H_

#include <functional>
#include <memory>
#include <string>

#include "rw/core/status.h"

struct sqlite3;
struct sqlite3_stmt;

namespace rw::station {

class Recording {
 public:
  // Opens path read-only; fails naming the file if it is missing, not
  // SQLite, or not a recording of a version this build reads.
  static core::Result<std::unique_ptr<Recording>> Open(const std::string& path);
  ~Recording();
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

  // Returns meta[key] ("" if absent).
  std::string Meta(const std::string& key);

  // Runs sql and calls row(statement) for every result row (read the
  // columns with sqlite3_column_*) until it returns false. Fails naming the
  // file and SQLite's message.
  core::Status Query(const std::string& sql, const std::function<bool(sqlite3_stmt*)>& row);

  const std::string& path() const { return path_; }

 private:
  Recording() = default;
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace rw::station

#endif  // RW_STATION_RECORDING_H_
