// Convergence of the ground-effect wake in the azimuth step: the over-stretch
// cut (WakeParams::max_stretch, stretch_window_rad) and the near-ground
// outwash of the UH-60A at 25 ft must not depend on whether the filaments
// are cut into 18 deg or 9 deg segments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "rw/core/biot_savart.h"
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
constexpr double kR = 8.18;             // UH-60A radius (m).
constexpr double kHub = 7.62;           // Hub height (m): 25 ft.

// The outcome of one run: the over-stretch cut and the radial outwash at
// 1 m height, 10 / 20 / 30 m from the axis (mean over 8 azimuths, sampled
// every frame over the last `window` s).
struct CutRun {
  std::vector<double> radii_m{10.0, 20.0, 30.0};
  std::vector<std::vector<double>> outwash;  // [station][sample] (m/s).
  long long cut_in_window = 0;       // Segments cut during the window.
  long long released_in_window = 0;  // Segments released during the window.
  // Circulation the cut removed during the window, in units of the bound
  // circulation times one segment: the sum over cut segments of |Gamma| /
  // Gamma_bound (fade and wall-jet decay included), taken the frame before.
  double cut_circulation = 0.0;
  // Sum over cut events (the pieces cut at once) of the square of their
  // share in cut_circulation, for its Poisson variance.
  double cut_circulation_sq = 0.0;
  long long nonfinite = 0;
  // Returns the share of the circulation released during the window that
  // the cut removed: a share of released azimuth weighted by strength, and
  // therefore comparable between azimuth steps. (The plain count of cut
  // segments is not: most cut segments are the faded free end of the wake,
  // the last ~2 segments of each filament, whose circulation is ~0.)
  double CutShare() const { return cut_circulation / static_cast<double>(released_in_window); }
  // Returns the standard deviation of CutShare() if the cut events are
  // independent (a compound Poisson process: variance = sum of squares).
  double CutShareSd() const {
    return std::sqrt(cut_circulation_sq) / static_cast<double>(released_in_window);
  }
};

// The UH-60A at 25 ft with a wake long enough to reach 4 R, 14 s from
// rest, last 4 s sampled. One convection step per 17.2 Hz frame (K release
// steps of az_deg cover the frame's 90 deg) at both azimuth steps, so that
// only the filament discretization changes, not the time step.
CutRun RunCase(double az_deg, double stretch_window_rad) {
  WakeParams p;
  p.azimuth_step_rad = az_deg * kPi / 180.0;
  p.stretch_window_rad = stretch_window_rad;
  p.release_steps_per_convection_step = static_cast<int>(std::lround(90.0 / az_deg));
  p.turns = TurnsToReach(test::Uh60a().rotors[0], p, kHub, test::Uh60aVh(), 4.0 * kR);
  test::WakeRun run = test::MakeUh60aRun(p, kHub);
  const ParallelFor pf = test::ThreadedFor(2);
  MultipoleOptions mo;
  mo.relative_error = 1e-4;  // rotorwash-flow's default.
  mo.parallel_for = pf;
  MultipoleEvaluator wake_ev(mo);
  DirectEvaluator field_ev(pf);
  WakeFlowField flow(*run.model, *run.state, field_ev);
  CutRun o;
  const long long per_piece =
      std::max(1LL, std::llround(stretch_window_rad / p.azimuth_step_rad));
  const int nr = static_cast<int>(o.radii_m.size()), naz = 8;
  Eigen::Matrix3Xd q(3, nr * naz), u(3, nr * naz);
  for (int i = 0; i < nr; ++i)
    for (int a = 0; a < naz; ++a) {
      const double t = 2.0 * kPi * (a + 0.5) / naz;
      q.col(i * naz + a) << o.radii_m[i] * std::cos(t), o.radii_m[i] * std::sin(t), 1.0;
    }
  o.outwash.assign(nr, {});
  const int nf = run.model->filament_count();
  const int max_k = run.model->segments_per_filament();
  // |Gamma| / Gamma_bound of every segment the frame before, by filament
  // and segment index, and the release steps taken then.
  std::vector<double> prev(static_cast<std::size_t>(nf) * max_k, 0.0), now(prev.size(), 0.0);
  long long prev_steps = 0;
  const double duration = 14.0, window = 4.0;
  long long cut0 = -1, released0 = 0;
  for (int f = 0; f * kFrame < duration; ++f) {
    StepWake(*run.model, run.inputs, *run.state, wake_ev, kFrame);
    const long long steps = run.state->steps();
    const int live = run.state->live_segments_per_filament();
    const double gb = run.state->bound_circulation(0);
    const bool in_window = f * kFrame >= duration - window;
    if (in_window && cut0 < 0) {
      cut0 = run.state->cut_segments();
      released0 = steps * nf;
    }
    for (int fi = 0; fi < nf; ++fi) {
      // Newly cut pieces of this frame: segment k was segment k - shift.
      const long long shift = steps - prev_steps;
      long long piece = -1;
      double piece_share = 0.0;
      for (int k = 0; k < live; ++k) {
        double g, rc;
        WakeSegmentProperties(*run.model, *run.state, fi, k, &g, &rc);
        now[fi * max_k + k] = std::abs(g) / gb;
        const long long k_prev = k - shift;
        const double before = k_prev >= 0 ? prev[fi * max_k + k_prev] : 1.0;
        if (!in_window || g != 0.0 || before == 0.0) continue;
        // Piece of the segment released at step steps - k (as in wake_strength.cc).
        const long long id = (steps - 1 - k) / per_piece;
        if (id != piece) {
          o.cut_circulation_sq += piece_share * piece_share;
          piece = id;
          piece_share = 0.0;
        }
        piece_share += before;
        o.cut_circulation += before;
      }
      o.cut_circulation_sq += piece_share * piece_share;
    }
    std::swap(prev, now);
    prev_steps = steps;
    if (!in_window) continue;
    flow.Refresh();
    flow.Velocity(q, u);
    for (int i = 0; i < nr; ++i) {
      double s = 0.0;
      for (int a = 0; a < naz; ++a) {
        const int j = i * naz + a;
        s += u.col(j).head<2>().dot(q.col(j).head<2>().normalized());
      }
      o.outwash[i].push_back(s / naz);
    }
  }
  o.cut_in_window = run.state->cut_segments() - cut0;
  o.released_in_window = run.state->steps() * nf - released0;
  o.nonfinite = run.state->nonfinite_nodes();
  return o;
}

// Returns the tolerance on the difference of the cut shares of a and b:
// three combined standard deviations (99.7 %).
double CutTolerance(const CutRun& a, const CutRun& b) {
  return 3.0 * std::hypot(a.CutShareSd(), b.CutShareSd());
}

void PrintCut(const char* label, const CutRun& r) {
  std::printf("%s: cut %.2f %% +- %.2f of the released circulation (%lld of %lld segments)\n",
              label, 100.0 * r.CutShare(), 100.0 * r.CutShareSd(), r.cut_in_window,
              r.released_in_window);
}

TEST(WakeConvergenceTest, OverStretchCutAndOutwashConvergeInTheAzimuthStep) {
  const double window = WakeParams().stretch_window_rad;
  const CutRun coarse = RunCase(18.0, window), fine = RunCase(9.0, window);
  PrintCut("18 deg", coarse);
  PrintCut("9 deg", fine);
  EXPECT_EQ(coarse.nonfinite, 0);
  EXPECT_EQ(fine.nonfinite, 0);
  // The share of the circulation cut is a property of the flow (pieces
  // torn apart), so it must agree between the two discretizations within
  // the scatter of the few events (measured 0.09 % vs 0.08 %, standard
  // deviations 0.02 / 0.03, tolerance 0.11 points), and stay a guard: under
  // 5 % (more would be reshaping the wall jet, see wake_test.cc).
  EXPECT_NEAR(fine.CutShare(), coarse.CutShare(), CutTolerance(coarse, fine));
  EXPECT_LT(coarse.CutShare(), 0.05);
  EXPECT_LT(fine.CutShare(), 0.05);
  for (std::size_t i = 0; i < coarse.radii_m.size(); ++i) {
    // 8 blocks of 8 frames (0.47 s, several wall-jet vortex passages: block
    // means nearly independent) per run.
    const SeriesStats a = BlockStats(coarse.outwash[i], 8), b = BlockStats(fine.outwash[i], 8);
    std::printf("r %.0f m: mean outwash at 1 m %.2f +- %.2f (18 deg) vs %.2f +- %.2f m/s (9 deg)\n",
                coarse.radii_m[i], a.mean, a.standard_error, b.mean, b.standard_error);
    // The two means agree within 3.5 combined standard errors (Student t,
    // 7 degrees of freedom, 99 % two-sided) plus 3 % for the wake's own
    // discretization error of the mean outwash (18 vs 30 deg steps differ
    // by < 3 % out to 3.25 R, wake_test.cc; halving the step again should
    // change less). The block standard errors of 8 correlated blocks
    // understate the scatter of this chaotic wall-jet statistic: runs that
    // differ only in the multipole's rounding and truncation (requested
    // 5e-5, 1e-4, 2e-4 after the cell-radius change, and 1e-4 before it)
    // gave 9 - 18 deg differences of 0.02 .. 0.14 m/s at 10 m, 0.43 .. 1.00
    // at 20 m and -0.09 .. 0.44 at 30 m: standard deviations over the four
    // of 0.07, 0.26 and 0.23 m/s (kScatter), whose 3.5 times are added in
    // quadrature. Measured (1e-4, now) 18.44 / 9.98 / 5.70 vs
    // 18.49 / 10.98 / 5.92 m/s.
    constexpr double kScatter[] = {0.07, 0.26, 0.23};  // m/s, at 10 / 20 / 30 m
    ASSERT_LT(i, std::size(kScatter));
    const double tol =
        std::hypot(3.5 * std::hypot(a.standard_error, b.standard_error), 3.5 * kScatter[i]) +
        0.03 * a.mean;
    EXPECT_NEAR(b.mean, a.mean, tol) << "r = " << coarse.radii_m[i] << " m";
  }
}

TEST(WakeConvergenceTest, PerSegmentCutDoesNotConverge) {
  // The same comparison with every segment its own piece (the criterion
  // before stretch_window_rad: a segment longer than 2 (r + R) x azimuth
  // step is cut): a finer filament develops more kinks between neighbouring
  // markers, each of which tears single segments, so the 9 deg wake cuts
  // several times the share the 18 deg wake cuts and the comparison above
  // fails by far more than its tolerance (measured 3.2 % vs 18.9 % of the
  // released circulation, 20 % vs 64 % of the segments; 15.7 points against
  // a tolerance of 1.8). This is what the piece criterion fixes; it also
  // shows that the comparison can fail.
  const CutRun coarse = RunCase(18.0, 0.0), fine = RunCase(9.0, 0.0);
  PrintCut("per-segment cut, 18 deg", coarse);
  PrintCut("per-segment cut, 9 deg", fine);
  EXPECT_GT(fine.CutShare() - coarse.CutShare(), 3.0 * CutTolerance(coarse, fine));
}

TEST(WakeConvergenceTest, RejectsBadStretchWindow) {
  WakeParams p;
  for (double w : {-0.1, 7.0, std::nan("")}) {
    p.stretch_window_rad = w;
    const auto model = WakeModel::Create({test::Uh60a()}, p);
    EXPECT_FALSE(model.ok()) << w;
    EXPECT_NE(model.message().find("stretch_window_rad"), std::string::npos) << w;
  }
  p.stretch_window_rad = 0.0;  // The per-segment cut.
  EXPECT_TRUE(WakeModel::Create({test::Uh60a()}, p).ok());
}

}  // namespace
}  // namespace rw::core
