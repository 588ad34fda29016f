#pragma once
// Test doubles for the loop: a Daq whose samples are a known function of the index, that records what was
// written and fails a chosen read, write or the emergency write (with a message of its own), and a controller
// that echoes its input so that delays and sets can be read off the commands.
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "hal/clock.hpp"
#include "hal/daq.hpp"
#include "hal/run_loop.hpp"

namespace stc::test {

class FakeDaq final : public hal::Daq {
 public:
  double period = 1e-3;
  std::uint64_t next = 0;               // samples delivered
  std::vector<std::size_t> read_sizes;  // one per read() call
  std::vector<std::vector<double>> writes;
  std::atomic<int> emergencies{0};
  double emergency_deg = -1.0;
  std::function<hal::IoStatus(std::uint64_t set)> on_read;  // a status to return (and side effects)
  std::function<hal::IoStatus(std::uint64_t write)> on_write;  // the status of the write-th write() call
  hal::IoStatus emergency_status = hal::IoStatus::ok;          // what emergency() returns
  std::string fault_text;                                      // what fault() says after a failure
  bool started = false, stopped = false;

  std::string_view name() const noexcept override { return "fake"; }
  double period_s() const noexcept override { return period; }
  void start(const control::Command&) override { started = true; }
  hal::IoStatus read(std::span<hal::Reading> out, std::span<hal::Truth>) noexcept override {
    const std::uint64_t set = read_sizes.size();
    read_sizes.push_back(out.size());
    if (on_read) {
      const hal::IoStatus s = on_read(set);
      if (s != hal::IoStatus::ok) return s;
    }
    for (auto& r : out) {
      r.sample.t_s = static_cast<double>(next) * period;
      r.sample.phi_meas_deg = static_cast<double>(next);  // the sample's index
      ++next;
    }
    return hal::IoStatus::ok;
  }
  hal::IoStatus write(std::span<const control::Command> c) noexcept override {
    std::vector<double> w;
    for (const auto& x : c) w.push_back(x.phi_cmd_deg);
    writes.push_back(w);
    return on_write ? on_write(writes.size() - 1) : hal::IoStatus::ok;
  }
  hal::IoStatus emergency(const control::Command& c) noexcept override {
    emergency_deg = c.phi_cmd_deg;
    ++emergencies;
    return emergency_status;
  }
  std::string_view fault() const noexcept override { return fault_text; }
  std::string_view emergency_fault() const noexcept override {
    return emergency_status == hal::IoStatus::ok ? std::string_view() : std::string_view(fault_text);
  }
  void stop() noexcept override { stopped = true; }
};

/// Commands φ = the sample's index (phi_meas_deg of FakeDaq) + 0.5; calls `hook(k)` at every tick.
class EchoController final : public control::Controller {
 public:
  std::function<void(std::uint64_t)> hook;
  std::uint64_t k = 0;
  std::vector<double> x_des_seen;
  bool request_safe_at_set = false;
  std::uint64_t request_safe_tick = ~0ull;
  std::string_view name() const noexcept override { return "echo"; }
  void reset() noexcept override { k = 0; }
  control::Command step(const control::Sample& s, double x_des) noexcept override {
    if (hook) hook(k);
    x_des_seen.push_back(x_des);
    control::Command c;
    c.phi_cmd_deg = s.phi_meas_deg + 0.5;
    c.request_safe = k == request_safe_tick;
    ++k;
    return c;
  }
  control::Command safe_command() const noexcept override {
    control::Command c;
    c.phi_cmd_deg = -7.0;  // recognisable
    c.flags = control::kCmdSafe;
    return c;
  }
  const control::Estimates& estimates() const noexcept override { return est_; }

 private:
  control::Estimates est_{};
};

/// Keeps the rows the loop logs.
class Rows final : public hal::TickSink {
 public:
  struct Row {
    std::uint64_t k;
    double cmd, x_des, phi_meas;
    std::uint32_t flags;
    double exec_cpu_s;
  };
  std::vector<Row> rows;
  void append(const hal::TickRecord& r) noexcept override {
    rows.push_back({r.k, r.command.phi_cmd_deg, r.x_des_in, r.reading->sample.phi_meas_deg, r.loop_flags, r.exec_cpu_s});
  }
};

}  // namespace stc::test
