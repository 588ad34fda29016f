#include "hal/sim_daq.hpp"

#include <cmath>

#include "core/error.hpp"

namespace stc::hal {

SimDaq::SimDaq(const SimDaqConfig& config) : cfg_(config) {
  require_param(cfg_.samples_per_set >= 1 && cfg_.samples_per_set <= 1000, "samples_per_set",
                static_cast<double>(cfg_.samples_per_set), "1 <= samples_per_set <= 1000");
  if (cfg_.reduced) plant_ = std::make_unique<sim::ReducedPlant>(cfg_.plant, cfg_.reduced);
  else plant_ = std::make_unique<sim::Plant>(cfg_.plant);
  ao_.assign(cfg_.samples_per_set, 0.0);
}

void SimDaq::start(const control::Command& initial) {
  plant_->reset(initial.phi_cmd_deg);
  ao_.assign(cfg_.samples_per_set, initial.phi_cmd_deg);
  last_applied_deg_ = initial.phi_cmd_deg;
  emergency_ = false;
  failed_ = false;
}

IoStatus SimDaq::read(std::span<Reading> out, std::span<Truth> truth) noexcept {
  if (failed_) return IoStatus::device_error;
  IoStatus status = IoStatus::ok;
  for (std::size_t j = 0; j < out.size(); ++j) {
    double cmd = ao_[j % ao_.size()];
    double held = cmd;  // what the output holds after this sample (the glitch's dip is not held)
    if (cfg_.set_boundary_glitch && j == 0) {
      held = last_applied_deg_;
      cmd = held - cfg_.glitch_deg;
    }
    if (emergency_.load(std::memory_order_relaxed)) cmd = held = emergency_deg_.load(std::memory_order_relaxed);
    try {
      plant_->step(cmd);
    } catch (...) {  // a solver failure: the device is gone, the loop goes safe
      failed_ = true;
      return IoStatus::device_error;
    }
    last_applied_deg_ = held;
    const sim::DaqFrame& f = plant_->read();
    Reading& r = out[j];
    r.volts = f.volts;
    r.counts = f.counts;
    cfg_.channels.to_sample(plant_->time_s(), r.volts, r.sample);
    for (double v : r.volts)
      if (std::isnan(v)) status = IoStatus::dropout;
    if (j < truth.size()) {
      const sim::FlowTruth t = plant_->truth();
      Truth& o = truth[j];
      o.x_le_in = t.x_le_in;
      o.p_bp_psia = t.p_bp_psia;
      o.p0_psia = t.p0_psia;
      o.phi_deg = plant_->phi_deg();
      o.mdot_bleed_kg_s = t.mdot_bleed_kg_s;
      o.formed = t.formed;
      o.unstarted = t.unstarted;
      o.p_station_psia = t.p_station_psia;
    }
  }
  return status;
}

IoStatus SimDaq::write(std::span<const control::Command> commands) noexcept {
  for (std::size_t j = 0; j < ao_.size(); ++j)
    ao_[j] = commands.empty() ? ao_[j] : commands[j < commands.size() ? j : commands.size() - 1].phi_cmd_deg;
  return IoStatus::ok;
}

void SimDaq::emergency(const control::Command& c) noexcept {
  emergency_deg_.store(c.phi_cmd_deg, std::memory_order_relaxed);
  emergency_.store(true, std::memory_order_release);
}

}  // namespace stc::hal
