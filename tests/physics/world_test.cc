// Stepping a world (world.cc): determinism (same inputs, same bits, across
// runs and threads) and independent worlds.
#include "rw/physics/world.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "rw/core/flow_field.h"
#include "test_flows.h"
#include "test_world.h"

namespace rw::physics {
namespace {

using testing::Box;
using testing::kFrame;
using testing::MakeWorld;

// Steps a scene with boxes that fall on each other and a cable in a shear
// flow and returns every pose component and cable node.
std::vector<double> RunScene(int frames) {
  auto world = MakeWorld();
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(testing::AddOrFail(*world, Box("box" + std::to_string(i), {0.2 * i, 0.1 * i, 0.4 + 0.7 * i})).valid());
  }
  world->SetHook("heli", {3, 0, 6}, {0.5, 0, 0});
  ObjectSpec c;
  c.object_id = "cable";
  c.shape = ShapeKind::kCable;
  c.dimensions = {0.02, 0, 3.0};
  c.mass_kg = 2.0;
  c.attached_to = "heli";
  EXPECT_TRUE(testing::AddOrFail(*world, c).valid());
  testing::ShearFlow flow(2.0);
  std::vector<double> out;
  std::vector<ObjectHandle> handles;
  Eigen::Matrix3Xd nodes;
  for (int f = 0; f < frames; ++f) {
    world->SetHook("heli", Eigen::Vector3d(3 + 0.5 * world->time_s(), 0, 6), {0.5, 0, 0});
    world->Step(flow, kFrame);
  }
  world->Handles(&handles);
  for (ObjectHandle h : handles) {
    ObjectPose p;
    world->Pose(h, &p);
    out.insert(out.end(), {p.position.x(), p.position.y(), p.position.z(), p.orientation.w(),
                           p.orientation.x(), p.orientation.y(), p.orientation.z(),
                           p.velocity.x(), p.velocity.y(), p.velocity.z()});
    if (world->CableNodes(h, &nodes)) out.insert(out.end(), nodes.data(), nodes.data() + nodes.size());
  }
  return out;
}

TEST(World, DeterministicSameInputsSameBits) {
  const std::vector<double> a = RunScene(60);
  const std::vector<double> b = RunScene(60);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(World, WorldsOnTwoThreadsGiveTheSerialBits) {
  // Same inputs, same bits, whether the worlds run one after another or at
  // the same time on two threads.
  const std::vector<double> serial = RunScene(40);
  std::vector<double> a, b;
  std::thread ta([&] { a = RunScene(40); });
  std::thread tb([&] { b = RunScene(40); });
  ta.join();
  tb.join();
  ASSERT_EQ(a.size(), serial.size());
  ASSERT_EQ(b.size(), serial.size());
  EXPECT_EQ(std::memcmp(a.data(), serial.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(b.data(), serial.data(), b.size() * sizeof(double)), 0);
}

TEST(World, TwoWorldsCoexist) {
  // ODE is initialized once; worlds are independent.
  auto w1 = MakeWorld();
  auto w2 = MakeWorld();
  ObjectHandle h1 = testing::AddOrFail(*w1, Box("a", {0, 0, 5}));
  ObjectHandle h2 = testing::AddOrFail(*w2, Box("a", {0, 0, 5}));
  core::UniformFlow still({0, 0, 0});
  for (int f = 0; f < 5; ++f) w1->Step(still, kFrame);
  ObjectPose p1, p2;
  w1->Pose(h1, &p1);
  w2->Pose(h2, &p2);
  EXPECT_LT(p1.position.z(), 5.0);
  EXPECT_EQ(p2.position.z(), 5.0);
  w1.reset();
  w2->Step(still, kFrame);
  w2->Pose(h2, &p2);
  EXPECT_LT(p2.position.z(), 5.0);
}

}  // namespace
}  // namespace rw::physics
