#pragma once
// The plant's speed figure (docs/physics.md §8; BENCHMARKS.md): the 17 → 19° ramp step at Re ≈ 7.1e6/ft
// through the whole plant — actuator, smooth forcing, flow, transducer chain sampled every step — from a
// settled state. Only the part after the step is timed. `stc plant bench` and bench/bench_plant print it.
#include <string>

#include "sim/plant/plant.hpp"

namespace stc::sim {

struct RampStepBench {
  double settle_s = 1.5;     ///< untimed: the plant runs at 17° from the tare until the train has settled
  double duration_s = 2.0;   ///< timed: from the step command on
  double phi0_deg = 17.0, phi1_deg = 19.0;
};

struct RampStepBenchResult {
  std::string solver;
  std::string sampling;      ///< the sampling in force: "dense" or "stop"
  int cells = 0;
  double rtf = 0;            ///< simulated seconds per wall-clock second over the timed part
  double wall_s = 0;
  double rtf_cpu = 0;        ///< the same per CPU second of this thread (a fair figure on a shared machine)
  double cpu_s = 0;
  long steps = 0, newton_failures = 0, error_test_failures = 0, rhs_evals = 0, jac_evals = 0;  ///< over the timed part
  double x_le_before_in = 0; ///< the LE at the step command
  double x_le_mean_in = 0;   ///< the LE's mean over the second half of the timed part
  double x_le_rms_in = 0;    ///< its RMS about that mean
  double t63_ms = 0;         ///< first 63 % crossing of the step (mean to mean), after the actuator moved
};

/// Runs the benchmark on a plant built from `config` (its forcing decides noise on or off).
RampStepBenchResult run_ramp_step_bench(const PlantConfig& config, const RampStepBench& bench = {});

}  // namespace stc::sim
