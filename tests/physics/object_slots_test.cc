// Adding and removing objects (object_slots.cc): validation at the boundary,
// unique ids, generational handles.
#include "rw/physics/world.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_world.h"

namespace rw::physics {
namespace {

using testing::Box;
using testing::MakeWorld;

TEST(ObjectSlots, RejectsBadObjectsNamingObjectAndField) {
  auto world = MakeWorld();
  std::string err;
  // Returns the message of a failed AddObject (a success fails the test).
  auto error_of = [&world](const ObjectSpec& spec) {
    const core::Result<ObjectHandle> h = world->AddObject(spec);
    EXPECT_FALSE(h.ok());
    return h.message();
  };
  ObjectSpec s = Box("b", {0, 0, 1});
  s.mass_kg = -1;
  err = error_of(s);
  EXPECT_NE(err.find("'b'"), std::string::npos) << err;
  EXPECT_NE(err.find("mass_kg"), std::string::npos) << err;
  s = Box("b", {0, 0, 1});
  s.restitution = 1.5;
  err = error_of(s);
  EXPECT_NE(err.find("restitution"), std::string::npos) << err;
  s = Box("b", {0, 0, 1});
  s.attached_to = "heli";
  err = error_of(s);
  EXPECT_NE(err.find("attached_to"), std::string::npos) << err;
  s = Box("b", {0, 0, 1});
  s.initial_orientation = Eigen::Quaterniond(2, 0, 0, 0);
  err = error_of(s);
  EXPECT_NE(err.find("initial_orientation"), std::string::npos) << err;
  s = Box("b", {0, 0, 1});
  s.dimensions.y() = 0;
  err = error_of(s);
  EXPECT_NE(err.find("dimensions"), std::string::npos) << err;
  ObjectSpec c;
  c.object_id = "c";
  c.shape = ShapeKind::kCable;
  c.dimensions = {0.2, 0, 3.0};
  c.cable_segments = 20;  // 0.15 m links, thinner than the 0.2 m diameter.
  err = error_of(c);
  EXPECT_NE(err.find("cable_segments"), std::string::npos) << err;
  EXPECT_TRUE(testing::AddOrFail(*world, Box("b", {0, 0, 1})).valid());
  err = error_of(Box("b", {0, 0, 3}));
  EXPECT_NE(err.find("already in use"), std::string::npos) << err;
  EXPECT_EQ(world->object_count(), 1);
}

TEST(ObjectSlots, HandlesAreGenerational) {
  auto world = MakeWorld();
  ObjectHandle a = testing::AddOrFail(*world, Box("a", {0, 0, 1}));
  ObjectHandle b = testing::AddOrFail(*world, Box("b", {2, 0, 1}));
  ASSERT_TRUE(a.valid() && b.valid());
  EXPECT_EQ(world->Find("b"), b);
  EXPECT_FALSE(world->Find("zzz").valid());
  EXPECT_TRUE(world->RemoveObject(a));
  EXPECT_FALSE(world->RemoveObject(a));  // Stale.
  ObjectPose p;
  EXPECT_FALSE(world->Pose(a, &p));
  EXPECT_EQ(world->Spec(a), nullptr);
  ObjectHandle c = testing::AddOrFail(*world, Box("c", {4, 0, 1}));
  ASSERT_TRUE(c.valid());
  EXPECT_EQ(c.index, a.index);  // The slot is reused ...
  EXPECT_NE(c, a);              // ... with a new generation.
  EXPECT_FALSE(world->Pose(a, &p));
  EXPECT_TRUE(world->Pose(c, &p));
  EXPECT_FALSE(ObjectHandle{}.valid());
  std::vector<ObjectHandle> all;
  world->Handles(&all);
  EXPECT_EQ(all.size(), 2u);
  Eigen::Matrix3Xd nodes;
  EXPECT_FALSE(world->CableNodes(c, &nodes));  // Not a cable.
}

}  // namespace
}  // namespace rw::physics
