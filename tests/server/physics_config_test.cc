// Tests of the physics config loader: the shipped config/physics.yaml equals
// the WorldParams defaults, keys override, bad values are rejected by name.
#include "rw/server/physics_config.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace {

using rw::physics::WorldParams;
using rw::server::LoadPhysicsConfig;
using rw::server::ParsePhysicsConfig;

const std::string kShipped = std::string(RW_SOURCE_DIR) + "/config/physics.yaml";

void ExpectRejected(const std::string& text, std::initializer_list<const char*> needles) {
  WorldParams p;
  p.substeps_per_frame = 7;  // A marker: a failed parse leaves *out unchanged.
  std::string error;
  EXPECT_FALSE(ParsePhysicsConfig(text, "physics.yaml", &p, &error)) << text;
  for (const char* n : needles) EXPECT_NE(error.find(n), std::string::npos) << error;
  EXPECT_EQ(error.rfind("physics.yaml", 0), 0u) << error;
  EXPECT_EQ(p.substeps_per_frame, 7);
}

TEST(PhysicsConfig, ShippedFileEqualsTheWorldParamsDefaults) {
  // The file documents itself as the defaults: start from values that differ
  // from every default, so each key the file sets is seen to be read.
  WorldParams p;
  p.gravity_m_s2 = 1.0;
  p.air_density_kg_m3 = 2.0;
  p.substeps_per_frame = 3;
  p.quick_step = true;
  p.quick_step_iterations = 5;
  p.erp = 0.9;
  p.cfm = 0.5;
  p.contact_erp = 0.9;
  p.contact_cfm = 0.5;
  p.contact_surface_layer_m = 0.5;
  p.contact_max_correcting_vel_m_s = 50.0;
  p.bounce_velocity_m_s = 5.0;
  p.max_contacts_per_pair = 2;
  p.cable_link_contacts = 5;
  p.iterative_island_rows = 7;
  p.flow_every_substep = true;
  p.ground_shield_gap_m = 0.5;
  p.pressure_gradient_force = false;
  p.added_mass_coefficient = 3.0;
  p.rest_speed_m_s = 5.0;
  p.rest_angular_speed_rad_s = 5.0;
  p.rest_time_s = 5.0;
  p.sleep_load_fraction = 0.5;
  p.sleep_safety_factor = 0.5;
  p.sleep_support_margin_m = 0.05;
  p.max_speed_m_s = 5.0;
  p.max_angular_speed_rad_s = 5.0;
  p.max_consecutive_resets = 2;
  p.ground.deck_height_m = 3.0;
  p.ground.finite_deck = true;
  p.ground.deck_center_m = {1.0, 1.0};
  p.ground.deck_size_m = {5.0, 5.0};
  p.ground.deck_thickness_m = 0.5;
  p.ground.lower_ground = false;
  p.ground.lower_ground_height_m = -1.0;
  std::string error;
  ASSERT_TRUE(LoadPhysicsConfig(kShipped, &p, &error)) << error;
  const WorldParams d;
  EXPECT_EQ(p.gravity_m_s2, d.gravity_m_s2);
  EXPECT_EQ(p.air_density_kg_m3, d.air_density_kg_m3);
  EXPECT_EQ(p.substeps_per_frame, d.substeps_per_frame);
  EXPECT_EQ(p.quick_step, d.quick_step);
  EXPECT_EQ(p.quick_step_iterations, d.quick_step_iterations);
  EXPECT_EQ(p.erp, d.erp);
  EXPECT_EQ(p.cfm, d.cfm);
  EXPECT_EQ(p.contact_erp, d.contact_erp);
  EXPECT_EQ(p.contact_cfm, d.contact_cfm);
  EXPECT_EQ(p.contact_surface_layer_m, d.contact_surface_layer_m);
  EXPECT_EQ(p.contact_max_correcting_vel_m_s, d.contact_max_correcting_vel_m_s);
  EXPECT_EQ(p.bounce_velocity_m_s, d.bounce_velocity_m_s);
  EXPECT_EQ(p.max_contacts_per_pair, d.max_contacts_per_pair);
  EXPECT_EQ(p.cable_link_contacts, d.cable_link_contacts);
  EXPECT_EQ(p.iterative_island_rows, d.iterative_island_rows);
  EXPECT_EQ(p.flow_every_substep, d.flow_every_substep);
  EXPECT_EQ(p.ground_shield_gap_m, d.ground_shield_gap_m);
  EXPECT_EQ(p.pressure_gradient_force, d.pressure_gradient_force);
  EXPECT_EQ(p.added_mass_coefficient, d.added_mass_coefficient);
  EXPECT_EQ(p.rest_speed_m_s, d.rest_speed_m_s);
  EXPECT_EQ(p.rest_angular_speed_rad_s, d.rest_angular_speed_rad_s);
  EXPECT_EQ(p.rest_time_s, d.rest_time_s);
  EXPECT_EQ(p.sleep_load_fraction, d.sleep_load_fraction);
  EXPECT_EQ(p.sleep_safety_factor, d.sleep_safety_factor);
  EXPECT_EQ(p.sleep_support_margin_m, d.sleep_support_margin_m);
  EXPECT_EQ(p.max_speed_m_s, d.max_speed_m_s);
  EXPECT_EQ(p.max_angular_speed_rad_s, d.max_angular_speed_rad_s);
  EXPECT_EQ(p.max_consecutive_resets, d.max_consecutive_resets);
  EXPECT_EQ(p.ground.deck_height_m, d.ground.deck_height_m);
  EXPECT_EQ(p.ground.finite_deck, d.ground.finite_deck);
  EXPECT_EQ(p.ground.deck_center_m, d.ground.deck_center_m);
  EXPECT_EQ(p.ground.deck_size_m, d.ground.deck_size_m);
  EXPECT_EQ(p.ground.deck_thickness_m, d.ground.deck_thickness_m);
  EXPECT_EQ(p.ground.lower_ground, d.ground.lower_ground);
  EXPECT_EQ(p.ground.lower_ground_height_m, d.ground.lower_ground_height_m);
}

TEST(PhysicsConfig, KeysOverrideAndAFiniteDeckIsRead) {
  WorldParams p;
  std::string error;
  ASSERT_TRUE(ParsePhysicsConfig(R"(
substeps_per_frame: 24
quick_step: true
erp: 0.5
ground:
  deck_height_m: 12.0
  finite_deck: true
  deck_center_m: [-40, 0]
  deck_size_m: [25, 15]
  lower_ground_height_m: 0.0
)", "ship.yaml", &p, &error)) << error;
  EXPECT_EQ(p.substeps_per_frame, 24);
  EXPECT_TRUE(p.quick_step);
  EXPECT_EQ(p.erp, 0.5);
  EXPECT_EQ(p.cfm, WorldParams{}.cfm);  // Omitted: default.
  EXPECT_EQ(p.ground.deck_height_m, 12.0);
  EXPECT_TRUE(p.ground.finite_deck);
  EXPECT_EQ(p.ground.deck_center_m.x(), -40.0);
  EXPECT_EQ(p.ground.deck_size_m.y(), 15.0);
  // And the world accepts it: a deck 12 m up with edges.
  const auto world = rw::physics::World::Create(p);
  EXPECT_TRUE(world.ok()) << world.message();
}

TEST(PhysicsConfig, BadValuesAreRejectedNamingTheKey) {
  ExpectRejected("erp: 1.5", {"erp", "[0, 1]"});
  ExpectRejected("cfm: -1", {"cfm", ">= 0"});
  ExpectRejected("substeps_per_frame: 0", {"substeps_per_frame", "1..1000"});
  ExpectRejected("substeps_per_frame: twelve", {"substeps_per_frame", "integer"});
  ExpectRejected("air_density_kg_m3: .nan", {"air_density_kg_m3", "finite"});
  ExpectRejected("quick_step: yes", {"quick_step", "true or false"});
  ExpectRejected("iterative_island_rows: -1", {"iterative_island_rows", ">= 0"});
  ExpectRejected("sleep_safety_factor: 1.2", {"sleep_safety_factor", "[0, 1]"});
  ExpectRejected("sleep_support_margin_m: 0.5", {"sleep_support_margin_m", "[0, 0.1]"});
  ExpectRejected("sub_steps: 12", {"sub_steps", "unknown field"});
  ExpectRejected("ground: {finite_deck: true, deck_size_m: [0, 20]}", {"deck_size_m"});
  ExpectRejected("ground: {deck_size_m: [30]}", {"ground.deck_size_m", "2 numbers"});
  ExpectRejected("ground: {deck: 1}", {"ground.deck", "unknown field"});
  ExpectRejected("ground: 5", {"ground", "map"});
  ExpectRejected("ground:", {"ground", "no value"});
  ExpectRejected("erp: 0.2\nerp: 0.3", {"erp", "given twice"});
  ExpectRejected("ground: {finite_deck: true, deck_height_m: 0.5}", {"lower_ground_height_m"});
  ExpectRejected("- erp", {"top level", "map"});
  ExpectRejected("erp: [0.2", {"not valid YAML"});
}

TEST(PhysicsConfig, MissingFileIsAnErrorNamingIt) {
  WorldParams p;
  std::string error;
  EXPECT_FALSE(LoadPhysicsConfig("/nonexistent/physics.yaml", &p, &error));
  EXPECT_NE(error.find("/nonexistent/physics.yaml"), std::string::npos) << error;
}

}  // namespace
