#include "engine/cli/option_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "geometry/input_error.h"
#include "optim/solver_registry.h"

namespace shelfplan::cli {
namespace {

// Parses the whole of `s` as a double; false on trailing garbage or an empty string.
bool parse_double(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

std::string bound(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

CLI::Validator number_in(double lo, double hi, bool lo_open) {
  const std::string desc = (lo_open ? "(" : "[") + bound(lo) + ", " + bound(hi) + "]";
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double v = 0;
        if (!parse_double(s, &v)) return "'" + s + "' is not a number";
        if (!std::isfinite(v)) return "'" + s + "' is not a finite number";
        const bool above_lo = lo_open ? v > lo : v >= lo;
        if (!(above_lo && v <= hi)) return "value " + s + " not in " + desc;
        return {};
      },
      "NUMBER in " + desc, "number_in");
}

CLI::Validator positive() {
  return number_in(0, std::numeric_limits<double>::max(), true).description("NUMBER > 0");
}

CLI::Validator non_negative() {
  return number_in(0, std::numeric_limits<double>::max()).description("NUMBER >= 0");
}

CLI::Validator finite() {
  return number_in(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max())
      .description("NUMBER");
}

CLI::Validator integer_in(int64_t lo, int64_t hi) {
  const std::string desc = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        size_t i = (!s.empty() && s[0] == '-') ? 1 : 0;
        if (i == s.size()) return "'" + s + "' is not an integer";
        for (size_t k = i; k < s.size(); ++k)
          if (s[k] < '0' || s[k] > '9') return "'" + s + "' is not an integer";
        errno = 0;
        const long long v = std::strtoll(s.c_str(), nullptr, 10);
        if (errno == ERANGE || v < lo || v > hi) return "value " + s + " not in " + desc;
        return {};
      },
      "INTEGER in " + desc, "integer_in");
}

CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty()) return "empty value";
        for (char c : s)
          if (c < '0' || c > '9')
            return "'" + s + "' is not a non-negative integer (digits only, no sign)";
        errno = 0;
        std::strtoull(s.c_str(), nullptr, 10);
        if (errno == ERANGE) return "value " + s + " does not fit in 64 bits";
        return {};
      },
      "UINT", "unsigned_integer");
}

void check_numeric_results(const CLI::App& app) {
  for (const CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    const bool is_float = type.rfind("FLOAT", 0) == 0;
    const bool is_unsigned = type.rfind("UINT", 0) == 0;
    if (!is_float && !is_unsigned) continue;
    for (const std::string& s : opt->results()) {
      double v = 0;
      if (is_float && parse_double(s, &v) && !std::isfinite(v))
        throw InputError("", 0, 0, opt->get_name(), "'" + s + "' is not a finite number");
      if (is_unsigned && s.find('-') != std::string::npos)
        throw InputError("", 0, 0, opt->get_name(),
                         "'" + s + "' is not a non-negative integer (no sign)");
    }
  }
}

CLI::Validator known_solver() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const std::vector<std::string> names = solver_names();  // includes "auto"
        std::string list;
        for (const std::string& n : names) {
          if (n == s) return {};
          list += (list.empty() ? "" : ", ") + n;
        }
        return "unknown solver '" + s + "' (known: " + list + ")";
      },
      "SOLVER", "known_solver");
}

}  // namespace shelfplan::cli
