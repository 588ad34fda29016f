#pragma once
// Hammerstein models (App C.2, Fig 5.4): a static polynomial u_NL = f(v) feeding an ARX/NARX model, with the
// separately regressed inverse v ≈ f⁻¹(u_NL) for the controller's nonlinearity inversion (Eq 5.20–5.23).
//
// Scale: f and the linear part are only defined up to a common factor; here the linear part has unit DC gain
// (B(1)/A(1) = 1), so u_NL is the steady-state output in the output's units — as the dissertation's maps,
// whose u_NL is "the LE location the static model predicts" (Eq 5.18: φ = 16° → 15.3 in; Eq 5.24–5.26 have
// DC gains 0.98–1.02).
//
// Estimation of f from dynamic (APRBS) data, `two_stage` (Bai 1998, "An optimal two-stage identification
// algorithm for Hammerstein–Wiener nonlinear systems"; Chang & Luus 1971): the over-parameterised ARX
//     y(k) = Σ a_i y(k−i) + Σ_j Σ_p θ_jp v^p(k−nk−j+1) + d,     θ_jp = b_j c_p,
// is linear in (a, θ, d); the rank-1 factorisation of Θ = [θ_jp] by SVD gives b and c, normalised to
// B(1)/A(1) = 1; c0 = d / Σ b. Then, as the dissertation did, the dynamic part (ARX or NARX terms) is
// regressed on u_NL = f(v) (Eq 5.24–5.26), and the inverse is regressed on (u_NL, v). Without noise it
// recovers a true Hammerstein system exactly. `regress` instead fits f to (v(k), y(k)) pairs directly (the
// dissertation's static fit, meant for stepped steady-state data such as runs 5.3–5.8).
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "controller/sysid/narx.hpp"
#include "controller/sysid/polynomial.hpp"

namespace stc::control {

class HammersteinModel {
 public:
  HammersteinModel(StaticPolynomial forward, StaticPolynomial inverse, NarxModel dynamic);

  const StaticPolynomial& forward() const { return forward_; }
  const StaticPolynomial& inverse() const { return inverse_; }
  const NarxModel& dynamic() const { return dynamic_; }
  std::vector<double> u_nl(std::span<const double> v) const { return forward_(v); }
  /// As NarxModel::predict / simulate, on the raw input v (mapped through f first).
  Prediction predict(std::span<const double> y, std::span<const double> v, std::size_t horizon) const;
  std::vector<double> simulate(std::span<const double> v, std::span<const double> y_init) const;

 private:
  StaticPolynomial forward_, inverse_;
  NarxModel dynamic_;
};

enum class StaticMethod { two_stage, regress };

struct HammersteinOptions {
  int static_order = 3;   ///< K of f (Eq 5.16–5.19: 3 for φ; Eq 5.4–5.6, 5.15: 2 for P_BP, P_BP/P0)
  int inverse_order = 3;  ///< of the inverse (Eq 5.20–5.23: 3)
  StaticMethod method = StaticMethod::two_stage;
  /// Orders of the over-parameterised first stage (two_stage) and, when `terms` is empty, of the ARX part.
  ArxOrders orders{2, 2, 1};
  std::vector<Term> terms;  ///< explicit NARX terms of the dynamic part (empty: ARX `orders`)
};

struct HammersteinFit {
  HammersteinModel model;
  NarxFit dynamic;              ///< the dynamic part regressed on u_NL
  PolynomialFit inverse;        ///< the inverse's regression
  std::optional<PolynomialFit> static_regression;  ///< method regress only
  double first_stage_rank1 = 1.0;  ///< σ1 / (Σ σ²)^½ of Θ: 1 for an exact Hammerstein structure
};

HammersteinFit fit_hammerstein(std::span<const IoRecord> data, const HammersteinOptions& options);

}  // namespace stc::control
