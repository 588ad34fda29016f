// The ramp-step benchmark of sim/plant/ramp_step_bench.hpp: settled at the first angle, then the run after the step
// timed by the wall and the thread's CPU clock, with the integrator's counters over that part and the LE's mean, RMS
// and t63 (counted from the actuator's delay) from the truth.
#include "sim/plant/ramp_step_bench.hpp"

#include <chrono>
#include <ctime>
#include <cmath>
#include <vector>

namespace stc::sim {

RampStepBenchResult run_ramp_step_bench(const PlantConfig& config, const RampStepBench& b) {
  Plant plant(config);
  plant.reset(b.phi0_deg);
  const double dt = config.actuator.sample_period_s;
  const auto n_settle = static_cast<long>(std::llround(b.settle_s / dt));
  const auto n_run = static_cast<long>(std::llround(b.duration_s / dt));
  for (long k = 0; k < n_settle; ++k) plant.step(b.phi0_deg);
  RampStepBenchResult r;
  r.solver = plant.flow().name();
  r.sampling = sampling_name(plant.sampling());
  r.cells = plant.flow().cells();
  r.x_le_before_in = plant.truth().x_le_in;
  const IntegratorStats s0 = plant.flow().stats();
  std::vector<double> x(static_cast<std::size_t>(n_run));
  timespec c0{}, c1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
  const auto w0 = std::chrono::steady_clock::now();
  for (long k = 0; k < n_run; ++k) {
    plant.step(b.phi1_deg);
    x[static_cast<std::size_t>(k)] = plant.truth().x_le_in;  // the truth, as a logged run reads it
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
  r.cpu_s = static_cast<double>(c1.tv_sec - c0.tv_sec) + 1e-9 * static_cast<double>(c1.tv_nsec - c0.tv_nsec);
  r.rtf_cpu = b.duration_s / r.cpu_s;
  const IntegratorStats s1 = plant.flow().stats();
  r.rtf = b.duration_s / r.wall_s;
  r.steps = s1.steps - s0.steps;
  r.newton_failures = s1.newton_conv_fails - s0.newton_conv_fails;
  r.error_test_failures = s1.err_test_fails - s0.err_test_fails;
  r.rhs_evals = (s1.rhs_evals + s1.rhs_evals_jac) - (s0.rhs_evals + s0.rhs_evals_jac);
  r.jac_evals = s1.jac_evals - s0.jac_evals;
  // Mean and RMS over the second half; t63 from the settled value before to that mean.
  const std::size_t half = x.size() / 2;
  double sum = 0, sq = 0;
  for (std::size_t k = half; k < x.size(); ++k) sum += x[k];
  r.x_le_mean_in = sum / static_cast<double>(x.size() - half);
  for (std::size_t k = half; k < x.size(); ++k) sq += (x[k] - r.x_le_mean_in) * (x[k] - r.x_le_mean_in);
  r.x_le_rms_in = std::sqrt(sq / static_cast<double>(x.size() - half));
  const double target = r.x_le_before_in + 0.632 * (r.x_le_mean_in - r.x_le_before_in);
  const double sign = r.x_le_mean_in < r.x_le_before_in ? -1.0 : 1.0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (sign * (x[k] - target) >= 0.0) {
      r.t63_ms = (static_cast<double>(k + 1) * dt - config.actuator.delay_s) * 1e3;
      break;
    }
  return r;
}

}  // namespace stc::sim
