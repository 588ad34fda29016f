// Cross-check against tests/vectors/gas_vectors.csv, written by gen_gas_vectors.py (numpy from the textbook
// forms; the two-branch inverses by scipy's brentq on the plain, not logarithmic, functions) for
// γ = 1.3, 1.4, 5/3. Both sides are double precision; the forms differ (e.g. p02/p01 from the two total
// pressures here, from ρ and p ratios in the C++), so agreement is to a few ulp × the condition number:
// 1e-12 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "sim/gas/fanno.hpp"
#include "sim/gas/isentropic.hpp"
#include "sim/gas/normal_shock.hpp"

namespace stc::sim::gas {
namespace {

double evaluate(const std::string& q, double m, double g) {
  if (q == "p_p0") return p_p0(m, g);
  if (q == "t_t0") return t_t0(m, g);
  if (q == "rho_rho0") return rho_rho0(m, g);
  if (q == "a_astar") return a_astar(m, g);
  if (q == "m2") return normal_shock(m, g).m2;
  if (q == "p2_p1") return normal_shock(m, g).p2_p1;
  if (q == "t2_t1") return normal_shock(m, g).t2_t1;
  if (q == "rho2_rho1") return normal_shock(m, g).rho2_rho1;
  if (q == "p02_p01") return normal_shock(m, g).p02_p01;
  if (q == "fanno_4fl_d") return fanno(m, g).fanno_4fl_d;
  if (q == "p_pstar") return fanno(m, g).p_pstar;
  if (q == "t_tstar") return fanno(m, g).t_tstar;
  if (q == "rho_rhostar") return fanno(m, g).rho_rhostar;
  if (q == "p0_p0star") return fanno(m, g).p0_p0star;
  ADD_FAILURE() << "unknown quantity " << q;
  return NAN;
}

TEST(ScipyVectors, EveryRowAgrees) {
  std::ifstream in(STC_TEST_VECTORS_DIR "/gas_vectors.csv");
  ASSERT_TRUE(in) << "missing " STC_TEST_VECTORS_DIR "/gas_vectors.csv";
  std::string line;
  std::getline(in, line);  // header
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string gs, ms, q, vs;
    std::getline(ss, gs, ',');
    std::getline(ss, ms, ',');
    std::getline(ss, q, ',');
    std::getline(ss, vs, ',');
    const double g = std::stod(gs), m = std::stod(ms), v = std::stod(vs);
    SCOPED_TRACE(line);
    if (q.rfind("inv_", 0) == 0) {  // inverse rows: `m` is scipy's Mach number for the value v
      const Branch b = q.find("subsonic") != std::string::npos ? Branch::subsonic : Branch::supersonic;
      const double ours = q.find("a_astar") != std::string::npos ? mach_from_a_astar(v, b, g)
                                                                 : mach_from_fanno_4fl_d(v, b, g);
      EXPECT_NEAR(ours, m, 1e-12 * m);
    } else {
      EXPECT_NEAR(evaluate(q, m, g), v, 1e-12 * std::fabs(v));
    }
    ++rows;
  }
  EXPECT_GT(rows, 300);
}

}  // namespace
}  // namespace stc::sim::gas
