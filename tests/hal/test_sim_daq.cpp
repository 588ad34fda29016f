// The sim backend's set-boundary glitch (Table 6.6): the first sample of each set holds the previous set's last
// command dipped by glitch_deg; the rest of the set plays the set's commands. Checked through the actuator's
// true angle against the same run without the glitch: the two differ first at a set's first sample, downwards.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hal/sim_daq.hpp"

namespace stc::hal {
namespace {

std::vector<double> true_angles(bool glitch) {
  SimDaqConfig c;
  c.samples_per_set = 20;
  c.set_boundary_glitch = glitch;
  c.glitch_deg = 0.5;
  SimDaq daq(c);
  control::Command cmd;
  cmd.phi_cmd_deg = 5.0;  // the ramp well below formation: the flow stays the tare's, the test is the actuator's
  daq.start(cmd);
  std::vector<Reading> r(20);
  std::vector<Truth> t(20);
  std::vector<control::Command> out(20, cmd);
  std::vector<double> phi;
  for (int set = 0; set < 8; ++set) {
    EXPECT_EQ(daq.read(r, t), IoStatus::ok);
    for (const auto& x : t) phi.push_back(x.phi_deg);
    EXPECT_EQ(daq.write(out), IoStatus::ok);
  }
  return phi;
}

TEST(SimDaq, TheSetBoundaryGlitchDipsTheFirstSampleOfEachSet) {
  const auto plain = true_angles(false), glitch = true_angles(true);
  ASSERT_EQ(plain.size(), glitch.size());
  std::size_t first = plain.size();
  for (std::size_t k = 0; k < plain.size(); ++k)
    if (glitch[k] != plain[k]) {
      first = k;
      break;
    }
  ASSERT_LT(first, plain.size()) << "the glitch never reached the actuator";
  // The actuator's transport delay (Eq 3.2's z^-18 and the servo) shifts where the dip shows, not its cadence:
  // it is a dip, and it comes back exactly every 20 samples — the line at 1000/20 Hz.
  EXPECT_LT(glitch[first], plain[first]);
  int dips = 0;
  for (std::size_t k = first; k < plain.size(); k += 20) {
    EXPECT_LT(glitch[k], plain[k]) << k;
    ++dips;
  }
  EXPECT_GE(dips, 3);
  // The actuator's impulse response outlasts a set, so the dips overlap into a periodic offset: by the last
  // sets the difference repeats set after set (to 1e-4 of its ≈ 0.03° size), with a negative mean — a periodic
  // signal of period 20 samples with a mean, i.e. lines at exactly 50 Hz and its harmonics.
  const std::size_t n = plain.size(), last = n - 20, prev = n - 40;
  double mean = 0.0;
  for (std::size_t j = 0; j < 20; ++j) {
    const double d_last = glitch[last + j] - plain[last + j], d_prev = glitch[prev + j] - plain[prev + j];
    EXPECT_NEAR(d_last, d_prev, 1e-4 * std::abs(d_prev)) << j;
    mean += d_last / 20.0;
  }
  EXPECT_LT(mean, -1e-3);
}

}  // namespace
}  // namespace stc::hal
