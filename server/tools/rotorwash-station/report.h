// rotorwash-station report: PNG plots of an SQLite recording, drawn by
// gnuplot (Debian's gnuplot-nox, pngcairo terminal), no daemon needed.
//
//   rotorwash-station report FILE.sqlite --plots DIR [--gnuplot PROGRAM]
//
// Into DIR (created if missing) it writes each plot's data (*.dat), the
// gnuplot script (report.gp, to re-run or edit) and, when the recording has
// what a plot needs:
//   object_height.png      height z of every object vs sim time (ObjectPose)
//   ground_tracks.png      x-y tracks of the objects (start o, end x) and of
//                          the aircraft (AircraftState, if recorded)
//   cable_deflection.png   horizontal distance of each cable's free end from
//                          its first node (the hook) vs sim time (CableState)
//   hazard_map.png         the worst index of each cell over the run, in the
//                          index colours, with the contours of the largest
//                          force at the three thresholds (the index boundaries)
//                          and the objects' and persons' last positions
//   outwash.png            mean speed vs height at each radius of the flow
//                          queries' points (FlowResult with the FlowQuery
//                          points: record with --record-inputs); radius about
//                          the aircraft's mean position
//   realtime_fraction.png  ServerStatus realtime_fraction and its p99 vs time
// A plot without data is skipped with a line that says why. Images are
// 1000 x 700 pixels. Exit codes: 0 done, 1 gnuplot failed or a file could not
// be written, 2 bad command line or not a recording.
#ifndef RW_STATION_REPORT_H_
#define RW_STATION_REPORT_H_

#include <string>
#include <vector>

namespace rw::station {

// Plot size (pixels).
inline constexpr int kPlotWidth = 1000;
inline constexpr int kPlotHeight = 700;

// Runs `report` with the arguments after the command word. Returns the exit
// code.
int RunReport(const std::vector<std::string>& args);

}  // namespace rw::station

#endif  // RW_STATION_REPORT_H_
