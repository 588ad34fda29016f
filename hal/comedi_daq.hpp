#pragma once
// The `comedi` backend (STC_DAQ=comedi; Debian libcomedi-dev; NI PXI-6259 / 6070E through comedi's
// ni_pcimio driver, docs/notes.md). Analog input: one hardware-timed streaming command over the 17 channels of
// the rig file's channel map at the loop rate (scan_begin TRIG_TIMER, stop TRIG_NONE, CMDF_WAKE_EOS), read
// N scans per set from the device file: the board's clock paces the loop (paced() is true). Codes become
// volts with comedi_to_phys (out-of-range → NaN, a dropout) and volts become psia/°R/deg with the rig file's
// calibration. Analog output: the ramp command, volts = volts_at_zero_deg + volts_per_deg · deg, written
// synchronously with comedi_data_write; with N > 1 the set's last command is written (the rig's actuator
// computer played all N — a buffered AO command would be the next step).
//
// Every comedilib call goes through ComediApi, a table of function pointers: real_comedi_api() is comedilib,
// tests substitute a fake device. Every return is checked: at construction and start() a failure is a
// std::runtime_error naming the call and comedi's own words (a missing /dev/comedi0 says what to check), the
// device handle (ComediDevice) closed however construction ends; on the loop's path a failed read or write is
// IoStatus::device_error with the call and comedi's (or the system's) words in fault(), and a failed emergency
// write is reported the same way (emergency_fault()), so the loop can say that the ramp may not be retracted.
#include <comedilib.h>

#include <string>
#include <sys/types.h>
#include <vector>

#include <atomic>

#include "hal/comedi_config.hpp"
#include "hal/comedi_device.hpp"
#include "hal/daq.hpp"
#include "hal/fault_text.hpp"

namespace stc::hal {

struct ComediApi {
  comedi_t* (*open)(const char*);
  int (*close)(comedi_t*);
  int (*find_subdevice_by_type)(comedi_t*, int, unsigned);
  int (*get_subdevice_flags)(comedi_t*, unsigned);
  int (*get_n_channels)(comedi_t*, unsigned);
  lsampl_t (*get_maxdata)(comedi_t*, unsigned, unsigned);
  comedi_range* (*get_range)(comedi_t*, unsigned, unsigned, unsigned);
  int (*get_cmd_generic_timed)(comedi_t*, unsigned, comedi_cmd*, unsigned, unsigned);
  int (*command_test)(comedi_t*, comedi_cmd*);
  int (*command)(comedi_t*, comedi_cmd*);
  int (*cancel)(comedi_t*, unsigned);
  int (*fileno)(comedi_t*);
  ssize_t (*read)(int, void*, size_t);
  int (*data_write)(comedi_t*, unsigned, unsigned, unsigned, unsigned, lsampl_t);
  double (*to_phys)(lsampl_t, comedi_range*, lsampl_t);
  lsampl_t (*from_phys)(double, comedi_range*, lsampl_t);
  int (*errno_)();
  const char* (*strerror)(int);
};

ComediApi real_comedi_api();

class ComediDaq final : public Daq {
 public:
  /// Opens the device and checks the subdevices and channels (std::runtime_error on failure).
  ComediDaq(const ComediConfig& config, std::size_t samples_per_set, const ComediApi& api = real_comedi_api());
  ~ComediDaq() override;
  ComediDaq(const ComediDaq&) = delete;
  ComediDaq& operator=(const ComediDaq&) = delete;
  std::string_view name() const noexcept override { return "comedi"; }
  double period_s() const noexcept override { return 1.0 / cfg_.sample_rate_hz; }
  bool paced() const noexcept override { return true; }
  /// Writes `initial`, sets up and starts the AI scan (std::runtime_error when the board refuses it).
  void start(const control::Command& initial) override;
  IoStatus read(std::span<Reading> out, std::span<Truth> truth) noexcept override;
  IoStatus write(std::span<const control::Command> commands) noexcept override;
  IoStatus emergency(const control::Command& c) noexcept override;
  void stop() noexcept override;
  std::string_view fault() const noexcept override { return fault_.view(); }
  std::string_view emergency_fault() const noexcept override;

  const comedi_cmd& scan_command() const noexcept { return cmd_; }
  const std::vector<unsigned>& chanlist() const noexcept { return chanlist_; }
  lsampl_t ao_code(double deg) const noexcept;  ///< the AO code for a ramp angle (clamped to the range)

 private:
  [[noreturn]] void fail(const std::string& what) const;
  unsigned subdevice(int configured, int type, const char* what) const;
  void check_ai_channels();
  void check_ao();
  /// The call that failed and comedi's words for it, into `out` (no allocation: the real-time path).
  void describe(const char* call, FaultText& out) const noexcept;
  ComediConfig cfg_;
  std::size_t n_;
  ComediApi api_;
  ComediDevice dev_;
  unsigned ai_ = 0, ao_ = 0;
  bool lsampl_ = false, running_ = false;
  std::vector<lsampl_t> maxdata_;
  std::vector<comedi_range*> range_;
  lsampl_t ao_max_ = 0;
  comedi_range* ao_range_ = nullptr;
  comedi_cmd cmd_{};
  std::vector<unsigned> chanlist_;
  std::vector<unsigned char> buf_;
  double t_s_ = 0.0;
  std::uint64_t scans_ = 0;
  FaultText fault_;  // the last failed read or write (the loop's thread)
  // The first failed emergency write's words: whichever thread (the loop, the watchdog) fails first claims the
  // buffer and publishes it; later failures keep it.
  FaultText emergency_fault_;
  std::atomic<bool> emergency_claimed_{false}, emergency_ready_{false};
};

}  // namespace stc::hal
