// The command line's argument validators (app/arg_checks.hpp): the text parsed whole with strtod/strtoll, so that a
// trailing character, a NaN, an infinity, an overflow or a negative unsigned is refused with the range it missed.
#include "app/arg_checks.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/input_file.hpp"

namespace stc::app {
namespace {

bool whole_double(const std::string& s, double& x) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  x = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

bool whole_integer(const std::string& s, long long& n) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  n = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

}  // namespace

CLI::Validator number_in(double lo, double hi, const std::string& range, bool lo_open) {
  return CLI::Validator(
      [lo, hi, range, lo_open](std::string& s) -> std::string {
        double x = 0.0;
        if (!whole_double(s, x) || !std::isfinite(x)) return "'" + s + "' is not a finite number; expected " + range;
        if (!(lo_open ? x > lo : x >= lo) || !(x <= hi)) return "'" + s + "' is out of range; expected " + range;
        return {};
      },
      range);
}

CLI::Validator integer_in(long long lo, long long hi) {
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        long long n = 0;
        if (!whole_integer(s, n)) return "'" + s + "' is not an integer; expected " + range;
        if (n < lo || n > hi) return "'" + s + "' is out of range; expected " + range;
        return {};
      },
      "INTEGER in " + range);
}

CLI::Validator seed_range() { return integer_in(0, 9007199254740991LL); }

CLI::Validator existing_not_directory() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::error_code ec;
        const auto st = std::filesystem::status(s, ec);
        if (ec || !std::filesystem::exists(st)) return {};
        try {
          check_input_file(s, "file", SIZE_MAX);
        } catch (const InputError& e) {
          return e.message();
        }
        return {};
      },
      "FILE");
}

void guard_numeric_options(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (type == "FLOAT") opt->check(number_in(-HUGE_VAL, HUGE_VAL, "a finite number"));
    if (type == "INT") opt->check(integer_in(LLONG_MIN, LLONG_MAX));
    if (type == "UINT") opt->check(integer_in(0, LLONG_MAX));
  }
  for (CLI::App* sub : app.get_subcommands({})) guard_numeric_options(*sub);
}

}  // namespace stc::app
