#pragma once
// The plant as a DAQ sees it, sample by sample (docs/design.md, `stc::sim::Plant`): the ramp actuator (Eq 3.1 with
// its delay, sim/actuator) driven by the command held over each sample, feeding the flow solver a C¹ angle.
// It carries the actuator, the smooth stochastic forcing, the flow, the transducer chain, the hole and the P0
// profile; the rig's run sequence (ambient → vacuum → tare → ramp deployed) drives it (sim/plant/run_sequence.hpp).
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "sim/actuator/delayed_ramp_actuator.hpp"
#include "sim/flow/flow_config.hpp"
#include "sim/flow/flow_solver.hpp"
#include "sim/forcing/ornstein_uhlenbeck.hpp"
#include "sim/plant/sampled_plant.hpp"
#include "sim/transducers/transducer_chain.hpp"

namespace stc::sim {

/// Smooth stochastic forcing inside the ODE: Ornstein–Uhlenbeck processes as exact AR(1) knots (every
/// min(1 ms, τ/5)) with cubic Hermite interpolation, each from its own stream derived from `seed`. σ = 0 turns
/// one off. Off by default; the plant's values are the calibration's `unsteadiness` section
/// (scenario::calibrated_forcing, docs/fidelity.md).
struct ForcingConfig {
  double throat_sigma = 0.0;    ///< n_A, relative: the separated ramp flow's effective-area fluctuation
  double throat_tau_s = 0.01;   ///< its correlation time (separated-interaction unsteadiness: 0.3–3 ms)
  double p0_sigma = 0.0;        ///< regulator noise on the P0 set point, relative
  double p0_tau_s = 0.05;       ///< its correlation time
  std::uint64_t seed = 1;
};

/// Disturbance II (§6.7.2): the P0 set point lowered along a profile of (time s, psia) points, joined by
/// C¹ smoothsteps (the flow's inputs must be smooth); before the first point and after the last it holds.
/// Empty: P0 stays at the operating point.
struct P0Profile {
  std::vector<std::pair<double, double>> points;
  double at(double t_s, double fallback_psia) const;
};

/// Disturbance I (§6.7.1): the top-wall tap (flow.bleed: x, diameter) opened by hand at open_time_s, the
/// opening growing over open_duration_s by a C¹ smoothstep. A negative time: the hole stays shut.
struct HoleConfig {
  double open_time_s = -1.0;
  double open_duration_s = 0.05;
  double opening(double t_s) const;
};

/// How the flow is sampled. Both integrate the same ODE to the same tolerances; they differ in where CVODE's
/// steps end (docs/physics.md, "Sampling the flow"; BENCHMARKS.md, "Plant speed").
enum class Sampling {
  /// dense_output with steps up to PlantConfig::dense_max_step_s or one sample period, whichever is longer:
  /// 0.5 ms at 10 kHz, 1 ms at 1 kHz (the steps of the stopping path, without the short steps its stops cut
  /// off: as accurate against a tight reference, and ≈ 18 % faster at 1 kHz; BENCHMARKS.md, "Plant speed").
  automatic,
  /// CVODE steps across sample instants, up to the actuator's look-ahead horizon (its delay), steps capped
  /// at dense_max_step_s, and each sample is its dense output at t_{k+1}.
  dense_output,
  /// A stop time at every sample instant: every sample is a step end, at least one step per sample.
  stop_at_samples,
};

/// "auto", "dense" or "stop": the names of the CLI and the scenario key plant.sampling.
const char* sampling_name(Sampling s);

struct PlantConfig {
  Sampling sampling = Sampling::automatic;
  /// The step cap of dense output, s (automatic sampling: this or one sample period, whichever is longer).
  /// Uncapped, dense output at the plant's tolerance (fitted.rtol 1e-3) lets the steps grow to ≈ 10 ms on
  /// smooth stretches and the LE err 0.1 in rms in closed loop: the calibrated plant's accuracy came from the
  /// 1 ms steps of its 1 kHz stops, not from the error test. At 1 ms the station spectra at 10 kHz lose 5–10 %
  /// per octave between 88 Hz and 2.8 kHz (BDF2 damps them); at 0.5 ms they are within 5 % of the stopping path
  /// and 3.6 % of a 1e-5 reference, the LE's statistics within 0.1 % (8 seeds; BENCHMARKS.md, "Plant speed").
  double dense_max_step_s = 5e-4;
  FlowConfig flow;
  HoleConfig hole;
  RampActuatorParams actuator;
  OperatingPoint op;
  ForcingConfig forcing;
  P0Profile p0_profile;
  TransducerChainParams transducers = one_kilohertz();  ///< its rate must be the actuator's sample rate

  static TransducerChainParams one_kilohertz() {
    TransducerChainParams p;
    p.sample_rate_hz = 1000.0;  // Ch V–VI: the control loop's rate
    return p;
  }
};

class Plant final : public SampledPlant {
 public:
  explicit Plant(const PlantConfig& config);
  ~Plant() override;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  /// The started tare flow at the operating point, the ramp at rest under `command_deg`, t = 0. The
  /// transducer chain starts afresh (new streams, new gain errors) unless `keep_transducers`: the run
  /// sequence starts the flow after the ambient phase with the same transducers.
  void reset(double command_deg, bool keep_transducers = false) override;
  /// A sample without flow (the run sequence's ambient and vacuum phases): every port and P0 at p_psia, T0 at
  /// t0_R, the transducers' own noise and errors on top.
  void sample_without_flow(double p_psia, double t0_R);
  /// One sample: the command issued at t_k is held (through the delay) and the plant advances to t_{k+1},
  /// where the transducers are sampled. The same as push_command then advance.
  void step(double command_deg) override {
    push_command(command_deg);
    advance();
  }
  /// The two halves, for a plant that runs ahead of its commands (hal's sim backend): the command issued
  /// at the next sample instant, in order, at most one ahead of advance(); and the next sample, which needs
  /// only the commands that reach the servo by then and by the dense output's horizon (can_advance()).
  /// Either way the run is the same, bit for bit. advance() without them is std::logic_error.
  void push_command(double command_deg);
  void advance();
  bool can_advance() const;
  bool can_push() const { return actuator_.commands_pushed() <= actuator_.sample_index() + 1; }
  /// How many samples advance() may run ahead of push_command(): the delay less the dense output's
  /// look-ahead (d with a stop at every sample, d − ⌈d/2⌉ with dense output).
  std::size_t run_ahead_samples() const;
  /// What the DAQ read at the end of the last step: the 14 transducers, P0 (channel 14), T0, φ_meas.
  const DaqFrame& read() const override { return frame_; }
  TransducerChain& transducers() { return *chain_; }

  double time_s() const override;
  FlowTruth truth() const override { return flow_->truth(); }
  double phi_deg() const override;  ///< the ramp's true angle now
  double phi_meas_deg() const;  ///< what its sensor reads now
  const FlowSolver& flow() const { return *flow_; }
  /// The sampling in force (automatic resolved by the sample rate).
  Sampling sampling() const { return sampling_; }

 private:
  class Inputs;
  std::size_t lookahead_samples() const;
  void generate_forcing(double t_s);
  void sample_transducers();
  PlantConfig cfg_;
  Sampling sampling_;
  DelayedRampActuator actuator_;
  std::optional<OrnsteinUhlenbeck> throat_noise_, p0_noise_;
  std::unique_ptr<Inputs> inputs_;
  std::unique_ptr<FlowSolver> flow_;
  std::unique_ptr<TransducerChain> chain_;
  DaqFrame frame_{};
};

}  // namespace stc::sim
