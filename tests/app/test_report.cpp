// The command line's one JSON writer (app/report.hpp): every kind of value, and the line-per-item layout of the
// files that people review as diffs (the regression baseline).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "app/report.hpp"
#include "core/error.hpp"

namespace stc::app {
namespace {

std::string json(const Report& r) {
  std::ostringstream os;
  r.print(os, true);
  return os.str();
}

TEST(Report, EveryKindOfValueAsJson) {
  Report inner;
  inner.add("x_le_in", 12.5);
  Report a, b;
  a.add("index", 0LL);
  b.add("index", 1LL);
  Report r;
  r.add("name", std::string("run \"6.2\""));
  r.add("runs", 3LL);
  r.add("ok", true);
  r.add_number_or_null("settling_s", NAN);
  r.add_numbers("gains", {0.5, INFINITY});
  r.add_strings("columns", {"seed", "set.x"});
  r.add_object("truth", inner);
  r.add_list("rows", {a, b});
  EXPECT_EQ(json(r),
            "{\"name\": \"run \\\"6.2\\\"\", \"runs\": 3, \"ok\": true, \"settling_s\": null, \"gains\": [0.5, null], "
            "\"columns\": [\"seed\", \"set.x\"], \"truth\": {\"x_le_in\": 12.5}, \"rows\": [{\"index\": 0}, "
            "{\"index\": 1}]}\n");
}

TEST(Report, LinesPutEachItemAndEachListedObjectOnItsOwnLine) {
  Report a, b;
  a.add("index", 0LL);
  a.add_number_or_null("e_rms_in", 0.25);
  b.add("index", 7LL);
  b.add_number_or_null("e_rms_in", NAN);
  Report r;
  r.add("campaign", std::string("make-test"));
  r.add_list("runs", {a, b});
  std::ostringstream os;
  r.print_json_lines(os);
  EXPECT_EQ(os.str(), "{\"campaign\": \"make-test\",\n \"runs\": [\n  {\"index\": 0, \"e_rms_in\": 0.25},\n"
                      "  {\"index\": 7, \"e_rms_in\": null}\n ]}\n");
  Report empty;
  empty.add_list("runs", {});
  std::ostringstream e;
  empty.print_json_lines(e);
  EXPECT_EQ(e.str(), "{\"runs\": [\n ]}\n");
}

TEST(Report, StringsAsTextAreCommaSeparated) {
  Report r;
  r.add_strings("columns", {"seed", "set.x"});
  std::ostringstream os;
  r.print(os, false);
  EXPECT_NE(os.str().find("seed,set.x"), std::string::npos) << os.str();
}

}  // namespace
}  // namespace stc::app
