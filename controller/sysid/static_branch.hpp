#pragma once
// The control nonlinearity from a steady static map (the dissertation's method, §5.5 and runs 5.3–5.8: the
// ramp stepped and held, x_Meas against φ): the forward polynomial φ → x and its separately regressed inverse
// x → φ, fitted on the branch of the map a controller may use.
//
// The plant's map x_LE(φ) is not monotone over the actuator's travel: below the angle where the train forms
// fully (≈ 11–12° in this plant) x_LE falls again as φ falls, and above the unstart angle the LE is in the
// nozzle. An integral loop through the inverse map is stable only where dx/dφ keeps one sign, so the branch is
// [φ at the map's maximum x, φ where x first falls to x_min_in]; the controller's command limits are that
// branch (the loop's anti-windup then holds u_I at the x the limits can reach).
#include <vector>

#include "controller/sysid/polynomial.hpp"

namespace stc::control {

struct StaticBranchFit {
  PolynomialFit forward;  ///< x_in = P(φ_deg)
  PolynomialFit inverse;  ///< φ_deg = P⁻¹(x_in)
  double phi_lo_deg = 0, phi_hi_deg = 0;  ///< the monotone branch used (the command limits)
  double x_hi_in = 0, x_lo_in = 0;        ///< x at its ends
  std::size_t points = 0;                 ///< map points fitted
};

/// `phi_deg` ascending, `x_in` the steady LE at each. The branch starts at the largest x and ends at the last
/// angle before x falls below `x_min_in` (linearly interpolated to x_min_in); x must fall strictly along it.
/// Throws InputError when fewer than order + 2 points remain or x does not fall monotonically on the branch.
StaticBranchFit fit_static_branch(const std::vector<double>& phi_deg, const std::vector<double>& x_in,
                                  double x_min_in, int order = 3, int inverse_order = 3);

}  // namespace stc::control
