// StatusTracker: the p99 of the real-time fraction over the last 1000
// frames, overruns, DEGRADED and recovery, the shed order, and when a
// ServerStatus is due.
#include "rw/server/status.h"

#include <gtest/gtest.h>

namespace {

using rw::server::ServerStateKind;
using rw::server::StatusTracker;

TEST(StatusTrackerTest, P99IsTheNearestRankOverTheWindow) {
  StatusTracker s(1000);
  EXPECT_EQ(s.FractionP99(), 0.0);
  // Fractions 0.001, 0.002, ..., 1.000 (compute i ms of a 1 s period).
  double t = 0.0;
  for (int i = 1; i <= 1000; ++i) s.RecordFrame(i * 1e-3, 1.0, t += 1.0);
  EXPECT_DOUBLE_EQ(s.last_fraction(), 1.0);
  EXPECT_NEAR(s.FractionP99(), 0.990, 1e-12);  // The 990th of 1000.
  // 1000 more frames at 0.1: the window forgets the old ones.
  for (int i = 0; i < 1000; ++i) s.RecordFrame(0.1, 1.0, t += 1.0);
  EXPECT_NEAR(s.FractionP99(), 0.1, 1e-12);
  EXPECT_EQ(s.overruns(), 0u);
}

TEST(StatusTrackerTest, OverrunDegradesShedsInOrderAndRecovers) {
  StatusTracker s(100);
  s.SetState(ServerStateKind::kRunning);
  double t = 0.0;
  const double period = 0.05;
  EXPECT_FALSE(s.RecordFrame(0.01, period, t += period));
  EXPECT_TRUE(s.RecordFrame(0.08, period, t += period));
  EXPECT_EQ(s.state(), ServerStateKind::kDegraded);
  EXPECT_EQ(s.overruns(), 1u);
  EXPECT_EQ(s.shed_level(), 1);  // Wake geometry first.
  EXPECT_TRUE(s.RecordFrame(0.08, period, t += period));
  EXPECT_EQ(s.shed_level(), 1);  // At most one level per second.
  t += 1.0;
  EXPECT_TRUE(s.RecordFrame(0.08, period, t));
  EXPECT_EQ(s.shed_level(), 2);  // Then the hazard-grid rate.
  // Light frames: one level back per 5 quiet seconds, RUNNING at level 0.
  for (int i = 0; i < 400; ++i) s.RecordFrame(0.01, period, t += period);  // 20 s.
  EXPECT_EQ(s.shed_level(), 0);
  EXPECT_EQ(s.state(), ServerStateKind::kRunning);
  EXPECT_EQ(s.overruns(), 3u);
}

TEST(StatusTrackerTest, DueAtTheRateAndOnEveryStateChange) {
  StatusTracker s;
  EXPECT_TRUE(s.Due(0.0, 1.0));  // STARTING not yet published.
  s.MarkPublished(0.0);
  EXPECT_FALSE(s.Due(0.5, 1.0));
  EXPECT_TRUE(s.Due(1.0, 1.0));
  EXPECT_TRUE(s.SetState(ServerStateKind::kRunning));
  EXPECT_TRUE(s.Due(0.5, 1.0));
  s.MarkPublished(0.5);
  EXPECT_FALSE(s.SetState(ServerStateKind::kRunning));
  EXPECT_FALSE(s.Due(0.6, 1.0));
}

}  // namespace
