#include "sim/plant/reduced_plant.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "sim/transducers/calibration.hpp"
#include "sim/transducers/stations.hpp"

namespace stc::sim {

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// 2^16 standard normal deviates (Box–Muller on a fixed splitmix64 stream), built once.
const std::array<double, 65536>& normal_table() {
  static const std::array<double, 65536> t = [] {
    std::array<double, 65536> v{};
    std::uint64_t s = 0x5eed5eed5eedULL;
    for (std::size_t i = 0; i < v.size(); i += 2) {
      const double u1 = (static_cast<double>(splitmix(s++) >> 11) + 0.5) * 0x1.0p-53;
      const double u2 = (static_cast<double>(splitmix(s++) >> 11) + 0.5) * 0x1.0p-53;
      const double r = std::sqrt(-2.0 * std::log(u1));
      v[i] = r * std::cos(2.0 * std::numbers::pi * u2);
      v[i + 1] = r * std::sin(2.0 * std::numbers::pi * u2);
    }
    return v;
  }();
  return t;
}

/// Linear interpolation in an increasing table, held at the ends; `i` the interval found.
double lerp(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t j = static_cast<std::size_t>(it - xs.begin());
  const double w = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
  return ys[j - 1] + w * (ys[j] - ys[j - 1]);
}

}  // namespace

void ReducedModel::validate() const {
  auto fail = [](const std::string& what) { throw InputError("reduced_model", what); };
  const std::size_t n = phi_deg.size();
  if (n < 2 || x_le_in.size() != n || x_le_hole_in.size() != n || x_le_low_p0_in.size() != n)
    fail("the static maps need the same number (>= 2) of phi_deg, x_le_in, x_le_hole_in and x_le_low_p0_in values");
  for (std::size_t i = 1; i < n; ++i)
    if (!(phi_deg[i] > phi_deg[i - 1])) fail("static.phi_deg must increase");
  if (profile_x_in.size() < 2 || profile_p_over_p0.size() != profile_x_in.size())
    fail("profile.x_le_in and profile.p_over_p0 need the same number (>= 2) of entries");
  for (std::size_t i = 1; i < profile_x_in.size(); ++i)
    if (!(profile_x_in[i] > profile_x_in[i - 1])) fail("profile.x_le_in must increase");
  if (a.empty() || b.empty() || a.size() > 8 || b.size() + static_cast<std::size_t>(nk) > 8 || nk < 1)
    fail("the ARX needs 1 <= na <= 8, 1 <= nb, nk >= 1, nb + nk <= 8");
  double sa = 1.0, sb = 0.0;
  for (double v : a) sa -= v;
  for (double v : b) sb += v;
  if (!(std::fabs(sa) > 1e-12) || std::fabs(sb / sa - 1.0) > 1e-3) fail("the ARX's DC gain must be 1 (u is the steady LE)");
  if (!(p0_low_psia < p0_ref_psia)) fail("p0_low_psia must be below p0_ref_psia");
}

double ReducedModel::steady_x_in(double phi, double hole_opening, double p0_psia) const {
  const double x_ref = lerp(phi_deg, x_le_in, phi);
  if (x_ref >= hinge_in) return hinge_in;  // no train: the hole and P0 move nothing
  const double dx_hole = lerp(phi_deg, x_le_hole_in, phi) - x_ref;
  const double dx_dp0 = (x_ref - lerp(phi_deg, x_le_low_p0_in, phi)) / (p0_ref_psia - p0_low_psia);
  return std::min(hinge_in, x_ref + hole_opening * dx_hole + (p0_psia - p0_ref_psia) * dx_dp0);
}

ReducedPlant::ReducedPlant(const PlantConfig& config, std::shared_ptr<const ReducedModel> model)
    : cfg_(config), m_(std::move(model)), actuator_(config.actuator), adc_(config.transducers.adc),
      period_s_(config.actuator.sample_period_s) {
  if (!m_) throw InputError("reduced_model", "missing");
  m_->validate();
  (void)normal_table();
  rho_u_ = std::exp(-period_s_ / m_->u_tau_s);
  sigma_u_ = m_->u_sigma_in * cfg_.forcing.throat_sigma / 0.004;  // identified at the default forcing
  drive_u_ = sigma_u_ * std::sqrt(1.0 - rho_u_ * rho_u_);
  const auto& t = cfg_.transducers;
  const bool transducer_noise = t.white_noise_psi > 0.0 || t.downstream_sigma_q1 > 0.0 || t.upstream_sigma_q > 0.0;
  sigma_up_ = transducer_noise ? m_->p_sigma_up_rel : 0.0;
  sigma_down_ = transducer_noise ? m_->p_sigma_down_rel : 0.0;
  sigma_p0_psi_ = t.white_noise_psi;
  sigma_t0_R_ = t.t0_noise_R;
  sigma_phi_deg_ = t.phi_noise_deg;
}

double ReducedPlant::gauss() noexcept {
  if (bits_left_ == 0) {  // xorshift64*: four 16-bit table indexes per draw
    rng_ ^= rng_ >> 12;
    rng_ ^= rng_ << 25;
    rng_ ^= rng_ >> 27;
    bits_ = rng_ * 0x2545f4914f6cdd1dULL;
    bits_left_ = 4;
  }
  const auto i = static_cast<std::size_t>(bits_ & 0xffffu);
  bits_ >>= 16;
  --bits_left_;
  return normal_table()[i];
}

void ReducedPlant::reset(double command_deg, bool keep_transducers) {
  (void)keep_transducers;
  actuator_.reset(0.0, command_deg);
  k_ = 0;
  phi_deg_ = command_deg;
  const double u0 = m_->steady_x_in(command_deg, cfg_.hole.opening(0.0), cfg_.p0_profile.at(0.0, cfg_.op.p0_psia));
  y_.fill(u0);
  u_.fill(u0);
  n_u_ = 0.0;
  rng_ = splitmix(cfg_.forcing.seed ^ 0x7265647563656400ULL) | 1u;  // never 0: xorshift's fixed point
  bits_left_ = 0;
  truth_ = FlowTruth{};
  truth_.x_le_in = u0;
  truth_.formed = u0 < m_->hinge_in - 0.05;
}

void ReducedPlant::step(double command_deg) {
  actuator_.begin_sample(command_deg);
  const double t = actuator_.interval_end_s();
  phi_deg_ = actuator_.phi_deg(t);
  const double phi_meas = actuator_.measured_deg(t);
  const double p0 = cfg_.p0_profile.at(t, cfg_.op.p0_psia);
  ++k_;
  // The Hammerstein model: the steady LE of the angle the ramp had over the last sample, plus the input noise.
  n_u_ = rho_u_ * n_u_ + drive_u_ * (sigma_u_ > 0.0 ? gauss() : 0.0);
  const double u_now = m_->steady_x_in(phi_deg_, cfg_.hole.opening(t), p0) + n_u_;
  const std::size_t na = m_->a.size(), nb = m_->b.size(), nk = static_cast<std::size_t>(m_->nk);
  // y_[i] = y(k − 1 − i), u_[j] = u(k − 1 − j): y(k) = Σ a_i y(k − i) + Σ b_j u(k − nk − j + 1), as identified
  // from the log, where u(k) and y(k) are taken at the same sample instant.
  double y = 0.0;
  for (std::size_t i = 0; i < na; ++i) y += m_->a[i] * y_[i];
  for (std::size_t j = 0; j < nb; ++j) y += m_->b[j] * u_[nk - 1 + j];
  for (std::size_t i = kMaxLags - 1; i > 0; --i) y_[i] = y_[i - 1];
  y_[0] = y;
  for (std::size_t j = kMaxLags - 1; j > 0; --j) u_[j] = u_[j - 1];
  u_[0] = u_now;
  const double x = std::min(y, m_->hinge_in);
  const bool formed = x < m_->hinge_in - 0.05;
  truth_.t_s = t;
  truth_.x_le_in = x;
  truth_.formed = formed;
  truth_.unstarted = formed && x < 0.5;
  truth_.p0_psia = p0;
  // The wall pressures: the steady profile at this LE, interpolated once for all 14 stations.
  const auto& px = m_->profile_x_in;
  const std::array<double, kStations>* lo = &m_->tare_p_over_p0;
  const std::array<double, kStations>* hi = lo;
  double w = 0.0;
  if (formed) {
    if (x <= px.front()) lo = hi = &m_->profile_p_over_p0.front();
    else if (x >= px.back()) lo = hi = &m_->profile_p_over_p0.back();
    else {
      const std::size_t j = static_cast<std::size_t>(std::upper_bound(px.begin(), px.end(), x) - px.begin());
      lo = &m_->profile_p_over_p0[j - 1];
      hi = &m_->profile_p_over_p0[j];
      w = (x - px[j - 1]) / (px[j] - px[j - 1]);
    }
  }
  for (std::size_t i = 0; i < kStations; ++i) {
    const double p_true = p0 * ((*lo)[i] + w * ((*hi)[i] - (*lo)[i]));
    truth_.p_station_psia[i] = p_true;
    const double sigma = kStationX_in[i] < x ? sigma_up_ : sigma_down_;
    const double p = sigma > 0.0 ? p_true + p0 * sigma * gauss() : p_true;
    frame_.analog[i] = p;
    frame_.counts[i] = adc_.counts(volts_from_psia(kTableG1[i], p));
    frame_.volts[i] = adc_.volts(frame_.counts[i]);
  }
  truth_.p_bp_psia = truth_.p_station_psia[kStations - 1];
  const double p0_read = sigma_p0_psi_ > 0.0 ? p0 + sigma_p0_psi_ * gauss() : p0;
  const double t0_read = sigma_t0_R_ > 0.0 ? cfg_.op.t0_R + sigma_t0_R_ * gauss() : cfg_.op.t0_R;
  const double phi_read = sigma_phi_deg_ > 0.0 ? phi_meas + sigma_phi_deg_ * gauss() : phi_meas;
  const auto& tp = cfg_.transducers;
  const double v[3] = {volts_from_psia(kTableG1[daq_channel::kP0], p0_read),
                       (t0_read - tp.t0_R_at_zero_volts) / tp.t0_R_per_volt,
                       (phi_read - tp.phi_deg_at_zero_volts) / tp.phi_deg_per_volt};
  const double analog[3] = {p0_read, t0_read, phi_read};
  for (std::size_t c = 0; c < 3; ++c) {
    frame_.analog[kStations + c] = analog[c];
    frame_.counts[kStations + c] = adc_.counts(v[c]);
    frame_.volts[kStations + c] = adc_.volts(frame_.counts[kStations + c]);
  }
}

}  // namespace stc::sim
