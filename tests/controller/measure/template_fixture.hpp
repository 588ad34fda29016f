#pragma once
// A synthetic wall-pressure template with a known shape, and samples generated from it at a known LE: the
// template method's tests check that it gives back the LE the samples were made with.
//   g(ξ) = 1 upstream of the LE (ξ < 0); a jump to 2 over 0.2 in; then a linear recovery to 3 at ξ = 10 in; flat.
#include <cmath>
#include <cstdint>
#include <memory>

#include "controller/measure/le_template.hpp"

namespace stc::control::test {

inline double shape(double xi) {
  if (xi < 0.0) return 1.0;
  if (xi < 0.2) return 1.0 + xi / 0.2;
  if (xi < 10.0) return 2.0 + (xi - 0.2) / 9.8;
  return 3.0;
}

inline constexpr double kTareOverP0 = 0.2;
inline constexpr double kP0 = 24.0;

inline LeTemplate synthetic_template() {
  LeTemplate t;
  t.xi_min_in = -12.0;
  t.xi_step_in = 0.1;
  t.xi_points = 321;
  t.x_le_points = 1;  // one row: the shape does not depend on where the LE is
  LeTemplateProfile p;
  p.p0_psia = kP0;
  for (int k = 0; k <= 320; ++k) p.ratio.push_back(shape(t.xi_min_in + 0.1 * k));
  t.profiles.push_back(p);
  t.tare_p_over_p0.fill(kTareOverP0);
  t.residual_sigma = 0.05;
  t.no_train_below_deg = 8.0;
  t.filter.q_in_per_sqrt_s = 1.0;
  t.filter.r_scale = 1.0;
  return t;
}

/// A sample of the synthetic flow with the LE at x_le_in (noise: a ratio error of `noise` × a uniform in [−1, 1)).
inline Sample template_sample(double x_le_in, double phi_deg = 17.0, double noise = 0.0, std::uint64_t* rng = nullptr) {
  Sample s;
  s.p0_psia = kP0;
  s.phi_meas_deg = phi_deg;
  for (std::size_t i = 0; i < kStations; ++i) {
    double r = shape(kRigStationX_in[i] - x_le_in);
    if (rng) {
      *rng = *rng * 6364136223846793005ULL + 1442695040888963407ULL;
      r += noise * (static_cast<double>(*rng >> 11) * 0x1.0p-53 * 2.0 - 1.0);
    }
    s.p_psia[i] = kTareOverP0 * kP0 * r;
  }
  return s;
}

inline Tare synthetic_tare() {
  Tare t;
  t.p_psia.fill(kTareOverP0 * kP0);
  return t;
}

}  // namespace stc::control::test
