// The frame clocks: realtime deadlines do not drift and skip whole missed
// periods; driven frames wait for the slowest active aircraft.
#include "rw/server/frame_clock.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using rw::server::DrivenFrameClock;
using rw::server::FakeClock;
using rw::server::RealtimeFrameClock;

TEST(RealtimeFrameClockTest, DeadlinesAreMultiplesOfThePeriodWithoutDrift) {
  FakeClock clock(10.0);
  RealtimeFrameClock rt(&clock);
  rt.Start();
  const double period = 1.0 / 17.2;
  for (int n = 1; n <= 10000; ++n) {
    clock.Advance(0.3 * period);  // The frame's work.
    EXPECT_EQ(rt.WaitNextFrame(period), 0);
  }
  // 10,000 frames later the deadline is where n * period puts it (only
  // rounding of the sum, no accumulated sleep error).
  EXPECT_NEAR(rt.frame_start_s(), 10.0 + 10000 * period, 1e-9);
  EXPECT_EQ(clock.NowS(), rt.frame_start_s());
  EXPECT_EQ(rt.skipped(), 0u);
}

TEST(RealtimeFrameClockTest, ALateFrameStartsAtOnceAndKeepsThePhase) {
  FakeClock clock(0.0);
  RealtimeFrameClock rt(&clock);
  rt.Start();
  clock.Advance(0.15);  // 1.5 periods of 0.1 s: late, but less than a period behind the deadline.
  EXPECT_EQ(rt.WaitNextFrame(0.1), 0);
  EXPECT_DOUBLE_EQ(clock.NowS(), 0.15);  // No sleep.
  EXPECT_DOUBLE_EQ(rt.frame_start_s(), 0.1);
  EXPECT_EQ(rt.WaitNextFrame(0.1), 0);
  EXPECT_DOUBLE_EQ(clock.NowS(), 0.2);  // Back on the grid.
}

TEST(RealtimeFrameClockTest, FallingFarBehindSkipsWholePeriods) {
  FakeClock clock(0.0);
  RealtimeFrameClock rt(&clock);
  rt.Start();
  clock.Advance(0.55);  // A 0.55 s stall at 0.1 s periods.
  const int skipped = rt.WaitNextFrame(0.1);
  EXPECT_EQ(skipped, 4);
  EXPECT_NEAR(rt.frame_start_s(), 0.5, 1e-12);
  EXPECT_EQ(rt.skipped(), 4u);
  rt.WaitNextFrame(0.1);
  EXPECT_NEAR(clock.NowS(), 0.6, 1e-12);
}

TEST(DrivenFrameClockTest, WaitsForEveryActiveAircraft) {
  EXPECT_FALSE(DrivenFrameClock::FrameReady(0.1, {}));  // No aircraft: no frame.
  EXPECT_TRUE(DrivenFrameClock::FrameReady(0.1, {0.1}));  // Keyframe exactly at the frame end.
  EXPECT_TRUE(DrivenFrameClock::FrameReady(0.1, {0.1 - 1e-12}));
  EXPECT_FALSE(DrivenFrameClock::FrameReady(0.1, {0.09}));
  // The slowest aircraft paces the site.
  EXPECT_FALSE(DrivenFrameClock::FrameReady(0.1, {5.0, 0.05}));
  EXPECT_TRUE(DrivenFrameClock::FrameReady(0.1, {5.0, 0.1}));
}

}  // namespace
