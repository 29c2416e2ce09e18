// A site for the physics tests that run whole frames (rotorwash_test.cc,
// rotorwash_cable_test.cc): one aircraft type whose wake is grown to reach a
// given distance along the ground, stepped by the site pipeline.
#ifndef RW_TESTS_PHYSICS_TEST_SITE_H_
#define RW_TESTS_PHYSICS_TEST_SITE_H_

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include "rw/core/aircraft_type.h"
#include "rw/core/status.h"
#include "rw/physics/site.h"

namespace rw::physics::testing {

// Returns a site of one aircraft type whose wake reaches reach_m (m) from
// the rotor axis along the ground (TurnsToReach of that one point: no
// margin, and no floor on the turns), the fine-step wake (one Heun step per
// azimuth step, as the whole-frame tests were measured with) and the
// multipole evaluator at 1e-4.
inline SiteConfig ReachSiteConfig(const core::AircraftType& type, double reach_m) {
  SiteConfig c;
  c.aircraft_types = {type};
  c.served_region_m = {{reach_m, 0.0}};
  c.wake_policy.reach_margin_radii = 0.0;
  c.wake_policy.min_turns = 1.0;
  c.wake.release_steps_per_convection_step = 1;
  c.evaluator = SiteEvaluator::kMultipole;
  c.relative_error = 1e-4;
  return c;
}

// Returns the model of a config (a failed test and null if it is rejected).
inline std::unique_ptr<SiteModel> MakeSiteModel(SiteConfig config) {
  core::Result<std::unique_ptr<SiteModel>> made = SiteModel::Create(std::move(config));
  EXPECT_TRUE(made.ok()) << made.message();
  return made.ok() ? std::move(made).value() : nullptr;
}

// Returns the frames of period dt (s) that grow the wake of an aircraft in
// air of density rho (kg/m^3) to its full length: the time its oldest
// marker needs at the slowest rotor speed of the type, plus one frame.
inline int WakeGrowthFrames(const SiteModel& model, const AircraftInput& aircraft,
                            double rho_kg_m3, double dt) {
  const core::AircraftType& type = *model.FindType(aircraft.type_name);
  const double turns = SiteWakeTurns(model.config(), type, aircraft.pose.position,
                                     aircraft.gross_weight_n, rho_kg_m3);
  double omega = type.rotors[0].rotor_speed_rad_s;
  for (const core::RotorSpec& r : type.rotors) omega = std::min(omega, r.rotor_speed_rad_s);
  return static_cast<int>(std::ceil(turns * 2.0 * std::numbers::pi / omega / dt)) + 1;
}

}  // namespace rw::physics::testing

#endif  // RW_TESTS_PHYSICS_TEST_SITE_H_
