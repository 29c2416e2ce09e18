// The shared command-line layer (rw/server/cli_flags.h).
#include "rw/server/cli_flags.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rw::server {
namespace {

using core::Status;

// Parses a whole string as a finite double; returns false with a reason.
bool ParseFinite(const std::string& text, double* out, std::string* why) {
  const Status s = ParseFiniteNumber(text, out);
  if (!s.ok()) *why = s.message();
  return s.ok();
}


std::string WithUnit(double v, const std::string& unit) {
  return FormatNumber(v) + (unit.empty() ? "" : " " + unit);
}

// The bounds of a flag as words: "> 0 s", "in (0, 90] deg", "in 1..64".
std::string BoundsText(const FlagSpec& f, bool integer) {
  const bool has_min = std::isfinite(f.min), has_max = std::isfinite(f.max);
  if (integer) {
    if (has_min && has_max) return "an integer in " + FormatNumber(f.min) + ".." + FormatNumber(f.max);
    if (has_min) return "an integer >= " + FormatNumber(f.min);
    return "an integer";
  }
  if (has_min && has_max) {
    return std::string("in ") + (f.min_exclusive ? "(" : "[") + FormatNumber(f.min) + ", " +
           FormatNumber(f.max) + "]" + (f.unit.empty() ? "" : " " + f.unit);
  }
  if (has_min) return (f.min_exclusive ? "> " : ">= ") + WithUnit(f.min, f.unit);
  if (has_max) return "<= " + WithUnit(f.max, f.unit);
  return "";
}

bool InBounds(const FlagSpec& f, double v) {
  if (f.min_exclusive ? !(v > f.min) : !(v >= f.min)) return false;
  return v <= f.max;
}

Status Store(const FlagSpec& f, const std::string& value) {
  auto bad = [&](const std::string& what) { return Status::Error(f.name + " " + what); };
  std::string why;
  if (std::string* const* s = std::get_if<std::string*>(&f.target)) {
    if (value.empty()) return bad("needs a non-empty value");
    **s = value;
    return Status::Ok();
  }
  if (double* const* d = std::get_if<double*>(&f.target)) {
    double v = 0.0;
    if (!ParseFinite(value, &v, &why)) return bad(why);
    if (!InBounds(f, v)) return bad("must be " + BoundsText(f, false) + " (got " + FormatNumber(v) + ")");
    **d = v;
    return Status::Ok();
  }
  if (int* const* i = std::get_if<int*>(&f.target)) {
    const std::string t = TrimBlanks(value);
    long v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) {
      return bad("must be " + BoundsText(f, true) + ", got \"" + value + "\"");
    }
    if (!InBounds(f, static_cast<double>(v))) {
      return bad("must be " + BoundsText(f, true) + " (got " + t + ")");
    }
    **i = static_cast<int>(v);
    return Status::Ok();
  }
  if (Eigen::Vector3d* const* vec = std::get_if<Eigen::Vector3d*>(&f.target)) {
    std::vector<std::string> parts;
    size_t start = 0;
    for (;;) {
      const size_t c = value.find(',', start);
      parts.push_back(value.substr(start, c == std::string::npos ? std::string::npos : c - start));
      if (c == std::string::npos) break;
      start = c + 1;
    }
    if (parts.size() != 3) {
      return bad("needs 3 comma-separated numbers X,Y,Z, got \"" + value + "\" (" +
                 std::to_string(parts.size()) + " component" + (parts.size() == 1 ? "" : "s") + ")");
    }
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      if (!ParseFinite(parts[k], &v[k], &why)) return bad("component " + std::to_string(k + 1) + ": " + why);
    }
    **vec = v;
    return Status::Ok();
  }
  if (const ListTarget* l = std::get_if<ListTarget>(&f.target)) {
    if (value.empty()) return bad("needs a non-empty value");
    l->values->push_back(value);
    return Status::Ok();
  }
  if (const ChoiceTarget* c = std::get_if<ChoiceTarget>(&f.target)) {
    for (size_t k = 0; k < c->words.size(); ++k) {
      if (value == c->words[k]) {
        *c->index = static_cast<int>(k);
        return Status::Ok();
      }
    }
    std::string words;
    for (size_t k = 0; k < c->words.size(); ++k) {
      words += (k == 0 ? "" : k + 1 == c->words.size() ? " or " : ", ") + c->words[k];
    }
    return bad("must be " + words + " (got \"" + value + "\")");
  }
  return Status::Ok();
}

std::string DefaultText(const FlagSpec& f) {
  if (!f.default_text.empty()) return f.default_text;
  if (std::string* const* s = std::get_if<std::string*>(&f.target)) return **s;
  if (double* const* d = std::get_if<double*>(&f.target)) return WithUnit(**d, f.unit);
  if (int* const* i = std::get_if<int*>(&f.target)) return std::to_string(**i);
  if (Eigen::Vector3d* const* v = std::get_if<Eigen::Vector3d*>(&f.target)) {
    return FormatNumber((**v).x()) + "," + FormatNumber((**v).y()) + "," + FormatNumber((**v).z());
  }
  if (const ChoiceTarget* c = std::get_if<ChoiceTarget>(&f.target)) return c->words[*c->index];
  return "";
}

}  // namespace

std::string TrimBlanks(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

core::Status ParseFiniteNumber(const std::string& text, double* out) {
  const std::string t = TrimBlanks(text);
  if (t.empty()) return Status::Error("is empty");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return Status::Error("\"" + t + "\" is not a number");
  if (!std::isfinite(v)) return Status::Error("\"" + t + "\" is not a finite number");
  *out = v;
  return Status::Ok();
}

std::string FormatNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

std::string FormatShortest(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return ec == std::errc() ? std::string(buf, ptr) : FormatNumber(v);
}

bool FlagGiven(const std::vector<std::string>& given, const std::string& name) {
  return std::find(given.begin(), given.end(), name) != given.end();
}

core::Status ParseFlags(const std::vector<FlagSpec>& flags, const std::vector<std::string>& args,
                        std::vector<std::string>* given) {
  std::vector<std::string> seen;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("-", 0) != 0) {
      return Status::Error("unexpected argument \"" + arg + "\" (flags start with --; see --help)");
    }
    std::string name = arg, value;
    bool inline_value = false;
    const size_t eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      inline_value = true;
    }
    if (name == "-h") name = "--help";
    const FlagSpec* flag = nullptr;
    for (const FlagSpec& f : flags) {
      if (f.name == name) flag = &f;
    }
    if (flag == nullptr) return Status::Error("unknown flag \"" + name + "\" (see --help)");
    if (bool* const* b = std::get_if<bool*>(&flag->target)) {
      if (inline_value) return Status::Error(flag->name + " takes no value");
      **b = true;
      if (given != nullptr) *given = seen;
      return Status::Ok();
    }
    const bool list = std::holds_alternative<ListTarget>(flag->target);
    if (!list && FlagGiven(seen, flag->name)) return Status::Error(flag->name + " is given twice");
    if (!FlagGiven(seen, flag->name)) seen.push_back(flag->name);
    if (const SwitchTarget* sw = std::get_if<SwitchTarget>(&flag->target)) {
      if (inline_value) return Status::Error(flag->name + " takes no value");
      *sw->value = true;
      continue;
    }
    if (!inline_value) {
      // A following "--flag" is a missing value; a negative number is not.
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) {
        return Status::Error(flag->name + " needs a value");
      }
      value = args[++i];
    }
    if (Status s = Store(*flag, value); !s.ok()) return s;
  }
  for (const FlagSpec& f : flags) {
    if (f.required && !FlagGiven(seen, f.name)) {
      return Status::Error("missing required flag " + f.name + " (see --help)");
    }
  }
  if (given != nullptr) *given = seen;
  return Status::Ok();
}

std::string FlagsUsage(const std::vector<FlagSpec>& flags) {
  constexpr size_t kColumn = 24;
  std::string out;
  for (const FlagSpec& f : flags) {
    std::string head = "  " + f.name + (f.value_name.empty() ? "" : " " + f.value_name);
    std::string text = f.help;
    const bool is_switch =
        std::holds_alternative<bool*>(f.target) || std::holds_alternative<SwitchTarget>(f.target);
    if (!is_switch) {
      const bool integer = std::holds_alternative<int*>(f.target);
      const std::string bounds =
          std::holds_alternative<double*>(f.target) || integer ? BoundsText(f, integer) : "";
      std::string facts = bounds;
      if (f.required) {
        facts += (facts.empty() ? "" : "; ") + std::string("required");
      } else {
        const std::string d = DefaultText(f);
        facts += (facts.empty() ? "" : "; ") + std::string("default ") + (d.empty() ? "none" : d);
      }
      text += "\n(" + facts + ")";
    }
    if (head.size() + 1 > kColumn) {
      out += head + "\n" + std::string(kColumn, ' ');
    } else {
      out += head + std::string(kColumn - head.size(), ' ');
    }
    // Indent continuation lines of the help under the column.
    for (size_t p = 0; p < text.size(); ++p) {
      out += text[p];
      if (text[p] == '\n') out += std::string(kColumn, ' ');
    }
    out += "\n";
  }
  return out;
}

}  // namespace rw::server
