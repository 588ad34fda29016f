// A fault on the loop's path as the run log records it (the sim build's fakes through runner::run_with): the rows up
// to the fault, the failed set flagged, and the finishing attributes stop_reason, stop_message,
// safe_state_confirmed and exit_code; the stderr line of stc run and stc-rig (runner::stop_line).
#include <gtest/gtest.h>

#include "fakes.hpp"
#include "tests/hal/fault_run.hpp"

namespace stc::hal {
namespace {

TEST(FaultLog, AWriteFailureIsLoggedWithItsReasonAndTheRowsUpToIt) {
  test::FakeDaq daq;
  daq.fault_text = "fake AO: cable unplugged";
  daq.on_write = [](std::uint64_t w) { return w == 3 ? IoStatus::device_error : IoStatus::ok; };
  const test::LoggedStop r = test::run_logged(daq, "write");
  EXPECT_EQ(r.stop_reason, "device_error");
  EXPECT_EQ(r.stop_message, "write of set 3 (samples 30-39) failed: device error: fake AO: cable unplugged");
  EXPECT_EQ(r.safe_state_confirmed, 1.0);
  EXPECT_EQ(r.exit_code, 1.0);
  ASSERT_EQ(r.loop_flags.size(), 40u);
  for (std::size_t k = 0; k < 40; ++k)
    EXPECT_EQ((static_cast<std::uint32_t>(r.loop_flags[k]) & kLoopWriteError) != 0, k >= 30) << k;
  EXPECT_EQ(r.phi_cmd_deg.back(), 17.0);  // what was computed for the failed set
  EXPECT_EQ(daq.writes.back(), std::vector<double>(10, 0.0));  // the safe angle written for a whole set
  EXPECT_EQ(daq.emergency_deg, 0.0);
  EXPECT_EQ(runner::stop_line(r.result).rfind("stopped (device_error: write of set 3 (samples 30-39) failed: device "
                                              "error: fake AO: cable unplugged) after 40 samples; ramp commanded to "
                                              "0 deg; log finalised: ", 0), 0u)
      << runner::stop_line(r.result);
}

TEST(FaultLog, AReadFailureIsLoggedWithItsReason) {
  test::FakeDaq daq;
  daq.fault_text = "fake AI: overflow";
  daq.on_read = [](std::uint64_t set) { return set == 6 ? IoStatus::device_error : IoStatus::ok; };
  const test::LoggedStop r = test::run_logged(daq, "read");
  EXPECT_EQ(r.stop_reason, "device_error");
  EXPECT_EQ(r.stop_message, "read of set 6 (samples 60-69) failed: device error: fake AI: overflow");
  EXPECT_EQ(r.exit_code, 1.0);
  EXPECT_EQ(r.loop_flags.size(), 60u);
}

TEST(FaultLog, AFailedEmergencyWriteSaysTheSafeStateWasNotConfirmed) {
  test::FakeDaq daq;
  daq.fault_text = "fake AO: gone";
  daq.on_write = [](std::uint64_t w) { return w >= 5 ? IoStatus::device_error : IoStatus::ok; };
  daq.emergency_status = IoStatus::device_error;
  const test::LoggedStop r = test::run_logged(daq, "emergency");
  EXPECT_EQ(r.stop_reason, "device_error");
  EXPECT_EQ(r.safe_state_confirmed, 0.0);
  EXPECT_EQ(r.exit_code, 3.0);
  EXPECT_EQ(r.result.summary.exit_code(), 3);
  EXPECT_NE(r.stop_message.find("the emergency write of the safe command failed: device error: fake AO: gone; the "
                                "safe state may not have been reached"), std::string::npos) << r.stop_message;
  EXPECT_NE(runner::stop_line(r.result).find("NOT confirmed by the device"), std::string::npos);
  EXPECT_EQ(r.loop_flags.size(), 60u);  // sets 0-5, the failed write the 6th
}

TEST(FaultLog, ACompletedRunHasNoStopMessage) {
  test::FakeDaq daq;
  const test::LoggedStop r = test::run_logged(daq, "completed");
  EXPECT_EQ(r.stop_reason, "completed");
  EXPECT_EQ(r.stop_message, " ");  // an empty text attribute is stored as one space
  EXPECT_EQ(r.safe_state_confirmed, 1.0);
  EXPECT_EQ(r.exit_code, 0.0);
  EXPECT_EQ(r.loop_flags.size(), 100u);
}

}  // namespace
}  // namespace stc::hal
