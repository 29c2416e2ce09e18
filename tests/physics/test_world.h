// A world with defaults and a tilted box, for the physics tests of the
// world's bookkeeping.
#ifndef RW_TESTS_PHYSICS_TEST_WORLD_H_
#define RW_TESTS_PHYSICS_TEST_WORLD_H_

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>

#include "rw/core/status.h"
#include "rw/physics/world.h"

namespace rw::physics::testing {

inline constexpr double kFrame = 1.0 / 17.19;  // UH-60A blade passage (s).

// Returns a world of parameters p; if World::Create fails, the calling test
// fails with its message and null is returned.
inline std::unique_ptr<World> MakeWorld(const WorldParams& p = {}) {
  core::Result<std::unique_ptr<World>> w = World::Create(p);
  EXPECT_TRUE(w.ok()) << w.message();
  return w.ok() ? std::move(w).value() : nullptr;
}

// Adds spec to world and returns its handle; if AddObject fails, the calling
// test fails with its message and the null handle is returned.
inline ObjectHandle AddOrFail(World& world, const ObjectSpec& spec) {
  const core::Result<ObjectHandle> h = world.AddObject(spec);
  EXPECT_TRUE(h.ok()) << h.message();
  return h.ok() ? *h : ObjectHandle{};
}

inline ObjectSpec Box(const std::string& id, const Eigen::Vector3d& pos) {
  ObjectSpec s;
  s.object_id = id;
  s.dimensions = {0.6, 0.4, 0.5};
  s.mass_kg = 8.0;
  s.initial_position = pos;
  s.initial_orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  return s;
}

}  // namespace rw::physics::testing

#endif  // RW_TESTS_PHYSICS_TEST_WORLD_H_
