// A world with defaults and a tilted box, for the physics tests of the
// world's bookkeeping.
#ifndef RW_TESTS_PHYSICS_TEST_WORLD_H_
#define RW_TESTS_PHYSICS_TEST_WORLD_H_

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "rw/physics/world.h"

namespace rw::physics::testing {

inline constexpr double kFrame = 1.0 / 17.19;  // UH-60A blade passage (s).

inline std::unique_ptr<World> MakeWorld(const WorldParams& p = {}) {
  std::string err;
  auto w = World::Create(p, &err);
  EXPECT_NE(w, nullptr) << err;
  return w;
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
