// Object file and coefficient table loaders (see object_config.h for the formats).
#include "rw/server/object_config.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <sstream>

#include "yaml_fields.h"

namespace rw::server {
namespace {

using physics::AeroSpec;
using physics::ObjectSpec;
using physics::ShapeKind;

bool ReadFile(const std::string& path, std::string* text, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open file";
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  *text = s.str();
  return true;
}

// Returns how messages name object `index` of source:
// "<source>:<line>: object <index> ('<id>')".
std::string ObjectContext(const std::string& source, const YAML::Node& node, size_t index,
                          const std::string& id) {
  std::ostringstream s;
  s << source;
  if (node.Mark().line >= 0) s << ":" << node.Mark().line + 1;
  s << ": object " << index;
  if (!id.empty()) s << " ('" << id << "')";
  return s.str();
}

// Reads the fields of one object map; its messages start with ObjectContext.
class ObjectParser : public YamlFields {
 public:
  ObjectParser(std::string context, std::string base_dir)
      : YamlFields(std::move(context)), base_dir_(std::move(base_dir)) {}

  bool Parse(const YAML::Node& n, ObjectSpec* spec) {
    if (!CheckKeys(n, "",
                   {"object_id", "shape", "dimensions", "mass_kg", "friction", "restitution",
                    "aero", "initial_position", "initial_orientation", "cable_segments",
                    "attached_to"})) {
      return false;
    }
    constexpr Presence kOpt = Presence::kOptional;
    std::string shape;
    if (!GetString(n, "object_id", "", &spec->object_id) || !GetString(n, "shape", "", &shape)) {
      return false;
    }
    const auto kind = physics::ParseShapeName(shape);
    if (!kind) {
      return Fail("shape", "must be BOX, CYLINDER, SPHERE, CAPSULE or CABLE (got '" + shape + "')");
    }
    spec->shape = *kind;
    double a[4];
    if (!GetNumbers(n, "dimensions", "", 3, a)) return false;
    spec->dimensions = Eigen::Vector3d(a[0], a[1], a[2]);
    if (!GetDouble(n, "mass_kg", "", &spec->mass_kg) ||
        !GetDouble(n, "friction", "", &spec->friction, kOpt) ||
        !GetDouble(n, "restitution", "", &spec->restitution, kOpt) ||
        !GetString(n, "attached_to", "", &spec->attached_to, kOpt) ||
        !GetInt(n, "cable_segments", "", &spec->cable_segments, kOpt)) {
      return false;
    }
    if (!CheckSection(n, "aero")) return false;
    if (Has(n, "aero") && !ParseAero(n["aero"], &spec->aero)) return false;
    const bool hangs = spec->shape == ShapeKind::kCable && !spec->attached_to.empty();
    if (!hangs && !n["initial_position"].IsDefined()) {
      return Fail("initial_position",
                  "missing required field (only a CABLE with attached_to may leave it out)");
    }
    if (!GetVector(n, "initial_position", "", &spec->initial_position, kOpt)) return false;
    if (n["initial_orientation"].IsDefined()) {
      if (!GetNumbers(n, "initial_orientation", "", 4, a)) return false;
      spec->initial_orientation = Eigen::Quaterniond(a[0], a[1], a[2], a[3]);
    }
    if (const core::Status why = physics::ValidateObjectSpec(*spec); !why.ok()) {
      return Fail("", "is invalid: " + why.message());
    }
    return true;
  }

 private:
  bool ParseAero(const YAML::Node& n, AeroSpec* aero) {
    if (!n.IsMap()) return Fail("aero", "must be a map of fields");
    const std::string pre = "aero.";
    if (!CheckKeys(n, pre, {"k1", "k2", "cd0", "reference_area_m2", "cp_separated", "table"})) {
      return false;
    }
    constexpr Presence kOpt = Presence::kOptional;
    std::string path;
    if (!GetDouble(n, "k1", pre, &aero->k1, kOpt) || !GetDouble(n, "k2", pre, &aero->k2, kOpt) ||
        !GetDouble(n, "cd0", pre, &aero->cd0, kOpt) ||
        !GetDouble(n, "reference_area_m2", pre, &aero->reference_area_m2, kOpt) ||
        !GetDouble(n, "cp_separated", pre, &aero->cp_separated, kOpt) ||
        !GetString(n, "table", pre, &path, kOpt)) {
      return false;
    }
    if (!Has(n, "table")) return true;
    std::filesystem::path p(path);
    if (p.is_relative() && !base_dir_.empty()) p = std::filesystem::path(base_dir_) / p;
    auto table = std::make_shared<core::AeroTable>();
    std::string why;
    if (!LoadAeroTableFile(p.string(), table.get(), &why)) {
      return Fail("aero.table", "could not be loaded: " + why);
    }
    aero->table = std::move(table);
    return true;
  }

  std::string base_dir_;  // Resolves relative table paths.
};

// Reads the object list at root into *specs (appended on success only).
bool ReadObjects(const YAML::Node& file, const std::string& source, const std::string& base_dir,
                 std::vector<ObjectSpec>* specs, std::string* error) {
  const YAML::Node root = (file.IsMap() && file["objects"]) ? file["objects"] : file;
  if (!root.IsSequence()) {
    *error = source + ": must be a sequence of objects (or a map with key 'objects')";
    return false;
  }
  std::vector<ObjectSpec> out;
  std::set<std::string> ids;
  try {
    for (size_t i = 0; i < root.size(); ++i) {
      const YAML::Node n = root[i];
      if (!n.IsMap()) {
        *error = ObjectContext(source, n, i, "") + ": must be a map of ObjectSpec fields";
        return false;
      }
      // The id first, so that every later message names the object.
      YamlFields id_reader(ObjectContext(source, n, i, ""));
      std::string id;
      if (!id_reader.GetString(n, "object_id", "", &id)) {
        *error = id_reader.error();
        return false;
      }
      ObjectParser parser(ObjectContext(source, n, i, id), base_dir);
      ObjectSpec spec;
      if (!parser.Parse(n, &spec)) {
        *error = parser.error();
        return false;
      }
      if (!ids.insert(spec.object_id).second) {
        parser.Fail("object_id", "is used by an earlier object");
        *error = parser.error();
        return false;
      }
      out.push_back(std::move(spec));
    }
  } catch (const std::exception& e) {
    *error = source + ": malformed object file: " + e.what();
    return false;
  }
  specs->insert(specs->end(), out.begin(), out.end());
  return true;
}

}  // namespace

bool ParseObjectConfig(const std::string& text, const std::string& source,
                       const std::string& base_dir, std::vector<ObjectSpec>* specs,
                       std::string* error) {
  YAML::Node root;
  return ParseYamlText(text, source, &root, error) &&
         ReadObjects(root, source, base_dir, specs, error);
}

bool LoadObjectConfig(const std::string& path, std::vector<ObjectSpec>* specs,
                      std::string* error) {
  YAML::Node root;
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return LoadYamlFile(path, &root, error) && ReadObjects(root, path, dir, specs, error);
}

bool ParseAeroTable(const std::string& text, const std::string& source, core::AeroTable* table,
                    std::string* error) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool header = false;
  std::map<std::pair<double, double>, std::array<double, 3>> nodes;
  std::set<double> alphas, betas;
  auto fail = [&](const std::string& what) {
    *error = source + ":" + std::to_string(line_no) + ": " + what;
    return false;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) {
      const size_t a = cell.find_first_not_of(" \t");
      const size_t b = cell.find_last_not_of(" \t");
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    if (!header) {
      if (cells != std::vector<std::string>{"alpha_deg", "beta_deg", "cl", "cd", "cm"}) {
        return fail("the header must be 'alpha_deg,beta_deg,cl,cd,cm'");
      }
      header = true;
      continue;
    }
    if (cells.size() != 5) return fail("expected 5 comma-separated numbers");
    double v[5];
    for (int i = 0; i < 5; ++i) {
      size_t used = 0;
      try {
        v[i] = std::stod(cells[i], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cells[i].size() || !std::isfinite(v[i])) {
        return fail("column " + std::to_string(i + 1) + " is not a finite number ('" + cells[i] + "')");
      }
    }
    if (v[0] < -180.0 || v[0] > 180.0) return fail("alpha_deg must be in -180..180");
    if (v[1] < -90.0 || v[1] > 90.0) return fail("beta_deg must be in -90..90");
    if (!nodes.emplace(std::make_pair(v[0], v[1]), std::array<double, 3>{v[2], v[3], v[4]}).second) {
      return fail("duplicate grid node (alpha_deg, beta_deg)");
    }
    alphas.insert(v[0]);
    betas.insert(v[1]);
  }
  if (!header) {
    line_no = 0;
    return fail("empty table (no header 'alpha_deg,beta_deg,cl,cd,cm')");
  }
  core::AeroTable t;
  for (double a : alphas) t.alpha_rad.push_back(a * kDeg);
  for (double b : betas) t.beta_rad.push_back(b * kDeg);
  for (double a : alphas) {
    for (double b : betas) {
      auto it = nodes.find({a, b});
      if (it == nodes.end()) {
        std::ostringstream s;
        s << source << ": incomplete grid: no row for alpha_deg " << a << ", beta_deg " << b;
        *error = s.str();
        return false;
      }
      t.cl.push_back(it->second[0]);
      t.cd.push_back(it->second[1]);
      t.cm.push_back(it->second[2]);
    }
  }
  if (const core::Status why = core::ValidateAeroTable(t); !why.ok()) {
    *error = source + ": " + why.message();
    return false;
  }
  *table = std::move(t);
  return true;
}

bool LoadAeroTableFile(const std::string& path, core::AeroTable* table, std::string* error) {
  std::string text;
  if (!ReadFile(path, &text, error)) return false;
  return ParseAeroTable(text, path, table, error);
}

}  // namespace rw::server
