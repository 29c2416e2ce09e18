// YAML field reader shared by the server's config loaders (see yaml_fields.h).
#include "yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

namespace rw::server {

std::string DefaultConfigPath(const std::string& name) {
  const char* env = std::getenv("RW_CONFIG_DIR");
  if (env != nullptr && env[0] != '\0') return std::string(env) + "/" + name;
#ifdef RW_SOURCE_CONFIG_DIR
  const std::string source_path = std::string(RW_SOURCE_CONFIG_DIR) + "/" + name;
  std::error_code ec;
  if (std::filesystem::is_regular_file(source_path, ec)) return source_path;
#endif
  return "/etc/rotorwashd/" + name;
}

bool LoadYamlFile(const std::string& path, YAML::Node* root, std::string* error) {
  try {
    *root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    *error = path + ": cannot open the file";
    return false;
  } catch (const YAML::ParserException& e) {
    *error = path + ":" + std::to_string(e.mark.line + 1) + ":" +
             std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg;
    return false;
  } catch (const std::exception& e) {
    *error = path + ": cannot read the file: " + e.what();
    return false;
  }
  return true;
}

bool ParseYamlText(const std::string& text, const std::string& source, YAML::Node* root,
                   std::string* error) {
  try {
    *root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    *error = source + ":" + std::to_string(e.mark.line + 1) + ":" +
             std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg;
    return false;
  }
  return true;
}

bool YamlFields::Fail(const std::string& field, const std::string& what) {
  if (error_.empty()) error_ = file_ + ": " + (field.empty() ? "" : field + ": ") + what;
  return false;
}

bool YamlFields::CheckKeys(const YAML::Node& map, const std::string& prefix,
                           const std::vector<std::string>& allowed) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) return Fail(prefix, "keys must be plain names");
    const std::string key = it->first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      return Fail(prefix + key, "unknown field (allowed here: " + list + ")");
    }
    if (!seen.insert(key).second) return Fail(prefix + key, "field given twice");
  }
  return true;
}

bool YamlFields::CheckSection(const YAML::Node& map, const std::string& key,
                              const std::string& prefix) {
  const YAML::Node value = map[key];
  if (value.IsDefined() && value.IsNull()) return Fail(prefix + key, "has no value");
  return true;
}

bool YamlFields::Has(const YAML::Node& map, const std::string& key) {
  // A yaml-cpp Node must be constructed from the lookup, never assigned:
  // assigning a missing key's node throws.
  const YAML::Node value = map[key];
  return value.IsDefined() && !value.IsNull();
}

YAML::Node YamlFields::Lookup(const YAML::Node& map, const std::string& key,
                              const std::string& prefix, Presence presence, bool* absent) {
  YAML::Node value = map[key];
  *absent = !value.IsDefined();
  if (*absent) {
    if (presence == Presence::kRequired) Fail(prefix + key, "missing required field");
    return YAML::Node(YAML::NodeType::Undefined);
  }
  if (value.IsNull()) {
    Fail(prefix + key, "has no value");
    *absent = false;
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return value;
}

bool YamlFields::GetString(const YAML::Node& map, const std::string& key,
                           const std::string& prefix, std::string* out, Presence presence) {
  bool absent = false;
  const YAML::Node v = Lookup(map, key, prefix, presence, &absent);
  if (!v.IsDefined()) return absent && presence == Presence::kOptional;
  if (!v.IsScalar()) return Fail(prefix + key, "must be a string");
  *out = v.Scalar();
  return true;
}

bool YamlFields::GetDouble(const YAML::Node& map, const std::string& key,
                           const std::string& prefix, double* out, Presence presence) {
  bool absent = false;
  const YAML::Node v = Lookup(map, key, prefix, presence, &absent);
  if (!v.IsDefined()) return absent && presence == Presence::kOptional;
  return ToDouble(v, prefix + key, out);
}

bool YamlFields::ToDouble(const YAML::Node& v, const std::string& field, double* out) {
  if (!v.IsScalar()) return Fail(field, "must be a number");
  double value = 0.0;
  try {
    value = v.as<double>();
  } catch (const YAML::Exception&) {
    return Fail(field, "must be a number (got \"" + v.Scalar() + "\")");
  }
  if (!std::isfinite(value)) return Fail(field, "must be a finite number (got " + v.Scalar() + ")");
  *out = value;
  return true;
}

bool YamlFields::GetInt(const YAML::Node& map, const std::string& key, const std::string& prefix,
                        int* out, Presence presence) {
  bool absent = false;
  const YAML::Node v = Lookup(map, key, prefix, presence, &absent);
  if (!v.IsDefined()) return absent && presence == Presence::kOptional;
  if (!v.IsScalar()) return Fail(prefix + key, "must be an integer");
  try {
    *out = v.as<int>();
  } catch (const YAML::Exception&) {
    return Fail(prefix + key, "must be an integer (got \"" + v.Scalar() + "\")");
  }
  return true;
}

bool YamlFields::GetBool(const YAML::Node& map, const std::string& key, const std::string& prefix,
                         bool* out, Presence presence) {
  bool absent = false;
  const YAML::Node v = Lookup(map, key, prefix, presence, &absent);
  if (!v.IsDefined()) return absent && presence == Presence::kOptional;
  const std::string& t = v.IsScalar() ? v.Scalar() : std::string();
  // YAML 1.2 core schema booleans only: "yes"/"on"/1 are typos here.
  if (t == "true" || t == "True" || t == "TRUE") {
    *out = true;
  } else if (t == "false" || t == "False" || t == "FALSE") {
    *out = false;
  } else {
    return Fail(prefix + key, "must be true or false (got \"" + t + "\")");
  }
  return true;
}

bool YamlFields::GetNumbers(const YAML::Node& map, const std::string& key,
                            const std::string& prefix, int n, double* out, Presence presence) {
  bool absent = false;
  const YAML::Node v = Lookup(map, key, prefix, presence, &absent);
  if (!v.IsDefined()) return absent && presence == Presence::kOptional;
  if (!v.IsSequence() || static_cast<int>(v.size()) != n) {
    return Fail(prefix + key, "must be a list of " + std::to_string(n) + " numbers");
  }
  for (int i = 0; i < n; ++i) {
    if (!ToDouble(v[i], prefix + key + "[" + std::to_string(i) + "]", &out[i])) return false;
  }
  return true;
}

bool YamlFields::GetVector(const YAML::Node& map, const std::string& key,
                           const std::string& prefix, Eigen::Vector3d* out, Presence presence) {
  bool absent = false;
  const YAML::Node v = Lookup(map, key, prefix, presence, &absent);
  if (!v.IsDefined()) return absent && presence == Presence::kOptional;
  if (!v.IsSequence() || v.size() != 3) {
    return Fail(prefix + key, "must be a list of 3 numbers [x, y, z]");
  }
  double xyz[3];
  for (int i = 0; i < 3; ++i) {
    if (!ToDouble(v[i], prefix + key + "[" + std::to_string(i) + "]", &xyz[i])) return false;
  }
  *out = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return true;
}

}  // namespace rw::server
