// The points CSV reader (rw/server/points_csv.h).
#include "rw/server/points_csv.h"

#include "rw/server/cli_flags.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <vector>

namespace rw::server {
namespace {

using core::Status;

std::vector<std::string> SplitCommas(const std::string& s) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (;;) {
    const size_t c = s.find(',', start);
    fields.push_back(s.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return fields;
}

}  // namespace

core::Status ReadPointsCsv(std::istream& in, const std::string& source_name,
                           Eigen::Matrix3Xd* points) {
  std::vector<Eigen::Vector3d> rows;
  std::string line;
  int line_number = 0;
  bool have_header = false;
  auto fail = [&](const std::string& what) {
    return Status::Error(source_name + ":" + std::to_string(line_number) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_number;
    const std::string t = TrimBlanks(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> fields = SplitCommas(t);
    if (!have_header) {
      if (fields.size() != 3 || TrimBlanks(fields[0]) != "x" || TrimBlanks(fields[1]) != "y" ||
          TrimBlanks(fields[2]) != "z") {
        return fail("expected the header \"x,y,z\", got \"" + t + "\"");
      }
      have_header = true;
      continue;
    }
    if (fields.size() != 3) {
      return fail("expected 3 comma-separated numbers x,y,z, got " + std::to_string(fields.size()) +
                  " field" + (fields.size() == 1 ? "" : "s") + " in \"" + t + "\"");
    }
    Eigen::Vector3d p;
    static const char* kNames[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      if (Status s = ParseFiniteNumber(fields[i], &p[i]); !s.ok()) {
        return fail(std::string(kNames[i]) + " " + s.message());
      }
    }
    rows.push_back(p);
  }
  if (in.bad()) return Status::Error(source_name + ": read error");
  if (!have_header) {
    return Status::Error(source_name + ": empty points file (expected the header \"x,y,z\" and points)");
  }
  if (rows.empty()) return Status::Error(source_name + ": no points after the header");
  points->resize(3, static_cast<Eigen::Index>(rows.size()));
  for (size_t j = 0; j < rows.size(); ++j) points->col(static_cast<Eigen::Index>(j)) = rows[j];
  return Status::Ok();
}

core::Status ReadPointsFile(const std::string& path, Eigen::Matrix3Xd* points) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Status::Error(path + ": is a directory");
  std::ifstream in(path);
  if (!in) return Status::Error(path + ": cannot open (" + std::strerror(errno) + ")");
  return ReadPointsCsv(in, path, points);
}

}  // namespace rw::server
