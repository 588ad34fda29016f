// The command line's validators (app/arg_checks.hpp) on a small CLI11 app: a refusal is a CLI11 ValidationError
// that names the option, before the value is converted; `nan`, `inf`, `-1` for an unsigned option and an integer
// with a fraction are refused where CLI11 alone would take them.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/arg_checks.hpp"

namespace stc::app {
namespace {

/// Parses `args` on an app with a ranged double, an unsigned seed, a guarded plain double and a count; returns
/// the refusal's text ("" when parsed).
std::string parse(std::vector<std::string> args) {
  CLI::App app{"t"};
  double d = 0.0, plain = 0.0;
  std::uint64_t seed = 0;
  int n = 0;
  app.add_option("--duration", d)->check(number_in(0.0, 600.0, "0 < duration <= 600", true));
  app.add_option("--seed", seed);
  app.add_option("--x", plain);
  app.add_option("--n", n)->check(integer_in(1, 100));
  guard_numeric_options(app);
  std::vector<std::string> rev(args.rbegin(), args.rend());
  try {
    app.parse(rev);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(ArgChecks, RangedNumbers) {
  EXPECT_EQ(parse({"--duration", "600"}), "");
  EXPECT_EQ(parse({"--duration", "1e-9"}), "");
  EXPECT_EQ(parse({"--duration", "0"}), "--duration: '0' is out of range; expected 0 < duration <= 600");
  EXPECT_EQ(parse({"--duration", "-1"}), "--duration: '-1' is out of range; expected 0 < duration <= 600");
  EXPECT_EQ(parse({"--duration", "600.000001"}), "--duration: '600.000001' is out of range; expected 0 < duration <= 600");
  EXPECT_EQ(parse({"--duration", "nan"}), "--duration: 'nan' is not a finite number; expected 0 < duration <= 600");
  EXPECT_EQ(parse({"--duration", "1e400"}), "--duration: '1e400' is not a finite number; expected 0 < duration <= 600");
  EXPECT_EQ(parse({"--duration", "5s"}), "--duration: '5s' is not a finite number; expected 0 < duration <= 600");
}

TEST(ArgChecks, EveryNumericOptionIsGuarded) {
  EXPECT_EQ(parse({"--x", "-1e300"}), "");
  EXPECT_NE(parse({"--x", "inf"}).find("--x: 'inf' is not a finite number"), std::string::npos);
  EXPECT_NE(parse({"--x", "-nan"}).find("--x: '-nan' is not a finite number"), std::string::npos);
  // CLI11 alone reads "-1" into an unsigned as 2^64 - 1.
  EXPECT_NE(parse({"--seed", "-1"}).find("--seed: '-1' is out of range; expected 0 to"), std::string::npos);
  EXPECT_EQ(parse({"--seed", "9223372036854775807"}), "");
  EXPECT_NE(parse({"--seed", "9223372036854775808"}).find("is not an integer"), std::string::npos);
}

TEST(ArgChecks, Integers) {
  EXPECT_EQ(parse({"--n", "100"}), "");
  EXPECT_EQ(parse({"--n", "0"}), "--n: '0' is out of range; expected 1 to 100");
  EXPECT_EQ(parse({"--n", "2.5"}), "--n: '2.5' is not an integer; expected 1 to 100");
  EXPECT_EQ(parse({"--n", "1e3"}), "--n: '1e3' is not an integer; expected 1 to 100");
  EXPECT_EQ(parse({"--n", ""}), "--n: '' is not an integer; expected 1 to 100");
}

TEST(ArgChecks, InputFiles) {
  CLI::App app{"t"};
  std::string f;
  app.add_option("--model", f)->check(existing_not_directory());
  const auto dir = std::filesystem::temp_directory_path();
  std::vector<std::string> args{dir.string(), "--model"};
  try {
    app.parse(args);
    ADD_FAILURE() << "a directory was taken";
  } catch (const CLI::ValidationError& e) {
    EXPECT_EQ(std::string(e.what()), "--model: '" + dir.string() + "' is a directory; expected a file");
  }
  // A missing file is its reader's to name.
  std::vector<std::string> missing{"/nonexistent/run.h5", "--model"};
  EXPECT_NO_THROW(app.parse(missing));
}

}  // namespace
}  // namespace stc::app
