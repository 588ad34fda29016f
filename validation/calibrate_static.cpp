// calibrate_static — the plant's static calibration, rerunnable:
//   build/default/validation/calibrate_static [--cells N] [--out data/plant_calibration.yaml]
//
// What it fits, and how (docs/physics.md §4). The LE position depends on the ramp only through the effective
// throat a = A_t,eff/A, and x_LE(a) is monotone at a given Reynolds number. So:
//  1. For each operating point of Eq 5.16, 5.17, 5.18 (Table 5.1's P0, T0), march the plant through a
//     quasi-static sweep of a (imposed directly: C_d = 1, no chord, no curvature, a constant throat offset),
//     from just below the swallow limit down to the edge of unstart, recording x_LE(a) and P_BP/P0.
//  2. Fit the ramp law a(φ) = C_d (1 − (L_r/D) sin φ) − k₂ (φ − 17°)² by nonlinear least squares (Ceres)
//     to the three equations, over every half degree of 9–20° where the equation gives 2–18 in, through
//     the interpolated sweeps (C_f ∝ Re^−0.2 carries the Reynolds trend; ν₀ is held, it sets P_BP/P0).
//  3. Verify: run the real static maps — the ramp raised 9 → 20° in half degrees with the formation
//     switch, as in runs 5.3–5.8 — with the fitted values, and tabulate x_LE against each equation and
//     P_BP/P0 against Eq 5.15. Those residuals (not the fit's) are what the calibration file records.
// The three operating points run in parallel (OpenMP), one plant per thread.
#include <ceres/ceres.h>
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "sim/flow/captured_flow.hpp"
#include "sim/flow/steady.hpp"
#include "sim/gas/reynolds.hpp"
#include "stc_version.hpp"
#include "validation/dissertation_maps.hpp"

namespace {

using namespace stc;
using namespace stc::sim;
using validation::RampMap;

struct SweepPoint {
  double a, x_le_in, p_bp_over_p0;
};

std::vector<SweepPoint> sweep_throat(const FlowConfig& base, const RampMap& m) {
  // The effective throat imposed directly: C_d = a, no chord, no curvature. Each point is a fresh plant of
  // that C_d continued from the previous point's state (a quasi-static sweep).
  FlowConfig c = base;
  c.ramp.chord_in = 0.0;
  c.ramp.k2_per_deg2 = 0.0;
  c.ramp.phi_form_deg = 0.0;
  ConstantInputs in(17.0, m.p0_psia);
  FlowSnapshot snap;
  double a_swallow = 0.0;
  {
    c.ramp.cd = 1.0;
    CapturedFlow tare(c);
    tare.set_inputs(&in);
    tare.reset({m.p0_psia, m.t0_R});
    snap = tare.snapshot();
    a_swallow = tare.swallow_area_ratio();
  }
  std::vector<SweepPoint> pts;
  SteadyCriteria crit;
  crit.tol_x_in = 0.003;
  for (double a = a_swallow - 0.001; a > 0.85; a -= 0.002) {
    c.ramp.cd = a;
    CapturedFlow flow(c);
    flow.set_inputs(&in);
    flow.restore(snap);
    flow.restart();  // the formation switch sees the new throat
    const auto r = run_to_steady(flow, crit);
    std::fprintf(stderr, "  Eq %s a %.4f: x_LE %.3f formed %d unstarted %d converged %d (%.2f s)\n", m.equation, a,
                 r.truth.x_le_in, r.truth.formed, r.truth.unstarted, r.converged, r.settle_time_s);
    snap = flow.snapshot();
    if (!r.truth.formed && pts.empty()) continue;  // still at the swallow edge
    if (!r.converged || !r.truth.formed || r.truth.x_le_in < 0.5) break;
    pts.push_back({a, r.truth.x_le_in, r.truth.p_bp_psia / r.truth.p0_psia});
    if (r.truth.x_le_in < 1.0) break;
  }
  return pts;
}

/// x_LE at throat ratio a by linear interpolation of a sweep (a descending); clamped at the ends.
double x_of_a(const std::vector<SweepPoint>& s, double a) {
  if (a >= s.front().a) return s.front().x_le_in + (a - s.front().a) * 400.0;  // steep past the swallow edge
  if (a <= s.back().a) return s.back().x_le_in - (s.back().a - a) * 400.0;
  for (std::size_t k = 1; k < s.size(); ++k)
    if (a >= s[k].a) {
      const double w = (a - s[k].a) / (s[k - 1].a - s[k].a);
      return s[k].x_le_in + w * (s[k - 1].x_le_in - s[k].x_le_in);
    }
  return s.back().x_le_in;
}

/// The ramp law with th = {cd, chord_in, k2, m, n}; re_rel = Re/Re_ref (the Reynolds number of the map's run).
double ramp_law(const double* th, double phi_deg, double height_in, double re_rel) {
  const double b = th[1] * std::pow(re_rel, th[4]) / height_in * std::sin(phi_deg * std::numbers::pi / 180.0);
  const double d = phi_deg - 17.0;
  return th[0] * std::pow(re_rel, th[3]) * (1.0 - b) - th[2] * d * d;
}

struct MapResidual {
  const std::vector<SweepPoint>* sweep;
  double phi, x_eq, height_in, re_rel;
  bool operator()(const double* th, double* r) const {
    r[0] = x_of_a(*sweep, ramp_law(th, phi, height_in, re_rel)) - x_eq;
    return true;
  }
};

/// The unit Reynolds number the plant computes for an operating point (App A, isentropic M 1.8).
double re_of(const RampMap& m) { return gas::unit_reynolds_isentropic(m.p0_psia, m.t0_R).re_per_ft; }

std::vector<double> fit_angles(const RampMap& m) {
  std::vector<double> phis;
  for (double phi = 9.0; phi <= 20.0 + 1e-9; phi += 0.5)
    if (m.x_in(phi) >= 2.0 && m.x_in(phi) <= 18.0) phis.push_back(phi);
  return phis;
}

/// What the command line holds fixed during the fit, with the grid.
struct Held {
  int cells = GridConfig{}.cells;
  double cf_ref = FlowConfig{}.friction.cf_ref, nu0 = FlowConfig{}.dispersion.nu0_m2_s;
  double sub = FlowConfig{}.friction.subsonic_factor;
  double width = FlowConfig{}.dispersion.mach_width;
  double mach_switch = FlowConfig{}.dispersion.mach_switch;
  std::string out = "data/plant_calibration.yaml";

  FlowConfig flow() const {
    FlowConfig base;
    base.grid.cells = cells;
    base.friction.cf_ref = cf_ref;
    base.dispersion.nu0_m2_s = nu0;
    base.friction.subsonic_factor = sub;
    base.dispersion.mach_width = width;
    base.dispersion.mach_switch = mach_switch;
    validate(base);
    return base;
  }
};

constexpr int kMaps = 3;

/// 1. Sweeps of the effective throat at the three operating points (empty when one found too few points).
std::vector<std::vector<SweepPoint>> sweep_all(const FlowConfig& base) {
  std::vector<std::vector<SweepPoint>> sweeps(kMaps);
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < kMaps; ++k) sweeps[static_cast<std::size_t>(k)] = sweep_throat(base, validation::kRampMaps[k]);
  for (int k = 0; k < kMaps; ++k) {
    if (sweeps[k].size() < 4) {
      std::fprintf(stderr, "calibrate_static: the sweep at Eq %s found too few steady points\n", validation::kRampMaps[k].equation);
      return {};
    }
    std::fprintf(stderr, "sweep Eq %s: %zu points, a %.4f..%.4f, x_LE %.2f..%.2f in\n", validation::kRampMaps[k].equation,
                 sweeps[k].size(), sweeps[k].front().a, sweeps[k].back().a, sweeps[k].front().x_le_in, sweeps[k].back().x_le_in);
  }
  return sweeps;
}

/// The ramp law's fitted parameters {cd, chord_in, k2, cd_re_exponent, chord_re_exponent} and Ceres' summary.
struct RampFit {
  double th[5];
  ceres::Solver::Summary summary;
};

/// 2. The ramp law through the sweeps, within the bounds the physics allows each parameter.
RampFit fit_ramp_law(const FlowConfig& base, const std::vector<std::vector<SweepPoint>>& sweeps) {
  RampFit fit{{base.ramp.cd, base.ramp.chord_in, base.ramp.k2_per_deg2, 0.0, 0.0}, {}};
  double* th = fit.th;
  ceres::Problem problem;
  for (int k = 0; k < kMaps; ++k) {
    const RampMap& m = validation::kRampMaps[k];
    for (double phi : fit_angles(m)) {
      auto* cost = new ceres::NumericDiffCostFunction<MapResidual, ceres::CENTRAL, 1, 5>(
          new MapResidual{&sweeps[static_cast<std::size_t>(k)], phi, m.x_in(phi), base.geometry.height_in,
                          re_of(m) / base.friction.re_ref_per_ft});
      problem.AddResidualBlock(cost, nullptr, th);
    }
  }
  const double bounds[5][2] = {{0.8, 1.1}, {0.0, 2.0}, {0.0, 2e-3}, {-0.1, 0.1}, {-3.0, 3.0}};
  for (int i = 0; i < 5; ++i) {
    problem.SetParameterLowerBound(th, i, bounds[i][0]);
    problem.SetParameterUpperBound(th, i, bounds[i][1]);
  }
  ceres::Solver::Options opts;
  opts.linear_solver_type = ceres::DENSE_QR;
  opts.max_num_iterations = 200;
  ceres::Solve(opts, &problem, &fit.summary);
  std::fprintf(stderr, "fit: %s; cd %.5f chord %.4f in k2 %.3e /deg^2 m %.4f n %.4f; cost %.4f\n",
               fit.summary.BriefReport().c_str(), th[0], th[1], th[2], th[3], th[4], fit.summary.final_cost);
  return fit;
}

FlowConfig calibrated(const FlowConfig& base, const RampFit& fit) {
  FlowConfig cal = base;
  cal.ramp.cd = fit.th[0];
  cal.ramp.chord_in = fit.th[1];
  cal.ramp.k2_per_deg2 = fit.th[2];
  cal.ramp.cd_re_exponent = fit.th[3];
  cal.ramp.chord_re_exponent = fit.th[4];
  return cal;
}

/// 3. The real static maps (φ-driven, with the formation switch) with the fitted values, at every half degree.
std::vector<std::vector<SteadyResult>> verify_maps(const FlowConfig& cal, const std::vector<double>& phis) {
  std::vector<std::vector<SteadyResult>> maps(kMaps);
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < kMaps; ++k) {
    const RampMap& m = validation::kRampMaps[k];
    CapturedFlow flow(cal);
    ConstantInputs in(0.0, m.p0_psia);
    maps[static_cast<std::size_t>(k)] = static_map(flow, in, {m.p0_psia, m.t0_R}, phis);
  }
  return maps;
}

/// 4a. The calibration file's header and values.
void write_values(std::ostream& f, const Held& h, const FlowConfig& cal, const RampFit& fit) {
  const double* th = fit.th;
  f << "# Plant static calibration, written by validation/calibrate_static (rerun it; do not edit by hand).\n"
    << "# build/default/validation/calibrate_static --cells " << h.cells << " --cf-ref " << h.cf_ref << " --nu0 " << h.nu0 << " --subsonic-friction " << h.sub << " --mach-width " << h.width << " --mach-switch " << h.mach_switch
    << " -o " << h.out << "\n"
    << "# Revision " << stc::kGitRevision << ". Fitted: ramp.cd, ramp.chord_in, ramp.k2_per_deg2 (Ceres, "
    << fit.summary.iterations.size() << " iterations), ramp.cd_re_exponent, ramp.chord_re_exponent;\n# held: friction.cf_ref, dispersion.nu0_m2_s, "
       "ramp.phi_form_deg, geometry.x_hinge_in, volumes.\n"
    << "grid:\n  cells: " << h.cells << "\n  nozzle_refinement: " << cal.grid.nozzle_refinement << "\n"
    << "geometry:\n  x_hinge_in: " << cal.geometry.x_hinge_in << "\n"
    << "friction:\n  cf_ref: " << h.cf_ref << "\n  re_ref_per_ft: " << cal.friction.re_ref_per_ft
    << "\n  re_exponent: " << cal.friction.re_exponent << "\n  subsonic_factor: " << h.sub << "\n"
    << "ramp:\n  cd: " << th[0] << "\n  cd_re_exponent: " << th[3] << "\n  chord_in: " << th[1]
    << "\n  chord_re_exponent: " << th[4]
    << "\n  k2_per_deg2: " << th[2]
    << "\n  phi_form_deg: " << cal.ramp.phi_form_deg << "\n"
    << "dispersion:\n  nu0_m2_s: " << h.nu0 << "\n  mach_width: " << h.width << "\n  mach_switch: " << h.mach_switch << "\n";
}

/// 4b. The verification maps' residual tables and their summary (returned, for stdout too).
std::string write_residuals(std::ostream& f, const std::vector<double>& phis,
                            const std::vector<std::vector<SteadyResult>>& maps, double wall_s) {
  f << "# Residuals of the verification maps (the ramp raised 9 -> 20 deg in half degrees from the tare).\n"
    << "# x_eq: Eq 5.16/5.17/5.18 at the run's Re; p_eq: Eq 5.15 at the model's x_LE (descending branch).\n"
    << "residuals:\n";
  double sx = 0, mx = 0, sp = 0, mp = 0;
  int nx = 0, np = 0, nx_bad = 0, np_bad = 0;
  char line[256];
  for (int k = 0; k < kMaps; ++k) {
    const RampMap& m = validation::kRampMaps[k];
    f << "  - equation: \"" << m.equation << "\"\n    re_per_ft: " << m.re_per_ft << "\n    p0_psia: " << m.p0_psia
      << "\n    t0_R: " << m.t0_R << "\n    #   phi_deg  x_eq_in  x_model_in  dx_in  p_bp_over_p0  p_eq  dp  formed\n    rows:\n";
    for (std::size_t j = 0; j < phis.size(); ++j) {
      const auto& t = maps[k][j].truth;
      const double xe = m.x_in(phis[j]);
      const double r = t.p_bp_psia / t.p0_psia;
      const bool in_x = t.formed && xe >= 2.0 && xe <= 18.0;
      const bool in_p = t.formed && t.x_le_in >= 1.0 && t.x_le_in <= 15.0;
      const double pe = in_p ? validation::eq5_15_p_ratio(t.x_le_in) : 0.0;
      std::snprintf(line, sizeof line, "      - [%5.1f, %7.3f, %7.3f, %7.3f, %7.4f, %7.4f, %7.4f, %d]\n", phis[j], xe,
                    t.x_le_in, t.x_le_in - xe, r, pe, in_p ? r - pe : 0.0, t.formed ? 1 : 0);
      f << line;
      if (in_x) {
        const double d = std::fabs(t.x_le_in - xe);
        sx += d * d; mx = std::max(mx, d); ++nx; nx_bad += d > 1.0;
      }
      if (in_p) {
        const double d = std::fabs(r - pe);
        sp += d * d; mp = std::max(mp, d); ++np; np_bad += d > 0.02;
      }
    }
  }
  std::snprintf(line, sizeof line,
                "summary:\n  x_points: %d\n  x_rms_in: %.3f\n  x_max_in: %.3f\n  x_beyond_1in: %d\n  p_points: %d\n"
                "  p_rms: %.4f\n  p_max: %.4f\n  p_beyond_0p02: %d\n  wall_s: %.0f\n",
                nx, std::sqrt(sx / std::max(nx, 1)), mx, nx_bad, np, std::sqrt(sp / std::max(np, 1)), mp, np_bad, wall_s);
  f << line;
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fit the plant's static parameters to Eq 5.15-5.18 and write the calibration file"};
  Held h;
  app.add_option("--cells", h.cells, "grid cells")->capture_default_str();
  app.add_option("--cf-ref", h.cf_ref, "Fanning C_f at Re 7.24e6/ft (held)")->capture_default_str();
  app.add_option("--nu0", h.nu0, "dispersion nu0, m^2/s (held)")->capture_default_str();
  app.add_option("--mach-switch", h.mach_switch, "Mach number of the dispersion's switch (held)")->capture_default_str();
  app.add_option("--mach-width", h.width, "width of the dispersion's Mach switch (held)")->capture_default_str();
  app.add_option("--subsonic-friction", h.sub, "C_f multiplier behind the LE (held)")->capture_default_str();
  app.add_option("-o,--out", h.out, "calibration file to write")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const auto wall0 = std::chrono::steady_clock::now();

  const FlowConfig base = h.flow();
  const auto sweeps = sweep_all(base);
  if (sweeps.empty()) return 1;
  const RampFit fit = fit_ramp_law(base, sweeps);
  const FlowConfig cal = calibrated(base, fit);
  std::vector<double> phis;
  for (double phi = 9.0; phi <= 20.0 + 1e-9; phi += 0.5) phis.push_back(phi);
  const auto maps = verify_maps(cal, phis);

  std::ofstream f(h.out);
  if (!f) {
    std::fprintf(stderr, "calibrate_static: cannot write %s\n", h.out.c_str());
    return 1;
  }
  write_values(f, h, cal, fit);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const std::string summary = write_residuals(f, phis, maps, wall);
  std::cout << "wrote " << h.out << "\n" << summary;
  return 0;
}
