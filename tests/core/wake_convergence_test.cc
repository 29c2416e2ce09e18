// Convergence of the ground-effect wake in the azimuth step: the over-stretch
// cut (WakeParams::max_stretch, stretch_window_rad) and the near-ground
// outwash of the UH-60A at 25 ft must not depend on whether the filaments
// are cut into 18 deg or 9 deg segments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "rw/core/biot_savart.h"
#include "rw/core/multipole.h"
#include "rw/core/wake.h"
#include "support/test_parallel.h"
#include "support/uh60a.h"
#include "support/uh60a_wake.h"

namespace rw::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFrame = 1.0 / 17.19;  // UH-60A blade passage (s).
constexpr double kR = 8.18;             // UH-60A radius (m).
constexpr double kHub = 7.62;           // Hub height (m): 25 ft.

// Mean of a sampled series and its standard error from block means.
struct SeriesStats {
  double mean = 0.0;
  double standard_error = 0.0;
};

SeriesStats Stats(const std::vector<double>& x, int block) {
  const int nb = static_cast<int>(x.size()) / block;
  std::vector<double> means(nb, 0.0);
  for (int b = 0; b < nb; ++b) {
    for (int i = 0; i < block; ++i) means[b] += x[b * block + i] / block;
  }
  SeriesStats s;
  for (double v : means) s.mean += v / nb;
  double var = 0.0;
  for (double v : means) var += (v - s.mean) * (v - s.mean);
  s.standard_error = std::sqrt(var / std::max(1, nb - 1) / nb);
  return s;
}

// The outcome of one run: the over-stretch cut and the radial outwash at
// 1 m height, 10 / 20 / 30 m from the axis (mean over 8 azimuths, sampled
// every frame over the last `window` s).
struct CutRun {
  std::vector<double> radii_m{10.0, 20.0, 30.0};
  std::vector<std::vector<double>> outwash;  // [station][sample] (m/s).
  long long cut_in_window = 0;       // Segments cut during the window.
  long long released_in_window = 0;  // Segments released during the window.
  int segments_per_piece = 1;        // Segments of one cut piece.
  long long nonfinite = 0;
  // Returns the fraction of the filament released during the window whose
  // circulation the cut removed, a fraction of released azimuth and
  // therefore comparable between azimuth steps.
  double CutFraction() const {
    return static_cast<double>(cut_in_window) / static_cast<double>(released_in_window);
  }
  // Returns the Poisson standard deviation of CutFraction(): the cut
  // removes whole pieces, so the events are the cut pieces (at least one).
  double CutFractionSd() const {
    const double pieces = static_cast<double>(cut_in_window) / segments_per_piece;
    return std::sqrt(std::max(pieces, 1.0)) * segments_per_piece /
           static_cast<double>(released_in_window);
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
  o.segments_per_piece =
      std::max(1, static_cast<int>(std::lround(stretch_window_rad / p.azimuth_step_rad)));
  const int nr = static_cast<int>(o.radii_m.size()), naz = 8;
  Eigen::Matrix3Xd q(3, nr * naz), u(3, nr * naz);
  for (int i = 0; i < nr; ++i)
    for (int a = 0; a < naz; ++a) {
      const double t = 2.0 * kPi * (a + 0.5) / naz;
      q.col(i * naz + a) << o.radii_m[i] * std::cos(t), o.radii_m[i] * std::sin(t), 1.0;
    }
  o.outwash.assign(nr, {});
  const double duration = 14.0, window = 4.0;
  long long cut0 = -1, released0 = 0;
  for (int f = 0; f * kFrame < duration; ++f) {
    StepWake(*run.model, run.inputs, *run.state, wake_ev, kFrame);
    if (f * kFrame < duration - window) continue;
    if (cut0 < 0) {
      cut0 = run.state->cut_segments();
      released0 = run.state->steps() * run.model->filament_count();
    }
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
  o.released_in_window = run.state->steps() * run.model->filament_count() - released0;
  o.nonfinite = run.state->nonfinite_nodes();
  return o;
}

// Returns the tolerance on the difference of the cut fractions of a and b:
// three combined Poisson standard deviations (99.7 %).
double CutTolerance(const CutRun& a, const CutRun& b) {
  return 3.0 * std::hypot(a.CutFractionSd(), b.CutFractionSd());
}

TEST(WakeConvergenceTest, OverStretchCutAndOutwashConvergeInTheAzimuthStep) {
  const double window = WakeParams().stretch_window_rad;
  const CutRun coarse = RunCase(18.0, window), fine = RunCase(9.0, window);
  std::printf("cut %.2f %% +- %.2f (18 deg, %lld of %lld) vs %.2f %% +- %.2f (9 deg, %lld of %lld)\n",
              100.0 * coarse.CutFraction(), 100.0 * coarse.CutFractionSd(), coarse.cut_in_window,
              coarse.released_in_window, 100.0 * fine.CutFraction(), 100.0 * fine.CutFractionSd(),
              fine.cut_in_window, fine.released_in_window);
  EXPECT_EQ(coarse.nonfinite, 0);
  EXPECT_EQ(fine.nonfinite, 0);
  // The fraction of the filament cut is a property of the flow (pieces torn
  // apart), so it must agree between the two discretizations within the
  // counting scatter (measured 2.0 % vs 1.8 %, tolerance 2.2 points).
  EXPECT_NEAR(fine.CutFraction(), coarse.CutFraction(), CutTolerance(coarse, fine));
  // And it stays a guard: the cut removes less than 5 % of what is released
  // (more would be reshaping the wall jet, see wake_test.cc).
  EXPECT_LT(coarse.CutFraction(), 0.05);
  EXPECT_LT(fine.CutFraction(), 0.05);
  for (std::size_t i = 0; i < coarse.radii_m.size(); ++i) {
    // 8 blocks of 8 frames (0.47 s, several wall-jet vortex passages: block
    // means nearly independent) per run.
    const SeriesStats a = Stats(coarse.outwash[i], 8), b = Stats(fine.outwash[i], 8);
    std::printf("r %.0f m: mean outwash at 1 m %.2f +- %.2f (18 deg) vs %.2f +- %.2f m/s (9 deg)\n",
                coarse.radii_m[i], a.mean, a.standard_error, b.mean, b.standard_error);
    // The two means agree within 3.5 combined standard errors (Student t,
    // 7 degrees of freedom, 99 % two-sided) plus 3 % for the wake's own
    // discretization error of the mean outwash (18 vs 30 deg steps differ
    // by < 3 % out to 3.25 R, wake_test.cc; halving the step again should
    // change less). Measured 18.45 / 10.14 / 5.69 vs 18.42 / 10.46 / 6.06
    // m/s (standard errors 0.02-0.14).
    const double tol = 3.5 * std::hypot(a.standard_error, b.standard_error) + 0.03 * a.mean;
    EXPECT_NEAR(b.mean, a.mean, tol) << "r = " << coarse.radii_m[i] << " m";
  }
}

TEST(WakeConvergenceTest, PerSegmentCutDoesNotConverge) {
  // The same comparison with every segment its own piece (the criterion
  // before stretch_window_rad: a segment longer than 2 (r + R) x azimuth
  // step is cut): a finer filament develops more kinks between neighbouring
  // markers, each of which tears single segments, so the 9 deg wake cuts
  // several times the fraction the 18 deg wake cuts (measured 63 % vs 17 %
  // of the released filament) and the test above would fail by ~8x its
  // tolerance. This is what the piece criterion fixes; it also shows that
  // the comparison can fail.
  const CutRun coarse = RunCase(18.0, 0.0), fine = RunCase(9.0, 0.0);
  std::printf("per-segment cut: %.2f %% (18 deg) vs %.2f %% (9 deg), tolerance %.2f points\n",
              100.0 * coarse.CutFraction(), 100.0 * fine.CutFraction(),
              100.0 * CutTolerance(coarse, fine));
  EXPECT_GT(fine.CutFraction() - coarse.CutFraction(), 3.0 * CutTolerance(coarse, fine));
}

}  // namespace
}  // namespace rw::core
