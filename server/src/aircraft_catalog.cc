// Aircraft type catalog loader (see aircraft_catalog.h for the file format).
#include "rw/server/aircraft_catalog.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <vector>

#include "yaml_fields.h"

namespace rw::server {
namespace {

namespace fs = std::filesystem;

constexpr char kExtension[] = ".yaml";

// The sum of the thrust shares must be 1 to this tolerance: the shares are
// written with a few significant digits, and 1e-6 of the gross weight is far
// below anything the wake resolves.
constexpr double kThrustShareTolerance = 1e-6;

// Reads one YAML file into an AircraftType, collecting the first error as
// "<file>: <field>: <what is wrong>".
class TypeParser : public YamlFields {
 public:
  explicit TypeParser(std::string file) : YamlFields(std::move(file)) {}

  bool Parse(const YAML::Node& root, const std::string& expected_name,
             core::AircraftType* out) {
    if (!root.IsMap()) return Fail("", "the top level must be a map of fields");
    if (!CheckKeys(root, "", {"name", "default_gross_weight_n", "hook_offset_m", "rotors", "jets"})) {
      return false;
    }
    core::AircraftType type;
    if (!GetString(root, "name", "", &type.name)) return false;
    if (type.name != expected_name) {
      return Fail("name", "is \"" + type.name + "\" but must equal the file name \"" +
                              expected_name + "\"");
    }
    if (!GetDouble(root, "default_gross_weight_n", "", &type.default_gross_weight_n)) return false;
    if (!(type.default_gross_weight_n > 0.0)) {
      return Fail("default_gross_weight_n",
                  "must be > 0 N (got " + FormatNumber(type.default_gross_weight_n) + ")");
    }
    if (!GetVector(root, "hook_offset_m", "", &type.hook_offset_m)) return false;

    const YAML::Node rotors = root["rotors"];
    const YAML::Node jets = root["jets"];
    if (!rotors && !jets) return Fail("rotors", "missing required field (or give jets)");
    double share_sum = 0.0;
    std::set<std::string> names;
    if (rotors) {
      if (!rotors.IsSequence() || rotors.size() == 0) {
        return Fail("rotors", "must be a non-empty list of rotors");
      }
      for (std::size_t i = 0; i < rotors.size(); ++i) {
        const std::string prefix = "rotors[" + std::to_string(i) + "].";
        core::RotorSpec rotor;
        if (!ParseRotor(rotors[i], prefix, &rotor)) return false;
        if (!names.insert(rotor.name).second) {
          return Fail(prefix + "name", "duplicate rotor name \"" + rotor.name + "\"");
        }
        share_sum += rotor.thrust_share;
        type.rotors.push_back(std::move(rotor));
      }
    }
    if (jets) {
      if (!jets.IsSequence() || jets.size() == 0) {
        return Fail("jets", "must be a non-empty list of jets");
      }
      for (std::size_t i = 0; i < jets.size(); ++i) {
        const std::string prefix = "jets[" + std::to_string(i) + "].";
        core::JetSpec jet;
        if (!ParseJet(jets[i], prefix, &jet)) return false;
        if (!names.insert(jet.name).second) {
          return Fail(prefix + "name", "duplicate rotor or jet name \"" + jet.name + "\"");
        }
        share_sum += jet.thrust_share;
        type.jets.push_back(std::move(jet));
      }
    }
    if (std::abs(share_sum - 1.0) > kThrustShareTolerance) {
      return Fail(type.jets.empty() ? "rotors[*].thrust_share" : "rotors[*].thrust_share + jets[*].thrust_share",
                  "the thrust shares must sum to 1 (got " + FormatNumber(share_sum) + ")");
    }
    *out = std::move(type);
    return true;
  }

 private:
  bool ParseJet(const YAML::Node& node, const std::string& p, core::JetSpec* j) {
    if (!node.IsMap()) return Fail(p.substr(0, p.size() - 1), "must be a map of jet fields");
    if (!CheckKeys(node, p,
                   {"name", "exit_offset_m", "direction", "exit_diameter_m", "thrust_share",
                    "exit_temperature_k"})) {
      return false;
    }
    if (!GetString(node, "name", p, &j->name)) return false;
    if (j->name.empty()) return Fail(p + "name", "must not be empty");
    if (!GetVector(node, "exit_offset_m", p, &j->exit_offset_m)) return false;
    if (!GetVector(node, "direction", p, &j->direction)) return false;
    const double norm = j->direction.norm();
    // Anything shorter than 1e-9 is a typo (all zeros), not a direction.
    if (!(norm > 1e-9)) return Fail(p + "direction", "must be a non-zero vector");
    j->direction /= norm;
    if (!GetDouble(node, "exit_diameter_m", p, &j->exit_diameter_m)) return false;
    if (!GetDouble(node, "thrust_share", p, &j->thrust_share)) return false;
    if (!GetDouble(node, "exit_temperature_k", p, &j->exit_temperature_k)) return false;
    // One set of bounds for the catalog and the site (core::ValidateJetSpec):
    // its message, after "jet '<name>': ", starts with the field name.
    if (core::Status st = core::ValidateJetSpec(*j); !st.ok()) {
      const std::string m = st.message();
      const std::size_t at = m.find("': ");
      return Fail(p.substr(0, p.size() - 1), at == std::string::npos ? m : m.substr(at + 3));
    }
    return true;
  }

  bool ParseRotor(const YAML::Node& node, const std::string& p, core::RotorSpec* r) {
    if (!node.IsMap()) return Fail(p.substr(0, p.size() - 1), "must be a map of rotor fields");
    if (!CheckKeys(node, p,
                   {"name", "hub_offset_m", "shaft_axis", "radius_m", "chord_m", "blade_count",
                    "rotor_speed_rad_s", "rotation_sense", "thrust_share", "root_cutout"})) {
      return false;
    }
    if (!GetString(node, "name", p, &r->name)) return false;
    if (r->name.empty()) return Fail(p + "name", "must not be empty");
    if (!GetVector(node, "hub_offset_m", p, &r->hub_offset_m)) return false;
    if (!GetVector(node, "shaft_axis", p, &r->shaft_axis)) return false;
    const double axis_norm = r->shaft_axis.norm();
    // Anything shorter than 1e-9 is a typo (all zeros), not a direction.
    if (!(axis_norm > 1e-9)) return Fail(p + "shaft_axis", "must be a non-zero vector");
    r->shaft_axis /= axis_norm;
    if (!GetDouble(node, "radius_m", p, &r->radius_m)) return false;
    if (!(r->radius_m > 0.0)) {
      return Fail(p + "radius_m", "must be > 0 m (got " + FormatNumber(r->radius_m) + ")");
    }
    if (!GetDouble(node, "chord_m", p, &r->chord_m)) return false;
    if (!(r->chord_m > 0.0)) {
      return Fail(p + "chord_m", "must be > 0 m (got " + FormatNumber(r->chord_m) + ")");
    }
    if (!GetInt(node, "blade_count", p, &r->blade_count)) return false;
    if (r->blade_count < 1) {
      return Fail(p + "blade_count", "must be >= 1 (got " + std::to_string(r->blade_count) + ")");
    }
    if (!GetDouble(node, "rotor_speed_rad_s", p, &r->rotor_speed_rad_s)) return false;
    if (!(r->rotor_speed_rad_s > 0.0)) {
      return Fail(p + "rotor_speed_rad_s",
                  "must be > 0 rad/s (got " + FormatNumber(r->rotor_speed_rad_s) + ")");
    }
    if (!GetInt(node, "rotation_sense", p, &r->rotation_sense)) return false;
    if (r->rotation_sense != 1 && r->rotation_sense != -1) {
      return Fail(p + "rotation_sense",
                  "must be 1 (counter-clockwise about shaft_axis) or -1 (got " +
                      std::to_string(r->rotation_sense) + ")");
    }
    if (!GetDouble(node, "thrust_share", p, &r->thrust_share)) return false;
    if (!(r->thrust_share >= 0.0 && r->thrust_share <= 1.0)) {
      return Fail(p + "thrust_share", "must be in [0, 1] (got " + FormatNumber(r->thrust_share) + ")");
    }
    if (!GetDouble(node, "root_cutout", p, &r->root_cutout)) return false;
    if (!(r->root_cutout >= 0.0 && r->root_cutout < 1.0)) {
      return Fail(p + "root_cutout",
                  "must be a fraction of R in [0, 1) (got " + FormatNumber(r->root_cutout) + ")");
    }
    return true;
  }
};

// A name is a plain file stem: no path separators, no leading dot.
bool IsPlainName(const std::string& name) {
  if (name.empty() || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '-' || c == '_' || c == '.';
  });
}

// Lists the <name>.yaml files of dir, sorted by name; false if dir is unreadable.
bool ListTypeFiles(const std::string& dir, std::vector<fs::path>* files, std::string* error) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *error = dir + ": aircraft catalog directory does not exist or is not a directory";
    return false;
  }
  files->clear();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& path = it->path();
    if (path.extension() == kExtension && IsPlainName(path.stem().string()) &&
        it->is_regular_file(ec)) {
      files->push_back(path);
    }
  }
  if (ec) {
    *error = dir + ": cannot read the aircraft catalog directory: " + ec.message();
    return false;
  }
  std::sort(files->begin(), files->end());
  return true;
}

bool LoadFile(const fs::path& path, core::AircraftType* out, std::string* error) {
  const std::string file = path.string();
  YAML::Node root;
  if (!LoadYamlFile(file, &root, error)) return false;
  TypeParser parser(file);
  try {
    if (parser.Parse(root, path.stem().string(), out)) return true;
    *error = parser.error();
  } catch (const std::exception& e) {
    // yaml-cpp throws on some malformed structures; report, never crash.
    *error = file + ": malformed aircraft type: " + e.what();
  }
  return false;
}

}  // namespace

bool LoadAircraftCatalog(const std::string& dir,
                         std::map<std::string, core::AircraftType>* out, std::string* error) {
  std::vector<fs::path> files;
  if (!ListTypeFiles(dir, &files, error)) return false;
  if (files.empty()) {
    *error = dir + ": the aircraft catalog directory has no <name>.yaml files";
    return false;
  }
  out->clear();
  for (const fs::path& f : files) {
    core::AircraftType type;
    if (!LoadFile(f, &type, error)) return false;
    const std::string name = type.name;
    (*out)[name] = std::move(type);
  }
  return true;
}

bool LoadAircraftType(const std::string& dir, const std::string& name, core::AircraftType* out,
                      std::string* error) {
  std::vector<fs::path> files;
  if (!ListTypeFiles(dir, &files, error)) return false;
  for (const fs::path& f : files) {
    if (f.stem().string() == name) return LoadFile(f, out, error);
  }
  std::string known;
  for (const fs::path& f : files) known += (known.empty() ? "" : ", ") + f.stem().string();
  *error = "unknown aircraft type \"" + name + "\" in " + dir +
           " (known types: " + (known.empty() ? "none" : known) + ")";
  return false;
}

std::string DefaultAircraftDir() {
  const char* env = std::getenv("RW_CONFIG_DIR");
  if (env != nullptr && env[0] != '\0') return std::string(env) + "/aircraft";
#ifdef RW_SOURCE_CONFIG_DIR
  const std::string source_dir = std::string(RW_SOURCE_CONFIG_DIR) + "/aircraft";
  std::error_code ec;
  if (fs::is_directory(source_dir, ec)) return source_dir;
#endif
  return "/etc/rotorwashd/aircraft";
}

}  // namespace rw::server
