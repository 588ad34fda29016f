#pragma once
// The 1-D Euler pieces of the finite-volume scheme, in the solver's non-dimensional units (p / p_ref,
// ρ / ρ_ref, u / a_ref with a_ref = √(R T_ref), so p = ρ T): primitive state, physical flux, and the HLLC
// flux (Toro, Riemann Solvers, §10.4; Davis wave-speed estimates). Inline: they run per face per RHS call.
#include <algorithm>
#include <cmath>

namespace stc::sim::euler {

struct Prim {
  double rho, u, p;
};

inline double energy(const Prim& q, double g) { return q.p / (g - 1.0) + 0.5 * q.rho * q.u * q.u; }
inline double sound_speed(const Prim& q, double g) { return std::sqrt(g * q.p / q.rho); }
inline double total_enthalpy(const Prim& q, double g) {
  return g / (g - 1.0) * q.p / q.rho + 0.5 * q.u * q.u;
}

inline void physical_flux(const Prim& q, double g, double f[3]) {
  const double e = energy(q, g);
  f[0] = q.rho * q.u;
  f[1] = q.rho * q.u * q.u + q.p;
  f[2] = (e + q.p) * q.u;
}

inline void hllc_flux(const Prim& l, const Prim& r, double g, double f[3]) {
  const double al = sound_speed(l, g), ar = sound_speed(r, g);
  const double sl = std::min(l.u - al, r.u - ar);
  const double sr = std::max(l.u + al, r.u + ar);
  if (sl >= 0.0) return physical_flux(l, g, f);
  if (sr <= 0.0) return physical_flux(r, g, f);
  const double ml = l.rho * (sl - l.u), mr = r.rho * (sr - r.u);
  const double ss = (r.p - l.p + l.u * ml - r.u * mr) / (ml - mr);
  const Prim& k = ss >= 0.0 ? l : r;
  const double sk = ss >= 0.0 ? sl : sr;
  double fk[3];
  physical_flux(k, g, fk);
  const double ek = energy(k, g);
  const double c = k.rho * (sk - k.u) / (sk - ss);
  const double ustar[3] = {c, c * ss, c * (ek / k.rho + (ss - k.u) * (ss + k.p / (k.rho * (sk - k.u))))};
  const double uk[3] = {k.rho, k.rho * k.u, ek};
  for (int v = 0; v < 3; ++v) f[v] = fk[v] + sk * (ustar[v] - uk[v]);
}

/// The state behind a normal shock standing in the supersonic state q of Mach number `mach` (Rankine–Hugoniot);
/// its Mach number goes to *m_behind when given. The outlet boundaries use it while the flow reaching them is
/// still supersonic.
inline Prim behind_normal_shock(const Prim& q, double mach, double g, double* m_behind = nullptr) {
  const double m2 = mach * mach;
  const double r = (g + 1.0) * m2 / ((g - 1.0) * m2 + 2.0);
  if (m_behind != nullptr) *m_behind = std::sqrt((1.0 + 0.5 * (g - 1.0) * m2) / (g * m2 - 0.5 * (g - 1.0)));
  return {q.rho * r, q.u / r, q.p * (1.0 + 2.0 * g / (g + 1.0) * (m2 - 1.0))};
}

/// van Albada's smooth limited slope from the left and right differences (per unit length). Smooth (kind
/// to Newton), symmetric, and zero at extrema; eps keeps it defined where both differences vanish.
inline double van_albada(double dl, double dr, double eps) {
  const double num = dl * (dr * dr + eps) + dr * (dl * dl + eps);
  const double den = dl * dl + dr * dr + 2.0 * eps;
  return dl * dr > 0.0 ? num / den : 0.0;
}

}  // namespace stc::sim::euler
