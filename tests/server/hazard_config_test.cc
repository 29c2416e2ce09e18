// Tests of the hazard config loader against the shipped config/hazard.yaml and
// against malformed texts: every key of the shipped file is read (a copy with
// every value changed lands value by value), every key optional with the core
// structs' defaults, every bad value a message naming the key.
#include "rw/server/hazard_config.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <set>
#include <string>

namespace {

using rw::server::HazardConfig;
using rw::server::LoadHazardConfig;
using rw::server::ParseHazardConfig;

const std::string kShipped = std::string(RW_SOURCE_DIR) + "/config/hazard.yaml";

// Parses text and expects a failure whose message contains every needle.
void ExpectRejected(const std::string& text, std::initializer_list<const char*> needles) {
  HazardConfig c;
  c.thresholds.force_n = {1.0, 2.0, 3.0};  // A marker: a failed parse leaves *out unchanged.
  std::string error;
  EXPECT_FALSE(ParseHazardConfig(text, "test.yaml", &c, &error)) << text;
  for (const char* n : needles) EXPECT_NE(error.find(n), std::string::npos) << error;
  EXPECT_EQ(error.rfind("test.yaml", 0), 0u) << error;  // Names the source first.
  EXPECT_EQ(c.thresholds.force_n[0], 1.0);
}

TEST(HazardConfig, ShippedFileLoadsAndEqualsTheStructDefaults) {
  // config/hazard.yaml documents itself as the defaults of the core structs:
  // if either changes without the other, this fails.
  HazardConfig c;
  std::string error;
  ASSERT_TRUE(LoadHazardConfig(kShipped, &c, &error)) << error;
  const HazardConfig d;
  EXPECT_EQ(c.person.height_m, d.person.height_m);
  EXPECT_EQ(c.person.mass_kg, d.person.mass_kg);
  EXPECT_EQ(c.person.drag_coefficient, d.person.drag_coefficient);
  EXPECT_EQ(c.person.stance_half_width_m, d.person.stance_half_width_m);
  EXPECT_EQ(c.person.station_count, d.person.station_count);
  ASSERT_EQ(c.person.width_profile.size(), d.person.width_profile.size());
  for (size_t i = 0; i < d.person.width_profile.size(); ++i) {
    EXPECT_EQ(c.person.width_profile[i].top_m, d.person.width_profile[i].top_m);
    EXPECT_EQ(c.person.width_profile[i].width_m, d.person.width_profile[i].width_m);
  }
  EXPECT_EQ(c.thresholds.force_n, d.thresholds.force_n);
  EXPECT_EQ(c.grid.centre_m, d.grid.centre_m);
  EXPECT_EQ(c.grid.extent_x_m, d.grid.extent_x_m);
  EXPECT_EQ(c.grid.extent_y_m, d.grid.extent_y_m);
  EXPECT_EQ(c.grid.cell_size_m, d.grid.cell_size_m);
  // And it builds the default grid: 60 x 60 cells of 6 stations.
  const auto grid = rw::core::HazardGridModel::Create(c.grid, c.person, c.thresholds);
  ASSERT_TRUE(grid.ok()) << grid.message();
  EXPECT_EQ(grid->point_count(), 60 * 60 * 6);
}

// Appends the dotted path of every leaf of node below prefix: a map is
// descended into, a scalar or a sequence (a list value such as
// thresholds_n or width_profile) is one leaf.
void CollectLeafKeys(const YAML::Node& node, const std::string& prefix,
                     std::set<std::string>* keys) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      CollectLeafKeys(kv.second, key + ".", keys);
    } else {
      keys->insert(key);
    }
  }
}

TEST(HazardConfig, EveryKeyOfTheShippedFileIsRead) {
  // The parser starts from the struct defaults and the shipped file holds
  // the defaults, so loading it cannot tell a key that is read from one that
  // is dropped. Take the shipped file, give every one of its keys a value
  // that differs from the default, and see each value land: a loader that
  // drops or misroutes a key fails here. The list of keys is the file's
  // own, so a key added to the file without a line here fails too.
  YAML::Node root = YAML::LoadFile(kShipped);
  std::set<std::string> keys;
  CollectLeafKeys(root, "", &keys);
  const std::set<std::string> changed = {
      "person.height_m", "person.mass_kg", "person.drag_coefficient",
      "person.stance_half_width_m", "person.stations", "person.width_profile", "thresholds_n",
      "grid.centre_m", "grid.extent_x_m", "grid.extent_y_m", "grid.cell_size_m"};
  EXPECT_EQ(keys, changed);
  root["person"]["height_m"] = 1.9;
  root["person"]["mass_kg"] = 91.0;
  root["person"]["drag_coefficient"] = 1.25;
  root["person"]["stance_half_width_m"] = 0.2;
  root["person"]["stations"] = 12;
  root["person"]["width_profile"] = YAML::Load(
      "[{top_m: 0.8, width_m: 0.28}, {top_m: 1.5, width_m: 0.46}, {top_m: 1.9, width_m: 0.2}]");
  root["thresholds_n"] = YAML::Load("[50.0, 110.0, 220.0]");
  root["grid"]["centre_m"] = YAML::Load("[10.0, -5.0]");
  root["grid"]["extent_x_m"] = 40.0;
  root["grid"]["extent_y_m"] = 30.0;
  root["grid"]["cell_size_m"] = 0.5;
  HazardConfig c;
  std::string error;
  ASSERT_TRUE(ParseHazardConfig(YAML::Dump(root), "changed.yaml", &c, &error)) << error;
  const HazardConfig d;
  // Each value as written, and none of them the default (so none of these
  // passes by the default showing through).
  EXPECT_EQ(c.person.height_m, 1.9);
  EXPECT_EQ(c.person.mass_kg, 91.0);
  EXPECT_EQ(c.person.drag_coefficient, 1.25);
  EXPECT_EQ(c.person.stance_half_width_m, 0.2);
  EXPECT_EQ(c.person.station_count, 12);
  ASSERT_EQ(c.person.width_profile.size(), 3u);
  const double tops[] = {0.8, 1.5, 1.9}, widths[] = {0.28, 0.46, 0.2};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(c.person.width_profile[i].top_m, tops[i]) << i;
    EXPECT_EQ(c.person.width_profile[i].width_m, widths[i]) << i;
    EXPECT_NE(c.person.width_profile[i].top_m, d.person.width_profile[i].top_m) << i;
    EXPECT_NE(c.person.width_profile[i].width_m, d.person.width_profile[i].width_m) << i;
  }
  EXPECT_EQ(c.thresholds.force_n, (std::array<double, 3>{50.0, 110.0, 220.0}));
  EXPECT_EQ(c.grid.centre_m, Eigen::Vector2d(10.0, -5.0));
  EXPECT_EQ(c.grid.extent_x_m, 40.0);
  EXPECT_EQ(c.grid.extent_y_m, 30.0);
  EXPECT_EQ(c.grid.cell_size_m, 0.5);
  EXPECT_NE(c.person.height_m, d.person.height_m);
  EXPECT_NE(c.person.mass_kg, d.person.mass_kg);
  EXPECT_NE(c.person.drag_coefficient, d.person.drag_coefficient);
  EXPECT_NE(c.person.stance_half_width_m, d.person.stance_half_width_m);
  EXPECT_NE(c.person.station_count, d.person.station_count);
  for (int i = 0; i < 3; ++i) EXPECT_NE(c.thresholds.force_n[i], d.thresholds.force_n[i]) << i;
  EXPECT_NE(c.grid.centre_m.x(), d.grid.centre_m.x());
  EXPECT_NE(c.grid.centre_m.y(), d.grid.centre_m.y());
  EXPECT_NE(c.grid.extent_x_m, d.grid.extent_x_m);
  EXPECT_NE(c.grid.extent_y_m, d.grid.extent_y_m);
  EXPECT_NE(c.grid.cell_size_m, d.grid.cell_size_m);
}

TEST(HazardConfig, OmittedKeysKeepDefaultsAndGivenOnesApply) {
  HazardConfig c;
  std::string error;
  ASSERT_TRUE(ParseHazardConfig("", "empty.yaml", &c, &error)) << error;
  EXPECT_EQ(c.thresholds.force_n, HazardConfig{}.thresholds.force_n);
  ASSERT_TRUE(ParseHazardConfig(R"(
person:
  mass_kg: 90
  stations: 12
  height_m: 1.7
  width_profile:
    - {top_m: 0.8, width_m: 0.3}
    - {top_m: 1.7, width_m: 0.45}
thresholds_n: [50, 100, 200]
grid:
  centre_m: [10, -5]
  extent_x_m: 40
  cell_size_m: 0.5
)", "custom.yaml", &c, &error)) << error;
  EXPECT_EQ(c.person.mass_kg, 90.0);
  EXPECT_EQ(c.person.station_count, 12);
  EXPECT_EQ(c.person.height_m, 1.7);
  EXPECT_EQ(c.person.drag_coefficient, 1.1);  // Omitted: default.
  ASSERT_EQ(c.person.width_profile.size(), 2u);
  EXPECT_EQ(c.person.width_profile[1].width_m, 0.45);
  EXPECT_EQ(c.thresholds.force_n[2], 200.0);
  EXPECT_EQ(c.grid.centre_m.x(), 10.0);
  EXPECT_EQ(c.grid.centre_m.y(), -5.0);
  EXPECT_EQ(c.grid.extent_x_m, 40.0);
  EXPECT_EQ(c.grid.extent_y_m, 60.0);  // Omitted: default.
  EXPECT_EQ(c.grid.cell_size_m, 0.5);
}

TEST(HazardConfig, BadValuesAreRejectedNamingTheKey) {
  ExpectRejected("person: {mass_kg: -77}", {"person.mass_kg", "positive"});
  ExpectRejected("person: {mass_kg: .nan}", {"person.mass_kg", "finite"});
  ExpectRejected("person: {height_m: abc}", {"person.height_m", "number"});
  ExpectRejected("person: {stations: 0}", {"person.stations"});
  ExpectRejected("person: {stations: 2.5}", {"person.stations", "integer"});
  ExpectRejected("person: {heigth_m: 1.8}", {"person.heigth_m", "unknown field"});
  ExpectRejected("person: {height_m: 2.0}", {"width_profile", "height_m"});  // Profile ends at 1.8.
  ExpectRejected("person: {width_profile: []}", {"person.width_profile", "non-empty"});
  ExpectRejected("person: {width_profile: [{top_m: 1.8}]}", {"width_profile[0].width_m", "missing"});
  ExpectRejected("person: {drag_coefficient: }", {"person.drag_coefficient", "no value"});
  ExpectRejected("person: 3", {"person", "map"});
  ExpectRejected("thresholds_n: [67, 133]", {"thresholds_n", "3 numbers"});
  ExpectRejected("thresholds_n: [133, 67, 267]", {"thresholds_n", "increasing"});
  ExpectRejected("thresholds_n: [0, 67, 267]", {"thresholds_n[0]", "positive"});
  ExpectRejected("grid: {cell_size_m: 0.7}", {"extent_x_m", "whole number"});
  ExpectRejected("grid: {cell_size_m: 0.01}", {"more than the limit"});
  // A ratio beyond any integer: rejected before the cast, not wrapped to 0 cells.
  ExpectRejected("grid: {cell_size_m: 1.0e-300}", {"extent_x_m", "more than the limit"});
  ExpectRejected("person: {mass_kg: 70, mass_kg: 80}", {"person.mass_kg", "given twice"});
  ExpectRejected("person:", {"person", "no value"});
  ExpectRejected("grid:\nthresholds_n: [67, 133, 267]", {"grid", "no value"});
  ExpectRejected("grid: {centre_m: [1, 2, 3]}", {"grid.centre_m", "2 numbers"});
  ExpectRejected("grid: {extent_x_m: -60}", {"extent_x_m", "positive"});
  ExpectRejected("thresholds: [1, 2, 3]", {"thresholds", "unknown field"});
  ExpectRejected("[1, 2]", {"top level", "map"});
  ExpectRejected("person: {mass_kg: 1\n  bad", {"not valid YAML"});
}

TEST(HazardConfig, MissingFileIsAnErrorNamingIt) {
  HazardConfig c;
  std::string error;
  EXPECT_FALSE(LoadHazardConfig("/nonexistent/hazard.yaml", &c, &error));
  EXPECT_NE(error.find("/nonexistent/hazard.yaml"), std::string::npos) << error;
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

}  // namespace
