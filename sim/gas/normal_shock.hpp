#pragma once
// Normal shock relations of a calorically perfect gas (Anderson, Modern Compressible Flow, §3.6; NACA 1135).
#include "sim/gas/isentropic.hpp"

namespace stc::sim::gas {

struct NormalShock {
  double m2;         ///< downstream Mach number
  double p2_p1;      ///< static pressure ratio
  double t2_t1;      ///< static temperature ratio
  double rho2_rho1;  ///< density ratio (= u1/u2)
  double p02_p01;    ///< total pressure ratio (the loss)
};

/// The jump for upstream Mach `mach1` > 1.
NormalShock normal_shock(double mach1, double gamma = kGammaAir);

/// Inverses: the upstream Mach number from each downstream quantity (all monotone in M1).
double mach1_from_m2(double m2, double gamma = kGammaAir);
double mach1_from_p2_p1(double p2_p1, double gamma = kGammaAir);
double mach1_from_rho2_rho1(double rho2_rho1, double gamma = kGammaAir);
double mach1_from_t2_t1(double t2_t1, double gamma = kGammaAir);
double mach1_from_p02_p01(double p02_p01, double gamma = kGammaAir);

}  // namespace stc::sim::gas
