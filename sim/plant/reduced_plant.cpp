// The reduced-order plant (sim/plant/reduced_plant.hpp holds the model): the model's checks and bucket indexes, the
// linear actuator's exact one-sample update, the ARX on the steady LE plus its OU input noise, and one pass per channel
// from pressure to ADC code, rounded by adding 1.5·2^52 (ties to even).
#include "sim/plant/reduced_plant.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "sim/forcing/seed.hpp"
#include "sim/transducers/calibration.hpp"
#include "sim/transducers/stations.hpp"

namespace stc::sim {

namespace {

/// 8192 standard normal deviates as floats (32 KB: the table stays in the L1/L2 cache, which a 2^16-entry double
/// table did not, at a third of the per-sample cost), from Box–Muller on a fixed splitmix64 stream, built once.
/// The largest deviate is about 4.2 sigma; the screening campaigns this plant is for need no further tails.
constexpr std::size_t kNormalTable = 8192;
const std::array<float, kNormalTable>& normal_table() {
  static const std::array<float, kNormalTable> t = [] {
    std::array<float, kNormalTable> v{};
    std::uint64_t s = 0x5eed5eed5eedULL;
    for (std::size_t i = 0; i < v.size(); i += 2) {
      const double u1 = unit_open_interval(splitmix64(s++));
      const double u2 = unit_open_interval(splitmix64(s++));
      const double r = std::sqrt(-2.0 * std::log(u1));
      v[i] = static_cast<float>(r * std::cos(2.0 * std::numbers::pi * u2));
      v[i + 1] = static_cast<float>(r * std::sin(2.0 * std::numbers::pi * u2));
    }
    return v;
  }();
  return t;
}

/// 1.5 · 2^52: adding it rounds a double of magnitude < 2^51 to the nearest integer (ties to even), which then
/// sits in the low bits of the sum's mantissa.
constexpr double kRoundMagic = 6755399441055744.0;

}  // namespace

BucketIndex::BucketIndex(const std::vector<double>& xs, std::size_t buckets)
    : x0_(xs.front()), inv_width_(static_cast<double>(buckets) / (xs.back() - xs.front())), start_(buckets) {
  for (std::size_t b = 0; b < buckets; ++b) {
    // The last element <= the bucket's lower edge: every x in the bucket has its upper bound at or after it.
    const double edge = x0_ + static_cast<double>(b) / inv_width_;
    std::size_t j = 0;
    while (j + 1 < xs.size() && xs[j + 1] <= edge) ++j;
    start_[b] = j;
  }
}

void ReducedModel::validate() {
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
  phi_index = BucketIndex(phi_deg);
  inv_dp0_ = 1.0 / (p0_ref_psia - p0_low_psia);
  profile_index = BucketIndex(profile_x_in);
}

double ReducedModel::steady_x_in(double phi, double hole_opening, double p0_psia) const {
  // One search in the angle table serves the three maps (they share phi_deg).
  std::size_t j = 1;
  double w = 0.0;
  if (phi >= phi_deg.back()) {
    j = phi_deg.size() - 1;
    w = 1.0;
  } else if (phi > phi_deg.front()) {
    j = phi_index.upper(phi_deg, phi);
    w = (phi - phi_deg[j - 1]) / (phi_deg[j] - phi_deg[j - 1]);
  }
  auto at = [&](const std::vector<double>& v) { return v[j - 1] + w * (v[j] - v[j - 1]); };
  const double x_ref = at(x_le_in);
  if (x_ref >= hinge_in) return hinge_in;  // no train: the hole and P0 move nothing
  const double dx_hole = at(x_le_hole_in) - x_ref;
  const double dx_dp0 = (x_ref - at(x_le_low_p0_in)) * inv_dp0_;
  return std::min(hinge_in, x_ref + hole_opening * dx_hole + (p0_psia - p0_ref_psia) * dx_dp0);
}

ReducedPlant::ReducedPlant(const PlantConfig& config, std::shared_ptr<const ReducedModel> model)
    : cfg_(config), m_(std::move(model)), actuator_(config.actuator), ramp_(config.actuator),
      delay_ring_(ramp_.delay_samples() + 1, 0.0), linear_actuator_(!std::isfinite(config.actuator.rate_max_deg_per_s)),
      adc_(config.transducers.adc), period_s_(config.actuator.sample_period_s) {
  const double aT = config.actuator.pole_per_s * period_s_;
  e_a_ = std::exp(-aT);
  ate_a_ = aT * e_a_;
  if (!m_ || !m_->phi_index.ready() || !m_->profile_index.ready())
    throw InputError("reduced_model", "missing or not validated (ReducedModel::validate builds its indexes)");
  normal_ = normal_table().data();
  // The hole map was taken with the 0.2 in tap: another diameter moves the LE in proportion to the bleed's area.
  const double d = cfg_.flow.bleed.diameter_in > 0.0 ? cfg_.flow.bleed.diameter_in : m_->hole_ref_diameter_in;
  hole_area_ratio_ = (d / m_->hole_ref_diameter_in) * (d / m_->hole_ref_diameter_in);
  for (std::size_t c = 0; c <= kStations; ++c) {  // stations 1-14 and P0: Table G.1
    inv_slope_[c] = 1.0 / kTableG1[c].slope_psia_per_volt;
    intercept_[c] = kTableG1[c].intercept_psia;
  }
  const auto& ap = cfg_.transducers.adc;
  adc_mid_ = 0.5 * (ap.v_min_volts + ap.v_max_volts);
  adc_lsb_ = adc_.lsb_volts();
  adc_inv_lsb_ = 1.0 / adc_lsb_;
  inv_t0_per_volt_ = 1.0 / cfg_.transducers.t0_R_per_volt;
  inv_phi_per_volt_ = 1.0 / cfg_.transducers.phi_deg_per_volt;
  adc_lo_ = static_cast<double>(adc_.min_counts());
  adc_hi_ = static_cast<double>(adc_.max_counts());
  rho_u_ = std::exp(-period_s_ / m_->u_tau_s);
  sigma_u_ = m_->u_sigma_in * cfg_.forcing.throat_sigma / m_->throat_sigma_ref;
  drive_u_ = sigma_u_ * std::sqrt(1.0 - rho_u_ * rho_u_);
  const auto& t = cfg_.transducers;
  const bool transducer_noise = t.white_noise_psi > 0.0 || t.downstream_sigma_q1 > 0.0 || t.upstream_sigma_q > 0.0;
  sigma_up_ = transducer_noise ? m_->p_sigma_up_rel : 0.0;
  sigma_down_ = transducer_noise ? m_->p_sigma_down_rel : 0.0;
  sigma_p0_psi_ = t.white_noise_psi;
  sigma_t0_R_ = t.t0_noise_R;
  sigma_phi_deg_ = t.phi_noise_deg;
  noisy_ = sigma_up_ > 0.0 || sigma_down_ > 0.0 || sigma_p0_psi_ > 0.0 || sigma_t0_R_ > 0.0 || sigma_phi_deg_ > 0.0;
}

inline std::uint64_t ReducedPlant::next_random() noexcept {  // xorshift64* (Vigna 2016)
  rng_ ^= rng_ >> 12;
  rng_ ^= rng_ << 25;
  rng_ ^= rng_ >> 27;
  return rng_ * 0x2545f4914f6cdd1dULL;
}

inline double ReducedPlant::gauss() noexcept {
  if (bits_left_ == 0) {  // four 16-bit chunks per output, each a table index
    bits_ = next_random();
    bits_left_ = 4;
  }
  const auto i = static_cast<std::size_t>(bits_ & (kNormalTable - 1));
  bits_ >>= 16;
  --bits_left_;
  return static_cast<double>(normal_[i]);
}

inline void ReducedPlant::quantise(std::size_t c, double volts) noexcept {
  // The 16-bit ADC without a float→int conversion on the path (the per-sample budget is ~0.1 us for 17
  // channels): the code is the nearest integer to (volts − mid)/lsb, clamped to the ADC's range. Adc::counts
  // rounds exact ties up, this rounds them to even: the two differ only on voltages exactly half a code apart.
  double x = (volts - adc_mid_) * adc_inv_lsb_;
  x = x < adc_lo_ ? adc_lo_ : x;  // maxsd / minsd: no branch
  x = x > adc_hi_ ? adc_hi_ : x;
  const double r = x + kRoundMagic;
  std::int64_t bits;
  std::memcpy(&bits, &r, sizeof bits);
  frame_.counts[c] = static_cast<std::int32_t>(static_cast<std::uint32_t>(bits & 0xffffffff));
  frame_.volts[c] = adc_mid_ + (r - kRoundMagic) * adc_lsb_;
}

void ReducedPlant::reset(double command_deg, bool keep_transducers) {
  (void)keep_transducers;  // the run sequence (which keeps them) drives the quasi-1D Plant only; SimDaq never asks
  actuator_.reset(0.0, command_deg);
  delay_ring_.assign(ramp_.delay_samples() + 1, command_deg);
  delay_head_ = 0;
  lag_deg_ = phi_deg_ = ramp_.setpoint_deg(command_deg);  // at rest under the command
  phi_meas_deg_ = phi_deg_ + cfg_.actuator.meas_offset_deg;
  k_ = 0;
  const double u0 = m_->steady_x_in(phi_deg_, cfg_.hole.opening(0.0) * hole_area_ratio_, cfg_.p0_profile.at(0.0, cfg_.op.p0_psia));
  y_.fill(u0);
  u_.fill(u0);
  n_u_ = 0.0;
  rng_ = splitmix64(cfg_.forcing.seed ^ 0x7265647563656400ULL) | 1u;  // never 0: xorshift's fixed point
  bits_left_ = 0;
  truth_ = FlowTruth{};
  truth_.x_le_in = u0;
  truth_.formed = u0 < m_->hinge_in - 0.05;
}

void ReducedPlant::step(double command_deg) {
  ++k_;
  const double t = static_cast<double>(k_) * period_s_;
  if (linear_actuator_) {  // e1 = lag − v, e2 = φ − v: e1(T) = E e1, e2(T) = E e2 + aT E e1
    // The transport delay as a ring (CommandDelay's, without its integer division per sample).
    if (++delay_head_ == delay_ring_.size()) delay_head_ = 0;
    delay_ring_[delay_head_] = command_deg;
    const std::size_t tail = delay_head_ + 1 == delay_ring_.size() ? 0 : delay_head_ + 1;
    const double v = ramp_.setpoint_deg(delay_ring_[tail]);
    const double e1 = lag_deg_ - v, e2 = phi_deg_ - v;
    lag_deg_ = v + e_a_ * e1;
    phi_deg_ = v + e_a_ * e2 + ate_a_ * e1;
    phi_meas_deg_ = phi_deg_ + cfg_.actuator.meas_offset_deg;
  } else {
    actuator_.begin_sample(command_deg);
    phi_deg_ = actuator_.phi_deg(actuator_.interval_end_s());
    phi_meas_deg_ = actuator_.measured_deg(actuator_.interval_end_s());
  }
  const double phi_meas = phi_meas_deg_;
  const double p0 = cfg_.p0_profile.points.empty() ? cfg_.op.p0_psia : cfg_.p0_profile.at(t, cfg_.op.p0_psia);
  const double hole = cfg_.hole.open_time_s < 0.0 ? 0.0 : cfg_.hole.opening(t) * hole_area_ratio_;
  // The Hammerstein model: the steady LE of the angle the ramp had over the last sample, plus the input noise.
  n_u_ = rho_u_ * n_u_ + drive_u_ * (sigma_u_ > 0.0 ? gauss() : 0.0);
  const double u_now = m_->steady_x_in(phi_deg_, hole, p0) + n_u_;
  const std::size_t na = m_->a.size(), nb = m_->b.size(), nk = static_cast<std::size_t>(m_->nk);
  // y_[i] = y(k − 1 − i), u_[j] = u(k − 1 − j): y(k) = Σ a_i y(k − i) + Σ b_j u(k − nk − j + 1), as identified
  // from the log, where u(k) and y(k) are taken at the same sample instant.
  double y = 0.0;
  for (std::size_t i = 0; i < na; ++i) y += m_->a[i] * y_[i];
  for (std::size_t j = 0; j < nb; ++j) y += m_->b[j] * u_[nk - 1 + j];
  for (std::size_t i = na - 1; i > 0; --i) y_[i] = y_[i - 1];
  y_[0] = y;
  for (std::size_t j = nk + nb - 2; j > 0; --j) u_[j] = u_[j - 1];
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
      const std::size_t j = m_->profile_index.upper(px, x);
      lo = &m_->profile_p_over_p0[j - 1];
      hi = &m_->profile_p_over_p0[j];
      w = (x - px[j - 1]) / (px[j] - px[j - 1]);
    }
  }
  // One pass per channel, value → noise → volts → code, everything in registers (separate passes through
  // arrays cost more in store-to-load forwarding than the arithmetic).
  const double* plo = lo->data();
  const double* phi_ = hi->data();
  std::uint64_t r = 0;
  for (std::size_t i = 0; i < kStations; ++i) {
    const double p_true = p0 * (plo[i] + w * (phi_[i] - plo[i]));
    truth_.p_station_psia[i] = p_true;
    double p = p_true;
    if (noisy_) {
      if ((i & 3u) == 0) r = next_random();  // four 13-bit table indexes per xorshift64* output
      p += p0 * (kStationX_in[i] < x ? sigma_up_ : sigma_down_) * static_cast<double>(normal_[r & (kNormalTable - 1)]);
      r >>= 16;
    }
    frame_.analog[i] = p;
    quantise(i, (p - intercept_[i]) * inv_slope_[i]);
  }
  truth_.p_bp_psia = truth_.p_station_psia[kStations - 1];
  double p0_read = p0, t0_read = cfg_.op.t0_R, phi_read = phi_meas;
  if (noisy_) {  // channels 14-16: one more output (14 & 3 = 2: r holds two indexes)
    p0_read += sigma_p0_psi_ * static_cast<double>(normal_[r & (kNormalTable - 1)]);
    r >>= 16;
    t0_read += sigma_t0_R_ * static_cast<double>(normal_[r & (kNormalTable - 1)]);
    r = next_random();
    phi_read += sigma_phi_deg_ * static_cast<double>(normal_[r & (kNormalTable - 1)]);
  }
  const auto& tp = cfg_.transducers;
  frame_.analog[daq_channel::kP0] = p0_read;
  frame_.analog[daq_channel::kT0] = t0_read;
  frame_.analog[daq_channel::kPhi] = phi_read;
  quantise(daq_channel::kP0, (p0_read - intercept_[kStations]) * inv_slope_[kStations]);
  quantise(daq_channel::kT0, (t0_read - tp.t0_R_at_zero_volts) * inv_t0_per_volt_);
  quantise(daq_channel::kPhi, (phi_read - tp.phi_deg_at_zero_volts) * inv_phi_per_volt_);
}

}  // namespace stc::sim
