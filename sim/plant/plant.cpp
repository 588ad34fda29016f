#include "sim/plant/plant.hpp"

#include "sim/flow/captured_flow.hpp"

namespace stc::sim {

/// The flow's inputs: the actuator's angle inside the current sample interval, the P0 set point.
class Plant::Inputs final : public FlowInputs {
 public:
  Inputs(const DelayedRampActuator& act, double p0_psia) : act_(act), p0_(p0_psia) {}
  double phi_deg(double t_s) const override {
    // CVODE evaluates inside [t_k, t_{k+1}] only (a stop time at every sample); the mode logic asks at t_{k+1}.
    const double lo = act_.interval_begin_s(), hi = act_.interval_end_s();
    return act_.phi_deg(t_s < lo ? lo : (t_s > hi ? hi : t_s));
  }
  double p0_set_psia(double) const override { return p0_; }

 private:
  const DelayedRampActuator& act_;
  double p0_;
};

Plant::Plant(const PlantConfig& config)
    : cfg_(config),
      actuator_(config.actuator),
      inputs_(std::make_unique<Inputs>(actuator_, config.op.p0_psia)),
      flow_(std::make_unique<CapturedFlow>(config.flow)) {
  flow_->set_inputs(inputs_.get());
}

Plant::~Plant() = default;

void Plant::reset(double command_deg) {
  actuator_.reset(0.0, command_deg);
  flow_->reset(cfg_.op);
  flow_->restart();  // the formation switch sees the ramp's angle
}

void Plant::step(double command_deg) {
  actuator_.begin_sample(command_deg);
  flow_->advance_to(actuator_.interval_end_s());
}

double Plant::time_s() const { return flow_->time_s(); }
double Plant::phi_deg() const { return actuator_.phi_deg(actuator_.interval_end_s()); }
double Plant::phi_meas_deg() const { return actuator_.measured_deg(actuator_.interval_end_s()); }

}  // namespace stc::sim
