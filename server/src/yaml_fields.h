// Field-by-field reading of YAML config files with messages a user can act
// on: "<file>: <field path>: <what is wrong>". Shared by the config loaders of
// server/ (aircraft catalog, hazard, physics and object files). Keys are
// checked against an allowed list (typo protection), numbers must be finite,
// nothing is clamped. The first error wins; later calls keep it. Not thread
// safe (one reader per file); private to rw_server.
#ifndef RW_SERVER_YAML_FIELDS_H_
#define RW_SERVER_YAML_FIELDS_H_

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rw/server/cli_flags.h"  // FormatNumber.

namespace rw::server {

// Whether a field must be present. An optional field that is absent leaves
// the output untouched (the struct's documented default); present, it must be
// valid like a required one.
enum class Presence { kRequired, kOptional };

// Returns where the config file `name` (e.g. "hazard.yaml") is:
// $RW_CONFIG_DIR/name if RW_CONFIG_DIR is set and non-empty, else the source
// tree's config/name if it exists, else /etc/rotorwashd/name.
std::string DefaultConfigPath(const std::string& name);

// Parses the YAML file at path into *root; on failure returns false with
// *error naming the file (and line:column for syntax errors).
bool LoadYamlFile(const std::string& path, YAML::Node* root, std::string* error);

// Parses YAML text (source names it in messages) into *root; on a syntax
// error returns false with *error = "<source>:<line>:<column>: not valid YAML".
bool ParseYamlText(const std::string& text, const std::string& source, YAML::Node* root,
                   std::string* error);

class YamlFields {
 public:
  // file: the name used as the prefix of every message.
  explicit YamlFields(std::string file) : file_(std::move(file)) {}

  // Records "<file>: <field>: <what>" unless an error is already recorded;
  // returns false (so that callers can `return Fail(...)`).
  bool Fail(const std::string& field, const std::string& what);

  // Rejects keys of map outside `allowed` and keys given twice. prefix is
  // the path of the map ("" at the top, "rotors[0]." inside).
  bool CheckKeys(const YAML::Node& map, const std::string& prefix,
                 const std::vector<std::string>& allowed);

  // Returns false (recording "has no value") if key is present in map with
  // no value: a section or list written as `key:` and nothing under it is a
  // mistake, not a request for the defaults. An absent key is fine.
  bool CheckSection(const YAML::Node& map, const std::string& key,
                    const std::string& prefix = "");

  // Returns true if map has key with a value (false for absent keys).
  static bool Has(const YAML::Node& map, const std::string& key);

  // Reads map[key] into *out. A required key that is absent or null is an
  // error; an optional key that is absent returns true with *out unchanged.
  bool GetString(const YAML::Node& map, const std::string& key, const std::string& prefix,
                 std::string* out, Presence presence = Presence::kRequired);
  bool GetDouble(const YAML::Node& map, const std::string& key, const std::string& prefix,
                 double* out, Presence presence = Presence::kRequired);
  bool GetInt(const YAML::Node& map, const std::string& key, const std::string& prefix, int* out,
              Presence presence = Presence::kRequired);
  bool GetBool(const YAML::Node& map, const std::string& key, const std::string& prefix, bool* out,
               Presence presence = Presence::kRequired);
  // A list of exactly n numbers, into out[0..n-1].
  bool GetNumbers(const YAML::Node& map, const std::string& key, const std::string& prefix,
                  int n, double* out, Presence presence = Presence::kRequired);
  // A list of 3 numbers [x, y, z].
  bool GetVector(const YAML::Node& map, const std::string& key, const std::string& prefix,
                 Eigen::Vector3d* out, Presence presence = Presence::kRequired);

  // Converts a scalar node to a finite double; field names it in the message.
  bool ToDouble(const YAML::Node& v, const std::string& field, double* out);

  // Returns the first recorded error ("" if none).
  const std::string& error() const { return error_; }

 private:
  // Returns map[key] if usable; an undefined node if absent (an error only
  // when required) or null (always an error). *absent tells the two apart.
  YAML::Node Lookup(const YAML::Node& map, const std::string& key, const std::string& prefix,
                    Presence presence, bool* absent);

  std::string file_;
  std::string error_;
};

// Runs Parser(source).Parse(root, out) (a YamlFields subclass); on failure
// sets *error to its message, or to "<source>: malformed <what>: ..." when
// yaml-cpp throws on a malformed structure (reported, never a crash).
template <typename Parser, typename Out>
bool RunYamlParser(const YAML::Node& root, const std::string& source, const char* what, Out* out,
                   std::string* error) {
  Parser parser(source);
  try {
    if (parser.Parse(root, out)) return true;
    *error = parser.error();
  } catch (const std::exception& e) {
    *error = source + ": malformed " + what + ": " + e.what();
  }
  return false;
}

// Parses YAML text (source names it in messages) with Parser, like
// RunYamlParser: the whole of a ParseXConfig(text, ...) function.
template <typename Parser, typename Out>
bool ParseYamlConfig(const std::string& text, const std::string& source, const char* what,
                     Out* out, std::string* error) {
  YAML::Node root;
  return ParseYamlText(text, source, &root, error) &&
         RunYamlParser<Parser>(root, source, what, out, error);
}

// Loads the YAML file at path with Parser, like RunYamlParser.
template <typename Parser, typename Out>
bool LoadYamlConfig(const std::string& path, const char* what, Out* out, std::string* error) {
  YAML::Node root;
  return LoadYamlFile(path, &root, error) && RunYamlParser<Parser>(root, path, what, out, error);
}

}  // namespace rw::server

#endif  // RW_SERVER_YAML_FIELDS_H_
