// AircraftTracker: sim_time going backwards is rejected; silence gives one
// notice, a hold, then the drop; extrapolation by velocity and angular
// velocity in both clocks.
#include "rw/server/aircraft_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using rw::server::AircraftTracker;

rw::physics::AircraftInput Aircraft(const std::string& id, double vx = 0.0) {
  rw::physics::AircraftInput a;
  a.aircraft_id = id;
  a.type_name = "UH-60A";
  a.pose.position = {0, 0, 10};
  a.pose.velocity = {vx, 0, 0};
  return a;
}

TEST(AircraftTrackerTest, SimTimeGoingBackwardsIsRejected) {
  AircraftTracker t(0.25, 1.0);
  ASSERT_TRUE(t.Update(Aircraft("a"), 5.0, 0.0).ok());
  ASSERT_TRUE(t.Update(Aircraft("a"), 5.0, 0.01).ok());  // A repeat is fine.
  const auto s = t.Update(Aircraft("a"), 4.9, 0.02);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("sim_time went backwards"), std::string::npos);
  EXPECT_TRUE(t.Update(Aircraft("b"), 1.0, 0.02).ok());  // Per aircraft.
}

TEST(AircraftTrackerTest, SilenceGivesOneNoticeThenHoldThenDrop) {
  AircraftTracker t(0.25, 1.0);
  ASSERT_TRUE(t.Update(Aircraft("a", 2.0), 0.0, 0.0).ok());
  std::vector<rw::physics::AircraftInput> out;
  std::vector<std::string> silent, dropped;
  t.Collect(false, 0.1, 0.1, 0.0, &out, &silent, &dropped);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].pose.position.x(), 0.2, 1e-12);  // 0.1 s at 2 m/s.
  EXPECT_TRUE(silent.empty());
  t.Collect(false, 0.3, 0.3, 0.0, &out, &silent, &dropped);
  ASSERT_EQ(silent, std::vector<std::string>{"a"});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].pose.position.x(), 0.5, 1e-12);  // Held where it went silent (0.25 s).
  t.Collect(false, 1.0, 1.0, 0.0, &out, &silent, &dropped);
  EXPECT_EQ(silent.size(), 1u);  // Once.
  EXPECT_NEAR(out[0].pose.position.x(), 0.5, 1e-12);
  EXPECT_TRUE(t.Known("a"));
  t.Collect(false, 1.25, 1.25, 0.0, &out, &silent, &dropped);
  EXPECT_TRUE(out.empty());  // Not listed: the site fades its wake.
  EXPECT_EQ(dropped, std::vector<std::string>{"a"});
  EXPECT_FALSE(t.Known("a"));
}

TEST(AircraftTrackerTest, DrivenExtrapolatesBySimTime) {
  AircraftTracker t(0.25, 1.0);
  ASSERT_TRUE(t.Update(Aircraft("a", 3.0), 10.0, 0.0).ok());
  std::vector<rw::physics::AircraftInput> out;
  std::vector<std::string> silent, dropped;
  t.Collect(true, 0.0, 0.0, 9.9, &out, &silent, &dropped);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].pose.position.x(), -0.3, 1e-12);
  std::vector<double> times;
  t.ActiveSimTimes(&times);
  EXPECT_EQ(times, std::vector<double>{10.0});
}

TEST(AircraftTrackerTest, AttitudeFollowsTheAngularVelocity) {
  rw::core::AircraftPose p;
  p.angular_velocity = {0, 0, 0.5};  // rad/s about z.
  const rw::core::AircraftPose q = AircraftTracker::Extrapolate(p, 2.0);
  EXPECT_NEAR(Eigen::AngleAxisd(q.orientation).angle(), 1.0, 1e-12);
  EXPECT_NEAR(q.orientation.norm(), 1.0, 1e-15);
}

TEST(AircraftTrackerTest, RemoveForgetsTheId) {
  AircraftTracker t(0.25, 1.0);
  ASSERT_TRUE(t.Update(Aircraft("a"), 0.0, 0.0).ok());
  EXPECT_TRUE(t.Remove("a"));
  EXPECT_FALSE(t.Remove("a"));
  EXPECT_EQ(t.size(), 0);
}

}  // namespace
