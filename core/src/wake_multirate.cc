// Multirate old sources (wake_internal.h, WakeParams::old_source_turns):
// which segments of a frame step are old, the old sources' velocity at the
// markers (evaluated on refresh steps, held or extrapolated per marker in
// between, evaluated every step at the markers released since the last
// refresh), and the refresh interval from the achieved error.
#include <algorithm>
#include <cmath>

#include "rw/core/biot_savart.h"
#include "wake_internal.h"

namespace rw::core::internal {

namespace {

// Calls body(f, k, slot) for every evaluated marker (every live node up to
// the filament's end node), filament by filament, newest first.
template <typename Body>
void ForEachMarker(const WakeModel& m, const WakeData& s, Body&& body) {
  for (int f = 0; f < s.filament_count; ++f) {
    const int last = LastNode(m, s, f);
    for (int k = 0; k <= last; ++k) body(f, k, s.Slot(f, k));
  }
}

// The velocity at pos.col(slot of node k) of filament f's own old segments
// within old_source_local_nodes of node k (and their images) in the stage
// geometry pos (segment j is stage segment ny + j, aged by age_shift): the
// local self-induction, which changes with the filament's own kinks from
// step to step, is summed every step rather than held.
Eigen::Vector3d LocalOld(const WakeModel& m, const WakeData& s, const Eigen::Matrix3Xd& pos,
                         int f, int k, int old_from, int ny, double age_shift) {
  const int w = m.params().old_source_local_nodes;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  if (w == 0) return u;
  const int last = std::min(std::min(s.live, m.segments_per_filament() - ny), m.end_node(f));
  const Eigen::Vector3d p = pos.col(s.Slot(f, k));
  const CoreModel core = m.params().core_model;
  const double h2 = 2.0 * s.env.deck_height_m;
  for (int j = std::max(old_from, k - w); j < std::min(last, k + w); ++j) {
    double g, rc;
    StageSegment(m, s, f, j, ny, age_shift, &g, &rc);
    if (g == 0.0) continue;
    const Eigen::Vector3d a = pos.col(s.Slot(f, j)), b = pos.col(s.Slot(f, j + 1));
    u += SegmentVelocity(a, b, g, rc, core, p);
    if (m.params().ground_plane) {
      u += SegmentVelocity(Eigen::Vector3d(a.x(), a.y(), h2 - a.z()),
                           Eigen::Vector3d(b.x(), b.y(), h2 - b.z()), -g, rc, core, p);
    }
  }
  return u;
}

}  // namespace

OldSourcePlan PlanOldSources(const WakeModel& m, WakeData& s) {
  OldSourcePlan plan;
  if (s.old_vel.cols() == 0 || m.old_source_node() >= s.live) {
    s.old_refresh_release = -1;  // Nothing old yet: the first step with old sources refreshes.
    return plan;
  }
  plan.active = true;
  plan.since = s.old_refresh_release < 0 ? 0 : s.convection_steps - s.old_refresh_step;
  plan.refresh = s.old_refresh_release < 0 || plan.since >= s.old_interval;
  if (plan.refresh) {
    plan.old_from = m.old_source_node();
    return plan;
  }
  // The nodes released since the last refresh: the old class keeps the
  // segments that were old then, now that many nodes further on.
  const long long released = s.steps - s.old_refresh_release;
  plan.fresh = static_cast<int>(std::min<long long>(released, s.stride));
  plan.old_from = static_cast<int>(std::min<long long>(m.old_source_node() + released, s.stride));
  return plan;
}

void EvaluateStage(const WakeModel& m, WakeData& s, const OldSourcePlan& plan,
                   InducedVelocityEvaluator& ev, const Eigen::Matrix3Xd& pos, int n, int q,
                   int ny, double age_shift, Eigen::Matrix3Xd* old_stage) {
  const CoreModel core = m.params().core_model;
  const bool any_old = s.old_segments.size() > 0;
  if (plan.refresh) {
    // Old part first, unpacked per slot (no freestream), then the young part.
    if (any_old) {
      ev.Evaluate(s.old_segments, core, s.free_pts.leftCols(q), s.free_vel.leftCols(q));
    } else {
      s.free_vel.leftCols(q).setZero();
    }
    UnpackMarkers(m, s, 0, Eigen::Vector3d::Zero(), old_stage);
    ForEachMarker(m, s, [&](int f, int k, int sl) {
      old_stage->col(sl) -= LocalOld(m, s, pos, f, k, plan.old_from, ny, age_shift);
    });
    s.old_free.leftCols(q) = s.free_vel.leftCols(q);
    ev.Evaluate(s.segments, core, s.free_pts.leftCols(q), s.free_vel.leftCols(q));
    s.free_vel.leftCols(q) += s.old_free.leftCols(q);
    return;
  }
  ev.Evaluate(s.segments, core, s.free_pts.leftCols(q), s.free_vel.leftCols(q));
  // The old sources at the markers released since the last refresh and at
  // the packed points after the markers (the step's young markers).
  int c = 0;
  ForEachMarker(m, s, [&](int, int k, int sl) {
    if (k < plan.fresh) s.fresh_pts.col(c++) = pos.col(sl);
  });
  const int markers = c;
  for (int j = n; j < q; ++j) s.fresh_pts.col(c++) = s.free_pts.col(j);
  if (any_old && c > 0) {
    ev.Evaluate(s.old_segments, core, s.fresh_pts.leftCols(c), s.fresh_vel.leftCols(c));
  } else {
    s.fresh_vel.leftCols(c).setZero();
  }
  s.free_vel.middleCols(n, q - n) += s.fresh_vel.middleCols(markers, q - n);
}

void AddOldVelocity(const WakeModel& m, WakeData& s, const OldSourcePlan& plan,
                    const Eigen::Matrix3Xd& pos, int ny, double age_shift, Eigen::Matrix3Xd* vel) {
  if (plan.refresh) {
    return;  // EvaluateStage summed old and young sources already.
  }
  const double n = static_cast<double>(plan.since);
  int c = 0;
  ForEachMarker(m, s, [&](int f, int k, int sl) {
    if (k < plan.fresh) {
      vel->col(sl) += s.fresh_vel.col(c++);
    } else {
      vel->col(sl) += s.old_vel.col(sl) + n * s.old_rate.col(sl) +
                      LocalOld(m, s, pos, f, k, plan.old_from, ny, age_shift);
    }
  });
}

void StoreOldSources(const WakeModel& m, WakeData& s, const OldSourcePlan& plan) {
  const WakeParams& p = m.params();
  const bool had = s.old_refresh_release >= 0;
  const double n = static_cast<double>(plan.since);
  // Markers that existed at the last refresh (they have a held velocity).
  const long long existed_from = had ? s.steps - s.old_refresh_release : s.stride + 1;
  double err2 = 0.0, norm2 = 0.0;
  ForEachMarker(m, s, [&](int, int k, int sl) {
    const Eigen::Vector3d now = 0.5 * (s.old_pred.col(sl) + s.old_corr.col(sl));
    if (k >= existed_from) {
      const Eigen::Vector3d used = s.old_vel.col(sl) + n * s.old_rate.col(sl);
      err2 += (now - used).squaredNorm();
      norm2 += (0.5 * (s.vel.col(sl) + s.vel_pred.col(sl))).squaredNorm();
      s.old_rate.col(sl) = p.old_source_extrapolate ? Eigen::Vector3d((now - s.old_vel.col(sl)) / n)
                                                    : Eigen::Vector3d::Zero();
    } else {
      s.old_rate.col(sl).setZero();
    }
    s.old_vel.col(sl) = now;
  });
  if (had && norm2 > 0.0) {
    // The error grows with the interval as n (held) or n^2 (extrapolated).
    const double e = std::sqrt(err2 / norm2);
    const double order = s.old_rate_valid ? 2.0 : 1.0;
    const int grow = static_cast<int>(std::min<long long>(2 * plan.since, p.old_source_max_steps));
    const double next = e > 0.0 ? n * std::pow(p.old_source_error / e, 1.0 / order) : grow;
    s.old_interval = std::clamp(static_cast<int>(std::floor(next)), 1, std::max(1, grow));
    s.old_error = e;
  } else {
    s.old_interval = 1;  // The second refresh measures the first interval.
  }
  s.old_rate_valid = had && p.old_source_extrapolate;
  s.old_refresh_release = s.steps;
  s.old_refresh_step = s.convection_steps;
  ++s.old_refreshes;
}

}  // namespace rw::core::internal
