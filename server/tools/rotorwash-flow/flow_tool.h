// rotorwash-flow's own code: its options, its run (the site pipeline with
// one hovering aircraft and the points as a flow query, sampled over the
// last seconds) and its output, separated from main() so that tests can
// call every piece.
//
// Output format (OUT.csv, one row per input point, in input order):
//   x,y,z,u_mean,v_mean,w_mean,speed_mean,speed_peak
// x, y, z: the point (m, site frame, z up) as read; u_mean, v_mean, w_mean:
// the time means of the air velocity components (m/s, site frame: wind plus
// rotorwash) over the averaging window; speed_mean: the time mean of the
// speed |u| (m/s); speed_peak: the largest speed (m/s) sampled at the frame
// rate in the window. The window is the last `average` seconds of the run.
// The points file format is rw/server/points_csv.h's.
//
// Exit codes of RunFlowTool: 0 success (also --help), 1 runtime failure
// (writing the output failed part-way, or the wake failed numerically),
// 2 bad input (arguments, catalog, points file, output not writable).
//
// Thread safety: the functions are reentrant; RunFlow uses its own threads.
#ifndef RW_TOOLS_ROTORWASH_FLOW_FLOW_TOOL_H_
#define RW_TOOLS_ROTORWASH_FLOW_FLOW_TOOL_H_

#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

#include "rw/core/aircraft_type.h"
#include "rw/core/status.h"
#include "rw/physics/site.h"
#include "rw/physics/world.h"

namespace rw::tools {

// Exit code of a successful run (or --help).
inline constexpr int kFlowExitOk = 0;
// Exit code of a runtime failure after the inputs were accepted.
inline constexpr int kFlowExitRuntime = 1;
// Exit code of bad input: arguments, catalog, points file or output path.
inline constexpr int kFlowExitBadInput = 2;

// The options of one run (SI units, site frame); the values are the defaults.
struct FlowToolOptions {
  bool help = false;                        // --help.
  std::string aircraft;                     // --aircraft: catalog type name (required).
  double weight_n = 0.0;                    // --weight-n: gross weight (N); 0: the type's default.
  Eigen::Vector3d hub{0.0, 0.0, 0.0};       // --hub: aircraft reference point (m; required).
  double deck_height_m = 0.0;               // --deck-height: ground/deck plane height (m).
  Eigen::Vector3d wind{0.0, 0.0, 0.0};      // --wind: uniform wind (m/s).
  double duration_s = 20.0;                 // --duration: simulated time (s).
  double average_s = 5.0;                   // --average: averaging window at the end (s).
  std::string points_path;                  // --points: input points CSV (required).
  std::string out_path;                     // --out: output CSV (required).
  int threads = 2;                          // --threads.
  int evaluator = 0;                        // --evaluator: 0 multipole, 1 direct.
  double turns = 0.0;                       // --turns: wake turns (0: the site's policy).
  double azimuth_step_deg = 18.0;           // --azimuth-step-deg.
  int root_trailer = 0;                     // --root-trailer 0|1.
  int release_steps_per_convection_step = 0;  // --release-steps-per-convection-step (0: one per frame).
  std::string catalog_dir;                  // --catalog: empty: DefaultAircraftDir().
  std::string physics_path;                 // --physics: empty: DefaultPhysicsConfigPath() if it exists.
};

// Returns the --help text.
std::string FlowToolUsage();

// Parses args (without the program name) into *options (from the defaults).
// Checks the cross-flag rules too (average <= duration).
core::Status ParseFlowToolArgs(const std::vector<std::string>& args, FlowToolOptions* options);

// The time statistics of the flow at the points over the averaging window.
struct FlowResults {
  Eigen::Matrix3Xd mean_velocity;  // Time mean of the air velocity (m/s), per point.
  Eigen::VectorXd speed_mean;      // Time mean of the speed |u| (m/s), per point.
  Eigen::VectorXd speed_peak;      // Largest sampled speed (m/s), per point.
  int window_frames = 0;           // Frames sampled in the window.
};

// What a run did, for the summary on stderr and for tests.
struct FlowRunSummary {
  double turns = 0.0;               // Wake turns kept.
  double frame_s = 0.0;             // Frame period (s).
  int frames = 0;                   // Frames run.
  int wake_segments = 0;            // Wake segments at the end (without images).
  int eval_points = 0;              // Points of the last frame's batch.
  double mean_compute_s = 0.0;      // Mean wall time per frame (s).
  double window_compute_s = 0.0;    // Mean wall time per frame (s) in the averaging window.
  double wall_s = 0.0;              // Wall time of the whole run (s).
};

// Returns the site config of a run: the one type, the wake and evaluator
// options, the physics config (world) with the deck at --deck-height, the
// points as the region served.
physics::SiteConfig FlowSiteConfig(const FlowToolOptions& options, const core::AircraftType& type,
                                   const physics::WorldParams& world, const Eigen::Matrix3Xd& points);

// Runs the site from rest to options.duration_s and samples the air velocity
// at points every frame of the averaging window. Progress goes to *log if
// not null. On failure returns an error and sets *exit_code.
core::Status RunFlow(const FlowToolOptions& options, const core::AircraftType& type,
                     const physics::WorldParams& world, const Eigen::Matrix3Xd& points,
                     std::ostream* log, FlowResults* results, FlowRunSummary* summary,
                     int* exit_code);

// Writes the header and one row per point (format in the file comment).
void WriteResultsCsv(std::ostream& out, const Eigen::Matrix3Xd& points, const FlowResults& results);

// The whole tool: parses args, loads the aircraft type, the physics config
// and the points, checks that the output can be written, runs, writes
// OUT.csv and the summary. --help goes to out, messages to err.
int RunFlowTool(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace rw::tools

#endif  // RW_TOOLS_ROTORWASH_FLOW_FLOW_TOOL_H_
