// ValidateWorldParams (world_params.cc): a bad parameter is refused, naming the field.
#include "rw/physics/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rw::physics {
namespace {

TEST(WorldParams, RejectsBadParametersNamingTheField) {
  // Returns the message of a failed World::Create (a success fails the test).
  auto error_of = [](const WorldParams& params) {
    const auto world = World::Create(params);
    EXPECT_FALSE(world.ok());
    return world.message();
  };
  std::string err;
  WorldParams p;
  p.substeps_per_frame = 0;
  err = error_of(p);
  EXPECT_NE(err.find("substeps_per_frame"), std::string::npos) << err;
  p = WorldParams{};
  p.erp = 1.5;
  err = error_of(p);
  EXPECT_NE(err.find("erp"), std::string::npos) << err;
  p = WorldParams{};
  p.air_density_kg_m3 = std::nan("");
  err = error_of(p);
  EXPECT_NE(err.find("air_density"), std::string::npos) << err;
  p = WorldParams{};
  p.ground_shield_gap_m = 0.0;
  err = error_of(p);
  EXPECT_NE(err.find("ground_shield_gap_m"), std::string::npos) << err;
  for (double ca : {-0.1, 5.5}) {
    p = WorldParams{};
    p.added_mass_coefficient = ca;
    err = error_of(p);
    EXPECT_NE(err.find("added_mass_coefficient"), std::string::npos) << err;
  }
  for (double f : {-0.1, 1.5}) {
    p = WorldParams{};
    p.sleep_safety_factor = f;
    err = error_of(p);
    EXPECT_NE(err.find("sleep_safety_factor"), std::string::npos) << err;
  }
  for (double m : {-0.01, 0.2}) {
    p = WorldParams{};
    p.sleep_support_margin_m = m;
    err = error_of(p);
    EXPECT_NE(err.find("sleep_support_margin_m"), std::string::npos) << err;
  }
  p = WorldParams{};
  p.ground.finite_deck = true;
  p.ground.deck_height_m = 1.0;
  p.ground.lower_ground_height_m = 0.5;  // Inside the 1 m thick deck.
  err = error_of(p);
  EXPECT_NE(err.find("lower_ground_height_m"), std::string::npos) << err;
}

}  // namespace
}  // namespace rw::physics
