#pragma once
// The reduced-order plant (scenario key plant.model: reduced; issue 10): the quasi-1D flow replaced by what was
// identified from it (validation/reduced/make_reduced_model.py → data/reduced_plant.yaml), behind the same
// SampledPlant seam, for screening campaigns at ≥ 10⁴ × real time. Per sample:
//   φ        the plant's own ramp actuator (Eq 3.1 with its 18 ms delay): the same as the quasi-1D plant's;
//   u        the steady LE at φ: the static map x_ss(φ) from the quasi-1D plant's steady states, moved towards
//            the hole-open map by the hole's opening (× (d / 0.2 in)², the bleed's area) and linearly in P0
//            between the maps at the reference and a lower P0;
//   x_LE     the identified Hammerstein dynamics: ARX(na, nb, nk) with unit DC gain on u + n_u, where n_u is
//            an Ornstein–Uhlenbeck input disturbance (τ of the throat forcing) sized so that x_LE's σ is the
//            quasi-1D plant's (scaled by noise.throat_sigma / 0.004);
//   p_i      P0(t) × the steady wall-pressure profile p_i/P0 at x_LE (the tare profile while no train has
//            formed), plus white noise of the measured transducer residual σ (ahead of / behind the LE);
//   volts    Table G.1 and the 16-bit ADC, as the quasi-1D plant's transducer chain writes them.
// Not modelled (the quasi-1D plant is the reference for these): unstart and restart hysteresis (a train whose
// LE passes 0.5 in is flagged unstarted, not latched), the chamber and tank dynamics, the Re dependence of
// the dynamics, transducer gain errors and band-limited fluctuations. Gaussian draws come from a fixed table of
// 2^16 normal deviates indexed by a seeded xorshift stream: the marginals are normal, the draws independent,
// and a sample costs table lookups instead of logarithms.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/actuator/delayed_ramp_actuator.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/sampled_plant.hpp"
#include "sim/transducers/adc.hpp"

namespace stc::sim {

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
  double p_sigma_up_rel = 0.0, p_sigma_down_rel = 0.0;
  double hole_ref_diameter_in = 0.2;

  /// Throws InputError naming the first inconsistency (sizes, order, DC gain).
  void validate() const;
  double steady_x_in(double phi_deg, double hole_opening, double p0_psia) const;
};

class ReducedPlant final : public SampledPlant {
 public:
  ReducedPlant(const PlantConfig& config, std::shared_ptr<const ReducedModel> model);
  void reset(double command_deg, bool keep_transducers = false) override;
  void step(double command_deg) override;
  const DaqFrame& read() const override { return frame_; }
  double time_s() const override { return static_cast<double>(k_) * period_s_; }
  FlowTruth truth() const override { return truth_; }
  double phi_deg() const override { return phi_deg_; }

 private:
  static constexpr int kMaxLags = 8;
  double gauss() noexcept;
  PlantConfig cfg_;
  std::shared_ptr<const ReducedModel> m_;
  DelayedRampActuator actuator_;
  Adc adc_;
  double period_s_;
  std::int64_t k_ = 0;
  double phi_deg_ = 0.0;
  std::array<double, kMaxLags> y_{}, u_{};  ///< y(k−1..), u(k−1..)
  double n_u_ = 0.0, rho_u_ = 0.0, sigma_u_ = 0.0, drive_u_ = 0.0;
  double sigma_up_ = 0.0, sigma_down_ = 0.0, sigma_p0_psi_ = 0.0, sigma_t0_R_ = 0.0, sigma_phi_deg_ = 0.0;
  std::uint64_t rng_ = 1, bits_ = 0;
  int bits_left_ = 0;
  FlowTruth truth_{};
  DaqFrame frame_{};
};

}  // namespace stc::sim
