// CONTROLLER.yaml: what stc design writes reads back to the same stack; mistakes are located errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "scenarios/controller_file.hpp"

namespace stc::scenario {
namespace {

std::string temp(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

TEST(ControllerFile, RoundTrip) {
  control::StackConfig c;
  c.variant = control::StackVariant::literal;
  c.ki = 0.01;
  c.samples_per_set = 20;
  c.rate_max_deg_s = 50.0;
  const control::ControlStack s(c, nullptr);
  const std::string path = temp("stc_controller_roundtrip.yaml");
  write_controller_file(path, c, s, {});
  const control::StackConfig r = read_controller_file(path);
  EXPECT_EQ(r.variant, c.variant);
  EXPECT_EQ(r.ki, c.ki);
  EXPECT_EQ(r.samples_per_set, 20);
  EXPECT_EQ(r.rate_max_deg_s, 50.0);
  EXPECT_EQ(r.forward.coefficients(), c.forward.coefficients());
  EXPECT_EQ(r.inverse.coefficients(), c.inverse.coefficients());
  EXPECT_EQ(r.shock_a, c.shock_a);
  EXPECT_EQ(r.ramp_b, c.ramp_b);
  std::filesystem::remove(path);
}

void expect_error(const std::string& text, const std::string& where) {
  const std::string path = temp("stc_controller_bad.yaml");
  std::ofstream(path) << text;
  try {
    (void)read_controller_file(path);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what() << " [wanted: " << where << "]";
  }
  std::filesystem::remove(path);
}

TEST(ControllerFile, MistakesAreLocated) {
  expect_error("controller:\n  varient: rig\n", "stc_controller_bad.yaml:2:");                   // misspelt key
  expect_error("controller:\n  variant: fancy\n", "controller.variant");                        // unknown value
  expect_error("controller:\n  ki: fast\n", "controller.ki");                                   // wrong type
  expect_error("controller:\n  shock_train: {a: [0.5, x], b: [1]}\n", "controller.shock_train.a[1]");
  expect_error("controller:\n  samples_per_set: 0\n", "samples_per_set");                       // out of range
  expect_error("controller:\n  shock_train: {a: [0, 0], b: [0, 0]}\n", "not observable");       // a dead model
}

}  // namespace
}  // namespace stc::scenario

namespace stc::scenario {
namespace {

std::string shipped(const std::string& name) {
  return std::string(STC_SOURCE_DIR) + "/scenarios/library/controllers/" + name;
}

TEST(ControllerFile, TheBeyondTheRigControllersLoad) {
  for (const char* name : {"beyond_lqg.yaml", "beyond_lqr.yaml", "beyond_lqg_governed.yaml"}) {
    const control::StackConfig c = read_controller_file(shipped(name));
    EXPECT_EQ(c.feedback.governor.enabled, std::string(name) == "beyond_lqg_governed.yaml") << name;
    EXPECT_TRUE(c.variant == control::StackVariant::lqg || c.variant == control::StackVariant::lqr) << name;
    ASSERT_EQ(c.feedback.schedule.size(), 3u) << name;  // Re 4.5, 5.8, 7.0
    EXPECT_EQ(c.feedback.model.delay_samples, 18);
    for (const auto& p : c.feedback.schedule) {
      EXPECT_LT(p.forward.derivative(0.5 * (p.phi_min_deg + p.phi_max_deg)), 0.0);  // raising the ramp: upstream
      EXPECT_EQ(p.le_tau_s.size(), 3u);
    }
  }
}

TEST(ControllerFile, ScheduleMistakesAreLocated) {
  std::ifstream in(shipped("beyond_lqg.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The second point's branch stretched below the map's turning point: a located error at that point's map.
  std::string bad = text;
  const auto point = bad.find("- p0_psia: 18.81");
  ASSERT_NE(point, std::string::npos);
  const auto at = bad.find("phi_min_deg: ", point);
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, bad.find('\n', at) - at, "phi_min_deg: 9.0");
  expect_error(bad, "controller.state_feedback.schedule[1].static_map");
  expect_error(bad, "stc_controller_bad.yaml:");
  expect_error("controller:\n  variant: lqg\n", "controller.state_feedback");  // the variant needs its model
  std::string typo = text;
  typo.replace(typo.find("observer_pole"), 13, "observer_poles");
  expect_error(typo, "observer_poles");
}

}  // namespace
}  // namespace stc::scenario
