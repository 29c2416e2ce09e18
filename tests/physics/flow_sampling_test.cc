// The flow batch (flow_sampling.cc): non-finite air is reported and ignored,
// and relaying out the batch leaves a body's pressure-gradient state alone.
#include "rw/physics/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "test_flows.h"
#include "test_world.h"

namespace rw::physics {
namespace {

using testing::Box;
using testing::kFrame;
using testing::MakeWorld;

TEST(FlowSampling, NonFiniteAirIsReportedAndIgnored) {
  auto world = MakeWorld();
  ObjectSpec s;
  s.object_id = "ball";
  s.shape = ShapeKind::kSphere;
  s.dimensions = {0.2, 0, 0};
  s.initial_position = {5, 0, 10};
  ObjectHandle h = testing::AddOrFail(*world, s);
  ASSERT_TRUE(h.valid());
  testing::RegionFlow flow(0.0, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  for (int f = 0; f < 5; ++f) world->Step(flow, kFrame);
  std::vector<PhysicsEvent> events;
  world->DrainEvents(&events);
  // One event when the air turns bad (not one per frame).
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].message.find("non-finite air"), std::string::npos);
  ObjectPose p;
  world->Pose(h, &p);
  // No aerodynamic load: it fell under gravity less its buoyancy (which
  // needs no flow sample) with the added mass's inertia, v = -g (m - rho V)
  // / (m + C_a rho V) t (semi-implicit Euler is exact for constant
  // acceleration velocities).
  const double volume = 4.0 / 3.0 * std::numbers::pi * 0.2 * 0.2 * 0.2;
  const double ca = WorldParams{}.added_mass_coefficient;
  const double g_net =
      9.80665 * (s.mass_kg - 1.225 * volume) / (s.mass_kg + ca * 1.225 * volume);
  EXPECT_NEAR(p.velocity.z(), -g_net * world->time_s(), 1e-9);
}

// Adding and removing another object mid-run relays out the flow batch
// (panel points first, then every body's 7 pressure-gradient probes), which
// moves a body's probes to other columns: its pressure-gradient state (the
// last air sample, kept per object) and hence its motion in a gusting wind
// must not change by a bit, the other object being far away (no contact)
// and the test flow pointwise.
TEST(FlowSampling, AddingAndRemovingAnObjectLeavesAnotherBodysMotion) {
  testing::GustFlow flow(4.0, 0.5, 1.0);
  auto run = [&](bool with_other) {
    auto w = MakeWorld();
    ObjectSpec s = Box("box", {0, 0, 0.5});
    s.dimensions = {0.3, 0.6, 0.9};  // 0.2 kg of air on a 1 kg box: Du/Dt matters.
    s.mass_kg = 1.0;
    const ObjectHandle h = testing::AddOrFail(*w, s);
    EXPECT_TRUE(h.valid());
    ObjectHandle other;
    for (int f = 0; f < 30; ++f) {
      if (with_other && f == 10) {
        other = testing::AddOrFail(*w, Box("other", {20, 0, 0.5}));
        EXPECT_TRUE(other.valid());
      }
      if (with_other && f == 20) {
        EXPECT_TRUE(w->RemoveObject(other));
      }
      flow.t = w->time_s();
      w->Step(flow, kFrame);
    }
    ObjectPose p;
    w->Pose(h, &p);
    return std::vector<double>{p.position.x(), p.position.y(), p.position.z(),
                               p.orientation.w(), p.orientation.x(), p.orientation.y(),
                               p.orientation.z(), p.velocity.x(), p.velocity.y(),
                               p.velocity.z()};
  };
  const std::vector<double> alone = run(false), accompanied = run(true);
  EXPECT_EQ(std::memcmp(alone.data(), accompanied.data(), alone.size() * sizeof(double)), 0);
  // The box did move (the comparison is not of two boxes at rest).
  EXPECT_GT(std::abs(alone[0]), 0.01);
}

}  // namespace
}  // namespace rw::physics
