// Hazard config loader (see hazard_config.h for the file format).
#include "rw/server/hazard_config.h"

#include <yaml-cpp/yaml.h>

#include <vector>

#include "yaml_fields.h"

namespace rw::server {
namespace {

class HazardParser : public YamlFields {
 public:
  explicit HazardParser(std::string source) : YamlFields(std::move(source)) {}

  bool Parse(const YAML::Node& root, HazardConfig* out) {
    HazardConfig c;
    // An empty file is a valid config: every default.
    if (root.IsNull() || !root.IsDefined()) {
      *out = std::move(c);
      return true;
    }
    if (!root.IsMap()) return Fail("", "the top level must be a map of sections");
    if (!CheckKeys(root, "", {"person", "thresholds_n", "grid"})) return false;
    if (!CheckSection(root, "person") || !CheckSection(root, "grid")) return false;
    if (Has(root, "person") && !ParsePerson(root["person"], &c.person)) return false;
    if (!GetNumbers(root, "thresholds_n", "", 3, c.thresholds.force_n.data(),
                    Presence::kOptional)) {
      return false;
    }
    if (Has(root, "grid") && !ParseGrid(root["grid"], &c.grid)) return false;
    // The core validators know the physical bounds; their messages name the
    // key ("person.height_m must be positive ...").
    if (const core::Status s = core::ValidatePersonModel(c.person); !s.ok()) {
      return Fail("", s.message());
    }
    if (const core::Status s = core::ValidateHazardThresholds(c.thresholds); !s.ok()) {
      return Fail("", s.message());
    }
    if (const core::Status s = core::ValidateHazardGridSpec(c.grid); !s.ok()) {
      return Fail("", s.message());
    }
    *out = std::move(c);
    return true;
  }

 private:
  bool ParsePerson(const YAML::Node& node, core::PersonModel* p) {
    if (!node.IsMap()) return Fail("person", "must be a map of fields");
    const std::string pre = "person.";
    if (!CheckKeys(node, pre,
                   {"height_m", "mass_kg", "drag_coefficient", "stance_half_width_m", "stations",
                    "width_profile"})) {
      return false;
    }
    constexpr Presence kOpt = Presence::kOptional;
    if (!GetDouble(node, "height_m", pre, &p->height_m, kOpt) ||
        !GetDouble(node, "mass_kg", pre, &p->mass_kg, kOpt) ||
        !GetDouble(node, "drag_coefficient", pre, &p->drag_coefficient, kOpt) ||
        !GetDouble(node, "stance_half_width_m", pre, &p->stance_half_width_m, kOpt) ||
        !GetInt(node, "stations", pre, &p->station_count, kOpt)) {
      return false;
    }
    if (!CheckSection(node, "width_profile", pre)) return false;
    if (!Has(node, "width_profile")) return true;
    const YAML::Node bands = node["width_profile"];
    if (!bands.IsSequence() || bands.size() == 0) {
      return Fail(pre + "width_profile", "must be a non-empty list of {top_m, width_m} bands");
    }
    std::vector<core::WidthBand> profile;
    for (std::size_t i = 0; i < bands.size(); ++i) {
      const std::string bp = pre + "width_profile[" + std::to_string(i) + "].";
      const YAML::Node b = bands[i];
      if (!b.IsMap()) return Fail(bp.substr(0, bp.size() - 1), "must be a map {top_m, width_m}");
      if (!CheckKeys(b, bp, {"top_m", "width_m"})) return false;
      core::WidthBand band;
      if (!GetDouble(b, "top_m", bp, &band.top_m) || !GetDouble(b, "width_m", bp, &band.width_m)) {
        return false;
      }
      profile.push_back(band);
    }
    p->width_profile = std::move(profile);
    return true;
  }

  bool ParseGrid(const YAML::Node& node, core::HazardGridSpec* g) {
    if (!node.IsMap()) return Fail("grid", "must be a map of fields");
    const std::string pre = "grid.";
    if (!CheckKeys(node, pre, {"centre_m", "extent_x_m", "extent_y_m", "cell_size_m"})) {
      return false;
    }
    constexpr Presence kOpt = Presence::kOptional;
    return GetNumbers(node, "centre_m", pre, 2, g->centre_m.data(), kOpt) &&
           GetDouble(node, "extent_x_m", pre, &g->extent_x_m, kOpt) &&
           GetDouble(node, "extent_y_m", pre, &g->extent_y_m, kOpt) &&
           GetDouble(node, "cell_size_m", pre, &g->cell_size_m, kOpt);
  }
};

}  // namespace

bool ParseHazardConfig(const std::string& text, const std::string& source, HazardConfig* out,
                       std::string* error) {
  return ParseYamlConfig<HazardParser>(text, source, "hazard config", out, error);
}

bool LoadHazardConfig(const std::string& path, HazardConfig* out, std::string* error) {
  return LoadYamlConfig<HazardParser>(path, "hazard config", out, error);
}

std::string DefaultHazardConfigPath() { return DefaultConfigPath("hazard.yaml"); }

}  // namespace rw::server
