// Physics config loader (see physics_config.h for the file format).
#include "rw/server/physics_config.h"

#include <yaml-cpp/yaml.h>

#include <variant>
#include <vector>

#include "yaml_fields.h"

namespace rw::server {
namespace {

using physics::GroundParams;
using physics::WorldParams;

// One key of the file: its name and the field it sets. One table per map is
// the single place a new parameter is added (STYLE.md: declarative config).
template <typename Params>
struct Key {
  const char* name;
  std::variant<double Params::*, int Params::*, bool Params::*, Eigen::Vector2d Params::*> field;
};

const std::vector<Key<WorldParams>>& WorldKeys() {
  static const std::vector<Key<WorldParams>> keys = {
      {"gravity_m_s2", &WorldParams::gravity_m_s2},
      {"air_density_kg_m3", &WorldParams::air_density_kg_m3},
      {"substeps_per_frame", &WorldParams::substeps_per_frame},
      {"quick_step", &WorldParams::quick_step},
      {"quick_step_iterations", &WorldParams::quick_step_iterations},
      {"erp", &WorldParams::erp},
      {"cfm", &WorldParams::cfm},
      {"contact_erp", &WorldParams::contact_erp},
      {"contact_cfm", &WorldParams::contact_cfm},
      {"contact_surface_layer_m", &WorldParams::contact_surface_layer_m},
      {"contact_max_correcting_vel_m_s", &WorldParams::contact_max_correcting_vel_m_s},
      {"bounce_velocity_m_s", &WorldParams::bounce_velocity_m_s},
      {"max_contacts_per_pair", &WorldParams::max_contacts_per_pair},
      {"cable_link_contacts", &WorldParams::cable_link_contacts},
      {"iterative_island_rows", &WorldParams::iterative_island_rows},
      {"flow_every_substep", &WorldParams::flow_every_substep},
      {"ground_shield_gap_m", &WorldParams::ground_shield_gap_m},
      {"pressure_gradient_force", &WorldParams::pressure_gradient_force},
      {"added_mass_coefficient", &WorldParams::added_mass_coefficient},
      {"rest_speed_m_s", &WorldParams::rest_speed_m_s},
      {"rest_angular_speed_rad_s", &WorldParams::rest_angular_speed_rad_s},
      {"rest_time_s", &WorldParams::rest_time_s},
      {"sleep_load_fraction", &WorldParams::sleep_load_fraction},
      {"sleep_safety_factor", &WorldParams::sleep_safety_factor},
      {"sleep_support_margin_m", &WorldParams::sleep_support_margin_m},
      {"max_speed_m_s", &WorldParams::max_speed_m_s},
      {"max_angular_speed_rad_s", &WorldParams::max_angular_speed_rad_s},
      {"max_consecutive_resets", &WorldParams::max_consecutive_resets},
  };
  return keys;
}

const std::vector<Key<GroundParams>>& GroundKeys() {
  static const std::vector<Key<GroundParams>> keys = {
      {"deck_height_m", &GroundParams::deck_height_m},
      {"finite_deck", &GroundParams::finite_deck},
      {"deck_center_m", &GroundParams::deck_center_m},
      {"deck_size_m", &GroundParams::deck_size_m},
      {"deck_thickness_m", &GroundParams::deck_thickness_m},
      {"lower_ground", &GroundParams::lower_ground},
      {"lower_ground_height_m", &GroundParams::lower_ground_height_m},
  };
  return keys;
}

class PhysicsParser : public YamlFields {
 public:
  explicit PhysicsParser(std::string source) : YamlFields(std::move(source)) {}

  bool Parse(const YAML::Node& root, WorldParams* out) {
    WorldParams p = *out;
    if (root.IsDefined() && !root.IsNull()) {
      if (!root.IsMap()) return Fail("", "the top level must be a map of parameters");
      if (!ReadMap(root, "", WorldKeys(), {"ground"}, &p)) return false;
      if (!CheckSection(root, "ground")) return false;
      if (Has(root, "ground")) {
        const YAML::Node g = root["ground"];
        if (!g.IsMap()) return Fail("ground", "must be a map of parameters");
        if (!ReadMap(g, "ground.", GroundKeys(), {}, &p.ground)) return false;
      }
    }
    if (const core::Status s = physics::ValidateWorldParams(p); !s.ok()) return Fail("", s.message());
    *out = p;
    return true;
  }

 private:
  template <typename Params>
  bool ReadMap(const YAML::Node& map, const std::string& prefix,
               const std::vector<Key<Params>>& keys, std::vector<std::string> sections,
               Params* p) {
    std::vector<std::string> allowed = std::move(sections);
    for (const Key<Params>& k : keys) allowed.emplace_back(k.name);
    if (!CheckKeys(map, prefix, allowed)) return false;
    constexpr Presence kOpt = Presence::kOptional;
    for (const Key<Params>& k : keys) {
      const bool ok = std::visit(
          [&](auto member) {
            auto& field = p->*member;
            using T = std::decay_t<decltype(field)>;
            if constexpr (std::is_same_v<T, double>) {
              return GetDouble(map, k.name, prefix, &field, kOpt);
            } else if constexpr (std::is_same_v<T, int>) {
              return GetInt(map, k.name, prefix, &field, kOpt);
            } else if constexpr (std::is_same_v<T, bool>) {
              return GetBool(map, k.name, prefix, &field, kOpt);
            } else {
              return GetNumbers(map, k.name, prefix, 2, field.data(), kOpt);
            }
          },
          k.field);
      if (!ok) return false;
    }
    return true;
  }
};

}  // namespace

bool ParsePhysicsConfig(const std::string& text, const std::string& source, WorldParams* out,
                        std::string* error) {
  return ParseYamlConfig<PhysicsParser>(text, source, "physics config", out, error);
}

bool LoadPhysicsConfig(const std::string& path, WorldParams* out, std::string* error) {
  return LoadYamlConfig<PhysicsParser>(path, "physics config", out, error);
}

std::string DefaultPhysicsConfigPath() { return DefaultConfigPath("physics.yaml"); }

}  // namespace rw::server
