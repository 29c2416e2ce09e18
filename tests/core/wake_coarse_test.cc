// Tests of the coarser far wake (WakeParams::coarse2_turns, coarse4_turns):
// the merged segments conserve the circulation along every filament (or,
// with coarse_targets_only, stay the full wake's while only the evaluated
// markers are coarsened), the
// coarse wake evaluates fewer markers against fewer sources, and its
// time-mean outwash stays within the sampling scatter of the full wake's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "rw/core/multipole.h"
#include "rw/core/wake.h"
#include "support/catalog_aircraft.h"
#include "support/series_stats.h"
#include "support/test_parallel.h"
#include "support/uh60a_wake.h"

namespace rw::core {
namespace {

using test::BlockStats;
using test::SeriesStats;

constexpr double kPi = std::numbers::pi;
constexpr double kFrame = 1.0 / 17.19;  // UH-60A blade passage (s).
constexpr double kR = test::kUh60aRadius;

// Counts what a wake step asks of its evaluator: targets and sources summed
// over the calls.
class CountingEvaluator final : public InducedVelocityEvaluator {
 public:
  explicit CountingEvaluator(InducedVelocityEvaluator* inner) : inner_(inner) {}
  void Evaluate(const SegmentSet& sources, CoreModel model,
                const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                Eigen::Ref<Eigen::Matrix3Xd> velocities) override {
    inner_->Evaluate(sources, model, targets, velocities);
    targets_ += targets.cols();
    sources_ += sources.size();
  }
  long long targets() const { return targets_; }
  long long sources() const { return sources_; }

 private:
  InducedVelocityEvaluator* inner_;
  long long targets_ = 0, sources_ = 0;
};

// The real-time wake (one convection step per 17.2 Hz frame, 18 deg steps)
// of the UH-60A hovering with its hub at 7.62 m, to 4 R.
WakeParams RealtimeParams() {
  WakeParams p;
  p.release_steps_per_convection_step = 5;
  p.turns = TurnsToReach(test::Uh60a().rotors[0], p, 7.62, test::Uh60aVh(), 4.0 * kR);
  return p;
}

// Returns the age (turns) at which TurnsToReach expects that wake to reach
// radii x R (the estimate without its fade and settling turns), where the
// levers below start.
double AgeAt(double radii) {
  const WakeParams p = RealtimeParams();
  return TurnsToReach(test::Uh60a().rotors[0], p, 7.62, test::Uh60aVh(), radii * kR) -
         p.fade_turns - 1.0;
}

// The coarsening measured in core/README.md ("the levers measured"): 2:1
// from the age of 2.5 R, 4:1 from that of 4 R.
constexpr double kCoarse2Radii = 2.5;
constexpr double kCoarse4Radii = 4.0;

MultipoleEvaluator Evaluator() {
  MultipoleOptions mo;
  mo.relative_error = 1e-3;  // The site's real-time accuracy (config/rotorwashd.yaml).
  mo.parallel_for = test::ThreadedFor(2);
  return MultipoleEvaluator(mo);
}

TEST(WakeCoarseTest, MergedSegmentsConserveCirculationAlongEveryFilament) {
  // A grown ground-effect wake, coarsened 2:1 beyond 3 turns and 4:1 beyond
  // 8: every merged segment joins two markers of one filament, carries the
  // arc-length mean circulation of the segments it replaces (so the
  // integral of circulation along each filament is that of the full wake,
  // to rounding), and every segment of nonzero circulation belongs to
  // exactly one merged segment.
  WakeParams p = RealtimeParams();
  p.coarse2_turns = 3.0;
  p.coarse4_turns = 8.0;
  test::WakeRun run = test::MakeUh60aRun(p, 7.62);
  MultipoleEvaluator mev = Evaluator();
  for (int f = 0; f * kFrame < 5.0; ++f) StepWake(*run.model, run.inputs, *run.state, mev, kFrame);
  const WakeModel& m = *run.model;
  const WakeState& s = *run.state;
  const int live = s.live_segments_per_filament();
  ASSERT_GT(live, m.coarse4_node() + 40);

  std::map<std::array<double, 3>, std::pair<int, int>> node_of;  // Exact position -> (f, k).
  for (int f = 0; f < m.filament_count(); ++f)
    for (int k = 0; k <= live; ++k) {
      const Eigen::Vector3d x = s.Node(f, k);
      node_of[{x.x(), x.y(), x.z()}] = {f, k};
    }
  SegmentSet coarse;
  BuildWakeSegments(m, s, &coarse);
  // The frame-step wake leaves out segments of zero circulation; with the
  // ground plane each segment is followed by its image.
  std::vector<std::vector<int>> covered(m.filament_count(), std::vector<int>(live, 0));
  std::vector<double> integral_coarse(m.filament_count(), 0.0);
  int merged_by_2 = 0, merged_by_4 = 0;
  for (int j = 0; j < coarse.size(); j += 2) {
    const Eigen::Vector3d a = coarse.a.col(j), b = coarse.b.col(j);
    const auto ia = node_of.find({a.x(), a.y(), a.z()});
    const auto ib = node_of.find({b.x(), b.y(), b.z()});
    ASSERT_NE(ia, node_of.end()) << "segment " << j << " starts off every marker";
    ASSERT_NE(ib, node_of.end()) << "segment " << j << " ends off every marker";
    const auto [f, ka] = ia->second;
    const int kb = ib->second.second;
    ASSERT_EQ(ib->second.first, f);
    ASSERT_GT(kb, ka);
    // Young segments pass unchanged; at most 4 merged, 5 where 2:1 meets 4:1.
    if (kb <= m.coarse2_node()) {
      EXPECT_EQ(kb - ka, 1) << "k = " << ka;
    }
    EXPECT_LE(kb - ka, 5);
    if (kb - ka == 2) ++merged_by_2;
    if (kb - ka == 4) ++merged_by_4;
    double gl = 0.0, l = 0.0, gmin = 1e300, gmax = -1e300;
    for (int k = ka; k < kb; ++k) {
      double g, rc;
      WakeSegmentProperties(m, s, f, k, &g, &rc);
      const double lk = (s.Node(f, k + 1) - s.Node(f, k)).norm();
      gl += g * lk;
      l += lk;
      gmin = std::min(gmin, g);
      gmax = std::max(gmax, g);
      ++covered[f][k];
    }
    const double gm = coarse.gamma[j];
    // Rounding of a sum of <= 5 terms: 1e-12 relative.
    EXPECT_NEAR(gm * l, gl, 1e-12 * std::abs(gl) + 1e-15) << "filament " << f << ", k = " << ka;
    EXPECT_GE(gm, gmin - 1e-12 * std::abs(gmin));
    EXPECT_LE(gm, gmax + 1e-12 * std::abs(gmax));
    EXPECT_EQ(coarse.gamma[j + 1], -gm);  // The image.
    integral_coarse[f] += gm * l;
  }
  EXPECT_GT(merged_by_2, 0);
  EXPECT_GT(merged_by_4, 0);
  for (int f = 0; f < m.filament_count(); ++f) {
    double integral = 0.0, scale = 0.0;
    for (int k = 0; k < live; ++k) {
      double g, rc;
      WakeSegmentProperties(m, s, f, k, &g, &rc);
      const double lk = (s.Node(f, k + 1) - s.Node(f, k)).norm();
      integral += g * lk;
      scale += std::abs(g) * lk;
      // A segment of circulation is in exactly one merged segment; one of
      // zero circulation is in none only if all it was merged with are zero.
      if (g != 0.0) {
        EXPECT_EQ(covered[f][k], 1) << "filament " << f << ", k = " << k;
      }
      EXPECT_LE(covered[f][k], 1);
    }
    EXPECT_NEAR(integral_coarse[f], integral, 1e-12 * scale) << "filament " << f;
  }
}

// The time-mean outwash of a ground-effect wake (UH-60A, hub hub_z, one
// convection step per frame): 4 s means after 8 s of growth, the largest
// azimuthal mean over 5 heights at each radius, with the evaluations' counts.
struct Ige {
  std::vector<double> radii_r{1.5, 2.0, 2.5, 3.0, 3.5};
  std::vector<double> heights{0.25, 0.5, 1.0, 1.5, 2.5};
  std::vector<std::vector<double>> series;  // [radius][frame].
  long long targets = 0, sources = 0;       // Evaluated in the last 4 s.
  long long nonfinite = 0;
};
Ige RunIge(const WakeParams& p, double hub_z) {
  Ige o;
  test::WakeRun run = test::MakeUh60aRun(p, hub_z);
  MultipoleEvaluator mev = Evaluator();
  CountingEvaluator ev(&mev);
  MultipoleOptions fo;
  fo.relative_error = 1e-4;
  fo.parallel_for = test::ThreadedFor(2);
  MultipoleEvaluator field(fo);
  WakeFlowField flow(*run.model, *run.state, field);
  constexpr int kAz = 8;
  const int nr = static_cast<int>(o.radii_r.size()), nz = static_cast<int>(o.heights.size());
  Eigen::Matrix3Xd q(3, nr * nz * kAz), u(3, nr * nz * kAz);
  int c = 0;
  for (double rr : o.radii_r)
    for (double z : o.heights)
      for (int a = 0; a < kAz; ++a) {
        const double t = 2.0 * kPi * (a + 0.5) / kAz;
        q.col(c++) << rr * kR * std::cos(t), rr * kR * std::sin(t), z;
      }
  o.series.assign(nr, {});
  long long t0 = 0, s0 = 0;
  for (int f = 0; f * kFrame < 12.0; ++f) {
    if (f * kFrame < 8.0) {
      t0 = ev.targets();
      s0 = ev.sources();
    }
    StepWake(*run.model, run.inputs, *run.state, ev, kFrame);
    if (f * kFrame < 8.0) continue;
    flow.Refresh();
    flow.Velocity(q, u);
    for (int ir = 0; ir < nr; ++ir) {
      double best = -1e300;
      for (int iz = 0; iz < nz; ++iz) {
        double acc = 0.0;
        for (int a = 0; a < kAz; ++a) {
          const int j = (ir * nz + iz) * kAz + a;
          acc += u.col(j).head<2>().dot(q.col(j).head<2>().normalized());
        }
        best = std::max(best, acc / kAz);
      }
      o.series[ir].push_back(best);
    }
  }
  o.targets = ev.targets() - t0;
  o.sources = ev.sources() - s0;
  o.nonfinite = run.state->nonfinite_nodes();
  return o;
}

TEST(WakeCoarseTest, CoarseWakeKeepsTheOutwashAndCostsLess) {
  // The time-mean outwash of the ground-effect wake (UH-60A, hub 7.62 m,
  // one convection step per frame, wake to 4 R), coarsened 2:1 from 2.5 R
  // and 4:1 from 4 R, against the full wake: 4 s means after 8 s of growth,
  // the largest azimuthal mean over 5 heights at each radius. (At 15 ft the
  // same coarsening lowers the outwash at 4-5 R by ~20 %, so the site does
  // not use it: core/README.md.)
  const WakeParams full_params = RealtimeParams();
  WakeParams coarse_params = full_params;
  // 2:1 from 2.5 R, 4:1 from 4 R (when within this wake).
  coarse_params.coarse2_turns = AgeAt(kCoarse2Radii);
  coarse_params.coarse4_turns = AgeAt(kCoarse4Radii) < full_params.turns ? AgeAt(kCoarse4Radii) : 0.0;
  const Ige full = RunIge(full_params, 7.62);
  const Ige coarse = RunIge(coarse_params, 7.62);
  const double vh = test::Uh60aVh();
  std::printf("turns %.1f, coarse 2:1 from %.1f, 4:1 from %.1f turns\n", full_params.turns,
              coarse_params.coarse2_turns, coarse_params.coarse4_turns);
  for (std::size_t ir = 0; ir < full.radii_r.size(); ++ir) {
    // 8 blocks of 8 frames (0.47 s, several wall-jet vortex passages).
    const SeriesStats a = BlockStats(full.series[ir], 8), b = BlockStats(coarse.series[ir], 8);
    std::printf("r/R %.1f: max mean outwash full %.3f +- %.3f, coarse %.3f +- %.3f v_h\n",
                full.radii_r[ir], a.mean / vh, a.standard_error / vh, b.mean / vh,
                b.standard_error / vh);
    // The wake's own discretization uncertainty of the mean outwash (18 vs
    // 30 deg azimuth steps differ by < 3 % out to 3.25 R; the frame step
    // against the fine step by 3 % out to 30 m, core/README.md) plus 3.5
    // combined standard errors (Student t, 7 degrees of freedom, 99 %).
    const double tol = 3.5 * std::hypot(a.standard_error, b.standard_error) + 0.03 * a.mean;
    EXPECT_NEAR(b.mean, a.mean, tol) << "r/R = " << full.radii_r[ir];
  }
  // The cost the coarsening saves over the last 4 s, in evaluated markers
  // (the multipole's work grows with them) and source segments: measured
  // 0.674 and 0.675 of the full wake's (deterministic counts; a 32-turn
  // wake, coarsened 2:1 from 11.9 turns and 4:1 from 29.9); bounded so that
  // a lever that stopped acting fails.
  const double targets = static_cast<double>(coarse.targets) / static_cast<double>(full.targets);
  const double sources = static_cast<double>(coarse.sources) / static_cast<double>(full.sources);
  std::printf("evaluated markers %lld vs %lld (%.3f), sources %lld vs %lld (%.3f)\n", coarse.targets,
              full.targets, targets, coarse.sources, full.sources, sources);
  EXPECT_LT(targets, 0.75);
  EXPECT_LT(sources, 0.8);
  EXPECT_EQ(full.nonfinite, 0);
  EXPECT_EQ(coarse.nonfinite, 0);
}

TEST(WakeCoarseTest, CoarseTargetsKeepEverySourceAndInterpolateTheSkippedMarkers) {
  // coarse_targets_only (2:1 beyond 3 turns, 4:1 beyond 8): the source
  // segments stay the full wake's (each joins consecutive markers), fewer
  // markers are evaluated, and over one more step every skipped old marker
  // moves by the cubic (Lagrange in node index through the two kept markers
  // on either side) of its kept neighbours' displacements: Heun's update is
  // linear in the velocities, so the interpolation carries over exactly.
  WakeParams p = RealtimeParams();
  p.turns = 12.0;
  p.coarse2_turns = 3.0;
  p.coarse4_turns = 8.0;
  p.coarse_targets_only = true;
  test::WakeRun run = test::MakeUh60aRun(p, 7.62);
  MultipoleEvaluator mev = Evaluator();
  CountingEvaluator ev(&mev);
  for (int f = 0; f * kFrame < 4.0; ++f) StepWake(*run.model, run.inputs, *run.state, ev, kFrame);
  const WakeModel& m = *run.model;
  const WakeState& s = *run.state;
  const int live = s.live_segments_per_filament();
  ASSERT_GT(live, m.coarse4_node() + 40);
  SegmentSet segments;
  BuildWakeSegments(m, s, &segments);
  int merged = 0;
  for (int j = 0; j < segments.size(); j += 2) {
    bool joined = false;
    for (int f = 0; f < m.filament_count() && !joined; ++f)
      for (int k = 0; k < live && !joined; ++k)
        joined = s.Node(f, k) == Eigen::Vector3d(segments.a.col(j)) &&
                 s.Node(f, k + 1) == Eigen::Vector3d(segments.b.col(j));
    merged += joined ? 0 : 1;
  }
  EXPECT_EQ(merged, 0);
  const int nf = m.filament_count();
  std::vector<Eigen::Vector3d> before;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k <= live; ++k) before.push_back(s.Node(f, k));
  const long long steps0 = s.steps();
  const long long t0 = ev.targets();
  StepWake(m, run.inputs, *run.state, ev, kFrame);
  const int mr = static_cast<int>(s.steps() - steps0);
  ASSERT_EQ(s.live_segments_per_filament(), live);  // Fully grown.
  // Both Heun evaluations of the step: fewer than 2 x (all nodes) targets
  // (2:1 from 3 turns and 4:1 from 8 of 12: about 0.5 of them).
  const double per_eval = 0.5 * static_cast<double>(ev.targets() - t0);
  EXPECT_LT(per_eval, 0.6 * nf * (live + 1));
  // Old nodes are kept by release step: (steps0 - k) % every == 0.
  auto kept = [&](int k) {
    if (k < m.coarse2_node()) return true;
    return (steps0 - k) % (k >= m.coarse4_node() ? 4 : 2) == 0;
  };
  double worst = 0.0, scale = 0.0;
  int checked = 0;
  for (int f = 0; f < nf; ++f) {
    std::vector<int> ks;
    for (int k = m.coarse2_node() - 8; k + mr <= live - 10; ++k)
      if (kept(k)) ks.push_back(k);
    for (std::size_t j = 1; j + 2 < ks.size(); ++j) {
      for (int i = ks[j] + 1; i < ks[j + 1]; ++i) {
        auto disp = [&](int k) { return Eigen::Vector3d(s.Node(f, k + mr) - before[f * (live + 1) + k]); };
        bool clear = true;  // None held at the plane.
        for (std::size_t a = j - 1; a <= j + 2; ++a) clear = clear && s.Node(f, ks[a] + mr).z() > 0.2;
        clear = clear && s.Node(f, i + mr).z() > 0.2 && before[f * (live + 1) + i].z() > 0.2;
        if (!clear) continue;
        Eigen::Vector3d expect = Eigen::Vector3d::Zero();
        for (std::size_t a = j - 1; a <= j + 2; ++a) {
          double w = 1.0;
          for (std::size_t b = j - 1; b <= j + 2; ++b)
            if (b != a) w *= static_cast<double>(i - ks[b]) / (ks[a] - ks[b]);
          expect += w * disp(ks[a]);
        }
        worst = std::max(worst, (disp(i) - expect).norm());
        scale = std::max(scale, disp(i).norm());
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(scale, 1e-2);  // The old wake moves (cm per frame at least).
  // Rounding of positions of tens of m and the weights: 1e-9 m.
  EXPECT_LT(worst, 1e-9);
}

TEST(WakeCoarseTest, MultirateHoldsTheOldWakeBetweenEvaluations) {
  // Multirate (multirate_steps 2 from 3 turns): every second convection
  // step evaluates only the young markers, and an old marker then moves by
  // exactly the displacement of its last evaluated step (its held velocity
  // x the step); on the steps in between everything is evaluated again.
  WakeParams p = RealtimeParams();
  p.turns = 10.0;
  p.multirate_steps = 2;
  p.multirate_turns = 3.0;
  test::WakeRun run = test::MakeUh60aRun(p, 7.62);
  MultipoleEvaluator mev = Evaluator();
  CountingEvaluator ev(&mev);
  for (int f = 0; f * kFrame < 3.0; ++f) StepWake(*run.model, run.inputs, *run.state, ev, kFrame);
  const WakeModel& m = *run.model;
  const WakeState& s = *run.state;
  const int nf = m.filament_count();
  // Displacement over the last step of each marker, keyed by filament and
  // release step.
  std::map<std::pair<int, long long>, Eigen::Vector3d> last;
  int held_steps = 0, evaluated_steps = 0;
  long long full_targets = 0;
  for (int frame = 0; frame < 8; ++frame) {
    const int live0 = s.live_segments_per_filament();
    const long long steps0 = s.steps();
    std::vector<Eigen::Vector3d> before;
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k <= live0; ++k) before.push_back(s.Node(f, k));
    const long long t0 = ev.targets();
    StepWake(m, run.inputs, *run.state, ev, kFrame);
    const long long targets = ev.targets() - t0;
    const int mr = static_cast<int>(s.steps() - steps0);
    ASSERT_EQ(s.live_segments_per_filament(), live0);  // Fully grown.
    full_targets = std::max(full_targets, targets);
    const bool held = targets < full_targets;
    double max_change = 0.0;
    int compared = 0;
    for (int f = 0; f < nf; ++f)
      // Old markers (from the multirate node on, with margin), none at the
      // oldest end (dropped) and none held down at the plane.
      for (int k = m.multirate_node() + 5; k + mr <= live0 - 5; ++k) {
        const Eigen::Vector3d x0 = before[f * (live0 + 1) + k], x1 = s.Node(f, k + mr);
        const std::pair<int, long long> key{f, steps0 - k};
        const Eigen::Vector3d d = x1 - x0;
        const auto it = last.find(key);
        if (it != last.end() && x0.z() > 0.2 && x1.z() > 0.2) {
          max_change = std::max(max_change, (d - it->second).norm());
          ++compared;
        }
        last[key] = d;
      }
    if (compared == 0) continue;
    if (held) {
      ++held_steps;
      // Rounding of x + H v: 1e-9 m.
      EXPECT_LT(max_change, 1e-9) << "frame " << frame;
    } else {
      ++evaluated_steps;
      // Re-evaluated: the old wake's velocity has moved (by mm at least).
      EXPECT_GT(max_change, 1e-4) << "frame " << frame;
    }
  }
  EXPECT_GE(held_steps, 3);
  EXPECT_GE(evaluated_steps, 3);
}

TEST(WakeCoarseTest, MergedFilamentsCloseEveryVortexLineAndConserveCirculation) {
  // Merged filaments (merge2_turns 3, merge4_turns 6 of a 12-turn wake), for
  // a counter-clockwise and a clockwise rotor: with one circulation
  // everywhere (constant thrust, out of ground effect so no wall-jet decay,
  // no fade, no over-stretch cut) every vortex line of the segment set is
  // closed: at every marker that is neither a blade tip nor the wake's end
  // the circulation flowing in equals that flowing out (the connecting
  // segments included: Helmholtz), and all the circulation released at the
  // 4 blade tips arrives at the one filament left, 4 Gamma from the second
  // merge on.
  for (int sense : {1, -1}) {
    WakeParams p = RealtimeParams();
    p.turns = 12.0;
    p.fade_turns = 0.0;
    p.ground_plane = false;
    p.max_stretch = 0.0;
    p.merge2_turns = 3.0;
    p.merge4_turns = 6.0;
    AircraftType type = test::Uh60a();
    type.rotors[0].rotation_sense = sense;
    auto made = WakeModel::Create({type}, p);
    ASSERT_TRUE(made.ok()) << made.message();
    const WakeModel& m = *made.value();
    std::unique_ptr<WakeState> state = m.NewState();
    WakeInputs in = m.DefaultInputs();
    in.aircraft[0].position = {0.0, 0.0, 7.62};
    MultipoleEvaluator mev = Evaluator();
    for (int f = 0; f * kFrame < 3.5; ++f) StepWake(m, in, *state, mev, kFrame);
    const WakeState& s = *state;
    const int live = s.live_segments_per_filament();
    ASSERT_EQ(live, m.segments_per_filament());  // Fully grown (12 turns in 2.8 s).
    ASSERT_EQ(m.merges().size(), 3u);            // 1 and 3 into 0 and 2, then one into the other.
    const double gb = (sense > 0 ? 1.0 : -1.0) * s.bound_circulation(0);
    // The survivor: the filament no merge ends.
    int survivor = -1;
    for (int f = 0; f < m.filament_count(); ++f)
      if (m.end_node(f) > live) survivor = survivor < 0 ? f : -2;
    ASSERT_GE(survivor, 0);

    SegmentSet segs;
    BuildWakeSegments(m, s, &segs);
    std::map<std::array<double, 3>, double> net;  // Exact position -> inflow - outflow.
    for (int j = 0; j < segs.size(); ++j) {
      const Eigen::Vector3d a = segs.a.col(j), b = segs.b.col(j);
      net[{a.x(), a.y(), a.z()}] -= segs.gamma[j];
      net[{b.x(), b.y(), b.z()}] += segs.gamma[j];
    }
    // Segments: each filament's up to its end node, plus one connector per merge.
    int expected = 0;
    for (int f = 0; f < m.filament_count(); ++f) expected += std::min(live, m.end_node(f));
    EXPECT_EQ(segs.size(), expected + static_cast<int>(m.merges().size()));
    auto at = [&](const Eigen::Vector3d& x) {
      const auto it = net.find({x.x(), x.y(), x.z()});
      EXPECT_NE(it, net.end());
      const double v = it == net.end() ? 0.0 : it->second;
      if (it != net.end()) net.erase(it);
      return v;
    };
    // Rounding of sums of a few circulations of 22 m^2/s: 1e-12 relative.
    const double tol = 1e-12 * std::abs(gb);
    for (int f = 0; f < m.filament_count(); ++f) EXPECT_NEAR(at(s.Node(f, 0)), -gb, tol) << "blade " << f;
    EXPECT_NEAR(at(s.Node(survivor, live)), 4.0 * gb, tol);
    int interior = 0;
    for (const auto& [x, v] : net) {
      EXPECT_NEAR(v, 0.0, tol) << "sense " << sense << " at (" << x[0] << ", " << x[1] << ", " << x[2] << ")";
      ++interior;
    }
    EXPECT_GT(interior, m.filament_count() * 60);  // The markers up to the first merge at least.
    // Along the survivor: Gamma, 2 Gamma from the first join, 4 Gamma from
    // the second (WakeSegmentProperties agrees with the segment set).
    int first_join = live, second_join = live;
    for (const WakeModel::FilamentMerge& mg : m.merges()) {
      if (mg.target != survivor) continue;
      const int j = mg.node - mg.offset;
      if (j < first_join) {
        second_join = first_join;
        first_join = j;
      } else {
        second_join = std::min(second_join, j);
      }
    }
    ASSERT_LT(first_join, second_join);
    ASSERT_LT(second_join, live);
    for (int k = 0; k < live; ++k) {
      double g, rc;
      WakeSegmentProperties(m, s, survivor, k, &g, &rc);
      const double want = k < first_join ? 1.0 : (k < second_join ? 2.0 : 4.0);
      EXPECT_NEAR(g, want * gb, tol) << "k = " << k;
    }
    // An ended filament carries nothing beyond its end.
    for (const WakeModel::FilamentMerge& mg : m.merges()) {
      double g, rc;
      WakeSegmentProperties(m, s, mg.source, mg.node + 3, &g, &rc);
      EXPECT_EQ(g, 0.0);
    }
  }
}

TEST(WakeCoarseTest, MergedFilamentsKeepTheOutwashAndCostLess) {
  // The shipped 15 ft hover (hub 4.572 m) with a short wake (to 4 R, 31
  // turns), its filaments merged 2:1 from the age at which TurnsToReach
  // expects the rings at 2.5 R and 4:1 from that of 3.5 R (earlier than the
  // site's 3.5 R / 4 R, so that both merges act within this short wake):
  // the time-mean outwash at 1.5-3.5 R against every filament's.
  const AircraftType uh60 = test::Uh60a();  // Outlives the reference below.
  const RotorSpec& rotor = uh60.rotors[0];
  constexpr double kHub = 4.572;
  WakeParams full_params = RealtimeParams();
  full_params.turns = TurnsToReach(rotor, full_params, kHub, test::Uh60aVh(), 4.0 * kR);
  auto age_at = [&](double radii) {
    return TurnsToReach(rotor, full_params, kHub, test::Uh60aVh(), radii * kR) -
           full_params.fade_turns - 1.0;
  };
  WakeParams merged_params = full_params;
  merged_params.merge2_turns = age_at(2.5);
  merged_params.merge4_turns = age_at(3.5);
  const Ige full = RunIge(full_params, kHub);
  const Ige merged = RunIge(merged_params, kHub);
  const double vh = test::Uh60aVh();
  std::printf("turns %.1f, merged 2:1 from %.1f, 4:1 from %.1f turns\n", full_params.turns,
              merged_params.merge2_turns, merged_params.merge4_turns);
  for (std::size_t ir = 0; ir < full.radii_r.size(); ++ir) {
    const SeriesStats a = BlockStats(full.series[ir], 8), b = BlockStats(merged.series[ir], 8);
    std::printf("r/R %.1f: max mean outwash full %.3f +- %.3f, merged %.3f +- %.3f v_h\n",
                full.radii_r[ir], a.mean / vh, a.standard_error / vh, b.mean / vh,
                b.standard_error / vh);
    // The band of the wake's own discretization uncertainty (3 %: frame vs
    // fine step to 30 m, 18 vs 30 deg steps) plus 3.5 combined standard
    // errors (Student t, 7 degrees of freedom, 99 %), as for the coarse wake.
    const double tol = 3.5 * std::hypot(a.standard_error, b.standard_error) + 0.03 * a.mean;
    EXPECT_NEAR(b.mean, a.mean, tol) << "r/R = " << full.radii_r[ir];
  }
  // Cost over the last 4 s: evaluated markers and source segments, measured
  // 0.608 and 0.609 of every filament's (deterministic counts); bounded so
  // that a merge that stopped acting fails.
  const double targets = static_cast<double>(merged.targets) / static_cast<double>(full.targets);
  const double sources = static_cast<double>(merged.sources) / static_cast<double>(full.sources);
  std::printf("evaluated markers %lld vs %lld (%.3f), sources %lld vs %lld (%.3f)\n",
              merged.targets, full.targets, targets, merged.sources, full.sources, sources);
  EXPECT_LT(targets, 0.7);
  EXPECT_LT(sources, 0.7);
  EXPECT_EQ(full.nonfinite, 0);
  EXPECT_EQ(merged.nonfinite, 0);
}

}  // namespace
}  // namespace rw::core
