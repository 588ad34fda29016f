// The sim backend's set-boundary glitch (Table 6.6): the first sample of each set holds the previous set's last
// command dipped by glitch_deg; the rest of the set plays the set's commands. Checked through the actuator's
// true angle against the same run without the glitch: the two differ first at a set's first sample, downwards.
// A plant that fails stops the loop as a device error that carries the plant's own message.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cmath>
#include <limits>
#include <vector>

#include "hal/run_loop.hpp"
#include "hal/sim_daq.hpp"
#include "scenarios/flow_calibration.hpp"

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

namespace stc::hal {
namespace {

/// A closed loop on the sim backend without the run loop: each set's commands a function of the readings
/// (a proportional law on station 8's volts), so that a wrong pairing of commands and samples shows at once.
struct LoopRecord {
  std::vector<double> volts, x_le, phi;
  bool failed = false;
};
LoopRecord drive(bool run_ahead, std::size_t per_set, bool glitch, double period_s, int sets, int nan_at_set = -1) {
  SimDaqConfig c;
  c.plant.flow = scenario::calibrated_flow_config();
  c.plant.actuator.sample_period_s = period_s;
  c.plant.transducers.sample_rate_hz = 1.0 / period_s;
  c.plant.forcing = scenario::calibrated_forcing();
  c.plant.forcing.seed = 5;
  c.samples_per_set = per_set;
  c.set_boundary_glitch = glitch;
  c.run_ahead = run_ahead;
  SimDaq daq(c);
  control::Command cmd;
  cmd.phi_cmd_deg = 17.0;
  daq.start(cmd);
  EXPECT_EQ(daq.running_ahead(), run_ahead);
  std::vector<Reading> r(per_set);
  std::vector<Truth> t(per_set);
  std::vector<control::Command> out(per_set, cmd);
  LoopRecord rec;
  for (int set = 0; set < sets; ++set) {
    if (daq.read(r, t) != IoStatus::ok) {
      rec.failed = true;
      break;
    }
    for (std::size_t j = 0; j < per_set; ++j) {
      rec.volts.insert(rec.volts.end(), r[j].volts.begin(), r[j].volts.end());
      rec.x_le.push_back(t[j].x_le_in);
      rec.phi.push_back(t[j].phi_deg);
      const double t_s = static_cast<double>(set * static_cast<int>(per_set)) * period_s;
      out[j].phi_cmd_deg = 17.0 + 0.3 * (r[j].volts[7] - 2.5) + (std::fmod(t_s, 0.2) < 0.1 ? 1.5 : 0.0);
      if (set == nan_at_set) out[j].phi_cmd_deg = std::numeric_limits<double>::quiet_NaN();
    }
    daq.write(out);
    // Now and then a slow tick, so that the worker fills its whole lead before the loop comes back.
    if (run_ahead && set % 97 == 13) std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  daq.stop();
  return rec;
}

TEST(SimDaq, RunningThePlantAheadGivesTheSameRunBitForBit) {
  // The worker thread computes up to the actuator's delay ahead of the loop; the readings, the truth and the
  // angles must be those of the synchronous backend exactly: at 1 kHz (a stop at every sample) and 10 kHz
  // (dense output), one sample per set and sets of 20 with the set-boundary glitch.
  struct Case {
    std::size_t per_set;
    bool glitch;
    double period_s;
    int sets;
  };
  for (const Case& k : {Case{1, false, 1e-3, 1500}, Case{20, true, 1e-3, 75}, Case{1, false, 1e-4, 6000}}) {
    const LoopRecord sync = drive(false, k.per_set, k.glitch, k.period_s, k.sets);
    const LoopRecord ahead = drive(true, k.per_set, k.glitch, k.period_s, k.sets);
    ASSERT_FALSE(sync.failed);
    ASSERT_FALSE(ahead.failed);
    EXPECT_EQ(sync.volts, ahead.volts) << "per set " << k.per_set << ", period " << k.period_s;
    EXPECT_EQ(sync.x_le, ahead.x_le);
    EXPECT_EQ(sync.phi, ahead.phi);
    EXPECT_GT(*std::max_element(sync.phi.begin(), sync.phi.end()) - *std::min_element(sync.phi.begin(), sync.phi.end()), 1.0);
  }
}

TEST(SimDaq, ARefusedCommandAheadIsADeviceErrorNotACrash) {
  // A NaN command reaches the plant on the worker thread: the backend reports a device error to the loop
  // (which goes to its safe state), as the synchronous backend does, and stops cleanly.
  const LoopRecord sync = drive(false, 1, false, 1e-3, 200, 100);
  const LoopRecord ahead = drive(true, 1, false, 1e-3, 200, 100);
  EXPECT_TRUE(sync.failed);
  EXPECT_TRUE(ahead.failed);
  EXPECT_EQ(sync.x_le.size(), 101u);  // the set after the NaN fails
  EXPECT_EQ(ahead.x_le.size(), sync.x_le.size());
}

/// Holds 17 deg, then commands NaN from tick `nan_from` on (a controller gone wrong; the plant refuses it).
class NanFrom final : public control::Controller {
 public:
  explicit NanFrom(std::uint64_t nan_from) : nan_from_(nan_from) {}
  std::string_view name() const noexcept override { return "nan"; }
  void reset() noexcept override { k_ = 0; }
  control::Command step(const control::Sample&, double) noexcept override {
    control::Command c;
    c.phi_cmd_deg = k_++ >= nan_from_ ? std::numeric_limits<double>::quiet_NaN() : 17.0;
    return c;
  }
  control::Command safe_command() const noexcept override { return {}; }
  const control::Estimates& estimates() const noexcept override { return est_; }

 private:
  std::uint64_t nan_from_, k_ = 0;
  control::Estimates est_{};
};

TEST(SimDaq, APlantFailureStopsTheLoopWithThePlantsMessage) {
  for (bool ahead : {false, true}) {
    SimDaqConfig c;
    c.run_ahead = ahead;
    SimDaq daq(c);
    NanFrom ctl(50);
    VirtualClock clock;
    LoopConfig lc;
    lc.samples = 300;
    lc.initial.phi_cmd_deg = 17.0;
    const RunSummary s = run_loop(daq, ctl, clock, lc, nullptr);
    EXPECT_EQ(s.reason, StopReason::device_error) << ahead;
    EXPECT_EQ(s.samples, 51u) << ahead;  // the command of tick 50 is refused as the next sample is made
    EXPECT_EQ(s.message.rfind("read of set 51 (samples 51-51) failed: device error: the plant ", 0), 0u) << s.message;
    EXPECT_GT(s.message.size(), std::string("read of set 51 (samples 51-51) failed: device error: the plant ").size() + 10)
        << s.message;  // and the plant's own words after it
    EXPECT_TRUE(s.safe_confirmed);
  }
}

}  // namespace
}  // namespace stc::hal
