// What the wake's files share (private to rw_core): the data of a
// WakeState (marker rings, per-node strength state, rotor phases, the last
// environment, and the scratch buffers of a step, all sized once by
// WakeModel::NewState; WakeState holds it by pointer and copies it deeply;
// not thread safe), the per-segment helpers every part reads, and the
// functions of the step's parts, by the file that defines them:
//   wake.cc             the model, the state, the public entry points
//   wake_params.cc      the validation of WakeParams
//   wake_segments.cc    the segment sets of a state or a stage geometry
//   wake_coarsen.cc     the evaluated markers (coarser far wake, multirate)
//   wake_strength.cc    wall-jet decay and the over-stretch cut
//   wake_merge.cc       merged old filaments: plan and hand-over
//   wake_multirate.cc   multirate old sources: split, held velocities, refresh
//   wake_step.cc        kinematics, the fine step, StepWake
//   wake_frame_step.cc  the frame step (several release steps per Heun step)
#ifndef RW_CORE_SRC_WAKE_INTERNAL_H_
#define RW_CORE_SRC_WAKE_INTERNAL_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "rw/core/induced_velocity.h"
#include "rw/core/parallel.h"
#include "rw/core/segments.h"
#include "rw/core/status.h"
#include "rw/core/vortex_core.h"
#include "rw/core/wake.h"

namespace rw::core::internal {

struct WakeData {
  // Returns the slot of node k (0 = newest) of filament f in the rings.
  int Slot(int f, int k) const { return f * stride + (head + k) % stride; }

  // The wake.
  int filament_count = 0;
  int stride = 0;          // Nodes per filament ring (segments + 1).
  int head = 0;            // Ring index of node 0 (newest).
  int live = 0;            // Live segments per filament.
  double time_s = 0.0;     // Simulated time since creation (s).
  double pending_s = 0.0;  // Time not yet stepped (less than one wake step, s).
  long long steps = 0;     // Release steps taken.
  long long nonfinite_nodes = 0;  // Node updates rejected as non-finite.
  long long cut_segments = 0;     // Segments cut for over-stretching.
  long long convection_steps = 0; // Heun steps taken (the multirate clock).
  Eigen::Matrix3Xd nodes;         // Marker positions, ring per filament (m).
  Eigen::VectorXd birth_gamma;    // Bound circulation when the node was released (per node slot).
  Eigen::VectorXd age;            // Age of each node (s).
  Eigen::VectorXd decay;          // Wall-jet decay factor of the segment starting at the node (<= 1).
  Eigen::VectorXd ref_radius;     // Ring radius of the segment when it entered the ground layer (0: not yet).
  Eigen::Matrix3Xd origin;        // Hub centre when the node was released (m).
  // Merged filaments (WakeParams::merge2_turns): the circulation (m^2/s, at
  // release, before decay and fade) the segment starting at the node
  // carries for the filaments merged into it (0 elsewhere).
  Eigen::VectorXd merged_gamma;
  std::vector<double> azimuth;      // Blade azimuth per rotor (rad).
  std::vector<double> gamma_bound;  // Bound circulation per rotor (m^2/s).
  std::vector<double> omega;        // Rotor speed per rotor (rad/s).
  std::vector<AircraftPose> poses;  // Aircraft poses at the end of the last step.
  WakeEnvironment env;              // Environment of the last step.
  // Multirate (WakeParams::multirate_steps > 1): per node slot, the velocity
  // of its last evaluated convection step (mean of predictor and corrector, m/s).
  Eigen::Matrix3Xd held_vel;
  // Multirate old sources (WakeParams::old_source_turns; wake_multirate.cc).
  // Per node slot: the old sources' velocity at the last refresh (mean of
  // its two stages, m/s) and its change per convection step (0: held).
  Eigen::Matrix3Xd old_vel;
  Eigen::Matrix3Xd old_rate;
  long long old_refresh_release = -1;  // Release steps taken at the last refresh (-1: none yet).
  long long old_refresh_step = 0;      // Convection steps taken at the last refresh.
  int old_interval = 1;                // Convection steps from the last refresh to the next.
  bool old_rate_valid = false;         // old_rate holds a two-refresh difference.
  long long old_refreshes = 0;         // Refresh steps taken.
  double old_error = 0.0;              // Achieved error measured at the last refresh.

  // Scratch of a step (its contents do not carry over to the next step).
  std::vector<int> kept_nodes;  // One filament's kept markers (UnpackCubic).
  Eigen::Matrix3Xd vel;       // Velocity at the nodes.
  Eigen::Matrix3Xd vel_pred;  // Velocity at the predicted nodes.
  Eigen::Matrix3Xd pos_pred;  // Predicted node positions.
  Eigen::Matrix3Xd free_pts;  // Packed free nodes.
  Eigen::Matrix3Xd free_vel;  // Velocities at the packed free nodes.
  Eigen::Matrix3Xd tips;      // Release points at the end of a step.
  // Frame-step scratch, column f * K + (j - 1) for the marker filament f
  // releases at the j-th release step of a convection step (K = the model's
  // release_steps_per_convection_step).
  Eigen::Matrix3Xd young_release;  // Release points (m).
  Eigen::Matrix3Xd young_origin;   // Hub centre at release (m).
  Eigen::Matrix3Xd young_vel0;     // Velocity at release (m/s).
  Eigen::Matrix3Xd young_nodes;    // Young nodes of a stage geometry, newest first (m).
  Eigen::Matrix3Xd stage_nodes;    // Existing nodes extrapolated to a stage time (m).
  SegmentSet segments;             // Wake + image segments.
  // Per filament: its segments of a stage geometry (BuildStage), built in
  // parallel and then appended to segments in filament order.
  std::vector<SegmentSet> filament_segments;
  // Multirate old sources' scratch: the old sources' velocity at the
  // predictor / corrector markers of a refresh step (slot layout), the
  // evaluation's old part (packed columns), the points evaluated against
  // the old sources on a held step and their velocities, the old set and
  // its per-filament parts.
  Eigen::Matrix3Xd old_pred, old_corr, old_free, fresh_pts, fresh_vel;
  SegmentSet old_segments;
  std::vector<SegmentSet> filament_old_segments;
};

// Per-segment and per-node helpers (inline: read for every segment of
// every build).

// Sign of a filament's circulation along node k -> k+1: the bound vortex of
// a blade turning counter-clockwise about its thrust axis points root to
// tip (Kutta-Joukowski, lift along the thrust axis), and by Helmholtz the
// tip trailer carries it on from the tip into the wake; clockwise rotors
// are the mirror image (opposite sign); root trailers have the opposite sign.
inline double Sign(const WakeModel& m, int f) {
  const WakeModel::Filament& fil = m.filaments()[f];
  const double sense = m.rotors()[fil.rotor].spec->rotation_sense >= 0 ? 1.0 : -1.0;
  return fil.root ? -sense : sense;
}

// Linear fade of the oldest fade_turns, so that the truncated wake ends in
// a gradual release of circulation rather than a spurious end vortex.
inline double Fade(const WakeModel& m, int k) {
  const int n = m.segments_per_filament();
  const double nf = m.params().fade_turns / m.params().turns * n;
  if (nf <= 0.0) return 1.0;
  return std::clamp((n - k) / nf, 0.0, 1.0);
}

// Squire / Bhagwat-Leishman core growth with the eddy-viscosity factor
// delta (fixed, or Ramasamy-Leishman 1 + a1 Gamma / nu).
inline double CoreRadius(const WakeModel& m, int rotor, double gamma_abs, double age) {
  const WakeParams& p = m.params();
  const double nu = p.kinematic_viscosity_m2_s;
  const double delta = p.eddy_viscosity_delta > 0.0
                           ? p.eddy_viscosity_delta
                           : 1.0 + p.ramasamy_leishman_a1 * gamma_abs / nu;
  return rw::core::CoreRadius(m.rotors()[rotor].initial_core_radius_m, delta, nu, age);
}

// Circulation (signed along node k -> k + 1, with decay and fade) and core
// radius of segment k of filament f of the state.
inline void Segment(const WakeModel& m, const WakeData& s, int f, int k, double* gamma,
                    double* rc) {
  const int slot = s.Slot(f, k);
  const int slot1 = s.Slot(f, k + 1);
  const double g0 = s.birth_gamma[slot] + s.merged_gamma[slot];
  const double age = 0.5 * (s.age[slot] + s.age[slot1]);
  *gamma = Sign(m, f) * g0 * s.decay[slot] * Fade(m, k);
  *rc = CoreRadius(m, m.filaments()[f].rotor, g0, age);
}

// Segment k of filament f's existing nodes in a frame-step stage geometry
// (BuildStage): segment ny + k of the filament, aged by age_shift.
inline void StageSegment(const WakeModel& m, const WakeData& s, int f, int k, int ny,
                         double age_shift, double* gamma, double* rc) {
  const int sl = s.Slot(f, k), sl1 = s.Slot(f, k + 1);
  const double g0 = s.birth_gamma[sl] + s.merged_gamma[sl];
  const double age = 0.5 * (s.age[sl] + s.age[sl1]) + age_shift;
  *gamma = Sign(m, f) * g0 * s.decay[sl] * Fade(m, ny + k);
  *rc = CoreRadius(m, m.filaments()[f].rotor, g0, age);
}

// Returns the oldest live node of filament f: the wake's, or the node at
// which a merge ends the filament (WakeParams::merge2_turns).
inline int LastNode(const WakeModel& m, const WakeData& s, int f) {
  return std::min(s.live, m.end_node(f));
}

// Coarser far wake (WakeParams::coarse2_turns, coarse4_turns): returns
// true if node k of a filament whose oldest node is `last` is a kept
// marker, given the release steps taken (node k was released at step
// steps - k). Kept: every node younger than coarse2_node, the oldest, and
// beyond coarse2_node (coarse4_node) the nodes released at a multiple of
// 2 (4) release steps, so a node keeps its role as it ages.
inline bool Kept(const WakeModel& m, long long steps, int k, int last) {
  if (k < m.coarse2_node() && k < m.coarse4_node()) return true;
  if (k >= last) return true;
  const long long every = k >= m.coarse4_node() ? 4 : 2;
  return (steps - k) % every == 0;
}

// Returns true if node k ends a source segment: every node when only the
// evaluated markers are coarsened (WakeParams::coarse_targets_only),
// otherwise the kept markers of Kept.
inline bool KeptSource(const WakeModel& m, long long steps, int k, int last) {
  return m.params().coarse_targets_only || Kept(m, steps, k, last);
}

// Returns p lifted to the smallest height above the plane that markers keep.
inline Eigen::Vector3d Lifted(const WakeModel& m, const WakeData& s, Eigen::Vector3d p) {
  if (m.params().ground_plane) {
    const double zmin = s.env.deck_height_m + m.params().min_height_above_plane_m;
    if (p.z() < zmin) p.z() = zmin;
  }
  return p;
}

// Returns the first node index of a level that starts at `turns` (>= 1:
// node 0 sits on the blade; `never`, beyond the oldest node, when off).
inline int FirstNode(double turns, double steps_per_turn, int never) {
  return turns > 0.0 ? std::clamp(static_cast<int>(std::lround(turns * steps_per_turn)), 1, never)
                     : never;
}

// wake_params.cc: OK if params are valid, otherwise an error naming the field.
Status ValidateWakeParams(const WakeParams& params);

// wake_segments.cc: the segment sets (wake + images).
void Build(const WakeModel& m, const WakeData& s, const Eigen::Matrix3Xd& pos,
           const Eigen::Matrix3Xd* new_tips, SegmentSet* out);
// With old_out, the existing segments from node old_from on (a merged
// chord by its first node; a connecting segment by the node before its
// merge node) go to *old_out instead of *out.
void BuildStage(const WakeModel& m, WakeData& s, int ny, const Eigen::Matrix3Xd& young,
                const Eigen::Matrix3Xd& pos, double age_shift, const ParallelFor& parallel_for,
                SegmentSet* out, int old_from = 0, SegmentSet* old_out = nullptr);

// wake_coarsen.cc: the evaluated markers and the velocities of all.
int PackMarkers(const WakeModel& m, WakeData& s, const Eigen::Matrix3Xd& pos, int q,
                bool held = false);
int UnpackMarkers(const WakeModel& m, WakeData& s, int q, const Eigen::Vector3d& u_inf,
                  Eigen::Matrix3Xd* vel, bool held = false);

// wake_strength.cc: the circulation as the segments age.
void UpdateWallJetDecay(const WakeModel& m, WakeData& s, int released);
void CutOverstretched(const WakeModel& m, WakeData& s, long long steps_after,
                      int released);

// wake_merge.cc: merged old filaments. PlanMerges fills merges and
// end_node for a model whose rotors, filaments and time step are set.
void PlanMerges(const WakeModel& m, double steps_per_turn, int never,
                std::vector<WakeModel::FilamentMerge>* merges, std::vector<int>* end_node);
void MergeFilaments(const WakeModel& m, WakeData& s, int released);

// wake_multirate.cc: multirate old sources (WakeParams::old_source_turns).
// A frame step's plan: whether old sources exist (active) and this step
// refreshes their velocity, the first existing node whose segments are old
// (BuildStage's old_from), how many of the newest nodes were released
// since the last refresh (fresh), convection steps since it (since).
struct OldSourcePlan {
  bool active = false;
  bool refresh = false;
  int old_from = 0;
  int fresh = 0;
  long long since = 0;
};
OldSourcePlan PlanOldSources(const WakeModel& m, WakeData& s);
// Evaluates the packed points free_pts[0, q) (markers of pos in [0, n),
// then the step's young markers) in s.segments (young) and s.old_segments:
// on a refresh step free_vel gets both and *old_stage the old part per
// slot; otherwise free_vel gets the young part, plus the old part at the
// young markers (and, for AddOldVelocity, at the fresh markers).
void EvaluateStage(const WakeModel& m, WakeData& s, const OldSourcePlan& plan,
                   InducedVelocityEvaluator& ev, const Eigen::Matrix3Xd& pos, int n, int q,
                   int ny, double age_shift, Eigen::Matrix3Xd* old_stage);
// After UnpackMarkers on a step that is not a refresh: adds the old
// sources' velocity to every marker's (fresh: evaluated; others: held or
// extrapolated).
void AddOldVelocity(const WakeModel& m, WakeData& s, const OldSourcePlan& plan,
                    const Eigen::Matrix3Xd& pos, int ny, double age_shift, Eigen::Matrix3Xd* vel);
// On a refresh step, after the corrector: stores the old sources' velocity
// per marker, measures the achieved error and sets the next interval.
void StoreOldSources(const WakeModel& m, WakeData& s, const OldSourcePlan& plan);

// wake_step.cc: kinematics and the end of a marker's step.
Eigen::Vector3d ReleasePoint(const WakeModel& m, const WakeData& s, int f);
void BeginStep(const WakeModel& m, const WakeInputs& in, WakeData& s, double t_rel);
void AdvanceBlades(const WakeModel& m, const WakeInputs& in, WakeData& s, double t_rel,
                   double dt);
void CommitNode(const WakeModel& m, WakeData& s, int f, int k,
                const Eigen::Vector3d& next, double dt);

// wake_frame_step.cc: one frame step of mr release steps of h.
void StepFrame(const WakeModel& m, const WakeInputs& in, WakeData& s, double t_rel,
               InducedVelocityEvaluator& ev, double h, int mr, const ParallelFor& parallel_for);

}  // namespace rw::core::internal

#endif  // RW_CORE_SRC_WAKE_INTERNAL_H_
