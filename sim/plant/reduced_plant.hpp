#pragma once
// The reduced-order plant (scenario key plant.model: reduced): the quasi-1D flow replaced by what was
// identified from it (validation/reduced/make_reduced_model.py → data/reduced_plant.yaml), behind the same
// SampledPlant seam, for screening campaigns at ≥ 10⁴ × real time. Per sample:
//   φ        the plant's own ramp actuator (Eq 3.1 with its 18 ms delay, sim/actuator): without a rate limit
//            (the default) it is linear, and its exact one-sample update (two lags, E = e^(−aT)) costs a few
//            multiplications instead of DelayedRampActuator's segment and exponentials; with a rate limit
//            DelayedRampActuator itself;
//   u        the steady LE at φ: the static map x_ss(φ) from the quasi-1D plant's steady states, moved towards
//            the hole-open map by the hole's opening (× (d / 0.2 in)², the bleed's area) and linearly in P0
//            between the maps at the reference and a lower P0;
//   x_LE     the identified Hammerstein dynamics: ARX(na, nb, nk) with unit DC gain on u + n_u, where n_u is
//            an Ornstein–Uhlenbeck input disturbance (τ of the throat forcing) sized so that x_LE's σ is the
//            quasi-1D plant's (scaled by noise.throat_sigma / the σ it was identified at);
//   p_i      P0(t) × the steady wall-pressure profile p_i/P0 at x_LE (the tare profile while no train has
//            formed), plus white noise of the measured transducer residual σ (ahead of / behind the LE);
//   volts    Table G.1 and the 16-bit ADC, as the quasi-1D plant's transducer chain writes them.
// Not modelled (the quasi-1D plant is the reference for these): unstart and restart hysteresis (a train whose
// LE passes 0.5 in is flagged unstarted, not latched), the chamber and tank dynamics, the Re dependence of
// the dynamics, transducer gain errors and band-limited fluctuations. Gaussian draws come from a fixed table of
// 8192 normal deviates indexed by a seeded xorshift stream: the marginals are normal (to 4.2 sigma), the draws
// independent, and a sample costs table lookups instead of logarithms.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/actuator/command_delay.hpp"
#include "sim/actuator/delayed_ramp_actuator.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/sampled_plant.hpp"
#include "sim/transducers/adc.hpp"

namespace stc::sim {

/// std::upper_bound over an increasing table in O(1): a uniform grid of buckets remembers where each bucket's
/// search would start, and a short scan finishes it. Same index as std::upper_bound, a tenth of its cost.
class BucketIndex {
 public:
  BucketIndex() = default;
  explicit BucketIndex(const std::vector<double>& xs, std::size_t buckets = 256);
  bool ready() const noexcept { return !start_.empty(); }
  /// The index of the first element of `xs` (the table it was built on) > x, for x in [xs.front(), xs.back()).
  std::size_t upper(const std::vector<double>& xs, double x) const noexcept {
    auto b = static_cast<std::size_t>((x - x0_) * inv_width_);
    if (b >= start_.size()) b = start_.size() - 1;
    std::size_t j = start_[b];
    while (j < xs.size() && xs[j] <= x) ++j;
    return j;
  }

 private:
  double x0_ = 0.0, inv_width_ = 0.0;
  std::vector<std::size_t> start_;
};

struct ReducedModel {
  double p0_ref_psia = 23.64;
  double p0_low_psia = 19.6;  ///< the second static map's P0
  double hinge_in = 23.5;     ///< x_LE while no train has formed
  std::vector<double> phi_deg, x_le_in, x_le_hole_in, x_le_low_p0_in;  ///< static maps (phi increasing)
  std::vector<double> profile_x_in;                                      ///< increasing
  std::vector<std::array<double, kStations>> profile_p_over_p0;
  std::array<double, kStations> tare_p_over_p0{};
  std::vector<double> a, b;  ///< y(k) = Σ a_i y(k−i) + Σ b_j u(k−nk−j+1), i, j from 1
  int nk = 1;
  double u_sigma_in = 0.0, u_tau_s = 0.01;
  double throat_sigma_ref = 0.004;  ///< the quasi-1D plant's throat forcing σ the noise was identified at
  double p_sigma_up_rel = 0.0, p_sigma_down_rel = 0.0;
  double hole_ref_diameter_in = 0.2;
  BucketIndex phi_index, profile_index;  ///< over phi_deg and profile_x_in, built by validate()
  double inv_dp0_ = 0.0;                 ///< 1 / (p0_ref − p0_low), by validate()

  /// Throws InputError naming the first inconsistency (sizes, order, DC gain).
  void validate();
  double steady_x_in(double phi_deg, double hole_opening, double p0_psia) const;
};

class ReducedPlant final : public SampledPlant {
 public:
  ReducedPlant(const PlantConfig& config, std::shared_ptr<const ReducedModel> model);
  void reset(double command_deg, bool keep_transducers = false) override;
  void step(double command_deg) override;
  const DaqFrame& read() const override { return frame_; }
  double time_s() const override { return static_cast<double>(k_) * period_s_; }  ///< t_k = k T (no drift)
  FlowTruth truth() const override { return truth_; }
  double phi_deg() const override { return phi_deg_; }

 private:
  static constexpr int kMaxLags = 8;
  inline std::uint64_t next_random() noexcept;
  inline double gauss() noexcept;
  inline void quantise(std::size_t channel, double volts) noexcept;
  const float* normal_ = nullptr;
  std::array<double, kStations + 1> inv_slope_{}, intercept_{};
  double inv_t0_per_volt_ = 0.0, inv_phi_per_volt_ = 0.0;
  double adc_mid_ = 0.0, adc_lsb_ = 0.0, adc_inv_lsb_ = 0.0, adc_lo_ = 0.0, adc_hi_ = 0.0;
  PlantConfig cfg_;
  std::shared_ptr<const ReducedModel> m_;
  DelayedRampActuator actuator_;  ///< with a rate limit only
  RampActuator ramp_;
  std::vector<double> delay_ring_;  ///< the last delay + 1 commands
  std::size_t delay_head_ = 0;
  bool linear_actuator_;
  double e_a_ = 0.0, ate_a_ = 0.0;    ///< e^(−aT), aT·e^(−aT)
  double lag_deg_ = 0.0, phi_meas_deg_ = 0.0;
  Adc adc_;
  double period_s_;
  std::int64_t k_ = 0;
  double phi_deg_ = 0.0;
  std::array<double, kMaxLags> y_{}, u_{};  ///< y(k−1..), u(k−1..)
  double n_u_ = 0.0, rho_u_ = 0.0, sigma_u_ = 0.0, drive_u_ = 0.0;
  bool noisy_ = false;
  double hole_area_ratio_ = 1.0;  ///< (d / 0.2 in)²
  double sigma_up_ = 0.0, sigma_down_ = 0.0, sigma_p0_psi_ = 0.0, sigma_t0_R_ = 0.0, sigma_phi_deg_ = 0.0;
  std::uint64_t rng_ = 1, bits_ = 0;
  int bits_left_ = 0;
  FlowTruth truth_{};
  DaqFrame frame_{};
};

}  // namespace stc::sim
