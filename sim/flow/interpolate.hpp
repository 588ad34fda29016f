#pragma once
// Linear interpolation of a quantity sampled at ascending positions (cell centres), held constant beyond the
// ends: the transducer stations' pressures from the flow's cells.
#include <algorithm>
#include <vector>

namespace stc::sim {

inline double interpolate_linear(const std::vector<double>& x, const std::vector<double>& v, double at) {
  auto it = std::upper_bound(x.begin(), x.end(), at);
  if (it == x.begin()) return v.front();
  if (it == x.end()) return v.back();
  const auto j = static_cast<std::size_t>(it - x.begin());
  const double w = (at - x[j - 1]) / (x[j] - x[j - 1]);
  return (1.0 - w) * v[j - 1] + w * v[j];
}

}  // namespace stc::sim
