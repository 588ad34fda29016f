// CONTROLLER.yaml: what stc design writes reads back to the same stack; mistakes are located errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
