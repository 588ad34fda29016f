#pragma once
// The analytic started flow with the ramp down (docs/physics.md §3): isentropic through the nozzle (subsonic
// before the throat, supersonic after), then Fanno flow from the nozzle-exit Mach number along the test
// section: 4fL*/D(M(x)) = 4fL*/D(M_exit) − 4 C_f x / D_h. It is the initial condition of every run and
// the reference of the tare verification test.
#include <vector>

#include "sim/flow/flow_config.hpp"

namespace stc::sim {

/// Mach number of the started, ramp-down flow at x (in) for a constant Fanning C_f.
double tare_mach(const FlowConfig& config, double cf, double x_in);

/// Static pressure / chamber total pressure of the same flow at x (in): p_p0(M) in the nozzle; in the duct
/// p_p0(M_exit)·(p/p*)(M)/(p/p*)(M_exit) (Fanno: T0 constant, p0 falls).
double tare_p_over_p0(const FlowConfig& config, double cf, double x_in);

/// A_t,eff/A above which a formed train is swallowed: the ramp throat passes the flow behind a normal shock
/// at the hinge, 1/(A/A*)(M2(M_hinge)) with M_hinge from this flow; 1 when the hinge flow is not supersonic.
double swallow_area_ratio(const FlowConfig& config, double cf);

/// The same at several positions.
std::vector<double> tare_mach(const FlowConfig& config, double cf, const std::vector<double>& x_in);

}  // namespace stc::sim
