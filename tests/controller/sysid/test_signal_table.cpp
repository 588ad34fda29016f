// CSV input for `stc identify`: header names, located errors (file:line, column), NaN refused, sample time.
#include <gtest/gtest.h>

#include "controller/sysid/signal_table.hpp"
#include "tests/common/expect_input_error.hpp"

namespace stc::control {
namespace {

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SignalTable, ParsesHeaderAndColumns) {
  const auto t = parse_csv("# comment\nt_s, phi_meas ,x_meas\n0,17,10\n0.001,17.5,9.5\n\n0.002,18,9\n", "a.csv");
  EXPECT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.column("phi_meas", "input", "a.csv")[1], 17.5);
  EXPECT_NEAR(t.sample_time_s("a.csv"), 0.001, 1e-15);
}

TEST(SignalTable, ErrorsNameTheProblem) {
  const auto t = parse_csv("t_s,u\n0,1\n1,2\n", "a.csv");
  EXPECT_NE(message([&] { t.column("x_meas", "output", "a.csv"); }).find("no column 'x_meas' in a.csv; expected one of t_s, u"),
            std::string::npos);
  EXPECT_NE(message([] { parse_csv("t_s,u\n0,nan\n", "b.csv"); }).find("b.csv:2: column 'u': NaN"), std::string::npos);
  EXPECT_NE(message([] { parse_csv("t_s,u\n0,abc\n", "b.csv"); }).find("b.csv:2: column 'u': 'abc' is not a number"),
            std::string::npos);
  EXPECT_NE(message([] { parse_csv("t_s,u\n0,1,2\n", "b.csv"); }).find("b.csv:2: 3 fields; expected 2"), std::string::npos);
  EXPECT_NE(message([] { parse_csv("t_s,u\n0,1\n0.5,1\n2,1\n", "c.csv").sample_time_s("c.csv"); }).find("not uniform"),
            std::string::npos);
  stc::testing::expect_input_error([] { read_csv("/nonexistent.csv"); }, "data");
}

}  // namespace
}  // namespace stc::control
