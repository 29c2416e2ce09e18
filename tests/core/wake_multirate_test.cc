// Multirate old sources (WakeParams::old_source_turns): the old segments'
// velocity at the markers refreshed every few frame steps and held in
// between, against the wake that sums every segment every step.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "rw/core/induced_velocity.h"
#include "rw/core/multipole.h"
#include "rw/core/wake.h"
#include "support/catalog_aircraft.h"
#include "support/test_parallel.h"
#include "support/uh60a_wake.h"

namespace rw::core {
namespace {

using test::MakeUh60aRun;
using test::WakeRun;

constexpr double kFrame = 1.0 / 17.19;  // UH-60A blade passage (s).
constexpr double kHub = 7.62;           // Hub height (m): the demo case, 25 ft.

// A short ground-effect frame-step wake (8 turns); old sources from 3 turns.
WakeParams Params(double old_turns, int max_steps, double error) {
  WakeParams p;
  p.release_steps_per_convection_step = 5;
  p.turns = 8.0;
  p.old_source_turns = old_turns;
  p.old_source_max_steps = max_steps;
  p.old_source_error = error;
  return p;
}

// Every node of every filament (f, k, xyz).
std::vector<double> Nodes(const WakeModel& m, const WakeState& s) {
  std::vector<double> out;
  for (int f = 0; f < m.filament_count(); ++f)
    for (int k = 0; k <= s.live_segments_per_filament(); ++k)
      for (int d = 0; d < 3; ++d) out.push_back(s.Node(f, k)[d]);
  return out;
}

// Steps run for frames frames; returns the frames that began with old
// sources in the wake (live segments beyond the model's old-source node).
int StepFrames(WakeRun& run, InducedVelocityEvaluator& ev, int frames) {
  int active = 0;
  for (int i = 0; i < frames; ++i) {
    if (run.state->live_segments_per_filament() > run.model->old_source_node()) ++active;
    StepWake(*run.model, run.inputs, *run.state, ev, kFrame);
  }
  return active;
}

TEST(WakeMultirateTest, RefreshingEveryStepIsTheEveryStepWake) {
  // With one step per refresh the old and the young sources are both summed
  // every step, in two direct sums instead of one: the same pairs, so the
  // markers after 2 s (34 frame steps, the old class active from 3 turns,
  // 0.7 s) differ by rounding only. A segment missed or counted twice by
  // the split (Gamma ~ 50 m^2/s seen from ~10 m: ~0.4 m/s) would move
  // markers by centimetres per frame step.
  WakeRun every = MakeUh60aRun(Params(0.0, 1, 1e-3), kHub);
  WakeRun split = MakeUh60aRun(Params(3.0, 1, 1e-3), kHub);
  DirectEvaluator ev;
  StepFrames(every, ev, 34);
  const int active = StepFrames(split, ev, 34);
  EXPECT_GT(active, 15);
  EXPECT_EQ(split.state->old_source_refreshes(), active);
  const std::vector<double> a = Nodes(*every.model, *every.state);
  const std::vector<double> b = Nodes(*split.model, *split.state);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  EXPECT_LT(worst, 1e-6) << "largest node difference (m)";
}

TEST(WakeMultirateTest, RefreshIntervalFollowsTheRequestedError) {
  // The achieved error at a refresh is the change of the old sources'
  // velocity over the interval just held, relative to the markers' total
  // velocity. Requested 1e-9 (far below any change in a frame step: the
  // wall-jet rings move ~0.1 m per step), every active step refreshes;
  // requested 1 (a change as large as the velocity itself) the interval
  // grows by n / e per refresh (held), at most doubling, to the cap of 4:
  // fewer refreshes than active steps, never fewer than one in 4.
  DirectEvaluator ev;
  WakeRun tight = MakeUh60aRun(Params(3.0, 4, 1e-9), kHub);
  const int active = StepFrames(tight, ev, 40);
  ASSERT_GE(active, 8);
  EXPECT_EQ(tight.state->old_source_refreshes(), active);
  EXPECT_GT(tight.state->old_source_achieved_error(), 1e-9);
  WakeRun loose = MakeUh60aRun(Params(3.0, 4, 1.0), kHub);
  ASSERT_EQ(StepFrames(loose, ev, 40), active);
  EXPECT_LT(loose.state->old_source_refreshes(), active);
  EXPECT_GE(loose.state->old_source_refreshes(), (active + 3) / 4);
  EXPECT_GT(loose.state->old_source_achieved_error(), 0.0);
}

TEST(WakeMultirateTest, HeldOldSourcesKeepTheRotorInflow) {
  // Held up to 4 frame steps (old from 3 turns), the wake keeps the rotor's
  // disk-mean inflow of the every-step wake: the old wake beyond 3 turns
  // (r > ~2 R along the ground) induces a small, slowly varying part of the
  // inflow at the disk. Time means over 1 s (17 frames) from 2 s on, when
  // the old class has been active for 1.3 s; the band is 1 % plus three
  // standard errors of the difference of the means (frames as independent
  // samples: the inflow of this young wake fluctuates frame to frame).
  // Measured: -14.19 (se 0.03) every step, -13.93 (se 0.07) m/s held (1.8 %).
  DirectEvaluator ev;
  WakeRun every = MakeUh60aRun(Params(0.0, 1, 1e-3), kHub);
  WakeRun held = MakeUh60aRun(Params(3.0, 4, 1.0), kHub);
  StepFrames(every, ev, 35);
  StepFrames(held, ev, 35);
  WakeFlowField fa(*every.model, *every.state, ev), fb(*held.model, *held.state, ev);
  std::vector<double> wa, wb;
  for (int i = 0; i < 17; ++i) {
    StepFrames(every, ev, 1);
    StepFrames(held, ev, 1);
    fa.Refresh();
    fb.Refresh();
    wa.push_back(test::DiskMeanW(fa, kHub));
    wb.push_back(test::DiskMeanW(fb, kHub));
  }
  auto mean_se = [](const std::vector<double>& v, double* se) {
    double m = 0.0, s2 = 0.0;
    for (double x : v) m += x;
    m /= v.size();
    for (double x : v) s2 += (x - m) * (x - m);
    *se = std::sqrt(s2 / (v.size() - 1) / v.size());
    return m;
  };
  double sa = 0.0, sb = 0.0;
  const double ma = mean_se(wa, &sa), mb = mean_se(wb, &sb);
  std::printf("disk mean w over 1 s: every step %.4f (se %.4f), held %.4f (se %.4f) m/s\n", ma, sa,
              mb, sb);
  EXPECT_NEAR(mb, ma, 0.01 * std::abs(ma) + 3.0 * std::hypot(sa, sb));
}

TEST(WakeMultirateTest, SameBitsOnAnyThreadsAndAfterACopyBetweenRefreshes) {
  // The split, the held velocities and the refresh clock are part of the
  // state: SerialFor, 1 and 2 threads (multipole at 1e-3, as the site runs
  // it) step to the same bits, and a copy taken between two refreshes steps
  // on to the bits of the original (with the local window of
  // old_source_local_nodes on, so that its sums are covered too).
  auto run_once = [](ParallelFor pf, bool copy) {
    WakeParams p = Params(3.0, 4, 1.0);
    p.old_source_local_nodes = 8;
    WakeRun run = MakeUh60aRun(p, 4.572);
    MultipoleOptions o;
    o.relative_error = 1e-3;
    o.parallel_for = pf;
    MultipoleEvaluator ev(o);
    for (int f = 0; f < 40; ++f) StepWake(*run.model, run.inputs, *run.state, ev, kFrame, pf);
    WakeState c = *run.state;
    WakeState& s = copy ? c : *run.state;
    for (int f = 0; f < 6; ++f) StepWake(*run.model, run.inputs, s, ev, kFrame, pf);
    return Nodes(*run.model, s);
  };
  const std::vector<double> serial = run_once(SerialFor, false);
  const std::vector<double> copied = run_once(SerialFor, true);
  const std::vector<double> two = run_once(test::ThreadedFor(2), false);
  const std::vector<double> one = run_once(test::ThreadedFor(1), true);
  ASSERT_EQ(serial.size(), copied.size());
  ASSERT_EQ(serial.size(), two.size());
  ASSERT_EQ(serial.size(), one.size());
  EXPECT_EQ(0, std::memcmp(serial.data(), copied.data(), serial.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(serial.data(), two.data(), serial.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(serial.data(), one.data(), serial.size() * sizeof(double)));
}

TEST(WakeMultirateTest, RejectsBadParams) {
  auto message = [](const WakeParams& p) {
    const auto m = WakeModel::Create({test::Uh60a()}, p);
    return m.ok() ? std::string() : m.message();
  };
  WakeParams p = Params(-1.0, 4, 1e-3);
  EXPECT_NE(message(p).find("old_source_turns"), std::string::npos);
  p = Params(3.0, 0, 1e-3);
  EXPECT_NE(message(p).find("old_source_max_steps"), std::string::npos);
  p = Params(3.0, 65, 1e-3);
  EXPECT_NE(message(p).find("old_source_max_steps"), std::string::npos);
  p = Params(3.0, 4, 0.0);
  EXPECT_NE(message(p).find("old_source_error"), std::string::npos);
  p = Params(3.0, 4, std::nan(""));
  EXPECT_NE(message(p).find("old_source_error"), std::string::npos);
  p = Params(3.0, 4, 1e-3);
  p.old_source_local_nodes = -1;
  EXPECT_NE(message(p).find("old_source_local_nodes"), std::string::npos);
  p = Params(3.0, 4, 1e-3);
  p.multirate_steps = 2;
  EXPECT_NE(message(p).find("multirate_steps"), std::string::npos);
  EXPECT_EQ(message(Params(3.0, 4, 1e-3)), "");
}

}  // namespace
}  // namespace rw::core
