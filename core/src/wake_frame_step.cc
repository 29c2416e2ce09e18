// The frame step (wake_internal.h): one Heun step over several release
// steps (WakeParams::release_steps_per_convection_step), the young markers
// released within it convected for their remaining time.
#include <algorithm>

#include "wake_internal.h"

namespace rw::core::internal {

namespace {

// The wake's predicted geometry at t0 + j h of a frame step: every existing
// marker up to its filament's end node moved by its predictor velocity
// (into *nodes, state slot layout), and the young markers of each filament
// (young_nodes, newest first): the blade's release point of step j, then
// the markers released at steps j - 1 .. 1 moved from their release points
// by their first velocities.
void ExtrapolateStage(const WakeModel& m, WakeData& s, int j, double h,
                      const ParallelFor& parallel_for, Eigen::Matrix3Xd* nodes) {
  const int per = s.live + 1;
  const int kk = m.params().release_steps_per_convection_step;
  const double t = j * h;
  // One filament per chunk (each writes its own columns). The chunk body
  // captures one pointer, so the ParallelFor's std::function does not
  // allocate.
  struct Job {
    const WakeModel& m;
    WakeData& s;
    int j, per, kk;
    double h, t;
    Eigen::Matrix3Xd* nodes;
    void Run(int f) const {
      // A merged filament's markers beyond its end node are read by no
      // segment set and no evaluation.
      const int live_nodes = std::min(per, m.end_node(f) + 1);
      for (int k = 0; k < live_nodes; ++k) {
        const int sl = s.Slot(f, k);
        nodes->col(sl) = Lifted(m, s, s.nodes.col(sl) + t * s.vel.col(sl));
      }
      s.young_nodes.col(f * kk) = s.young_release.col(f * kk + j - 1);
      for (int i = 1; i < j; ++i) {
        const int idx = f * kk + j - i - 1;  // Released at step j - i.
        s.young_nodes.col(f * kk + i) =
            Lifted(m, s, s.young_release.col(idx) + (i * h) * s.young_vel0.col(idx));
      }
    }
  };
  const Job job{m, s, j, per, kk, h, t, nodes};
  const Job* jp = &job;
  parallel_for(s.filament_count, [jp](int f) { jp->Run(f); });
}

}  // namespace

// One frame step: a single Heun step of H = mr h (mr >= 2 release steps
// of h) over which a marker is still released on every blade each h.
//
// Markers: the existing ones (node 0 on the blade at t0) are convected for
// H; the marker released at t_j = t0 + j h (j = 1 .. mr - 1) for its
// remaining tau_j = H - j h, from its release point P_j (the blade moves
// kinematically, so P_j is known in advance); the one released at t0 + H
// sits on the blade. Each marker takes Heun's step over its own interval,
//   x(t0 + H) = x_r + tau / 2 (u(x_r, t_r) + u(x~, t0 + H)),
//   x~ = x_r + tau u(x_r, t_r),
// which is second order in tau if both velocities are first-order
// accurate in the geometry (predictor) and second-order at the end
// (corrector):
//  - predictor of the existing markers: the wake at t0, as in StepOnce;
//  - predictor of the marker released at t_j: its release point in the
//    wake at t_j, extrapolated from t0 with the predictor velocities
//    (existing nodes at x + j h u(x, t0), earlier young markers at
//    P_i + (j - i) h u(P_i, t_i), the blade at P_j). The young wake under
//    a blade (the previous blade's vortex passes ~0.03 R below the tip)
//    moves during the step, so the wake at t0 would give O(H) velocity
//    errors there; this costs one small evaluation (one target per
//    filament) per release step;
//  - corrector: all markers at their predicted positions in the wake at
//    t0 + H (the blade at P_mr, every young marker at x~, ages and fades
//    of t0 + H).
// Two evaluations of all markers per frame step instead of 2 mr.
void StepFrame(const WakeModel& m, const WakeInputs& in, WakeData& s, double t_rel,
               InducedVelocityEvaluator& ev, double h, int mr, const ParallelFor& parallel_for) {
  const int nf = s.filament_count;
  const int per = s.live + 1;
  const int kk = m.params().release_steps_per_convection_step;
  const double big_h = mr * h;
  const CoreModel core = m.params().core_model;
  const Eigen::Vector3d u_inf = s.env.Freestream();
  BeginStep(m, in, s, t_rel);
  // Release points and hub centres at t0 + j h, j = 1 .. mr (the blades
  // advance exactly as mr StepOnce calls would move them).
  for (int j = 1; j <= mr; ++j) {
    AdvanceBlades(m, in, s, t_rel + j * h, h);
    for (int f = 0; f < nf; ++f) {
      const WakeModel::Rotor& rot = m.rotors()[m.filaments()[f].rotor];
      const AircraftPose& pose = s.poses[rot.aircraft];
      s.young_release.col(f * kk + j - 1) = ReleasePoint(m, s, f);
      s.young_origin.col(f * kk + j - 1) = pose.position + pose.orientation * rot.spec->hub_offset_m;
    }
  }
  // Multirate: the old markers are evaluated only every multirate_steps-th
  // step; in between they keep their held velocities.
  const bool held = m.multirate_node() <= s.live &&
                    s.convection_steps % m.params().multirate_steps != 0;
  // Multirate old sources: the old segments go to their own set.
  const OldSourcePlan plan = PlanOldSources(m, s);
  SegmentSet* old_set = plan.active ? &s.old_segments : nullptr;
  // Predictor of the existing markers: the wake at t0.
  BuildStage(m, s, 0, s.young_nodes, s.nodes, 0.0, parallel_for, &s.segments, plan.old_from,
             old_set);
  {
    const int n = PackMarkers(m, s, s.nodes, 0, held);
    if (plan.active) {
      EvaluateStage(m, s, plan, ev, s.nodes, n, n, 0, 0.0, &s.old_pred);
    } else {
      ev.Evaluate(s.segments, core, s.free_pts.leftCols(n), s.free_vel.leftCols(n));
    }
    UnpackMarkers(m, s, 0, u_inf, &s.vel, held);
    if (plan.active) AddOldVelocity(m, s, plan, s.nodes, 0, 0.0, &s.vel);
  }
  // Predictor of the young markers, at their release points and times.
  for (int j = 1; j < mr; ++j) {
    const double tj = j * h;
    ExtrapolateStage(m, s, j, h, parallel_for, &s.stage_nodes);
    for (int f = 0; f < nf; ++f) s.free_pts.col(f) = s.young_release.col(f * kk + j - 1);
    BuildStage(m, s, j, s.young_nodes, s.stage_nodes, tj, parallel_for, &s.segments);
    ev.Evaluate(s.segments, core, s.free_pts.leftCols(nf), s.free_vel.leftCols(nf));
    for (int f = 0; f < nf; ++f) s.young_vel0.col(f * kk + j - 1) = s.free_vel.col(f) + u_inf;
  }
  // Predicted positions at t0 + H.
  ExtrapolateStage(m, s, mr, h, parallel_for, &s.pos_pred);
  // Corrector: every marker in the wake at t0 + H.
  BuildStage(m, s, mr, s.young_nodes, s.pos_pred, big_h, parallel_for, &s.segments,
             plan.old_from, old_set);
  int q = PackMarkers(m, s, s.pos_pred, 0, held);
  const int n_markers = q;
  for (int f = 0; f < nf; ++f)
    for (int i = 1; i < mr; ++i) s.free_pts.col(q++) = s.young_nodes.col(f * kk + i);
  if (plan.active) {
    EvaluateStage(m, s, plan, ev, s.pos_pred, n_markers, q, mr, big_h, &s.old_corr);
  } else {
    ev.Evaluate(s.segments, core, s.free_pts.leftCols(q), s.free_vel.leftCols(q));
  }
  q = UnpackMarkers(m, s, 0, u_inf, &s.vel_pred, held);
  if (plan.active) AddOldVelocity(m, s, plan, s.pos_pred, mr, big_h, &s.vel_pred);
  if (plan.refresh) StoreOldSources(m, s, plan);
  const bool multirate = s.held_vel.cols() > 0;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < per; ++k) {
      const int sl = s.Slot(f, k);
      if (multirate) s.held_vel.col(sl) = 0.5 * (s.vel.col(sl) + s.vel_pred.col(sl));
      CommitNode(m, s, f, k, s.nodes.col(sl) + 0.5 * big_h * (s.vel.col(sl) + s.vel_pred.col(sl)),
                 big_h);
    }
  // Release: shift every ring by mr; node i < mr is the marker released
  // i release steps before t0 + H (node 0 on the blade).
  s.head = (s.head + s.stride - mr) % s.stride;
  s.live = std::min(s.live + mr, m.segments_per_filament());
  for (int f = 0; f < nf; ++f) {
    const double gb = s.gamma_bound[m.filaments()[f].rotor];
    for (int i = 0; i < mr; ++i) {
      const int idx = f * kk + mr - i - 1;  // Released at step mr - i.
      const int sl = s.Slot(f, i);
      s.birth_gamma[sl] = gb;
      s.age[sl] = 0.0;
      s.decay[sl] = 1.0;
      s.ref_radius[sl] = 0.0;
      s.merged_gamma[sl] = 0.0;
      s.origin.col(sl) = s.young_origin.col(idx);
      // Released at its release point (where it stays on numerical
      // trouble), then its own Heun step of i h.
      s.nodes.col(sl) = s.young_release.col(idx);
      if (i == 0) continue;
      const Eigen::Vector3d u1 = s.free_vel.col(q++) + u_inf;
      CommitNode(m, s, f, i,
                 s.young_release.col(idx) + (0.5 * i * h) * (s.young_vel0.col(idx) + u1),
                 i * h);
    }
  }
  UpdateWallJetDecay(m, s, mr);
  CutOverstretched(m, s, s.steps + mr, mr);
  MergeFilaments(m, s, mr);
  s.time_s += big_h;
  s.steps += mr;
  ++s.convection_steps;
}

}  // namespace rw::core::internal
