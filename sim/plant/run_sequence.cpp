// The run sequence of sim/plant/run_sequence.hpp: before the flow every transducer reads the ambient pressure, then its
// exponential fall towards the vacuum; when the valves open the plant is reset to the started tare flow, its
// transducers kept, and the command acts only once the ramp is deployed.
#include "sim/plant/run_sequence.hpp"

#include <cmath>

#include "core/error.hpp"

namespace stc::sim {

RunSequence::RunSequence(const PlantConfig& plant, const RunSequenceConfig& c)
    : cfg_(c), plant_(plant), dt_s_(plant.actuator.sample_period_s) {
  auto need = [](bool ok, const char* key, double v, const char* expected) { require_param(ok && std::isfinite(v), key, v, expected); };
  need(c.ambient_s >= 0, "ambient_s", c.ambient_s, ">= 0 s");
  need(c.vacuum_s >= 0, "vacuum_s", c.vacuum_s, ">= 0 s");
  need(c.tare_s >= 0, "tare_s", c.tare_s, ">= 0 s");
  need(c.ambient_psia > 0 && c.ambient_psia < 20, "ambient_psia", c.ambient_psia, "0 < ambient_psia < 20");
  need(c.vacuum_psia > 0 && c.vacuum_psia <= c.ambient_psia, "vacuum_psia", c.vacuum_psia, "0 < vacuum_psia <= ambient_psia");
  need(c.vacuum_tau_s > 0, "vacuum_tau_s", c.vacuum_tau_s, "> 0 s");
  need(c.ambient_R > 300 && c.ambient_R < 800, "ambient_R", c.ambient_R, "300 < ambient_R < 800");
}

void RunSequence::reset() {
  plant_.reset(cfg_.tare_ramp_deg);  // the transducers (and their gain errors) for the whole run
  k_ = 0;
  t_s_ = 0.0;
  phase_ = flow_start_s() > 0.0 ? RunPhase::ambient : (cfg_.tare_s > 0.0 ? RunPhase::tare : RunPhase::deployed);
}

double RunSequence::pre_flow_psia(double t_s) const {
  if (t_s <= cfg_.ambient_s) return cfg_.ambient_psia;
  const double tv = t_s - cfg_.ambient_s;
  return cfg_.vacuum_psia + (cfg_.ambient_psia - cfg_.vacuum_psia) * std::exp(-tv / cfg_.vacuum_tau_s);
}

void RunSequence::step(double command_deg) {
  ++k_;
  const double t_next = static_cast<double>(k_) * dt_s_;
  const double eps = 1e-9 * dt_s_;
  if (t_next <= flow_start_s() + eps) {
    phase_ = t_next <= cfg_.ambient_s + eps ? RunPhase::ambient : RunPhase::vacuum;
    plant_.sample_without_flow(pre_flow_psia(t_next), cfg_.ambient_R);
  } else {
    if (phase_ == RunPhase::ambient || phase_ == RunPhase::vacuum) {
      plant_.reset(cfg_.tare_ramp_deg, /*keep_transducers=*/true);  // the valves open: the flow starts
      phase_ = RunPhase::tare;
    }
    if (t_next > deploy_time_s() + eps) phase_ = RunPhase::deployed;
    plant_.step(phase_ == RunPhase::deployed ? command_deg : cfg_.tare_ramp_deg);
  }
  t_s_ = t_next;
}

FlowTruth RunSequence::truth() const {
  if (phase_ == RunPhase::tare || phase_ == RunPhase::deployed) {
    FlowTruth t = plant_.truth();
    t.t_s = t_s_;
    return t;
  }
  FlowTruth t;
  t.t_s = t_s_;
  t.x_le_in = plant_.flow().truth().x_le_in;  // no train: the hinge, as the solvers report it
  const double p = pre_flow_psia(t_s_);
  t.p0_psia = p;
  t.p_bp_psia = p;
  t.p_tank_psia = p;
  t.p_station_psia.fill(p);
  return t;
}

}  // namespace stc::sim
