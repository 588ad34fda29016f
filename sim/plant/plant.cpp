// The plant (sim/plant/plant.hpp): the flow's inputs (the actuator's angle clamped to the current advance, the P0
// profile and the hole as smoothsteps, the OU forcing), fresh seeded streams at every reset, and each sample advanced
// to a horizon up to which every input is known (the sample instant, or a look-ahead for dense output), then sampled.
#include "sim/plant/plant.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "sim/flow/make_flow_solver.hpp"
#include "sim/flow/interpolate.hpp"
#include "sim/forcing/seed.hpp"
#include "sim/transducers/wall_pressure.hpp"

namespace stc::sim {

/// The flow's inputs: the actuator's angle inside the current sample interval, the P0 set point.
class Plant::Inputs final : public FlowInputs {
 public:
  Inputs(const DelayedRampActuator& act, double p0_psia, const P0Profile& profile, const HoleConfig& hole,
         const std::optional<OrnsteinUhlenbeck>& throat, const std::optional<OrnsteinUhlenbeck>& p0)
      : act_(act), p0_(p0_psia), profile_(profile), hole_(hole), throat_(throat), p0_noise_(p0) {}
  double hole_open(double t_s) const override { return hole_.opening(t_s); }
  double phi_deg(double t_s) const override {
    // CVODE evaluates inside [t_k, its stop time] only (t_{k+1}, or the plant's dense-output horizon); the
    // mode logic asks at t_{k+1}.
    const double lo = act_.interval_begin_s(), hi = horizon_s;
    return act_.phi_deg(t_s < lo ? lo : (t_s > hi ? hi : t_s));
  }
  double horizon_s = 0.0;  ///< the stop time of the current advance (≥ its sample instant t_{k+1})
  double p0_set_psia(double t_s) const override {
    const double p0 = profile_.at(t_s, p0_);
    return p0_noise_ ? p0 * (1.0 + p0_noise_->value(t_s)) : p0;
  }
  double throat_noise(double t_s) const override { return throat_ ? throat_->value(t_s) : 0.0; }

 private:
  const DelayedRampActuator& act_;
  double p0_;
  const P0Profile& profile_;
  const HoleConfig& hole_;
  const std::optional<OrnsteinUhlenbeck>& throat_;
  const std::optional<OrnsteinUhlenbeck>& p0_noise_;
};

double P0Profile::at(double t_s, double fallback_psia) const {
  if (points.empty()) return fallback_psia;
  if (t_s <= points.front().first) return points.front().second;
  for (std::size_t k = 1; k < points.size(); ++k)
    if (t_s < points[k].first) {
      const auto& [ta, pa] = points[k - 1];
      const auto& [tb, pb] = points[k];
      const double s = (t_s - ta) / (tb - ta);
      return pa + (pb - pa) * s * s * (3.0 - 2.0 * s);  // smoothstep: C¹, zero slope at the points
    }
  return points.back().second;
}

double HoleConfig::opening(double t_s) const {
  if (open_time_s < 0.0 || t_s <= open_time_s) return 0.0;
  if (t_s >= open_time_s + open_duration_s) return 1.0;
  const double s = (t_s - open_time_s) / open_duration_s;
  return s * s * (3.0 - 2.0 * s);
}

const char* sampling_name(Sampling s) {
  switch (s) {
    case Sampling::dense_output: return "dense";
    case Sampling::stop_at_samples: return "stop";
    default: return "auto";
  }
}

namespace {

Sampling resolve(const PlantConfig& c) {
  return c.sampling == Sampling::automatic ? Sampling::dense_output : c.sampling;
}

/// Dense output's step cap: the configured one; automatic sampling allows one sample period where that is
/// longer (1 kHz: the 1 ms steps the stopping path took, without its stops).
double dense_step_cap_s(const PlantConfig& c) {
  return c.sampling == Sampling::automatic ? std::max(c.dense_max_step_s, c.actuator.sample_period_s)
                                           : c.dense_max_step_s;
}

FlowConfig flow_for(const PlantConfig& c) {
  FlowConfig f = c.flow;
  if (resolve(c) == Sampling::dense_output) f.max_step_s = dense_step_cap_s(c);
  return f;
}

}  // namespace

Plant::Plant(const PlantConfig& config)
    : cfg_(config),
      sampling_(resolve(config)),
      actuator_(config.actuator),
      inputs_(std::make_unique<Inputs>(actuator_, config.op.p0_psia, cfg_.p0_profile, cfg_.hole, throat_noise_,
                                       p0_noise_)),
      flow_(make_flow_solver(flow_for(config))) {
  if (!(std::isfinite(cfg_.dense_max_step_s) && cfg_.dense_max_step_s > 0.0 && cfg_.dense_max_step_s <= 0.1))
    throw InputError("dense_max_step_s", std::to_string(cfg_.dense_max_step_s) + " s: expected 0 < step <= 0.1 s");
  for (std::size_t k = 0; k < cfg_.p0_profile.points.size(); ++k) {
    const auto& [t, p] = cfg_.p0_profile.points[k];
    if (!(std::isfinite(t) && std::isfinite(p) && p > 0.0 && p <= 100.0) ||
        (k > 0 && !(t > cfg_.p0_profile.points[k - 1].first)))
      throw InputError("p0_profile", "point " + std::to_string(k) + " (" + std::to_string(t) + " s, " +
                                         std::to_string(p) + " psia): expected increasing times, 0 < P0 <= 100 psia");
  }
  const double rate = 1.0 / config.actuator.sample_period_s;
  if (std::fabs(config.transducers.sample_rate_hz - rate) > 1e-9 * rate)
    throw InputError("sample_rate_hz", std::to_string(config.transducers.sample_rate_hz) +
                                           " is not the actuator's sample rate " + std::to_string(rate) + " Hz");
  flow_->set_inputs(inputs_.get());
}

Plant::~Plant() = default;

void Plant::reset(double command_deg, bool keep_transducers) {
  actuator_.reset(0.0, command_deg);
  inputs_->horizon_s = actuator_.interval_end_s();  // t = 0: the flow's restart asks the angle there
  // Fresh, reproducible streams at every reset (the same seed gives the same run).
  const auto& f = cfg_.forcing;
  throat_noise_.reset();
  p0_noise_.reset();
  // Knots every 1 ms, or τ/5 for a short correlation time: between knots the cubic interpolant loses variance
  // (0.95 σ² at τ = 5Δ, ornstein_uhlenbeck.hpp), and 1 ms knots cost the same as finer ones.
  auto knot_dt = [](double tau_s) { return std::min(1e-3, tau_s / 5.0); };
  if (f.throat_sigma > 0.0)
    throat_noise_.emplace(OrnsteinUhlenbeckParams{f.throat_sigma, f.throat_tau_s, knot_dt(f.throat_tau_s), 0.0, 4096},
                          derive_seed(f.seed, stream::kThroatArea));
  if (f.p0_sigma > 0.0)
    p0_noise_.emplace(OrnsteinUhlenbeckParams{f.p0_sigma, f.p0_tau_s, knot_dt(f.p0_tau_s), 0.0, 4096},
                      derive_seed(f.seed, stream::kP0Regulator));
  generate_forcing(1e-3);
  if (!keep_transducers || !chain_)
    chain_ = std::make_unique<TransducerChain>(cfg_.transducers, derive_seed(f.seed, stream::kTransducers));
  flow_->reset(cfg_.op);
  flow_->restart();  // the formation switch sees the ramp's angle
}

void Plant::generate_forcing(double t_s) {
  if (throat_noise_) throat_noise_->generate_until(t_s);
  if (p0_noise_) p0_noise_->generate_until(t_s);
}

void Plant::push_command(double command_deg) { actuator_.push_command(command_deg); }

std::size_t Plant::lookahead_samples() const {
  // Dense output steps up to half the delay ahead (9 ms, ≫ its 0.5 ms step cap); the other half is what
  // the plant may run ahead of its commands. Stopping at every sample needs no look-ahead.
  return sampling_ == Sampling::dense_output ? actuator_.delay_samples() - actuator_.delay_samples() / 2 : 0;
}

std::size_t Plant::run_ahead_samples() const { return actuator_.delay_samples() - lookahead_samples(); }

bool Plant::can_advance() const {
  // The next interval k + 1 and its look-ahead need commands up to k + 1 + lookahead − d.
  const std::int64_t need = actuator_.sample_index() + 2 + static_cast<std::int64_t>(lookahead_samples()) -
                            static_cast<std::int64_t>(actuator_.delay_samples());
  return actuator_.commands_pushed() >= need;
}

void Plant::advance() {
  if (!can_advance()) throw std::logic_error("Plant::advance: the commands it needs have not been pushed");
  actuator_.next_interval();
  const double t_sample = actuator_.interval_end_s();
  // Every input is known and C¹ up to the horizon: the angle (the delay line holds the commands that act
  // until then), the forcing (generated ahead, its knots never change), the P0 profile and the hole
  // (smoothsteps). So CVODE may step on to there and the sample is read from its dense output. The horizon
  // counts from the sample, not from the commands pushed: the same run whether or not the plant runs ahead.
  const double period = cfg_.actuator.sample_period_s;
  const double t_stop = sampling_ == Sampling::dense_output
                            ? actuator_.interval_begin_s() + static_cast<double>(1 + lookahead_samples()) * period
                            : t_sample;
  inputs_->horizon_s = t_stop;
  generate_forcing(t_stop);
  flow_->advance_to(t_sample, t_stop);
  sample_transducers();
}

void Plant::sample_transducers() {
  const FlowTruth tr = flow_->truth();
  const auto x_eval = chain_->begin_sample();  // the stations, moved by the chain's jitter
  std::array<double, kStations> p{};
  const double q1 = flow_->core_sample(x_eval, p);
  if (const double ell = cfg_.transducers.wall_interaction_length_in; ell > 0.0) {
    // The wall sees the core profile smoothed over the interaction: the whole profile is needed.
    const FlowProfile pr = flow_->profile();
    for (std::size_t i = 0; i < kStations; ++i) p[i] = wall_pressure(pr.x_in, pr.p_psia, x_eval[i], ell);
  }
  frame_ = chain_->finish_sample(p, {tr.formed ? tr.x_le_in : 1e9, q1, tr.p0_psia, cfg_.op.t0_R, phi_meas_deg()});
}

void Plant::sample_without_flow(double p_psia, double t0_R) {
  if (!chain_) throw std::logic_error("Plant::sample_without_flow before reset");
  frame_ = chain_->sample([p_psia](double) { return p_psia; }, {1e9, 0.0, p_psia, t0_R, phi_meas_deg()});
}

double Plant::time_s() const { return flow_->time_s(); }
double Plant::phi_deg() const { return actuator_.phi_deg(actuator_.interval_end_s()); }
double Plant::phi_meas_deg() const { return actuator_.measured_deg(actuator_.interval_end_s()); }

}  // namespace stc::sim
