// Campaigns: the counter-based seeds, the grid and Monte Carlo expansion, located errors for bad
// overrides, and the results table's statistics and merge.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "runner/campaign.hpp"
#include "runner/campaign_results.hpp"
#include "runner/sweep.hpp"
#include "scenarios/yaml_input.hpp"
#include "sim/forcing/seed.hpp"

namespace stc::runner {
namespace {

const std::string kData = STC_TEST_APP_DATA;

/// A campaign in the temporary folder whose `base: short_base.yaml` names the test data's file.
std::string write_campaign(const std::string& name, std::string text) {
  const std::string path = (std::filesystem::temp_directory_path() / ("stc_" + name)).string();
  const std::string rel = "base: short_base.yaml", abs = "base: " + kData + "/short_base.yaml";
  if (const auto p = text.find(rel); p != std::string::npos) text.replace(p, rel.size(), abs);
  std::ofstream(path) << text;
  return path;
}

TEST(Splitmix64, MatchesTheReferenceSequence) {
  // Vigna's splitmix64.c with state 0: the first two outputs.
  EXPECT_EQ(sim::splitmix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(sim::splitmix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
}

TEST(RunSeed, DependsOnlyOnCampaignSeedAndIndex) {
  const std::uint64_t a = run_seed(5, 17);
  for (std::uint64_t i = 0; i < 100; ++i) (void)run_seed(5, i);  // other runs first: nothing changes
  EXPECT_EQ(run_seed(5, 17), a);
  EXPECT_NE(run_seed(5, 18), a);
  EXPECT_NE(run_seed(6, 17), a);
  for (std::uint64_t i = 0; i < 1000; ++i) EXPECT_LT(run_seed(5, i), 1ULL << 53);
}

TEST(Campaign, GridIsTheCartesianProductLastKeyFastest) {
  const std::string f = write_campaign("grid_test.yaml",
                                       "name: g\nbase: short_base.yaml\nper_run_seed: false\n"
                                       "grid:\n  operating_point.t0_R: [510, 530]\n  measurement.method: [rise_50, p_sum, sigma]\n");
  const Campaign c = load_campaign(f);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c.columns(), (std::vector<std::string>{"seed", "set.operating_point.t0_R", "set.measurement.method"}));
  const RunSpec r4 = run_spec(c, 4);  // (1, 1): t0 530, p_sum
  EXPECT_EQ(r4.set[0].text, "530");
  EXPECT_EQ(r4.set[1].text, "p_sum");
  const scenario::Scenario s = build_scenario(c, r4);
  EXPECT_EQ(s.plant.op.t0_R, 530.0);
  EXPECT_EQ(s.measurement, "p_sum");
  EXPECT_EQ(s.seed, 3u);  // per_run_seed false: the base scenario's seed
  EXPECT_EQ(spec_columns(c, r4), (std::vector<double>{3.0, 530.0, 1.0}));  // a name is recorded by its position
  std::filesystem::remove(f);
}

TEST(Campaign, MonteCarloDrawsFollowTheirDistributions) {
  const std::string f = write_campaign("mc_test.yaml",
                                       "name: m\nbase: short_base.yaml\nseed: 9\nmonte_carlo:\n  runs: 400\n  dispersions:\n"
                                       "    operating_point.p0_psia: {uniform: [20, 26]}\n"
                                       "    operating_point.t0_R: {normal: [520, 4]}\n"
                                       "    seed: {integer: [1, 4]}\n");
  // Parsing validates all 400 scenarios; expand the specs only (build_scenario is exercised above).
  const Campaign c = load_campaign(f);
  ASSERT_EQ(c.size(), 400u);
  EXPECT_FALSE(c.per_run_seed);  // the campaign disperses the seed itself
  double su = 0, sn = 0, sn2 = 0;
  int counts[5] = {0, 0, 0, 0, 0};
  for (std::uint64_t i = 0; i < c.size(); ++i) {
    const RunSpec r = run_spec(c, i);
    ASSERT_GE(r.set[0].number, 20.0);
    ASSERT_LT(r.set[0].number, 26.0);
    su += r.set[0].number;
    sn += r.set[1].number;
    sn2 += (r.set[1].number - 520.0) * (r.set[1].number - 520.0);
    const int k = static_cast<int>(r.set[2].number);
    ASSERT_TRUE(k >= 1 && k <= 4);
    ++counts[k];
  }
  const double n = 400.0;
  // Means within 4 standard errors: uniform sigma 6/sqrt(12), normal sigma 4.
  EXPECT_NEAR(su / n, 23.0, 4.0 * (6.0 / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_NEAR(sn / n, 520.0, 4.0 * 4.0 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sn2 / n), 4.0, 4.0 * 4.0 / std::sqrt(2.0 * n));
  for (int k = 1; k <= 4; ++k) EXPECT_NEAR(counts[k], 100, 4.0 * std::sqrt(400 * 0.25 * 0.75));
  // The same index gives the same draw however often and in whatever order it is asked for.
  EXPECT_EQ(run_spec(c, 123).set[1].text, run_spec(c, 123).set[1].text);
  std::filesystem::remove(f);
}

TEST(Campaign, ABadOverrideIsLocatedInTheCampaignBeforeAnythingRuns) {
  try {
    (void)load_campaign(kData + "/bad_override.yaml");
    FAIL() << "no error";
  } catch (const scenario::YamlError& e) {
    const std::string m = e.message();
    EXPECT_NE(m.find("bad_override.yaml:4:"), std::string::npos) << m;
    EXPECT_NE(m.find("controller.ki_deg_per_in_s"), std::string::npos) << m;
    EXPECT_NE(m.find("run 1"), std::string::npos) << m;
    EXPECT_NE(m.find("500"), std::string::npos) << m;
  }
}

TEST(Campaign, UnknownKeysAndMissingBaseAreErrors) {
  const std::string f = write_campaign("typo_test.yaml", "name: t\nbase: short_base.yaml\ngird: {seed: [1, 2]}\n");
  EXPECT_THROW((void)load_campaign(f), scenario::YamlError);
  std::ofstream(f) << "name: t\nbase: /nonexistent/base.yaml\ngrid: {seed: [1, 2]}\n";
  EXPECT_THROW((void)load_campaign(f), scenario::YamlError);
  std::filesystem::remove(f);
}

TEST(Campaign, MoreThanTenMillionRunsAreRefusedBeforeAnyIsBuilt) {
  // 3000^3 = 2.7e10 runs: counted in floating point (a size_t product would not overflow here, but 10 such lists
  // would), refused at the grid before the first of them is validated.
  std::string list = "[";
  for (int i = 0; i < 3000; ++i) list += (i ? ", " : "") + std::to_string(1.0 + 1e-4 * i);
  list += "]";
  const std::string f = write_campaign("huge_grid.yaml", "name: t\nbase: short_base.yaml\ngrid:\n  controller.ki: " +
                                                             list + "\n  seed: " + list + "\n  duration_s: " + list + "\n");
  try {
    (void)load_campaign(f);
    FAIL() << "no error";
  } catch (const scenario::YamlError& e) {
    EXPECT_NE(e.message().find("stc_huge_grid.yaml:4:3: grid: 2.7e+10 runs"), std::string::npos) << e.message();
  }
  std::filesystem::remove(f);
}

TEST(Sweep, ObserversSeeTheCampaignThenEveryRowAndAThrowingOneIsRethrownAfterTheRuns) {
  const std::string f = write_campaign("observed.yaml", "name: observed\nbase: short_base.yaml\n"
                                                        "overrides: {plant.model: reduced, duration_s: 1.0}\n"
                                                        "grid: {controller.ki_deg_per_in_s: [1.0, 1.5, 2.0]}\n");
  SweepOptions o;
  o.campaign = f;
  o.quiet = true;
  std::vector<std::string> seen;
  o.on_start = [&](const SweepStart& s) {
    seen.push_back(s.campaign_name + " " + std::to_string(s.total) + " " + std::to_string(s.columns.size()));
  };
  o.on_row = [&](const SweepProgress& p) {
    ASSERT_NE(p.values, nullptr);
    seen.push_back(std::to_string(p.finished) + "/" + std::to_string(p.total) + " " + p.label + " " +
                   std::to_string(p.values->size()));
  };
  ThreadExecutor serial(1);
  const SweepResult r = sweep(o, serial);
  const std::string cols = std::to_string(r.table.columns.size());
  EXPECT_EQ(seen, (std::vector<std::string>{"observed 3 " + cols, "1/3 run-0 " + cols, "2/3 run-1 " + cols,
                                            "3/3 run-2 " + cols}));
  // An observer that throws: the runs all finish (the table complete), then sweep() rethrows its exception.
  int rows = 0;
  o.on_start = nullptr;
  o.on_row = [&rows](const SweepProgress&) {
    ++rows;
    throw std::runtime_error("observer broke");
  };
  ThreadExecutor two(2);
  try {
    (void)sweep(o, two);
    ADD_FAILURE() << "the observer's exception was lost";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "observer broke");
  }
  EXPECT_EQ(rows, 1);  // called no more once it threw
}

TEST(Campaign, ARunsEntryCarriesItsOverridesAndLabel) {
  // One scenario file twice, told apart by labels; an entry's overrides apply to it alone.
  const std::string base = kData + "/short_base.yaml";
  const std::string f = write_campaign("runs_test.yaml", "name: r\nruns:\n  - " + base + "\n  - {file: " + base +
                                                            ", label: cooler, overrides: {operating_point.t0_R: 505}}\n");
  const Campaign c = load_campaign(f);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.label(0), "short_base");
  EXPECT_EQ(c.label(1), "cooler");
  EXPECT_EQ(build_scenario(c, run_spec(c, 1)).plant.op.t0_R, 505.0);
  EXPECT_NE(build_scenario(c, run_spec(c, 0)).plant.op.t0_R, 505.0);
  // Two runs of one label would be indistinguishable in a baseline: refused, located.
  std::ofstream(f) << "name: r\nruns:\n  - " << base << "\n  - {file: " << base << "}\n";
  try {
    (void)load_campaign(f);
    ADD_FAILURE() << "a duplicate label was accepted";
  } catch (const scenario::YamlError& e) {
    EXPECT_NE(e.message().find("runs[1]"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("label"), std::string::npos) << e.message();
  }
  std::filesystem::remove(f);
}

ResultTable table_of(std::vector<double> col) {
  ResultTable t;
  t.campaign_text = "x";
  t.columns = {"m"};
  for (std::size_t i = 0; i < col.size(); ++i) t.rows[i] = {col[i]};
  return t;
}

TEST(Results, SummaryIsNumpysLinearPercentileOverFiniteValues) {
  const auto s = summarize(table_of({5, 1, 4, std::numeric_limits<double>::quiet_NaN(), 2, 3}));
  // numpy.percentile([1, 2, 3, 4, 5], [5, 50, 95]) = 1.2, 3, 4.8
  EXPECT_DOUBLE_EQ(s[0].p5, 1.2);
  EXPECT_DOUBLE_EQ(s[0].p50, 3.0);
  EXPECT_DOUBLE_EQ(s[0].p95, 4.8);
  EXPECT_DOUBLE_EQ(s[0].mean, 3.0);
  EXPECT_DOUBLE_EQ(s[0].worst, 5.0);
  EXPECT_EQ(s[0].finite, 5u);
}

TEST(Results, RoundTripIsBitExactAndMergeRefusesConflicts) {
  const std::string path = (std::filesystem::temp_directory_path() / "stc_test_results.h5").string();
  ResultTable t = table_of({0.1, std::numeric_limits<double>::quiet_NaN(), 1e-300});
  t.campaign_runs = 3;
  write_results(path, t);
  const ResultTable back = read_results(path);
  std::size_t missing = 9;
  EXPECT_EQ(differing_rows(t, back, &missing), 0u);
  EXPECT_EQ(missing, 0u);
  EXPECT_TRUE(std::isnan(back.rows.at(1)[0]));
  ResultTable a = table_of({1.0}), b = table_of({1.0, 2.0});
  EXPECT_EQ(merge_results({a, b}).rows.size(), 2u);
  b.rows[0] = {1.0000000000000002};
  EXPECT_THROW(merge_results({a, b}), std::runtime_error);
  b.campaign_text = "another";
  EXPECT_THROW(merge_results({a, b}), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace stc::runner
