// The web view's wire format: a LiveSnapshot as one JSON object, which the
// page (web/index.html) draws. Non-finite numbers are written null (JSON has
// no NaN); strings are escaped (ids and messages may carry any bytes a
// station sent).
//
// {"version", "rt", "status": {...} | null, "progress": {...},
//  "grid_version", "grid": {...} (only when asked for),
//  "objects": [{"id", "p": [x, y, z], "speed", "rest"}],
//  "cables": [{"id", "nodes": [[x, y, z], ...]}],
//  "aircraft": [{"id", "type", "p", "heading"}],
//  "personnel": [{"id", "p" | null, "heading", "index" | null, "force_n" | null}],
//  "events": [{"seq", "sim_time", "severity", "topic", "key", "message", "detail"}],
//  "events_total"}
// The grid: {"site_id", "sim_time", "origin", "cell", "nx", "ny", "index"
// (a string of digits '0'..'3', row-major ix + nx * iy), "thresholds_n",
// "alive"}. Units and frame as in the ICD (SI, site frame).
//
// Pure functions; thread safe.
#ifndef RW_STATION_WEB_JSON_H_
#define RW_STATION_WEB_JSON_H_

#include <string>

#include "live_model.h"

namespace rw::station {

// Returns the JSON text of s; the grid only if with_grid (and there is one),
// and at most max_events of the latest events.
std::string SnapshotJson(const LiveSnapshot& s, bool with_grid, size_t max_events = 12);

// Returns text as a JSON string literal (quotes included), with control
// characters, quotes, backslashes and bytes that are not UTF-8 escaped
// (a stray byte becomes U+FFFD).
std::string JsonString(const std::string& text);

// Returns the JSON array of the hazard colours (hazard_colors.h), e.g.
// [{"index":0,"name":"none","hex":"#2e7d32"},...].
std::string HazardColorsJson();

}  // namespace rw::station

#endif  // RW_STATION_WEB_JSON_H_
