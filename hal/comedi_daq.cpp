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

ComediDaq::ComediDaq(const ComediConfig& config, std::size_t samples_per_set, const ComediApi& api)
    : cfg_(config), n_(samples_per_set), api_(api) {
  if (n_ < 1) throw std::invalid_argument("samples_per_set must be >= 1");
  errno = 0;
  dev_ = api_.open(cfg_.device.c_str());
  if (!dev_) {
    const int e = errno;
    throw std::runtime_error("cannot open the DAQ device '" + cfg_.device + "': " +
                             (e ? std::strerror(e) : "comedi_open failed") +
                             " (is the board's comedi driver loaded, e.g. `comedi_config " + cfg_.device +
                             " ni_pcimio`, and may this user read and write the device file?)");
  }
  const int ai = cfg_.ai_subdevice >= 0 ? cfg_.ai_subdevice : api_.find_subdevice_by_type(dev_, COMEDI_SUBD_AI, 0);
  const int ao = cfg_.ao_subdevice >= 0 ? cfg_.ao_subdevice : api_.find_subdevice_by_type(dev_, COMEDI_SUBD_AO, 0);
  if (ai < 0) fail("no analog-input subdevice");
  if (ao < 0) fail("no analog-output subdevice");
  ai_ = static_cast<unsigned>(ai);
  ao_ = static_cast<unsigned>(ao);
  const int nch = api_.get_n_channels(dev_, ai_);
  const int flags = api_.get_subdevice_flags(dev_, ai_);
  lsampl_ = flags >= 0 && (flags & SDF_LSAMPL);
  for (std::size_t c = 0; c < kChannels; ++c) {
    if (nch < 0 || cfg_.ai_channel[c] >= static_cast<unsigned>(nch))
      fail("analog input channel " + std::to_string(cfg_.ai_channel[c]) + " (logical " + std::to_string(c) +
           ") does not exist; the subdevice has " + std::to_string(nch));
    comedi_range* r = api_.get_range(dev_, ai_, cfg_.ai_channel[c], cfg_.ai_range[c]);
    if (!r) fail("analog input channel " + std::to_string(cfg_.ai_channel[c]) + " has no range " + std::to_string(cfg_.ai_range[c]));
    range_.push_back(r);
    maxdata_.push_back(api_.get_maxdata(dev_, ai_, cfg_.ai_channel[c]));
    chanlist_.push_back(CR_PACK(cfg_.ai_channel[c], cfg_.ai_range[c], static_cast<unsigned>(cfg_.aref)));
  }
  ao_range_ = api_.get_range(dev_, ao_, cfg_.ao_channel, cfg_.ao_range);
  if (!ao_range_) fail("analog output channel " + std::to_string(cfg_.ao_channel) + " has no range " + std::to_string(cfg_.ao_range));
  ao_max_ = api_.get_maxdata(dev_, ao_, cfg_.ao_channel);
  buf_.resize(n_ * kChannels * (lsampl_ ? sizeof(lsampl_t) : sizeof(sampl_t)));
}

ComediDaq::~ComediDaq() {
  stop();
  if (dev_) api_.close(dev_);
}

lsampl_t ComediDaq::ao_code(double deg) const noexcept {
  double v = cfg_.ao_volts_at_zero_deg + cfg_.ao_volts_per_deg * deg;
  if (v < ao_range_->min) v = ao_range_->min;
  if (v > ao_range_->max) v = ao_range_->max;
  return api_.from_phys(v, ao_range_, ao_max_);
}

void ComediDaq::start(const control::Command& initial) {
  if (api_.data_write(dev_, ao_, cfg_.ao_channel, cfg_.ao_range, AREF_GROUND, ao_code(initial.phi_cmd_deg)) < 0)
    fail("cannot write the ramp command");
  const unsigned period_ns = static_cast<unsigned>(std::llround(1e9 / cfg_.sample_rate_hz));
  std::memset(&cmd_, 0, sizeof cmd_);
  if (api_.get_cmd_generic_timed(dev_, ai_, &cmd_, kChannels, period_ns) < 0)
    fail("the analog-input subdevice cannot scan " + std::to_string(kChannels) + " channels hardware-timed");
  cmd_.chanlist = chanlist_.data();
  cmd_.chanlist_len = kChannels;
  cmd_.scan_end_arg = kChannels;
  cmd_.stop_src = TRIG_NONE;
  cmd_.stop_arg = 0;
  cmd_.flags |= CMDF_WAKE_EOS;  // wake the reader at every scan
  int rc = 0;
  for (int i = 0; i < 3 && (rc = api_.command_test(dev_, &cmd_)) > 0; ++i) {
  }
  if (rc != 0) fail("the board refused the scan command (comedi_command_test returned " + std::to_string(rc) + ")");
  if (cmd_.scan_begin_arg != period_ns)
    fail("the board cannot scan at " + std::to_string(cfg_.sample_rate_hz) + " Hz exactly (it offers a " +
         std::to_string(cmd_.scan_begin_arg) + " ns period)");
  if (api_.command(dev_, &cmd_) < 0) fail("cannot start the scan");
  running_ = true;
  scans_ = 0;
}

IoStatus ComediDaq::read(std::span<Reading> out, std::span<Truth>) noexcept {
  const std::size_t bytes = out.size() * kChannels * (lsampl_ ? sizeof(lsampl_t) : sizeof(sampl_t));
  if (bytes > buf_.size()) return IoStatus::device_error;
  std::size_t got = 0;
  const int fd = api_.fileno(dev_);
  while (got < bytes) {
    const ssize_t r = api_.read(fd, buf_.data() + got, bytes - got);
    if (r < 0 && errno == EINTR) {
      if (got == 0) return IoStatus::interrupted;
      continue;
    }
    if (r <= 0) return IoStatus::device_error;  // 0: the command stopped (buffer overflow); < 0: an error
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
  const int rc = api_.data_write(dev_, ao_, cfg_.ao_channel, cfg_.ao_range, AREF_GROUND,
                                 ao_code(commands.back().phi_cmd_deg));
  return rc < 0 ? IoStatus::device_error : IoStatus::ok;
}

void ComediDaq::emergency(const control::Command& c) noexcept {
  api_.data_write(dev_, ao_, cfg_.ao_channel, cfg_.ao_range, AREF_GROUND, ao_code(c.phi_cmd_deg));
}

void ComediDaq::stop() noexcept {
  if (running_ && dev_) api_.cancel(dev_, ai_);
  running_ = false;
}

}  // namespace stc::hal
