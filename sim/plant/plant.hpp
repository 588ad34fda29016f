#pragma once
// The plant as a DAQ sees it, sample by sample (DESIGN.md, `stc::sim::Plant`): the ramp actuator (Eq 3.1 with
// its delay, sim/actuator) driven by the command held over each sample, feeding the flow solver a C¹ angle.
// This first cut carries the actuator and the flow; the stochastic forcing, the transducer chain and the run
// sequence join it in the rest of plant part 2.
#include <memory>

#include "sim/actuator/delayed_ramp_actuator.hpp"
#include "sim/flow/flow_config.hpp"
#include "sim/flow/flow_solver.hpp"

namespace stc::sim {

struct PlantConfig {
  FlowConfig flow;
  RampActuatorParams actuator;
  OperatingPoint op;
};

class Plant {
 public:
  explicit Plant(const PlantConfig& config);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  /// The started tare flow at the operating point, the ramp at rest under `command_deg`, t = 0.
  void reset(double command_deg);
  /// One sample: the command issued at t_k is held (through the delay) and the plant advances to t_{k+1}.
  void step(double command_deg);

  double time_s() const;
  FlowTruth truth() const { return flow_->truth(); }
  double phi_deg() const;       ///< the ramp's true angle now
  double phi_meas_deg() const;  ///< what its sensor reads now
  const FlowSolver& flow() const { return *flow_; }

 private:
  class Inputs;
  PlantConfig cfg_;
  DelayedRampActuator actuator_;
  std::unique_ptr<Inputs> inputs_;
  std::unique_ptr<FlowSolver> flow_;
};

}  // namespace stc::sim
