#pragma once
// The continuous models of Table 5.2 fitted in simulation (output-error) mode, as the MATLAB System
// Identification Toolbox's process models were (`procest`, "simulation" focus, §5.2):
//     lag:            G = K / (s + p)
//     lead_lag:       G = K (s + z) / (s + p)
//     integrator:     G = K (s + z) / (s (s + p))          (Eq 5.11 is one, with its ZOH Eq 5.12)
// The input is held between samples (ZOH); the initial state is estimated with the parameters (MATLAB's
// InitialCondition 'estimate'). Method: in the partial-fraction form
//     lag: y = w1 x,   lead_lag: y = w0 u + w1 x,   integrator: y = w1 x + w2 ξ,   x' = −p x + u, ξ' = u,
// the output is linear in the weights w and in the free-response weights for a fixed pole p, so the pole
// is found first by variable projection (a 1-D search: log grid then golden section), and all parameters are
// then refined jointly by Ceres (Levenberg–Marquardt, central differences) from that start. Deterministic.
#include <cstddef>
#include <span>
#include <string>

#include "controller/sysid/transfer_function.hpp"

namespace stc::control {

enum class ContinuousStructure { lag, lead_lag, integrator };
const char* name(ContinuousStructure s);

struct ContinuousModel {
  ContinuousStructure structure = ContinuousStructure::lag;
  double gain = 0.0;  ///< K
  double pole = 0.0;  ///< p (rad/s), the non-integrating pole at −p
  double zero = 0.0;  ///< z (lead_lag, integrator), the zero at −z
  double delay_s = 0.0;
  ContinuousTf tf() const;
};

struct ContinuousFitOptions {
  double sample_time_s = 1e-3;
  std::size_t delay_samples = 0;  ///< dead time, whole samples
  double pole_min_per_s = 0.05, pole_max_per_s = 0.0;  ///< search range of p (max 0: 0.5/T)
  int max_iterations = 100;
};

struct ContinuousFit {
  ContinuousModel model;
  std::vector<double> simulated;  ///< the model's output over the estimation record (estimated initial state)
  double e_rms = 0.0, bias = 0.0; ///< of y − simulated
  int iterations = 0;
  bool converged = false;
};

/// Throws InputError for mismatched lengths, fewer than 20 samples, non-finite data.
ContinuousFit fit_continuous(ContinuousStructure structure, std::span<const double> u, std::span<const double> y,
                             const ContinuousFitOptions& options = {});

}  // namespace stc::control
