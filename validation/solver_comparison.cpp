// The two flow solvers on the same calibration (BENCHMARKS.md, docs/results/plant.md): the static maps of Eq 5.16–5.18
// (ramp raised 9 → 20° in half degrees from the tare, as calibrate_static verifies them), each solver's
// residuals against the dissertation (x_LE against Eq 5.16–5.18 where they give 2–18 in; P_BP/P0 against
// Eq 5.15 where the model's x_LE is 1–15 in — the same rules as the calibration file), and the fitted
// solver's difference from the captured one. Prints Markdown.
//   build/default/validation/solver_comparison [--calibration FILE]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "scenarios/flow_calibration.hpp"
#include "sim/flow/make_flow_solver.hpp"
#include "sim/flow/steady.hpp"
#include "validation/dissertation_maps.hpp"

using namespace stc::sim;
using stc::validation::kRampMaps;

int main(int argc, char** argv) {
  CLI::App app{"Fitted vs captured flow solver on the calibrated static maps"};
  std::string cal = stc::scenario::default_calibration_path();
  app.add_option("--calibration", cal, "plant calibration file")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::vector<double> phis;
  for (double phi = 9.0; phi <= 20.0 + 1e-9; phi += 0.5) phis.push_back(phi);
  constexpr int kMaps = 3;
  std::vector<SteadyResult> res[kMaps][2];
#pragma omp parallel for schedule(dynamic, 1) collapse(2)
  for (int k = 0; k < kMaps; ++k)
    for (int s = 0; s < 2; ++s) {
      FlowConfig c = stc::scenario::calibrated_flow_config(cal);
      c.solver = s == 0 ? SolverKind::fitted : SolverKind::captured;
      const auto flow = make_flow_solver(c);
      ConstantInputs in(0.0, kRampMaps[k].p0_psia);
      res[k][s] = static_map(*flow, in, {kRampMaps[k].p0_psia, kRampMaps[k].t0_R}, phis);
    }
  const char* names[2] = {"fitted", "captured"};
  std::printf("| map | phi (deg) | x Eq (in) | x fitted | x captured | dx f-c | PBP/P0 fitted | captured | d f-c |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  double sx[2] = {}, mx[2] = {}, sp[2] = {}, mp[2] = {}, dxm = 0, dpm = 0, dx16 = 0, dp16 = 0;
  int nx[2] = {}, np[2] = {};
  for (int k = 0; k < kMaps; ++k)
    for (std::size_t j = 0; j < phis.size(); ++j) {
      const FlowTruth &f = res[k][0][j].truth, &c = res[k][1][j].truth;
      const double xe = kRampMaps[k].x_in(phis[j]);
      const double rf = f.p_bp_psia / f.p0_psia, rc = c.p_bp_psia / c.p0_psia;
      std::printf("| %s | %.1f | %.2f | %.2f | %.2f | %+.2f | %.4f | %.4f | %+.4f |\n", kRampMaps[k].equation, phis[j], xe,
                  f.x_le_in, c.x_le_in, f.x_le_in - c.x_le_in, rf, rc, rf - rc);
      for (int s = 0; s < 2; ++s) {
        const FlowTruth& t = res[k][s][j].truth;
        const double r = t.p_bp_psia / t.p0_psia;
        if (t.formed && xe >= 2.0 && xe <= 18.0) {
          const double d = std::fabs(t.x_le_in - xe);
          sx[s] += d * d; mx[s] = std::max(mx[s], d); ++nx[s];
        }
        if (t.formed && t.x_le_in >= 1.0 && t.x_le_in <= 15.0) {
          const double d = std::fabs(r - stc::validation::eq5_15_p_ratio(t.x_le_in));
          sp[s] += d * d; mp[s] = std::max(mp[s], d); ++np[s];
        }
      }
      if (f.formed && c.formed && phis[j] >= 16.0) {  // the operating range of Ch V–VI
        dx16 = std::max(dx16, std::fabs(f.x_le_in - c.x_le_in));
        dp16 = std::max(dp16, std::fabs(rf - rc));
      }
      if (f.formed && c.formed) {
        dxm = std::max(dxm, std::fabs(f.x_le_in - c.x_le_in));
        dpm = std::max(dpm, std::fabs(rf - rc));
      }
    }
  std::printf("\n| solver | x points | x rms (in) | x max (in) | P points | P rms | P max |\n|---|---|---|---|---|---|---|\n");
  for (int s = 0; s < 2; ++s)
    std::printf("| %s | %d | %.3f | %.3f | %d | %.4f | %.4f |\n", names[s], nx[s], std::sqrt(sx[s] / std::max(nx[s], 1)),
                mx[s], np[s], std::sqrt(sp[s] / std::max(np[s], 1)), mp[s]);
  std::printf("\nfitted - captured: max |dx| %.3f in, max |d PBP/P0| %.4f over 9-20 deg; %.3f in, %.4f over 16-20 deg\n",
              dxm, dpm, dx16, dp16);
  return 0;
}
