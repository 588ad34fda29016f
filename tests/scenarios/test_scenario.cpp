// The scenario loader: values land in the config structs as the schema says (checked against numbers
// derived by hand: App D's APRBS sequence, docs/reference.md's Reynolds number, the stairs of runs 5.1-5.8),
// every key of the schema is documented, every committed scenario loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "runner/run_scenario.hpp"
#include "hal/h5_reader.hpp"
#include "hal/replay_daq.hpp"
#include "scenarios/rig_file.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/flow_calibration.hpp"
#include "scenarios/yaml_input.hpp"

namespace stc::scenario {
namespace {

TEST(Scenario, DefaultsAndRequiredKeys) {
  const Scenario s = parse_scenario("name: x\nduration_s: 1.5\n", "x.yaml");
  EXPECT_EQ(s.samples(), 1500u);
  EXPECT_EQ(s.sample_rate_hz, 1000.0);
  EXPECT_EQ(s.samples_per_set, 1u);
  EXPECT_EQ(s.plant.op.p0_psia, 23.64);
  EXPECT_EQ(s.plant.op.t0_R, 520.0);
  EXPECT_EQ(s.ramp, (control::RampProgram{{0.0, 0.0}}));
  EXPECT_EQ(s.plant.forcing.throat_sigma, calibrated_forcing().throat_sigma);  // the calibration's
  EXPECT_GT(s.plant.forcing.throat_sigma, 0.0);
  EXPECT_EQ(s.controller, ControllerMode::open_loop);
  EXPECT_EQ(s.measurement, "rise_50");
  EXPECT_EQ(s.log_path, "runs/x.h5");
  EXPECT_EQ(s.plant.actuator.sample_period_s, 1e-3);
  EXPECT_EQ(s.plant.transducers.sample_rate_hz, 1000.0);
  EXPECT_THROW(parse_scenario("duration_s: 1\n", "x.yaml"), YamlError);
}

/// A calibration file of its own under the temporary folder: FlowConfig's defaults and `text`.
std::string calibration_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(Scenario, TheUnsteadinessComesFromTheCalibrationAndNoiseKeysOverrideIt) {
  const std::string cal = calibration_file(
      "stc_test_unsteady.yaml", "unsteadiness: {throat_sigma: 0.0021, throat_tau_s: 0.0042, p0_sigma: 0.001}\n");
  const sim::ForcingConfig f = calibrated_forcing(cal);
  EXPECT_EQ(f.throat_sigma, 0.0021);
  EXPECT_EQ(f.throat_tau_s, 0.0042);
  EXPECT_EQ(f.p0_sigma, 0.001);
  EXPECT_EQ(f.p0_tau_s, sim::ForcingConfig{}.p0_tau_s);  // left out: ForcingConfig's
  const std::string head = "name: u\nduration_s: 1\nseed: 7\nplant: {calibration: " + cal + "}\n";
  const Scenario s = parse_scenario(head, "u.yaml");
  EXPECT_EQ(s.plant.forcing.throat_sigma, 0.0021);
  EXPECT_EQ(s.plant.forcing.throat_tau_s, 0.0042);
  EXPECT_EQ(s.plant.forcing.seed, 7u);
  const Scenario o = parse_scenario(head + "noise: {throat_sigma: 0.001}\n", "u.yaml");
  EXPECT_EQ(o.plant.forcing.throat_sigma, 0.001);
  EXPECT_EQ(o.plant.forcing.throat_tau_s, 0.0042);
  // No section: no forcing (a file from the static calibrator alone describes a quiet plant).
  EXPECT_EQ(calibrated_forcing(calibration_file("stc_test_quiet.yaml", "grid: {cells: 200}\n")).throat_sigma, 0.0);
}

TEST(Scenario, BadUnsteadinessIsLocated) {
  const std::string cal = calibration_file("stc_test_bad_unsteady.yaml", "unsteadiness:\n  throat_tau_s: 0\n");
  try {
    calibrated_forcing(cal);
    FAIL() << "accepted throat_tau_s 0";
  } catch (const YamlError& e) {
    const std::string m = e.message();
    EXPECT_NE(m.find(cal + ":2:"), std::string::npos) << m;
    EXPECT_NE(m.find("unsteadiness.throat_tau_s"), std::string::npos) << m;
  }
  EXPECT_THROW(calibrated_forcing(calibration_file("stc_test_bad_key.yaml", "unsteadiness: {throat_sgima: 0.1}\n")),
               YamlError);
}

TEST(Scenario, TheTransducerNoiseComesFromTheCalibrationAndNoiseOffSilencesIt) {
  const std::string cal = calibration_file("stc_test_transducers.yaml",
                                           "transducers: {white_noise_psi: 0.011, upstream_sigma_q: 0.006}\n");
  const std::string head = "name: u\nduration_s: 1\nseed: 7\nplant: {calibration: " + cal + "}\n";
  const Scenario s = parse_scenario(head, "u.yaml");
  EXPECT_EQ(s.plant.transducers.white_noise_psi, 0.011);
  EXPECT_EQ(s.plant.transducers.upstream_sigma_q, 0.006);
  const sim::TransducerChainParams d;
  EXPECT_EQ(s.plant.transducers.downstream_sigma_q1, d.downstream_sigma_q1);  // left out: the chain's
  EXPECT_EQ(s.plant.transducers.wall_interaction_length_in, d.wall_interaction_length_in);
  const Scenario q = parse_scenario(head + "noise: {transducers: false}\n", "u.yaml");
  EXPECT_EQ(q.plant.transducers.white_noise_psi, 0.0);
  EXPECT_EQ(q.plant.transducers.upstream_sigma_q, 0.0);
  try {
    load_plant_calibration(calibration_file("stc_test_bad_noise.yaml", "transducers:\n  white_noise_psi: -1\n"));
    FAIL() << "accepted a negative white noise";
  } catch (const YamlError& e) {
    EXPECT_NE(e.message().find("transducers.white_noise_psi"), std::string::npos) << e.message();
  }
}

TEST(Scenario, AprbsFollowsAppendixD) {
  // docs/reference.md: from [1, 0, 0, 0] the symbols are 1,0,0,3,0,2,0,4,...; levels 16..20 deg map 0..4.
  const Scenario s = parse_scenario(
      "name: a\nduration_s: 3\nrun_sequence: {tare_s: 2}\nramp_program: {type: aprbs, hold_s: 0.1}\n", "a.yaml");
  ASSERT_GE(s.ramp.size(), 9u);
  const std::vector<double> want = {16 + 1, 16 + 0, 16 + 0, 16 + 3, 16 + 0, 16 + 2, 16 + 0, 16 + 4};
  EXPECT_EQ(s.ramp[0], (std::pair<double, double>{0.0, 0.0}));  // the tare
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(s.ramp[i + 1].first, 2.0 + 0.1 * static_cast<double>(i), 1e-12);
    EXPECT_EQ(s.ramp[i + 1].second, want[i]) << i;
  }
}

TEST(Scenario, StairsOfTheStaticMapRuns) {
  const Scenario s = parse_scenario(
      "name: s\nduration_s: 14\nrun_sequence: {tare_s: 2}\n"
      "ramp_program: {type: stairs, start_deg: 9, stop_deg: 20, step_deg: 0.5, dwell_s: 0.5}\n",
      "s.yaml");
  ASSERT_EQ(s.ramp.size(), 1u + 23u);  // the tare and 9, 9.5, ..., 20
  EXPECT_EQ(s.ramp[1], (std::pair<double, double>{2.0, 9.0}));
  EXPECT_EQ(s.ramp.back(), (std::pair<double, double>{2.0 + 22 * 0.5, 20.0}));
}

TEST(Scenario, ReynoldsNumberSetsP0) {
  // docs/reference.md: P0 24.45 psia, T0 520 R give Re ≈ 7.2e6 /ft (App A, R = 53.35); Re ∝ P0 at fixed T0.
  const Scenario s = parse_scenario("name: r\nduration_s: 1\noperating_point: {re_per_ft: 7.2e6, t0_R: 520}\n", "r.yaml");
  EXPECT_NEAR(s.plant.op.p0_psia, 24.45, 0.25);
  const Scenario h = parse_scenario("name: r\nduration_s: 1\noperating_point: {re_per_ft: 3.6e6, t0_R: 520}\n", "r.yaml");
  EXPECT_DOUBLE_EQ(h.plant.op.p0_psia * 2.0, s.plant.op.p0_psia);
}

TEST(Scenario, ScheduleAndDisturbances) {
  const Scenario s = parse_scenario(
      "name: d\nduration_s: 20\nx_des: {schedule_in: [4, 8, 6], start_s: 3, dwell_s: 2}\n"
      "controller: {mode: integral, ki_deg_per_in_s: 2, start_s: 3}\n"
      "disturbances:\n  hole: {open_s: 6}\n  p0_profile: [[5, 23], [7, 20]]\n"
      "samples_per_set: 20\nset_boundary_glitch: true\nloop: {overrun_policy: safe, overrun_limit: 4}\n",
      "d.yaml");
  EXPECT_EQ(s.x_des, (control::RampProgram{{0.0, 4.0}, {5.0, 8.0}, {7.0, 6.0}}));
  EXPECT_EQ(s.controller, ControllerMode::integral);
  EXPECT_EQ(s.integral.ki_deg_per_in_s, 2.0);
  EXPECT_EQ(s.plant.hole.open_time_s, 6.0);
  EXPECT_EQ(s.plant.flow.bleed.diameter_in, 0.2);
  EXPECT_EQ(s.plant.p0_profile.points.size(), 2u);
  EXPECT_EQ(s.samples_per_set, 20u);
  EXPECT_TRUE(s.set_boundary_glitch);
  EXPECT_EQ(s.overrun_policy, hal::OverrunPolicy::safe);
  EXPECT_EQ(s.overrun_limit, 4u);
}

TEST(Scenario, StackOverridesEdgeRulesAndGlitch) {
  const std::string stack =
      "controller:\n  mode: stack\n  ki: 0.005\n  open_s: 5.5\n  start_s: 3\n  stack: {ki: 0.0075, phi_min_deg: 11}\n";
  const Scenario s = parse_scenario(
      "name: k\nduration_s: 8\nx_des: {steps: [[0, 12]]}\n" + stack +
          "measurement: {method: rise_50, no_crossing_in: 19, at_first_station_in: 1.5, min_rise_ratio: 1.6}\n"
          "set_boundary_glitch: true\nset_boundary_glitch_deg: 0.25\n",
      "k.yaml");
  EXPECT_EQ(s.stack.ki, 0.005);  // the scenario's gain replaces the controller's
  EXPECT_EQ(s.stack.phi_min_deg, 11.0);
  EXPECT_EQ(s.open_s, 5.5);
  EXPECT_EQ(s.measure.edges.no_crossing_in, 19.0);
  EXPECT_EQ(s.measure.edges.at_first_station_in, 1.5);
  EXPECT_EQ(s.measure.edges.min_rise_ratio, 1.6);
  EXPECT_EQ(s.stack.measure.edges.min_rise_ratio, 1.6);  // the stack's estimator gets them
  EXPECT_EQ(s.glitch_deg, 0.25);
  // Defaults: App H's rules, no opening.
  const Scenario d = parse_scenario("name: d\nduration_s: 2\n", "d.yaml");
  EXPECT_EQ(d.measure.edges.no_crossing_in, 0.0);
  EXPECT_EQ(d.measure.edges.min_rise_ratio, 0.0);
  EXPECT_TRUE(std::isinf(d.open_s));
  EXPECT_EQ(d.measure.screen.stuck_samples, 50u);
  // Noise-free transducers repeat their codes: the stuck-station screen is off for them, the stack's too.
  const Scenario q = parse_scenario("name: q\nduration_s: 8\nx_des: {steps: [[0, 12]]}\n" + stack +
                                        "noise: {transducers: false}\n", "q.yaml");
  EXPECT_EQ(q.measure.screen.stuck_samples, 0u);
  EXPECT_EQ(q.stack.measure.screen.stuck_samples, 0u);
  // ki and open_s belong to the stack; open_s cannot precede start_s.
  EXPECT_THROW(parse_scenario("name: e\nduration_s: 8\nx_des: {steps: [[0, 12]]}\n"
                              "controller: {mode: integral, ki: 0.01}\n", "e.yaml"), YamlError);
  try {
    parse_scenario("name: e\nduration_s: 8\nx_des: {steps: [[0, 12]]}\n"
                   "controller: {mode: stack, start_s: 3, open_s: 2, stack: {ki: 0.0075}}\n", "e.yaml");
    FAIL();
  } catch (const YamlError& e) {
    EXPECT_EQ(e.param(), "controller.open_s");
  }
}

TEST(Scenario, ARigsOwnPressureCorrelations) {
  const Scenario s = parse_scenario(
      "name: c\nduration_s: 2\nmeasurement: {method: p_sum, p_sum_coefficients: [34.2, -0.297, 8.7e-4, -1.2e-6], "
      "p_bp_coefficients: [-40, 9]}\n", "c.yaml");
  EXPECT_EQ(s.measure.p_sum.degree, 3u);
  EXPECT_EQ(s.measure.p_sum.c[3], -1.2e-6);
  EXPECT_EQ(s.measure.p_bp.degree, 1u);
  EXPECT_EQ(s.measure.p_bp.c[1], 9.0);
  // Without them, the dissertation's rig: Eq 4.16 and 4.17.
  const Scenario d = parse_scenario("name: d\nduration_s: 2\n", "d.yaml");
  EXPECT_EQ(d.measure.p_sum.c[0], control::kPressureSumEq416.c[0]);
  EXPECT_EQ(d.measure.p_bp.degree, control::kBackPressureEq417.degree);
  try {
    parse_scenario("name: e\nduration_s: 2\nmeasurement:\n  p_sum_coefficients: [1, 2, 3, 4, 5]\n", "e.yaml");
    FAIL();
  } catch (const YamlError& e) {
    EXPECT_EQ(e.param(), "measurement.p_sum_coefficients");
    EXPECT_NE(e.message().find("e.yaml:4:"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("expected 1 to 4 coefficients"), std::string::npos) << e.message();
  }
}

TEST(Scenario, ErrorsNameFileLineColumnAndKey) {
  try {
    parse_scenario("name: e\nduration_s: 2\nplant:\n  cells: 5\n", "e.yaml");
    FAIL();
  } catch (const YamlError& e) {
    EXPECT_EQ(e.message(), "e.yaml:4:10: plant.cells: 5 is out of range; expected 40 <= cells <= 4000");
    EXPECT_EQ(e.param(), "plant.cells");
  }
}

TEST(Scenario, EveryKeyIsDeclaredOnceWithItsMeaning) {
  const std::string ref = scenario_schema().markdown();
  std::set<std::string> seen;
  for (const auto& k : scenario_schema().fields()) {
    EXPECT_TRUE(seen.insert(k.path).second) << k.path;
    EXPECT_NE(ref.find("`" + k.path + "`"), std::string::npos) << k.path;
    EXPECT_GT(k.help.size(), 5u) << k.path;
    // A key with a range says it; a choice's default is one of its options.
    if (std::isfinite(k.lo) || std::isfinite(k.hi)) {
      EXPECT_FALSE(k.range.empty()) << k.path;
    }
    const auto options = choice_options(k);
    if (!options.empty() && !k.def.empty() && k.def != "the calibration's") {
      EXPECT_NE(std::find(options.begin(), options.end(), k.def), options.end()) << k.path;
    }
  }
}

TEST(Scenario, DeclaredDefaultsAreTheLoadersDefaults) {
  // A minimal scenario takes every declared numeric default: the reference cannot say one thing and the loader
  // do another.
  const Scenario s = parse_scenario("name: d\nduration_s: 2\n", "d.yaml");
  const Schema& sc = scenario_schema();
  EXPECT_EQ(static_cast<double>(s.seed), *numeric_default(*sc.find("seed")));
  EXPECT_EQ(s.sample_rate_hz, *numeric_default(*sc.find("sample_rate_hz")));
  EXPECT_EQ(s.glitch_deg, *numeric_default(*sc.find("set_boundary_glitch_deg")));
  EXPECT_EQ(s.plant.op.p0_psia, *numeric_default(*sc.find("operating_point.p0_psia")));
  EXPECT_EQ(s.plant.op.t0_R, *numeric_default(*sc.find("operating_point.t0_R")));
  EXPECT_EQ(s.measurement, sc.find("measurement.method")->def);
  EXPECT_EQ(static_cast<double>(s.overrun_limit), *numeric_default(*sc.find("loop.overrun_limit")));
  EXPECT_EQ(s.log_path, "runs/d.h5");
}

TEST(Scenario, EveryCommittedScenarioLoads) {
  std::size_t n = 0;
  std::set<std::string> families;
  for (const auto& e : std::filesystem::directory_iterator(STC_SOURCE_DIR "/scenarios/library")) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = load_scenario(e.path().string());
    EXPECT_GT(s.samples(), 0u);
    if (!s.family.empty()) families.insert(s.family);
    ++n;
  }
  // 4.1-4.14, 5.1-5.23, 6.1-6.24, Fig 6.17 (on and off share a family), the unstart protection.
  EXPECT_EQ(families.size(), 14u + 23u + 24u + 1u + 1u);
  EXPECT_EQ(n, families.size() + 2);  // fig6.17 has two files; and the default (no family)
}

TEST(RigFile, ChannelMapAndCalibration) {
  const hal::ComediConfig c = parse_rig_file(
      "device: /dev/comedi3\nanalog_output: {channel: 1, volts_per_deg: 0.5}\n", "rig.yaml");
  EXPECT_EQ(c.device, "/dev/comedi3");
  EXPECT_EQ(c.ao_channel, 1u);
  EXPECT_EQ(c.ai_channel[16], 16u);
  EXPECT_EQ(c.channels.scale[0].per_volt, 4.7394);
  EXPECT_THROW(parse_rig_file("analog_input: {channels: [{channel: 0}]}\n", "rig.yaml"), YamlError);
  EXPECT_THROW(parse_rig_file("devise: x\n", "rig.yaml"), YamlError);
  const hal::ComediConfig ex = load_rig_file(STC_SOURCE_DIR "/scenarios/rig/pxi6259.yaml");
  EXPECT_EQ(ex.device, "/dev/comedi0");
}

/// A closed-loop run through the sim backend, then through the replay backend: the commands come back bit
/// for bit (they depend on every reading through x_Meas); the same run twice gives the same bytes.
TEST(ScenarioRun, ReplayReproducesTheCommandsBitForBit) {
  const Scenario s = load_scenario(STC_SOURCE_DIR "/tests/scenarios/data/closed_sets.yaml");
  const std::string p = (std::filesystem::temp_directory_path() / "stc_test_closed_sets.h5").string();
  runner::RunOptions o;
  o.log_path = p;
  o.signals = false;
  const runner::RunResult r = runner::run_sim(s, o);
  EXPECT_EQ(r.summary.reason, hal::StopReason::completed);
  EXPECT_EQ(r.rows, 600u);
  hal::ReplayDaq replay(p);
  hal::VirtualClock clock;
  runner::RunOptions o2 = o;
  o2.log_path = p + ".replay.h5";
  runner::run_with(s, replay, clock, o2);
  const auto& rec = replay.recorded_commands_deg();
  const auto& got = replay.written_commands_deg();
  ASSERT_EQ(rec.size(), 600u);
  ASSERT_EQ(got.size(), 600u);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    EXPECT_EQ(std::memcmp(&rec[i], &got[i], sizeof(double)), 0) << i;
    moved += rec[i] != 17.0;
  }
  EXPECT_GT(moved, 100u);  // the loop did act: the commands are not the program's constant 17 deg
  std::filesystem::remove(p);
  std::filesystem::remove(o2.log_path);
}

}  // namespace
}  // namespace stc::scenario

namespace stc::scenario {

TEST(YamlNode, AssignmentRebindsAndLeavesTheTreeAlone) {
  // yaml-cpp's Node `=` writes into the node it refers to; the reader's own `=` must only rebind.
  const YamlNode root = YamlNode::parse("a: {b: 1}\nc: 2\n", "t.yaml");
  YamlNode n = root;
  n = root.child("a");
  EXPECT_EQ(n.number("b"), 1.0);
  EXPECT_TRUE(root.has("a"));
  EXPECT_EQ(root.number("c"), 2.0);
  EXPECT_EQ(root.child("a").number("b"), 1.0);
}

}  // namespace stc::scenario

namespace stc::scenario {

TEST(Scenario, TheRigsRunSequenceComesBeforeTheProgram) {
  const std::string text =
      "name: seq\nduration_s: 1.5\nrun_sequence: {ambient_s: 0.2, vacuum_s: 0.3, tare_s: 0.5}\n"
      "ramp_program: {type: steps, steps: [[0, 17]]}\n";
  const Scenario s = parse_scenario(text, "seq.yaml");
  ASSERT_TRUE(s.sequence.has_value());
  EXPECT_EQ(s.sequence->ambient_s, 0.2);
  EXPECT_EQ(s.sequence->vacuum_s, 0.3);
  EXPECT_EQ(s.sequence->tare_s, 0.5);
  EXPECT_DOUBLE_EQ(s.tare_end_s, 1.0);  // the program counts from the deployment
  ASSERT_EQ(s.ramp.size(), 2u);
  EXPECT_DOUBLE_EQ(s.ramp[1].first, 1.0);
  EXPECT_EQ(s.ramp[1].second, 17.0);
  EXPECT_THROW(parse_scenario("name: r\nduration_s: 2\nplant: {model: reduced}\nrun_sequence: {ambient_s: 0.2}\n", "r.yaml"),
               YamlError);
  EXPECT_THROW(parse_scenario("name: l\nduration_s: 0.9\nrun_sequence: {ambient_s: 0.5, tare_s: 0.5}\n", "l.yaml"),
               YamlError);
  EXPECT_FALSE(parse_scenario("name: t\nduration_s: 2\nrun_sequence: {tare_s: 0.5}\n", "t.yaml").sequence);

  // On the sim backend: ambient readings first (no flow: every station near the room's 14.4 psia), the tare flow
  // from 0.5 s with the ramp down, the command from 1 s.
  runner::RunOptions o;
  o.log_path = (std::filesystem::temp_directory_path() / "stc_test_sequence.h5").string();
  o.signals = false;
  const runner::RunResult r = runner::run_sim(s, o);
  EXPECT_EQ(r.summary.samples, 1500u);
  const hal::H5Reader h5(o.log_path);
  const auto p = h5.read("sample/p_psia");
  const auto formed = h5.read_vector("truth/formed");
  const auto phi = h5.read_vector("actuator/phi_deg");
  EXPECT_NEAR(p.at(100, 0), 14.4, 0.5);  // 0.1 s: ambient
  // 0.48 s: draining towards the 1 psia tank with the sequence's 0.3 s time constant (RunSequenceConfig).
  const double t480 = h5.read_vector("time_s")[480];
  EXPECT_NEAR(p.at(480, 0), 1.0 + 13.4 * std::exp(-(t480 - 0.2) / 0.3), 0.3);
  EXPECT_EQ(formed[300], 0.0);
  EXPECT_NEAR(phi[900], 0.0, 1e-9);      // the tare: the ramp down
  EXPECT_NEAR(phi[1400], 17.0, 0.2);     // deployed and settled (18 ms delay, ≈ 20 ms rise)
}

}  // namespace stc::scenario
