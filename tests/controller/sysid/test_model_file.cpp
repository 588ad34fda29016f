// MODEL.yaml: a written model reads back to the same numbers (shortest round-trip decimals), and a bad file
// is a located error naming the key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/error.hpp"
#include "scenarios/model_file.hpp"

namespace stc::scenario {
namespace {

TEST(ModelFile, RoundTripAndLocatedErrors) {
  ModelFile m;
  m.static_coefficients = {-58.021, 14.9685, -0.899, 0.0152};
  m.inverse_coefficients = {20.67, -0.3667, 0.015, -0.001};
  m.terms = control::arx_terms({2, 2, 1});
  m.coefficients = {0.6725, 0.3018, 0.2623, -0.2361};
  m.ci95 = {0.01, 0.01, 0.005, 0.005};
  m.data = {{"run.h5", "fnv1a64:0123456789abcdef"}};
  m.metrics = {{"estimation_one_step", {1, 1000, 0.25, 0.01, 95.0}}};
  m.dominant_pole = 0.9744;
  m.dc_gain = 1.0194;
  const std::string path = ::testing::TempDir() + "model_roundtrip.yaml";
  write_model_file(path, m);
  const ModelFile r = read_model_file(path);
  EXPECT_EQ(r.static_coefficients, m.static_coefficients);
  EXPECT_EQ(r.inverse_coefficients, m.inverse_coefficients);
  EXPECT_EQ(r.coefficients, m.coefficients);
  EXPECT_EQ(r.ci95, m.ci95);
  EXPECT_EQ(control::format_terms(r.terms), "y(k-1),y(k-2),u(k-1),u(k-2)");
  EXPECT_EQ(r.data, m.data);
  ASSERT_EQ(r.metrics.size(), 1u);
  EXPECT_EQ(r.metrics[0].metrics.e_rms, 0.25);
  const auto h = hammerstein(r);
  EXPECT_NEAR(h.forward()(16.0), -58.021 + 14.9685 * 16 - 0.899 * 256 + 0.0152 * 4096, 1e-12);
  // A bad term: file:line:column and the key path.
  std::ofstream(path + ".bad") << "format: stc-model-1\nsample_time_s: 0.001\ninput: {name: phi_meas, unit: deg}\n"
                                  "output: {name: x_meas, unit: in}\nstatic: {coefficients: [0, 1]}\n"
                                  "inverse: {coefficients: [0, 1]}\ndynamic:\n  type: arx\n  terms: [y(k-1), y(k)]\n"
                                  "  coefficients: [0.5, 0.1]\n";
  try {
    read_model_file(path + ".bad");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".bad:9:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("dynamic.terms[1]"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  std::remove((path + ".bad").c_str());
}

/// The message read_model_file gives for a model whose dynamic map is `dynamic` ("" when it reads).
std::string dynamic_refusal(const std::string& dynamic) {
  const std::string path = ::testing::TempDir() + "model_orders.yaml";
  std::ofstream(path) << "format: stc-model-1\nsample_time_s: 0.001\ninput: {name: phi_meas}\noutput: {name: x_meas}\n"
                         "static: {coefficients: [0, 1], input_range: [9, 21]}\ninverse: {coefficients: [0, 1]}\n"
                      << dynamic;
  std::string what;
  try {
    (void)read_model_file(path);
  } catch (const InputError& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}

TEST(ModelFile, TheOrdersAreRangedAndAreTheTerms) {
  const std::string terms = "  terms: [y(k-1), y(k-2), u(k-1), u(k-2)]\n  coefficients: [1.5, -0.6, 0.1, 0.05]\n";
  EXPECT_EQ(dynamic_refusal("dynamic:\n  type: arx\n  na: 2\n  nb: 2\n  nk: 1\n" + terms), "");
  EXPECT_NE(dynamic_refusal("dynamic:\n  type: arx\n  na: -1\n" + terms).find(":9:7: dynamic.na: -1 is out of range"),
            std::string::npos);
  EXPECT_NE(dynamic_refusal("dynamic:\n  type: arx\n  nk: 100000\n" + terms).find("dynamic.nk: 100000 is out of range"),
            std::string::npos);
  EXPECT_NE(dynamic_refusal("dynamic:\n  type: arx\n  na: 2\n  na: 2\n" + terms).find(":10:3: dynamic.na: duplicate key"),
            std::string::npos);
  // Orders that are not the terms: ARX(1, 2, 1) has no y(k-2).
  EXPECT_NE(dynamic_refusal("dynamic:\n  type: arx\n  na: 1\n" + terms)
                .find("are not the terms of ARX(1, 2, 1); expected y(k-1),u(k-1),u(k-2)"),
            std::string::npos);
  EXPECT_NE(dynamic_refusal("dynamic:\n  type: narx\n  nk: 3\n" + terms).find("dynamic.nk: applies to type arx only"),
            std::string::npos);
  EXPECT_EQ(dynamic_refusal("dynamic:\n  type: narx\n" + terms), "");
}

}  // namespace
}  // namespace stc::scenario
