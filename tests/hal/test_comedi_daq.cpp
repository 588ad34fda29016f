// The comedi backend against a fake device (the function table of hal/comedi_daq.hpp; CI cannot load the
// comedi_test kernel driver, docs/notes.md): scan setup, channel map, calibration, AO write, a missing device,
// the device handle closed once however construction ends, and a read, a write and the emergency write that
// fail on a chosen scan or call: the loop ends each time in the safe state and the run log says why.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <functional>
#include <vector>

#include "hal/comedi_daq.hpp"
#include "scenarios/rig_file.hpp"
#include "tests/hal/fault_run.hpp"

namespace stc::hal {
namespace {

struct Fake {
  bool exists = true;
  std::string opened;
  comedi_range ai_range{-10.0, 10.0, UNIT_volt};
  comedi_range ao_range{0.0, 10.0, UNIT_volt};
  comedi_cmd last_cmd{};
  std::vector<unsigned> chanlist;
  bool started = false, cancelled = false;
  std::vector<sampl_t> stream;  // the codes the board "acquires", scan after scan
  std::size_t pos = 0;
  std::vector<std::pair<unsigned, lsampl_t>> ao_writes;  // (channel, code), the writes that succeeded
  int opens = 0, closes = 0;
  lsampl_t ai_maxdata = 65535;
  long read_fails_at_scan = -1;                     // a read that would deliver this scan fails with EIO
  std::function<bool(std::size_t call)> write_fails;  // comedi_data_write call (0: start's) → fails
  std::size_t write_calls = 0;
  int comedi_errno = 0;
} g;

comedi_t* fake_dev() { return reinterpret_cast<comedi_t*>(&g); }

ComediApi fake_api() {
  ComediApi a{};
  a.open = [](const char* p) -> comedi_t* {
    g.opened = p;
    if (!g.exists) {
      errno = ENOENT;
      return nullptr;
    }
    ++g.opens;
    return fake_dev();
  };
  a.close = [](comedi_t*) {
    ++g.closes;
    return 0;
  };
  a.find_subdevice_by_type = [](comedi_t*, int type, unsigned) { return type == COMEDI_SUBD_AI ? 0 : 1; };
  a.get_subdevice_flags = [](comedi_t*, unsigned) { return 0; };  // 16-bit sampl_t
  a.get_n_channels = [](comedi_t*, unsigned s) { return s == 0 ? 32 : 4; };
  a.get_maxdata = [](comedi_t*, unsigned s, unsigned) -> lsampl_t { return s == 0 ? g.ai_maxdata : 65535; };
  a.get_range = [](comedi_t*, unsigned s, unsigned, unsigned r) -> comedi_range* {
    if (r != 0) return nullptr;
    return s == 0 ? &g.ai_range : &g.ao_range;
  };
  a.get_cmd_generic_timed = [](comedi_t*, unsigned s, comedi_cmd* c, unsigned n, unsigned ns) {
    std::memset(c, 0, sizeof *c);
    c->subdev = s;
    c->start_src = TRIG_NOW;
    c->scan_begin_src = TRIG_TIMER;
    c->scan_begin_arg = ns;
    c->convert_src = TRIG_TIMER;
    c->scan_end_src = TRIG_COUNT;
    c->scan_end_arg = n;
    c->stop_src = TRIG_COUNT;
    c->stop_arg = 1000;
    return 0;
  };
  a.command_test = [](comedi_t*, comedi_cmd*) { return 0; };
  a.command = [](comedi_t*, comedi_cmd* c) {
    g.last_cmd = *c;
    g.chanlist.assign(c->chanlist, c->chanlist + c->chanlist_len);
    g.started = true;
    return 0;
  };
  a.cancel = [](comedi_t*, unsigned) {
    g.cancelled = true;
    return 0;
  };
  a.fileno = [](comedi_t*) { return 99; };
  a.read = [](int, void* b, size_t n) -> ssize_t {
    const std::size_t scan_after = (g.pos + n / sizeof(sampl_t) + 16) / 17;  // scans delivered after this read
    if (g.read_fails_at_scan >= 0 && scan_after > static_cast<std::size_t>(g.read_fails_at_scan)) {
      errno = EIO;
      return -1;
    }
    const std::size_t avail = (g.stream.size() - g.pos) * sizeof(sampl_t);
    const std::size_t m = std::min(n, avail);
    std::memcpy(b, g.stream.data() + g.pos, m);
    g.pos += m / sizeof(sampl_t);
    return static_cast<ssize_t>(m);
  };
  a.data_write = [](comedi_t*, unsigned, unsigned ch, unsigned, unsigned, lsampl_t d) {
    if (g.write_fails && g.write_fails(g.write_calls++)) {
      g.comedi_errno = 5;
      return -1;
    }
    g.ao_writes.emplace_back(ch, d);
    return 1;
  };
  // Linear conversions as comedilib's for a bipolar/unipolar range (independent of the library).
  a.to_phys = [](lsampl_t d, comedi_range* r, lsampl_t max) { return r->min + (r->max - r->min) * d / max; };
  a.from_phys = [](double v, comedi_range* r, lsampl_t max) {
    return static_cast<lsampl_t>((v - r->min) / (r->max - r->min) * max + 0.5);
  };
  a.errno_ = [] { return g.comedi_errno; };
  a.strerror = [](int e) { return e == 5 ? "fake AO failure" : "fake error"; };
  return a;
}

class ComediFake : public ::testing::Test {
 protected:
  void SetUp() override { g = Fake{}; }
};

TEST_F(ComediFake, ScanSetupChannelMapAndAoWrite) {
  ComediConfig c = scenario::parse_rig_file(
      "device: /dev/comedi7\nanalog_input: {aref: diff}\nanalog_output: {channel: 2, volts_per_deg: 0.4}\n", "rig.yaml");
  c.ai_channel[0] = 20;  // station 1 wired to board channel 20
  ComediDaq d(c, 2, fake_api());
  EXPECT_EQ(g.opened, "/dev/comedi7");
  control::Command init;
  init.phi_cmd_deg = 12.5;
  d.start(init);
  ASSERT_TRUE(g.started);
  EXPECT_EQ(g.last_cmd.scan_begin_src, static_cast<unsigned>(TRIG_TIMER));
  EXPECT_EQ(g.last_cmd.scan_begin_arg, 1'000'000u);  // 1 kHz
  EXPECT_EQ(g.last_cmd.stop_src, static_cast<unsigned>(TRIG_NONE));
  EXPECT_NE(g.last_cmd.flags & CMDF_WAKE_EOS, 0u);
  ASSERT_EQ(g.chanlist.size(), 17u);
  EXPECT_EQ(g.chanlist[0], CR_PACK(20, 0, AREF_DIFF));
  EXPECT_EQ(g.chanlist[16], CR_PACK(16, 0, AREF_DIFF));
  // The initial command: 12.5 deg · 0.4 V/deg = 5 V on a 0–10 V range of 65535 codes → 32768 (rounded).
  ASSERT_EQ(g.ao_writes.size(), 1u);
  EXPECT_EQ(g.ao_writes[0].first, 2u);
  EXPECT_EQ(g.ao_writes[0].second, 32768u);

  // Two scans: code 49151.25 ≈ +5 V needs a whole code: use 52428 → −10 + 20·52428/65535 = 6.0000 V.
  g.stream.assign(2 * 17, 32768);  // ≈ 0 V
  for (std::size_t c2 = 0; c2 < 17; ++c2) g.stream[17 + c2] = 52428;
  std::vector<Reading> r(2);
  EXPECT_EQ(d.read(r, {}), IoStatus::ok);
  const double v6 = -10.0 + 20.0 * 52428.0 / 65535.0;
  EXPECT_DOUBLE_EQ(r[1].volts[0], v6);
  EXPECT_EQ(r[1].counts[5], 52428);
  EXPECT_DOUBLE_EQ(r[1].sample.p_psia[0], 4.7394 * v6 + 0.0676);  // Table G.1 row 1
  EXPECT_DOUBLE_EQ(r[1].sample.t0_R, 459.67 + 100.0 * v6);
  EXPECT_DOUBLE_EQ(r[1].sample.phi_meas_deg, 3.0 * v6);
  EXPECT_DOUBLE_EQ(r[1].sample.t_s, 2e-3);

  control::Command cmds[2];
  cmds[0].phi_cmd_deg = 10.0;
  cmds[1].phi_cmd_deg = 20.0;  // the set's last command is written: 8 V → 52428
  EXPECT_EQ(d.write(cmds), IoStatus::ok);
  EXPECT_EQ(g.ao_writes.back().second, 52428u);
  control::Command big;
  big.phi_cmd_deg = 40.0;  // 16 V clamps to the range's 10 V
  d.emergency(big);
  EXPECT_EQ(g.ao_writes.back().second, 65535u);
  // The stream ends: a device error, not a hang.
  EXPECT_EQ(d.read(r, {}), IoStatus::device_error);
  d.stop();
  EXPECT_TRUE(g.cancelled);
}

TEST_F(ComediFake, CalibrationFromTheRigFile) {
  std::string yaml = "analog_input:\n  channels:\n";
  for (int i = 0; i < 17; ++i) yaml += "    - {channel: " + std::to_string(i) + ", slope: 2.0, intercept: " + std::to_string(i) + "}\n";
  const ComediConfig c = scenario::parse_rig_file(yaml, "rig.yaml");
  ComediDaq d(c, 1, fake_api());
  d.start({});
  g.stream.assign(17, 65535);  // +10 V
  std::vector<Reading> r(1);
  ASSERT_EQ(d.read(r, {}), IoStatus::ok);
  EXPECT_DOUBLE_EQ(r[0].sample.p_psia[3], 2.0 * 10.0 + 3.0);
  EXPECT_DOUBLE_EQ(r[0].sample.p0_psia, 2.0 * 10.0 + 14.0);
}

TEST_F(ComediFake, AMissingChannelIsRefused) {
  ComediConfig c;
  c.ai_channel[4] = 40;  // the fake board has 32
  try {
    ComediDaq d(c, 1, fake_api());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("channel 40"), std::string::npos) << e.what();
  }
}

TEST_F(ComediFake, AMissingDeviceIsAClearError) {
  g.exists = false;
  try {
    ComediDaq d(ComediConfig{}, 1, fake_api());
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot open the DAQ device '/dev/comedi0'"), std::string::npos) << m;
    EXPECT_NE(m.find("No such file or directory"), std::string::npos) << m;
  }
}

TEST(ComediReal, NoDeviceHereIsAClearErrorToo) {
  ComediConfig c;
  c.device = "/dev/comedi_stc_test_missing";
  EXPECT_THROW(ComediDaq(c, 1), std::runtime_error);
}

TEST_F(ComediFake, TheHandleIsClosedOnceHoweverConstructionEnds) {
  ComediConfig c;
  c.ai_channel[4] = 40;  // refused after the open
  EXPECT_THROW(ComediDaq(c, 1, fake_api()), std::runtime_error);
  EXPECT_EQ(g.opens, 1);
  EXPECT_EQ(g.closes, 1);
  g.ai_maxdata = 0;  // comedi_get_maxdata's failure value
  try {
    ComediDaq d(ComediConfig{}, 1, fake_api());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("comedi_get_maxdata failed on analog input channel 0"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(g.closes, 2);
  g.ai_maxdata = 65535;
  {
    ComediDaq d(ComediConfig{}, 1, fake_api());
    d.start({});
  }
  EXPECT_EQ(g.opens, 3);
  EXPECT_EQ(g.closes, 3);
  EXPECT_TRUE(g.cancelled);
  ComediConfig ao;
  ao.ao_channel = 4;  // the fake AO subdevice has 4 channels
  EXPECT_THROW(ComediDaq(ao, 1, fake_api()), std::runtime_error);
  EXPECT_EQ(g.closes, 4);
}

/// The fault scenario (100 scans in sets of 10) on the fake board, every scan at 0 V.
test::LoggedStop run_on_fake(const std::string& tag) {
  g.stream.assign(100 * 17, 32768);
  ComediDaq daq(ComediConfig{}, 10, fake_api());
  return test::run_logged(daq, "comedi_" + tag);
}

// comedi_data_write calls in the fault scenario: 0 the initial command (start), 1-10 sets 0-9, then the safe
// set's write and the emergency write.
constexpr lsampl_t kSafeCode = 0;  // 0 deg → 0 V on the fake's 0-10 V output

TEST_F(ComediFake, AFailedReadEndsTheRunInTheSafeStateAndTheLogSaysWhy) {
  g.read_fails_at_scan = 35;  // inside set 3 (scans 30-39)
  const test::LoggedStop r = run_on_fake("read");
  EXPECT_EQ(r.stop_reason, "device_error");
  EXPECT_EQ(r.stop_message, "read of set 3 (samples 30-39) failed: device error: read: Input/output error");
  EXPECT_EQ(r.exit_code, 1.0);
  EXPECT_EQ(r.safe_state_confirmed, 1.0);
  EXPECT_EQ(r.loop_flags.size(), 30u);
  ASSERT_GE(g.ao_writes.size(), 2u);
  EXPECT_EQ(g.ao_writes.back().second, kSafeCode);
  EXPECT_EQ(g.ao_writes[g.ao_writes.size() - 2].second, kSafeCode);  // the safe set and the emergency write
  EXPECT_TRUE(g.cancelled);
}

TEST_F(ComediFake, AFailedWriteEndsTheRunInTheSafeStateAndTheLogSaysWhy) {
  g.write_fails = [](std::size_t call) { return call == 4; };  // set 3's commands
  const test::LoggedStop r = run_on_fake("write");
  EXPECT_EQ(r.stop_reason, "device_error");
  EXPECT_EQ(r.stop_message, "write of set 3 (samples 30-39) failed: device error: comedi_data_write: fake AO failure");
  EXPECT_EQ(r.exit_code, 1.0);
  EXPECT_EQ(r.safe_state_confirmed, 1.0);
  ASSERT_EQ(r.loop_flags.size(), 40u);
  for (std::size_t k = 0; k < 40; ++k)
    EXPECT_EQ((static_cast<std::uint32_t>(r.loop_flags[k]) & kLoopWriteError) != 0, k >= 30) << k;
  ASSERT_EQ(g.ao_writes.size(), 6u);  // start, sets 0-2, the safe set, the emergency write
  EXPECT_EQ(g.ao_writes[4].second, kSafeCode);
  EXPECT_EQ(g.ao_writes[5].second, kSafeCode);
}

TEST_F(ComediFake, AFailedEmergencyWriteIsLoggedAndTheExitCodeSaysTheSafeStateMayNotBeReached) {
  g.write_fails = [](std::size_t call) { return call == 12; };  // a completed run: only the emergency write fails
  const test::LoggedStop r = run_on_fake("emergency");
  EXPECT_EQ(r.stop_reason, "completed");
  EXPECT_EQ(r.stop_message, "the emergency write of the safe command failed: device error: comedi_data_write "
                            "(emergency): fake AO failure; the safe state may not have been reached");
  EXPECT_EQ(r.safe_state_confirmed, 0.0);
  EXPECT_EQ(r.exit_code, 3.0);
  EXPECT_EQ(r.loop_flags.size(), 100u);
  EXPECT_EQ(g.ao_writes.back().second, kSafeCode);  // the safe set's write did go through
}

TEST_F(ComediFake, ADeadOutputFailsEveryWriteAfterTheFault) {
  g.write_fails = [](std::size_t call) { return call >= 7; };  // from set 6 on, the safe writes included
  const test::LoggedStop r = run_on_fake("dead");
  EXPECT_EQ(r.stop_reason, "device_error");
  EXPECT_EQ(r.exit_code, 3.0);
  EXPECT_EQ(r.safe_state_confirmed, 0.0);
  EXPECT_EQ(r.stop_message.rfind("write of set 6 (samples 60-69) failed: device error: comedi_data_write: fake AO "
                                 "failure; the safe command's write failed: device error: comedi_data_write: fake AO "
                                 "failure; the emergency write of the safe command failed", 0), 0u)
      << r.stop_message;
  EXPECT_EQ(r.loop_flags.size(), 70u);
}

}  // namespace
}  // namespace stc::hal
