// The CSV layer the tools share: the points file that rotorwash-flow reads
// (and any tool that takes points), and a writer of numeric CSV rows.
//
// Points file format: the first line that is neither blank nor a comment
// must be the header `x,y,z`; every following non-blank, non-comment line
// holds three comma-separated finite numbers (m, site frame). A comment line
// starts with `#` (after optional white space); white space around fields
// and a trailing CR (CRLF files) are ignored. Errors name the source and the
// line number (1-based, counting every line).
//
// Thread safety: the functions are reentrant.
#ifndef RW_SERVER_POINTS_CSV_H_
#define RW_SERVER_POINTS_CSV_H_

#include <Eigen/Core>
#include <iosfwd>
#include <string>

#include "rw/core/status.h"

namespace rw::server {

// Reads a points CSV from in into *points (3 x n, n >= 1); source_name is
// used in messages ("<source_name>:<line>: ...").
core::Status ReadPointsCsv(std::istream& in, const std::string& source_name,
                           Eigen::Matrix3Xd* points);

// Reads the points CSV file at path (see ReadPointsCsv); a file that cannot
// be opened is an error naming it.
core::Status ReadPointsFile(const std::string& path, Eigen::Matrix3Xd* points);

}  // namespace rw::server

#endif  // RW_SERVER_POINTS_CSV_H_
