#pragma once
// What the flow solver knows that no transducer sees (docs/physics.md §7): the leading-edge position, the
// unstart flag, mass flows, and the wall-pressure profile, in the rig's units.
#include <array>
#include <vector>

#include "sim/transducers/stations.hpp"  // the 14 stations: kStations, kStationX_in, kBackPressureStation

namespace stc::sim {

struct FlowTruth {
  double t_s = 0;
  double x_le_in = 0;        ///< LE: the steepest compression of the first jump downstream of the throat,
                             ///< refined inside the cell (leading_edge.hpp); the hinge when no train is formed
  bool formed = false;       ///< a shock train sits in the duct (the outlet is choked)
  bool unstarted = false;    ///< x_LE < 0.5 in (the LE left the duct), or no supersonic cell for x > 0
  double p0_psia = 0;        ///< chamber total pressure
  double p_bp_psia = 0;      ///< wall pressure at station 14
  double p_tank_psia = 0;
  double mdot_in_kg_s = 0, mdot_out_kg_s = 0, mdot_bleed_kg_s = 0;
  double a_eff = 0;          ///< A_t,eff/A of the ramp throat in the last evaluation (0 when not choked)
  std::array<double, kStations> p_station_psia{};
};

struct FlowProfile {
  std::vector<double> x_in, p_psia, mach, rho_kg_m3, u_m_s;
};

}  // namespace stc::sim
