#pragma once
// What a wall transducer sees of the core pressure under the shock train's leading edge.
//
// The quasi-1D flow gives the core pressure, with the leading shock as a jump. At the wall the shock meets the
// boundary layer: the pressure rise starts ahead of the core shock (upstream influence through the subsonic
// part of the layer, then separation under the λ-foot) and is completed behind it (the foot's rear leg and
// reattachment), over an interaction a few boundary-layer thicknesses long, centred on the λ's middle — the
// optical leading edge. The wall pressure here is the core profile smoothed by a two-sided exponential kernel,
//     p_wall(x) = ∫ p_core(x') e^{−|x' − x|/ℓ} / (2ℓ) dx',
// the exponential being the shape of the free-interaction's upstream influence; ℓ = 0 gives the core pressure
// itself. It changes what the stations read (a rise spread over ≈ 4ℓ instead of a jump that the 1.188 in
// spacing cannot resolve), not the flow.
#include <vector>

namespace stc::sim {

/// p_wall at x_in for the piecewise-linear core profile (x_in ascending, a repeated x is a jump: the value
/// before it, then after), exact for that profile; beyond its ends the end values hold. length_in ≤ 0: linear
/// interpolation of the profile. Never allocates.
double wall_pressure(const std::vector<double>& x_in, const std::vector<double>& p, double at_x_in, double length_in);

}  // namespace stc::sim
