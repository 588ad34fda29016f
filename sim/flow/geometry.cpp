// The duct's contour and grid (sim/flow/geometry.hpp): the nozzle's cosine area law, the dispersion mask, and the
// three-block grid with faces at the throat and at x = 0, its cell areas and perimeters by 3-point Gauss–Legendre.
#include "sim/flow/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/units.hpp"

namespace stc::sim {

double nozzle_area_ratio(const GeometryConfig& g, double x) {
  const double pi = std::numbers::pi;
  const double a_star = g.throat_area_ratio;
  if (x >= 0.0) return 1.0;
  if (x >= g.x_throat_in) {
    const double s = (x - g.x_throat_in) / (0.0 - g.x_throat_in);
    return a_star + (1.0 - a_star) * 0.5 * (1.0 - std::cos(pi * s));
  }
  const double s = (std::max(x, g.x_inlet_in) - g.x_inlet_in) / (g.x_throat_in - g.x_inlet_in);
  return a_star + (g.inlet_area_ratio - a_star) * 0.5 * (1.0 + std::cos(pi * s));
}

double dispersion_mask(const FlowConfig& c, double x_in) {
  const double pi = std::numbers::pi;
  const double onset = c.dispersion.onset_in, margin = c.dispersion.end_margin_in;
  const double xh = c.geometry.x_hinge_in;
  if (x_in <= 0.0 || x_in >= xh) return 0.0;
  double chi = 1.0;
  if (onset > 0.0 && x_in < onset) chi = 0.5 * (1.0 - std::cos(pi * x_in / onset));
  if (margin > 0.0 && x_in > xh - margin) chi *= 0.5 * (1.0 + std::cos(pi * (x_in - (xh - margin)) / margin));
  return chi;
}

Geometry::Geometry(const FlowConfig& c) : n_(c.grid.cells) {
  const auto& g = c.geometry;
  // L_ref: the test section's hydraulic diameter 4A/P (= 2.5 in for the square duct).
  l_ref_in_ = 2.0 * g.width_in * g.height_in / (g.width_in + g.height_in);
  l_ref_m_ = units::in_to_m(l_ref_in_);
  const double a_t_in2 = g.width_in * g.height_in;
  area_ts_ = a_t_in2 / (l_ref_in_ * l_ref_in_);

  // Three uniform blocks with nearly equal spacing; faces at the throat and at x = 0.
  const double len_c = g.x_throat_in - g.x_inlet_in, len_v = -g.x_throat_in, len_d = g.x_hinge_in;
  const double fn = c.grid.nozzle_refinement;  // the nozzle's cells per inch relative to the duct's
  const double per_in = n_ / (len_d + fn * (len_c + len_v));
  const int n_c = std::max(4, static_cast<int>(std::lround(fn * per_in * len_c)));
  const int n_v = std::max(4, static_cast<int>(std::lround(fn * per_in * len_v)));
  const int n_d = n_ - n_c - n_v;
  throat_face_ = n_c;
  first_duct_ = n_c + n_v;

  std::vector<double> xf_in(static_cast<std::size_t>(n_) + 1);
  for (int f = 0; f <= n_c; ++f) xf_in[f] = g.x_inlet_in + len_c * f / n_c;
  for (int f = 1; f <= n_v; ++f) xf_in[n_c + f] = g.x_throat_in + len_v * f / n_v;
  for (int f = 1; f <= n_d; ++f) xf_in[n_c + n_v + f] = len_d * f / n_d;
  xf_in[n_c] = g.x_throat_in;
  xf_in[n_c + n_v] = 0.0;

  auto area_in2_to_nd = [&](double ratio) { return ratio * area_ts_; };
  x_face_.resize(xf_in.size());
  area_face_.resize(xf_in.size());
  chi_face_.resize(xf_in.size());
  for (std::size_t f = 0; f < xf_in.size(); ++f) {
    x_face_[f] = xf_in[f] / l_ref_in_;
    area_face_[f] = area_in2_to_nd(nozzle_area_ratio(g, xf_in[f]));
    chi_face_[f] = c.dispersion.enabled ? dispersion_mask(c, xf_in[f]) : 0.0;
  }
  const auto n = static_cast<std::size_t>(n_);
  x_cell_.resize(n);
  dx_.resize(n);
  area_cell_.resize(n);
  perim_cell_.resize(n);
  fric_mask_.resize(n);
  // Cell averages of A by 3-point Gauss–Legendre (exact for quintics; the contour is smooth per block).
  const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  for (std::size_t i = 0; i < n; ++i) {
    const double a = xf_in[i], b = xf_in[i + 1], mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double avg = 0.0, perim = 0.0;
    for (int q = 0; q < 3; ++q) {
      const double ratio = nozzle_area_ratio(g, mid + half * gx[q]);
      avg += 0.5 * gw[q] * ratio;
      const double h_in = ratio * a_t_in2 / g.width_in;  // planar nozzle: W fixed, h(x) varies
      perim += 0.5 * gw[q] * 2.0 * (g.width_in + h_in);
    }
    x_cell_[i] = mid / l_ref_in_;
    dx_[i] = (b - a) / l_ref_in_;
    area_cell_[i] = area_in2_to_nd(avg);
    perim_cell_[i] = perim / l_ref_in_;
    fric_mask_[i] = (mid > 0.0 && c.friction.enabled) ? 1.0 : 0.0;
  }
}

double Geometry::x_in(double x_nondim) const { return x_nondim * l_ref_in_; }
double Geometry::nondim(double x_inches) const { return x_inches / l_ref_in_; }

}  // namespace stc::sim
