#pragma once
// The `sim` backend: the in-process plant (sim::Plant) behind the Daq interface. It has no clock of its own —
// the loop's clock decides whether it runs as fast as possible (virtual) or paced by CLOCK_MONOTONIC. Each
// read() advances the plant one sample per Reading, holding the command the actuator buffer gives for that
// sample: the commands written after set s play over set s + 1, as the rig's actuator computer played the
// previous 20 commands while LabVIEW computed the next (§6.6). With `set_boundary_glitch` the first sample of
// each set still holds the previous set's last command (the buffer is swapped one sample late) and the output
// dips by `glitch_deg` for that sample (the analog output re-armed at each set). Holding alone is not enough:
// its effect is proportional to the set-to-set change of a command that wanders about zero mean, which puts a
// notch at 1000/N Hz with sidebands ≈ 2 Hz either side (measured on run 6.13: the residual's power at 50 Hz
// 1/100 of that at 47.5 and 52.5 Hz). A dip of fixed sign is the deterministic per-set effect that puts the
// residual lines at exactly 1000/N Hz (docs/reference.md, Table 6.6); 0.5° through the actuator's ≈ 0.012°/° first
// response gives φ residuals of the 0.006° of Table 6.5.
#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "hal/channel_map.hpp"
#include "hal/daq.hpp"
#include "hal/fault_text.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/reduced_plant.hpp"
#include "sim/plant/run_sequence.hpp"

namespace stc::hal {

struct SimDaqConfig {
  /// The quasi-1D plant on a worker thread that runs ahead of the loop by up to its run_ahead_samples()
  /// (the actuator's delay, or half of it with dense output): the commands of the loop reach the flow only
  /// after the delay, so the samples up to then are already determined. The loop's read() then only waits
  /// for a sample already made, and a compute spike of the flow (a CVODE restart, a Newton failure's short
  /// steps) is absorbed by the lead instead of landing in the loop's tick. The same run, bit for bit (the
  /// plant's horizon counts from the sample, not from the commands: sim/plant/plant.hpp). For paced runs
  /// (stc-rig); the reduced plant is never run ahead (its sample costs 0.1 µs).
  bool run_ahead = false;
  sim::PlantConfig plant;
  std::shared_ptr<const sim::ReducedModel> reduced;  ///< set: the reduced-order plant instead of the quasi-1D one
  /// Set (quasi-1D plant only): the rig's run sequence first — ambient readings, the vacuum valve, then the
  /// started tare flow with the ramp at its tare angle; the commands act from the deployment on. Such a run is
  /// never run ahead.
  std::optional<sim::RunSequenceConfig> sequence;
  std::size_t samples_per_set = 1;
  bool set_boundary_glitch = false;
  double glitch_deg = 0.5;  ///< the dip of the glitch sample, deg
  ChannelMap channels{};
};

class SimDaq final : public Daq {
 public:
  explicit SimDaq(const SimDaqConfig& config);
  ~SimDaq() override;
  SimDaq(const SimDaq&) = delete;
  SimDaq& operator=(const SimDaq&) = delete;
  std::string_view name() const noexcept override { return cfg_.reduced ? "sim-reduced" : "sim"; }
  double period_s() const noexcept override { return cfg_.plant.actuator.sample_period_s; }
  void start(const control::Command& initial) override;
  IoStatus read(std::span<Reading> out, std::span<Truth> truth) noexcept override;
  IoStatus write(std::span<const control::Command> commands) noexcept override;
  IoStatus emergency(const control::Command& c) noexcept override;
  void stop() noexcept override;
  bool has_truth() const noexcept override { return true; }
  /// After a device error: the plant's message (the solver's exception text), with the call that failed.
  std::string_view fault() const noexcept override { return fault_.view(); }

  /// The plant; with run_ahead only between runs (before start(), after stop()).
  sim::SampledPlant& plant() { return *plant_; }
  double last_applied_deg() const noexcept { return last_applied_deg_; }  ///< the last command the plant held
  bool running_ahead() const noexcept { return ahead_ != nullptr; }

 private:
  /// The command of each sample of the next set, from the commands written (set-boundary glitch applied).
  void queue_set(std::span<const double> ao);
  /// The plant's current sample into `r`/`t`: false on a solver failure, described in `why`.
  bool sample_into(Reading& r, Truth& t, FaultText& why);

  SimDaqConfig cfg_;
  std::unique_ptr<sim::SampledPlant> plant_;
  std::vector<double> ao_;  // the commands of the current set
  double last_applied_deg_ = 0.0;
  std::atomic<bool> emergency_{false};
  std::atomic<double> emergency_deg_{0.0};
  bool failed_ = false;
  FaultText fault_;          // why failed_ (the plant's words)
  struct Ahead;              // the worker and its two rings (run_ahead)
  std::unique_ptr<Ahead> ahead_;
};

}  // namespace stc::hal
