#pragma once
// Linear interpolation of a quantity sampled at ascending positions (cell centres), held constant beyond the
// ends: the transducer stations' pressures from the flow's cells.
#include <algorithm>
#include <vector>

#include "sim/flow/flow_truth.hpp"

namespace stc::sim {

inline double interpolate_linear(const std::vector<double>& x, const std::vector<double>& v, double at) {
  auto it = std::upper_bound(x.begin(), x.end(), at);
  if (it == x.begin()) return v.front();
  if (it == x.end()) return v.back();
  const auto j = static_cast<std::size_t>(it - x.begin());
  const double w = (at - x[j - 1]) / (x[j] - x[j - 1]);
  return (1.0 - w) * v[j - 1] + w * v[j];
}

/// q₁ = ½γpM² (psi) of the supersonic core just ahead of the leading edge, read off a profile whose shock is
/// smeared over a few cells (the captured solver's): at the node two before the first at or past x_le_in.
inline double core_q1_from_profile(const FlowProfile& pr, double x_le_in, double gamma) {
  auto it = std::lower_bound(pr.x_in.begin(), pr.x_in.end(), std::min(x_le_in, pr.x_in.back()));
  std::size_t j = static_cast<std::size_t>(it - pr.x_in.begin());
  j = j >= 2 ? j - 2 : 0;
  return 0.5 * gamma * pr.p_psia[j] * pr.mach[j] * pr.mach[j];
}

}  // namespace stc::sim
