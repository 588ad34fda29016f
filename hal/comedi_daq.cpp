// The comedi backend (hal/comedi_daq.hpp holds the contract): comedilib bound into ComediApi, the device opened and its
// channels and ranges checked at construction, a hardware-timed scan started at exactly the loop period (else refused),
// and each read unpacked into codes, volts (NaN: a dropout) and a Sample.
#include "hal/comedi_daq.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace stc::hal {

namespace {
ssize_t sys_read(int fd, void* b, size_t n) { return ::read(fd, b, n); }
}  // namespace

ComediApi real_comedi_api() {
  ComediApi a{};
  a.open = comedi_open;
  a.close = comedi_close;
  a.find_subdevice_by_type = comedi_find_subdevice_by_type;
  a.get_subdevice_flags = comedi_get_subdevice_flags;
  a.get_n_channels = comedi_get_n_channels;
  a.get_maxdata = comedi_get_maxdata;
  a.get_range = comedi_get_range;
  a.get_cmd_generic_timed = comedi_get_cmd_generic_timed;
  a.command_test = comedi_command_test;
  a.command = comedi_command;
  a.cancel = comedi_cancel;
  a.fileno = comedi_fileno;
  a.read = sys_read;
  a.data_write = comedi_data_write;
  a.to_phys = comedi_to_phys;
  a.from_phys = comedi_from_phys;
  a.errno_ = comedi_errno;
  a.strerror = comedi_strerror;
  comedi_set_global_oor_behavior(COMEDI_OOR_NAN);  // out-of-range codes read as NaN (a dropout)
  return a;
}

void ComediDaq::fail(const std::string& what) const {
  const int e = api_.errno_ ? api_.errno_() : 0;
  throw std::runtime_error("comedi device '" + cfg_.device + "': " + what +
                           (api_.strerror ? std::string(": ") + api_.strerror(e) : std::string()));
}

void ComediDaq::describe(const char* call, FaultText& out) const noexcept {
  const char* words = api_.strerror ? api_.strerror(api_.errno_ ? api_.errno_() : 0) : nullptr;
  out.set(call, words ? words : "no message");
}

unsigned ComediDaq::subdevice(int configured, int type, const char* what) const {
  const int s = configured >= 0 ? configured : api_.find_subdevice_by_type(dev_.get(), type, 0);
  if (s < 0) fail(std::string("no ") + what + " subdevice");
  return static_cast<unsigned>(s);
}

void ComediDaq::check_ai_channels() {
  const int nch = api_.get_n_channels(dev_.get(), ai_);
  if (nch < 0) fail("comedi_get_n_channels failed on the analog-input subdevice " + std::to_string(ai_));
  const int flags = api_.get_subdevice_flags(dev_.get(), ai_);
  if (flags < 0) fail("comedi_get_subdevice_flags failed on the analog-input subdevice " + std::to_string(ai_));
  lsampl_ = (flags & SDF_LSAMPL) != 0;
  for (std::size_t c = 0; c < kChannels; ++c) {
    const unsigned ch = cfg_.ai_channel[c];
    if (ch >= static_cast<unsigned>(nch))
      fail("analog input channel " + std::to_string(ch) + " (logical " + std::to_string(c) +
           ") does not exist; the subdevice has " + std::to_string(nch));
    comedi_range* r = api_.get_range(dev_.get(), ai_, ch, cfg_.ai_range[c]);
    if (!r) fail("analog input channel " + std::to_string(ch) + " has no range " + std::to_string(cfg_.ai_range[c]));
    const lsampl_t max = api_.get_maxdata(dev_.get(), ai_, ch);
    if (max == 0) fail("comedi_get_maxdata failed on analog input channel " + std::to_string(ch));
    range_.push_back(r);
    maxdata_.push_back(max);
    chanlist_.push_back(CR_PACK(ch, cfg_.ai_range[c], static_cast<unsigned>(cfg_.aref)));
  }
}

void ComediDaq::check_ao() {
  const int nch = api_.get_n_channels(dev_.get(), ao_);
  if (nch < 0) fail("comedi_get_n_channels failed on the analog-output subdevice " + std::to_string(ao_));
  if (cfg_.ao_channel >= static_cast<unsigned>(nch))
    fail("analog output channel " + std::to_string(cfg_.ao_channel) + " does not exist; the subdevice has " +
         std::to_string(nch));
  ao_range_ = api_.get_range(dev_.get(), ao_, cfg_.ao_channel, cfg_.ao_range);
  if (!ao_range_) fail("analog output channel " + std::to_string(cfg_.ao_channel) + " has no range " + std::to_string(cfg_.ao_range));
  ao_max_ = api_.get_maxdata(dev_.get(), ao_, cfg_.ao_channel);
  if (ao_max_ == 0) fail("comedi_get_maxdata failed on analog output channel " + std::to_string(cfg_.ao_channel));
}

ComediDaq::ComediDaq(const ComediConfig& config, std::size_t samples_per_set, const ComediApi& api)
    : cfg_(config), n_(samples_per_set), api_(api), dev_(api_.open, api_.close, cfg_.device) {
  if (n_ < 1) throw std::invalid_argument("samples_per_set must be >= 1");  // dev_ closes itself
  ai_ = subdevice(cfg_.ai_subdevice, COMEDI_SUBD_AI, "analog-input");
  ao_ = subdevice(cfg_.ao_subdevice, COMEDI_SUBD_AO, "analog-output");
  check_ai_channels();
  check_ao();
  buf_.resize(n_ * kChannels * (lsampl_ ? sizeof(lsampl_t) : sizeof(sampl_t)));
}

ComediDaq::~ComediDaq() {
  stop();
  dev_.close();  // a failed close leaves nothing to undo: the handle is released either way
}

lsampl_t ComediDaq::ao_code(double deg) const noexcept {
  double v = cfg_.ao_volts_at_zero_deg + cfg_.ao_volts_per_deg * deg;
  if (v < ao_range_->min) v = ao_range_->min;
  if (v > ao_range_->max) v = ao_range_->max;
  return api_.from_phys(v, ao_range_, ao_max_);
}

void ComediDaq::start(const control::Command& initial) {
  if (api_.data_write(dev_.get(), ao_, cfg_.ao_channel, cfg_.ao_range, AREF_GROUND, ao_code(initial.phi_cmd_deg)) < 0)
    fail("cannot write the ramp command (comedi_data_write)");
  const unsigned period_ns = static_cast<unsigned>(std::llround(1e9 / cfg_.sample_rate_hz));
  std::memset(&cmd_, 0, sizeof cmd_);
  if (api_.get_cmd_generic_timed(dev_.get(), ai_, &cmd_, kChannels, period_ns) < 0)
    fail("the analog-input subdevice cannot scan " + std::to_string(kChannels) + " channels hardware-timed");
  cmd_.chanlist = chanlist_.data();
  cmd_.chanlist_len = kChannels;
  cmd_.scan_end_arg = kChannels;
  cmd_.stop_src = TRIG_NONE;
  cmd_.stop_arg = 0;
  cmd_.flags |= CMDF_WAKE_EOS;  // wake the reader at every scan
  int rc = 0;
  for (int i = 0; i < 3 && (rc = api_.command_test(dev_.get(), &cmd_)) > 0; ++i) {
  }
  if (rc < 0) fail("comedi_command_test failed");
  if (rc != 0) fail("the board refused the scan command (comedi_command_test returned " + std::to_string(rc) + ")");
  if (cmd_.scan_begin_arg != period_ns)
    fail("the board cannot scan at " + std::to_string(cfg_.sample_rate_hz) + " Hz exactly (it offers a " +
         std::to_string(cmd_.scan_begin_arg) + " ns period)");
  if (api_.command(dev_.get(), &cmd_) < 0) fail("cannot start the scan (comedi_command)");
  running_ = true;
  scans_ = 0;
}

IoStatus ComediDaq::read(std::span<Reading> out, std::span<Truth>) noexcept {
  const std::size_t bytes = out.size() * kChannels * (lsampl_ ? sizeof(lsampl_t) : sizeof(sampl_t));
  if (bytes > buf_.size()) {
    fault_.set("read: more samples than the set's buffer holds");
    return IoStatus::device_error;
  }
  std::size_t got = 0;
  const int fd = api_.fileno(dev_.get());
  if (fd < 0) {
    describe("comedi_fileno: ", fault_);
    return IoStatus::device_error;
  }
  while (got < bytes) {
    errno = 0;
    const ssize_t r = api_.read(fd, buf_.data() + got, bytes - got);
    if (r < 0 && errno == EINTR) {
      if (got == 0) return IoStatus::interrupted;
      continue;
    }
    if (r == 0) {  // the command stopped: the board's buffer overflowed, or it was cancelled
      fault_.set("read: the scan stopped (end of the acquisition: a buffer overflow or a cancelled command)");
      return IoStatus::device_error;
    }
    if (r < 0) {
      fault_.set("read: ", std::strerror(errno));
      return IoStatus::device_error;
    }
    got += static_cast<std::size_t>(r);
  }
  IoStatus st = IoStatus::ok;
  for (std::size_t j = 0; j < out.size(); ++j) {
    Reading& rd = out[j];
    for (std::size_t c = 0; c < kChannels; ++c) {
      const std::size_t i = j * kChannels + c;
      lsampl_t code;
      if (lsampl_) std::memcpy(&code, buf_.data() + i * sizeof(lsampl_t), sizeof code);
      else {
        sampl_t s;
        std::memcpy(&s, buf_.data() + i * sizeof(sampl_t), sizeof s);
        code = s;
      }
      rd.counts[c] = static_cast<std::int32_t>(code);
      rd.volts[c] = api_.to_phys(code, range_[c], maxdata_[c]);
      if (std::isnan(rd.volts[c])) st = IoStatus::dropout;
    }
    ++scans_;
    cfg_.channels.to_sample(static_cast<double>(scans_) / cfg_.sample_rate_hz, rd.volts, rd.sample);
  }
  return st;
}

IoStatus ComediDaq::write(std::span<const control::Command> commands) noexcept {
  if (commands.empty()) return IoStatus::ok;
  const int rc = api_.data_write(dev_.get(), ao_, cfg_.ao_channel, cfg_.ao_range, AREF_GROUND,
                                 ao_code(commands.back().phi_cmd_deg));
  if (rc >= 0) return IoStatus::ok;
  describe("comedi_data_write: ", fault_);
  return IoStatus::device_error;
}

IoStatus ComediDaq::emergency(const control::Command& c) noexcept {
  const int rc = api_.data_write(dev_.get(), ao_, cfg_.ao_channel, cfg_.ao_range, AREF_GROUND, ao_code(c.phi_cmd_deg));
  if (rc >= 0) return IoStatus::ok;
  if (!emergency_claimed_.exchange(true, std::memory_order_acq_rel)) {
    describe("comedi_data_write (emergency): ", emergency_fault_);
    emergency_ready_.store(true, std::memory_order_release);
  }
  return IoStatus::device_error;
}

std::string_view ComediDaq::emergency_fault() const noexcept {
  return emergency_ready_.load(std::memory_order_acquire) ? emergency_fault_.view() : std::string_view();
}

void ComediDaq::stop() noexcept {
  // A cancel that fails leaves the scan running until the device is closed (the destructor): nothing more to do.
  if (running_ && dev_.get()) (void)api_.cancel(dev_.get(), ai_);
  running_ = false;
}

}  // namespace stc::hal
