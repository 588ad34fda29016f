#pragma once
// The test-section unit Reynolds number as the dissertation computes it (Appendix A, Eq A.1–A.9), with the
// gas-constant erratum of docs/reference.md fixed (R = 53.35 ft·lbf/(lbm·°R), not the universal 1545.31).
#include "sim/gas/isentropic.hpp"

namespace stc::sim::gas {

struct UnitReynolds {
  double mach;          ///< from P0/Ps, Eq A.2
  double t_K;           ///< static temperature, Eq A.4
  double velocity_m_s;  ///< Eq A.5–A.6
  double rho_kg_m3;     ///< Eq A.7
  double mu_pa_s;       ///< Sutherland, Eq A.8
  double re_per_m;
  double re_per_ft;  ///< Eq A.9
};

/// From the (tare-averaged) total pressure, total temperature and the static pressure at the first
/// station. Rig units in, as the DAQ reports them; 0 < ps_psia < p0_psia.
UnitReynolds unit_reynolds(double p0_psia, double t0_R, double ps_psia, double gamma = kGammaAir);

/// The same with the isentropic static pressure of `mach` (default the nozzle's 1.8) in place of a
/// measured Ps.
UnitReynolds unit_reynolds_isentropic(double p0_psia, double t0_R, double mach = 1.8,
                                      double gamma = kGammaAir);

}  // namespace stc::sim::gas
