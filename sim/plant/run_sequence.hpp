#pragma once
// The rig's run sequence (§3.2.1, docs/reference.md): ambient readings of every transducer and the thermocouple;
// the vacuum-tank valve opened (the duct and the chamber drain towards the tank); the high-pressure valve
// opened and the tunnel started — the tare phase, ≈ 2 s of flow with the ramp down, whose time average is
// the tare pressure P_Tare,i; then the ramp deployed, from which the ramp program runs. The tunnel's
// starting transient (the starting shock crossing the test section, ≈ 10 ms) is not modelled: the flow
// begins as the started tare flow.
#include <optional>

#include "sim/plant/plant.hpp"
#include "sim/plant/sampled_plant.hpp"

namespace stc::sim {

enum class RunPhase { ambient = 0, vacuum = 1, tare = 2, deployed = 3 };

struct RunSequenceConfig {
  double ambient_s = 1.0;        ///< readings at ambient, both valves shut
  double vacuum_s = 1.0;         ///< the vacuum valve open, no flow yet
  double tare_s = 2.0;           ///< flow with the ramp down (§3.2.1: "approximately two seconds")
  double tare_ramp_deg = 0.0;    ///< "the ramp is not deployed"
  double ambient_psia = 14.4;    ///< the room (the bleed hole's ambient, docs/physics.md §2)
  double ambient_R = 530.0;
  double vacuum_psia = 1.0;      ///< what the duct drains towards with the vacuum valve open
  double vacuum_tau_s = 0.3;     ///< the draining's time constant
};

/// A Plant driven through the run sequence. Times count from the start of the ambient phase; the ramp
/// program's commands apply from the deployment on (before it the ramp is held at tare_ramp_deg). As a
/// SampledPlant it stands in for the plant behind the sim backend (a scenario with ambient and vacuum phases).
class RunSequence final : public SampledPlant {
 public:
  RunSequence(const PlantConfig& plant, const RunSequenceConfig& sequence);

  void reset();
  /// SampledPlant: the sequence from its start; the ramp rests at tare_ramp_deg whatever `command_deg`, and
  /// the transducers' streams always start afresh.
  void reset(double /*command_deg*/, bool /*keep_transducers*/) override { reset(); }
  /// One sample; `command_deg` is used only once the ramp is deployed.
  void step(double command_deg) override;

  double time_s() const override { return t_s_; }
  RunPhase phase() const { return phase_; }
  double deploy_time_s() const { return cfg_.ambient_s + cfg_.vacuum_s + cfg_.tare_s; }
  double flow_start_s() const { return cfg_.ambient_s + cfg_.vacuum_s; }
  const DaqFrame& read() const override { return plant_.read(); }
  /// The flow's truth once the flow runs; before it, no train and every port at the phase's pressure.
  FlowTruth truth() const override;
  double phi_deg() const override { return plant_.phi_deg(); }
  double phi_meas_deg() const { return plant_.phi_meas_deg(); }
  Plant& plant() { return plant_; }

 private:
  double pre_flow_psia(double t_s) const;
  RunSequenceConfig cfg_;
  Plant plant_;
  double dt_s_;
  long k_ = 0;
  double t_s_ = 0.0;
  RunPhase phase_ = RunPhase::ambient;
};

}  // namespace stc::sim
