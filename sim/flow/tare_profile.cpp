// The tare profile of sim/flow/tare_profile.hpp: the Mach number and p/P0 along the duct from the isentropic and Fanno
// relations, and swallow_area_ratio(), the throat that passes the flow behind a normal shock at the hinge (1 when the
// tare flow there is not supersonic).
#include "sim/flow/tare_profile.hpp"

#include <algorithm>

#include "sim/flow/geometry.hpp"
#include "sim/gas/fanno.hpp"
#include "sim/gas/isentropic.hpp"
#include "sim/gas/normal_shock.hpp"

namespace stc::sim {

double tare_mach(const FlowConfig& c, double cf, double x_in) {
  const auto& g = c.geometry;
  const double gamma = c.gamma;
  const double ratio = nozzle_area_ratio(g, x_in) / g.throat_area_ratio;  // A/A*
  if (x_in < 0.0) {
    if (ratio <= 1.0) return 1.0;
    return gas::mach_from_a_astar(ratio, x_in < g.x_throat_in ? gas::Branch::subsonic : gas::Branch::supersonic,
                                  gamma);
  }
  const double m_exit = gas::mach_from_a_astar(1.0 / g.throat_area_ratio, gas::Branch::supersonic, gamma);
  const double d_h = 2.0 * g.width_in * g.height_in / (g.width_in + g.height_in);
  const double remaining = gas::fanno_4fl_d(m_exit, gamma) - 4.0 * cf * x_in / d_h;
  return gas::mach_from_fanno_4fl_d(std::max(remaining, 0.0), gas::Branch::supersonic, gamma);
}

double tare_p_over_p0(const FlowConfig& c, double cf, double x_in) {
  const double m = tare_mach(c, cf, x_in);
  if (x_in < 0.0) return gas::p_p0(m, c.gamma);
  const double m_exit = tare_mach(c, cf, 0.0);
  return gas::p_p0(m_exit, c.gamma) * gas::fanno(m, c.gamma).p_pstar / gas::fanno(m_exit, c.gamma).p_pstar;
}

double swallow_area_ratio(const FlowConfig& c, double cf) {
  const double m_hinge = tare_mach(c, cf, c.geometry.x_hinge_in);
  return m_hinge > 1.0 ? 1.0 / gas::a_astar(gas::normal_shock(m_hinge, c.gamma).m2, c.gamma) : 1.0;
}

std::vector<double> tare_mach(const FlowConfig& c, double cf, const std::vector<double>& x_in) {
  std::vector<double> m(x_in.size());
  std::transform(x_in.begin(), x_in.end(), m.begin(), [&](double x) { return tare_mach(c, cf, x); });
  return m;
}

}  // namespace stc::sim
