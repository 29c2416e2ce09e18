// The guard (guards.cc): an exploding body is reset, then removed, with events.
#include "rw/physics/world.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_flows.h"
#include "test_world.h"

namespace rw::physics {
namespace {

using testing::Box;
using testing::kFrame;
using testing::MakeWorld;

TEST(Guards, ExplodingBodyIsResetThenRemovedWithEvents) {
  WorldParams params;
  params.max_consecutive_resets = 3;
  auto world = MakeWorld(params);
  ObjectHandle calm = testing::AddOrFail(*world, Box("calm", {-5, 0, 0.25}));
  ObjectSpec s;
  s.object_id = "victim";
  s.shape = ShapeKind::kSphere;
  s.dimensions = {0.3, 0, 0};
  s.mass_kg = 0.01;
  s.initial_position = {5, 0, 2};
  ObjectHandle victim = testing::AddOrFail(*world, s);
  ASSERT_TRUE(calm.valid() && victim.valid());
  // 1e5 m/s of "air" at x > 0: far above any physical speed bound.
  testing::RegionFlow flow(0.0, Eigen::Vector3d(1e5, 0, 0));
  std::vector<PhysicsEvent> events;
  world->Step(flow, kFrame);
  world->DrainEvents(&events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].object_id, "victim");
  EXPECT_NE(events[0].message.find("speed"), std::string::npos) << events[0].message;
  EXPECT_NE(events[0].message.find("reset"), std::string::npos) << events[0].message;
  ObjectPose p;
  ASSERT_TRUE(world->Pose(victim, &p));
  // Reset to its state at the start of the frame (where it was released).
  EXPECT_NEAR((p.position - s.initial_position).norm(), 0.0, 1e-12);
  EXPECT_TRUE(p.velocity.allFinite());
  for (int f = 0; f < 3; ++f) world->Step(flow, kFrame);
  events.clear();
  world->DrainEvents(&events);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_NE(events.back().message.find("removed"), std::string::npos) << events.back().message;
  EXPECT_FALSE(world->Pose(victim, &p));
  EXPECT_EQ(world->object_count(), 1);
  // The frame went on for the other object.
  EXPECT_TRUE(world->Pose(calm, &p));
  EXPECT_TRUE(p.position.allFinite());
  EXPECT_EQ(world->frames(), 4);
}

}  // namespace
}  // namespace rw::physics
