// The monotone branch of a stepped static map and its two polynomials (controller/sysid/static_branch.hpp): the points
// from the map's maximum x on while x falls strictly, ended where x crosses x_min_in (interpolated), then the forward
// polynomial and the separately regressed inverse fitted on them.
#include "controller/sysid/static_branch.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {

StaticBranchFit fit_static_branch(const std::vector<double>& phi_deg, const std::vector<double>& x_in,
                                  double x_min_in, int order, int inverse_order) {
  if (phi_deg.size() != x_in.size()) throw InputError("x_in", "has a different length from phi_deg");
  for (std::size_t i = 1; i < phi_deg.size(); ++i)
    if (!(phi_deg[i] > phi_deg[i - 1])) throw InputError("phi_deg", "is not strictly ascending");
  for (double x : x_in)
    if (!std::isfinite(x)) throw InputError("x_in", "has a non-finite value");
  if (phi_deg.empty()) throw InputError("phi_deg", "is empty");
  const std::size_t top = static_cast<std::size_t>(std::max_element(x_in.begin(), x_in.end()) - x_in.begin());
  std::vector<double> phi, x;
  for (std::size_t i = top; i < phi_deg.size(); ++i) {
    if (x_in[i] < x_min_in) {
      // The branch ends where x crosses x_min_in between the last kept point and this one.
      const double f = (x.back() - x_min_in) / (x.back() - x_in[i]);
      phi.push_back(phi.back() + f * (phi_deg[i] - phi.back()));
      x.push_back(x_min_in);
      break;
    }
    if (!x.empty() && !(x_in[i] < x.back()))
      throw InputError("x_in", "does not fall strictly from its maximum at " + std::to_string(phi_deg[top]) +
                                   " deg (at " + std::to_string(phi_deg[i]) + " deg)");
    phi.push_back(phi_deg[i]);
    x.push_back(x_in[i]);
  }
  const std::size_t need = static_cast<std::size_t>(std::max(order, inverse_order)) + 2;
  if (phi.size() < need)
    throw InputError("phi_deg", "leaves " + std::to_string(phi.size()) + " points on the monotone branch; expected at least " +
                                    std::to_string(need));
  StaticBranchFit r;
  r.forward = fit_polynomial(phi, x, order);
  r.inverse = fit_polynomial(x, phi, inverse_order);
  r.phi_lo_deg = phi.front();
  r.phi_hi_deg = phi.back();
  r.x_hi_in = x.front();
  r.x_lo_in = x.back();
  r.points = phi.size();
  return r;
}

}  // namespace stc::control
