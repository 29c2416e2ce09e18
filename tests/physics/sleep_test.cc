// Sleeping (physics/src/sleep.cc): objects at rest under a steady load are
// frozen, and woken by a load change, a touch or a removal.
#include <gtest/gtest.h>

#include <memory>

#include "rw/core/flow_field.h"
#include "rw/physics/world.h"
#include "test_world.h"

namespace rw::physics {
namespace {

using testing::kFrame;

void RunFor(World* world, core::FlowField& flow, double seconds) {
  const double end = world->time_s() + seconds;
  while (world->time_s() + 0.5 * kFrame < end) world->Step(flow, kFrame);
}

ObjectSpec Cube(const std::string& id, double z, double mass) {
  ObjectSpec s;
  s.object_id = id;
  s.dimensions = {0.5, 0.5, 0.5};
  s.mass_kg = mass;
  s.friction = 0.5;
  s.restitution = 0.0;
  s.initial_position = {0, 0, z};
  return s;
}

TEST(Sleep, ABoxAtRestInASteadyWindSleepsAndHoldsItsPose) {
  auto world = testing::MakeWorld();
  const ObjectHandle h = testing::AddOrFail(*world, Cube("cube", 0.25, 10.0));
  // 3 m/s: a drag of ~3 N on a 98 N box with 49 N of friction: it stays.
  core::UniformFlow wind({3, 0, 0});
  RunFor(world.get(), wind, 1.5);  // Settles, at rest after rest_time_s, then sleeps.
  EXPECT_EQ(world->asleep_count(), 1);
  ObjectPose p0, p1;
  world->Pose(h, &p0);
  EXPECT_TRUE(p0.at_rest);
  EXPECT_EQ(p0.velocity.norm(), 0.0);  // Frozen: zero velocity, exactly.
  RunFor(world.get(), wind, 1.0);
  world->Pose(h, &p1);
  EXPECT_EQ(p1.position, p0.position);
  EXPECT_TRUE(p1.at_rest);
}

TEST(Sleep, ALoadChangeWakesASleeperAndItSlides) {
  auto world = testing::MakeWorld();
  const ObjectHandle h = testing::AddOrFail(*world, Cube("cube", 0.25, 10.0));
  core::UniformFlow wind({0, 0, 0});
  RunFor(world.get(), wind, 1.5);
  ASSERT_EQ(world->asleep_count(), 1);
  // 20 m/s: a drag of ~130 N against 49 N of friction: it must slide (the
  // slide threshold itself is tested in contact_test.cc, through sleep).
  wind.set_velocity({20, 0, 0});
  ObjectPose p0, p1;
  world->Pose(h, &p0);
  RunFor(world.get(), wind, 1.0);
  world->Pose(h, &p1);
  EXPECT_EQ(world->asleep_count(), 0);
  EXPECT_GT(p1.position.x() - p0.position.x(), 0.5);
}

TEST(Sleep, AFallingBoxWakesTheSleeperItHits) {
  auto world = testing::MakeWorld();
  const ObjectHandle low = testing::AddOrFail(*world, Cube("low", 0.25, 10.0));
  core::UniformFlow still({0, 0, 0});
  RunFor(world.get(), still, 1.5);
  ASSERT_EQ(world->asleep_count(), 1);
  // Dropped from 1 m onto the low cube's edge: the contact wakes the sleeper
  // (a sleeping body would otherwise be an immovable support), and once the
  // pair has settled both sleep again.
  ObjectSpec top = Cube("top", 1.5, 10.0);
  top.initial_position = {0.3, 0.0, 1.5};
  testing::AddOrFail(*world, top);
  bool woke = false;
  for (int i = 0; i < 20; ++i) {
    world->Step(still, kFrame);
    woke = woke || world->asleep_count() == 0;
  }
  EXPECT_TRUE(woke);
  RunFor(world.get(), still, 3.0);
  EXPECT_EQ(world->asleep_count(), 2);
  ObjectPose p;
  world->Pose(low, &p);
  EXPECT_TRUE(p.at_rest);
}

TEST(Sleep, RemovingTheSupportWakesWhatRestedOnIt) {
  auto world = testing::MakeWorld();
  const ObjectHandle base = testing::AddOrFail(*world, Cube("base", 0.25, 10.0));
  const ObjectHandle top = testing::AddOrFail(*world, Cube("top", 0.75, 10.0));
  core::UniformFlow still({0, 0, 0});
  RunFor(world.get(), still, 2.0);
  ASSERT_EQ(world->asleep_count(), 2);
  ASSERT_TRUE(world->RemoveObject(base));
  RunFor(world.get(), still, 1.0);
  ObjectPose p;
  world->Pose(top, &p);
  EXPECT_NEAR(p.position.z(), 0.25, 0.01);  // Fell the 0.5 m onto the ground.
}

TEST(Sleep, RemovingAFarObjectLeavesASleeperAsleep) {
  // The daemon removes and adds objects at run time: only sleepers near the
  // removed object (bounding boxes within 1 cm) lose their sleep.
  auto world = testing::MakeWorld();
  testing::AddOrFail(*world, Cube("here", 0.25, 10.0));
  ObjectSpec far = Cube("far", 0.25, 10.0);
  far.initial_position = {5, 0, 0.25};
  const ObjectHandle gone = testing::AddOrFail(*world, far);
  core::UniformFlow still({0, 0, 0});
  RunFor(world.get(), still, 1.5);
  ASSERT_EQ(world->asleep_count(), 2);
  ASSERT_TRUE(world->RemoveObject(gone));
  EXPECT_EQ(world->asleep_count(), 1);
}

TEST(Sleep, ZeroFractionNeverSleeps) {
  WorldParams params;
  params.sleep_load_fraction = 0.0;
  auto world = testing::MakeWorld(params);
  testing::AddOrFail(*world, Cube("cube", 0.25, 10.0));
  core::UniformFlow still({0, 0, 0});
  RunFor(world.get(), still, 2.0);
  EXPECT_EQ(world->asleep_count(), 0);
}

TEST(Sleep, ASnapshotWithSleepersReplaysBitForBit) {
  auto world = testing::MakeWorld();
  const ObjectHandle a = testing::AddOrFail(*world, Cube("a", 0.25, 10.0));
  core::UniformFlow wind({0, 0, 0});
  RunFor(world.get(), wind, 1.5);
  ASSERT_EQ(world->asleep_count(), 1);
  WorldSnapshot snap;
  world->SaveState(&snap);
  wind.set_velocity({20, 0, 0});
  RunFor(world.get(), wind, 0.5);
  ObjectPose first, second;
  world->Pose(a, &first);
  ASSERT_TRUE(world->RestoreState(snap).ok());
  EXPECT_EQ(world->asleep_count(), 1);
  RunFor(world.get(), wind, 0.5);
  world->Pose(a, &second);
  EXPECT_EQ(first.position, second.position);
  EXPECT_EQ(first.velocity, second.velocity);
}

}  // namespace
}  // namespace rw::physics
