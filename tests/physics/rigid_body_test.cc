// Rigid bodies (rigid_body.cc): the added mass follows the air density.
#include "rw/physics/world.h"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <string>

#include "test_flows.h"
#include "test_world.h"

namespace rw::physics {
namespace {

using testing::kFrame;
using testing::MakeWorld;

TEST(RigidBody, AirDensitySetsTheAddedMassOfBodiesOldAndNew) {
  // A light bulky sphere (2 kg, r = 0.5 m: rho V = 0.64 kg at 1.225 kg/m^3)
  // falls from rest in non-finite air (no aerodynamic load, only gravity and
  // buoyancy) at g (m - rho V) / (m + C_a rho V), both terms at the density
  // set last, whether it was set before or after the body was added. Had
  // the added mass kept the old density it would fall 14 % faster; the
  // 1e-9 m/s tolerance is round-off (semi-implicit Euler is exact here).
  const double rho = 2.0 * 1.225, r = 0.5, m = 2.0;
  const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const WorldParams params;
  const double g_net = params.gravity_m_s2 * (m - rho * volume) /
                       (m + params.added_mass_coefficient * rho * volume);
  ObjectSpec s;
  s.object_id = "ball";
  s.shape = ShapeKind::kSphere;
  s.dimensions = {r, 0, 0};
  s.mass_kg = m;
  s.initial_position = {5, 0, 10};
  testing::RegionFlow flow(0.0, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  for (bool before : {true, false}) {
    auto world = MakeWorld(params);
    if (before) world->set_air_density(rho);
    ObjectHandle h = testing::AddOrFail(*world, s);
    ASSERT_TRUE(h.valid());
    if (!before) world->set_air_density(rho);
    for (int f = 0; f < 3; ++f) world->Step(flow, kFrame);
    ObjectPose p;
    world->Pose(h, &p);
    EXPECT_NEAR(p.velocity.z(), -g_net * world->time_s(), 1e-9) << "set before: " << before;
  }
}

}  // namespace
}  // namespace rw::physics
