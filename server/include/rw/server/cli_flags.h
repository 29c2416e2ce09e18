// The command-line layer every tool shares: one table of flags (name, type,
// bounds, default, help), as Redis declares its config, one parser with one
// message style, and the usage text made from the same table.
//
// A flag writes into a field of the tool's options struct; the field's value
// before parsing is the default (printed by FlagsUsage). Accepted forms:
// `--flag value` and `--flag=value`; a flag given twice (unless it is a
// list, ListTarget), an empty value, a
// non-finite number, a value out of bounds, an unknown flag, a stray
// argument and a missing required flag are errors whose message names the
// flag ("--duration must be > 0 s (got -1)").
//
// Thread safety: the functions are reentrant.
#ifndef RW_SERVER_CLI_FLAGS_H_
#define RW_SERVER_CLI_FLAGS_H_

#include <Eigen/Core>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "rw/core/status.h"

namespace rw::server {

// A choice among words, stored as the index of the word given.
struct ChoiceTarget {
  int* index = nullptr;
  std::vector<std::string> words;
};

// A switch that takes no value and sets *value (--realtime); unlike a bool
// target it does not stop parsing.
struct SwitchTarget {
  bool* value = nullptr;
};

// A flag that may be given more than once: each value (non-empty) is
// appended to *values, in command-line order (--filter).
struct ListTarget {
  std::vector<std::string>* values = nullptr;
};

// One flag of a tool.
struct FlagSpec {
  std::string name;        // "--hub".
  std::string value_name;  // "X,Y,Z" in the usage; empty for a switch (bool or SwitchTarget).
  std::string help;        // What it does (one or more lines, no trailing newline).
  // Where the value goes: a string, a double, an int (integer values), a
  // bool (a switch that ends parsing: --help), a 3-vector ("X,Y,Z"), a
  // choice, a switch (SwitchTarget), a repeatable string (ListTarget).
  std::variant<std::string*, double*, int*, bool*, Eigen::Vector3d*, ChoiceTarget, SwitchTarget,
               ListTarget>
      target;
  std::string unit{};      // Unit in messages and usage ("s", "N", "m").
  double min = -std::numeric_limits<double>::infinity();  // Bounds of a number or int.
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  // The bound min itself is not allowed.
  bool required = false;       // The flag must be given.
  std::string default_text{};  // Shown as the default in the usage; empty: the target's value.
};

// Parses args (without the program name) into the flags' targets. Returns
// an error naming the flag; *given (if not null) receives the names of the
// flags given. A bool target (a switch, e.g. --help) stops parsing: the
// other flags are then not checked.
core::Status ParseFlags(const std::vector<FlagSpec>& flags, const std::vector<std::string>& args,
                        std::vector<std::string>* given = nullptr);

// Returns the option lines of the usage: every flag with its value name,
// help, bounds and default, aligned.
std::string FlagsUsage(const std::vector<FlagSpec>& flags);

// Returns true if name is in given.
bool FlagGiven(const std::vector<std::string>& given, const std::string& name);

// Parses the whole of text (white space around it allowed) as a finite
// number; the error says why not, without naming a field ("is empty",
// "\"2s\" is not a number", "\"nan\" is not a finite number").
core::Status ParseFiniteNumber(const std::string& text, double* out);

// Returns text without the blanks (space, tab, CR) around it.
std::string TrimBlanks(const std::string& text);

// Formats a number for messages, with enough digits (10) to see what was read.
std::string FormatNumber(double v);

// Formats a double in its shortest round-trip form (CSV output).
std::string FormatShortest(double v);

}  // namespace rw::server

#endif  // RW_SERVER_CLI_FLAGS_H_
