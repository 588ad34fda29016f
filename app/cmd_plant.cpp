// `stc plant steady|static-map|run|bench`: steady solutions of the quasi-1D plant, its static map, plant-only
// runs written to HDF5 (the plant-run log) and the plant's speed.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/arg_checks.hpp"
#include "app/commands.hpp"
#include "app/report.hpp"
#include "core/format.hpp"
#include "controller/sysid/static_branch.hpp"
#include "core/error.hpp"
#include "scenarios/flow_calibration.hpp"
#include "scenarios/model_file.hpp"
#include "sim/flow/make_flow_solver.hpp"
#include "sim/flow/steady.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/ramp_step_bench.hpp"
#include "sim/plant/run_sequence.hpp"
#include "hal/clock.hpp"
#include "hal/sim_daq.hpp"
#include "runner/run_scenario.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/yaml_input.hpp"
#include "stc_version.hpp"

namespace stc::app {
namespace {

struct PlantArgs {
  double p0_psia = 23.64;
  double t0_R = 520.0;
  int cells = 0;  // 0: the calibration file's grid
  std::string calibration = scenario::default_calibration_path();
  double max_time_s = sim::SteadyCriteria{}.max_time_s;
  std::string solver;  // empty: the calibration file's (fitted unless it says otherwise)
  int fitted_cells = 0;  // 0: the calibration's
  double rtol = 0.0;     // 0: FlowConfig's (1e-4)
  bool json = false;
};

void add_common(CLI::App* cmd, PlantArgs& a) {
  // P0, T0, the cells and rtol are checked by the plant's own validation (sim::validate, the steady solver).
  cmd->add_option("--p0-psia", a.p0_psia, "stagnation (regulator set-point) pressure, psia")->capture_default_str();
  cmd->add_option("--t0-R", a.t0_R, "stagnation temperature, deg R")->capture_default_str();
  cmd->add_option("--cells", a.cells, "finite-volume cells from the nozzle entry to the ramp hinge "
                                      "(default: the calibration's grid)");
  cmd->add_option("--calibration", a.calibration, "plant calibration file")->capture_default_str();
  cmd->add_option("--max-time-s", a.max_time_s, "give up if not steady after this much simulated time")
      ->check(number_in(0.0, 3600.0, "0 < max_time_s <= 3600", true))->capture_default_str();
  cmd->add_option("--solver", a.solver, "flow solver: fitted (the leading shock fitted, default) or captured "
                                        "(the reference)")->check(CLI::IsMember({"fitted", "captured"}));
  cmd->add_option("--fitted-cells", a.fitted_cells, "fitted solver: cells from the shock to the hinge "
                                                    "(default: the calibration's)");
  cmd->add_option("--rtol", a.rtol, "CVODE relative tolerance (default: 1e-3 fitted, 1e-4 captured)");
  cmd->add_flag("--json", a.json, "print one JSON object");
}

sim::FlowConfig flow_config(const PlantArgs& a) {
  sim::FlowConfig c = scenario::calibrated_flow_config(a.calibration);
  if (a.cells != 0) c.grid.cells = a.cells;
  if (a.fitted_cells != 0) c.fitted.cells = a.fitted_cells;
  if (a.rtol != 0.0) c.rtol = c.fitted.rtol = a.rtol;
  if (a.solver == "captured") c.solver = sim::SolverKind::captured;
  if (a.solver == "fitted") c.solver = sim::SolverKind::fitted;
  sim::validate(c);
  return c;
}

void check_ramp(const sim::FlowConfig& c, double phi, const char* param) {
  if (!(std::isfinite(phi) && phi >= c.ramp.phi_min_deg && phi <= c.ramp.phi_max_deg)) {
    std::ostringstream m;
    m << phi << " is out of range; expected a ramp angle in the actuator's range " << c.ramp.phi_min_deg
      << " to " << c.ramp.phi_max_deg << " deg";
    throw InputError(param, m.str());
  }
}

/// "A:B:S" → A, A+S, ..., B (inclusive within half a step); a single number is one angle. Every part finite, the
/// step positive, at most 1000 points (counted in floating point, before any conversion to an integer).
std::vector<double> parse_range(const std::string& spec) {
  std::vector<double> parts;
  std::stringstream ss(spec);
  std::string tok;
  while (std::getline(ss, tok, ':')) {
    try {
      std::size_t used = 0;
      parts.push_back(std::stod(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw InputError("ramp_deg", "'" + spec + "' is not a number or a range START:STOP:STEP");
    }
  }
  for (double p : parts)
    if (!std::isfinite(p)) throw InputError("ramp_deg", "'" + spec + "' has a part that is not a finite number");
  if (parts.size() == 1) return parts;
  if (parts.size() != 3 || !(parts[2] > 0) || !(parts[1] >= parts[0]))
    throw InputError("ramp_deg", "'" + spec + "' is not a range START:STOP:STEP with STOP >= START and STEP > 0");
  std::vector<double> out;
  const double points = std::floor((parts[1] - parts[0]) / parts[2] + 0.5);
  if (!(points <= 1000.0)) throw InputError("ramp_deg", "'" + spec + "' has more than 1000 points; expected a larger STEP");
  const int n = static_cast<int>(points);
  for (int k = 0; k <= n; ++k) out.push_back(parts[0] + k * parts[2]);
  return out;
}

void add_truth(Report& r, const sim::SteadyResult& s, double p0_psia) {
  const auto& t = s.truth;
  r.add("x_le_in", t.x_le_in);
  r.add("formed", t.formed);
  r.add("unstarted", t.unstarted);
  r.add("p_bp_psia", t.p_bp_psia);
  r.add("p_bp_over_p0", t.p_bp_psia / t.p0_psia);
  r.add("p0_psia", t.p0_psia);
  r.add("p0_set_psia", p0_psia);
  r.add("mdot_in_kg_s", t.mdot_in_kg_s);
  r.add("mdot_out_kg_s", t.mdot_out_kg_s);
  r.add("mass_balance_rel", (t.mdot_in_kg_s + t.mdot_bleed_kg_s - t.mdot_out_kg_s) / t.mdot_in_kg_s);
  r.add("converged", s.converged);
  r.add("settle_time_s", s.settle_time_s);
}

void add_steady(CLI::App& plant) {
  auto* cmd = plant.add_subcommand("steady", "run the plant at a fixed ramp angle to a steady state");
  auto a = std::make_shared<PlantArgs>();
  auto phi = std::make_shared<double>(0.0);
  auto prof = std::make_shared<bool>(false);
  cmd->add_option("--ramp-deg", *phi, "ramp angle, deg")->required();
  cmd->add_flag("--profile", *prof, "also print the p, Mach profile along the duct");
  add_common(cmd, *a);
  cmd->callback([a, phi, prof] {
    const sim::FlowConfig cfg = flow_config(*a);
    check_ramp(cfg, *phi, "ramp_deg");
    const auto solver = sim::make_flow_solver(cfg);
    sim::FlowSolver& flow = *solver;
    sim::ConstantInputs in(*phi, a->p0_psia);
    sim::SteadyCriteria crit;
    crit.max_time_s = a->max_time_s;
    const auto res = sim::static_map(flow, in, {a->p0_psia, a->t0_R}, {*phi}, crit).front();
    Report r;
    r.add("ramp_deg", *phi);
    add_truth(r, res, a->p0_psia);
    r.add("cells", static_cast<long long>(flow.cells()));
    r.add("solver", std::string(flow.name()));
    r.add("rtf", flow.time_s() / res.wall_s);
    const auto st = flow.stats();
    r.add("steps", static_cast<long long>(st.steps));
    r.add("newton_failures", static_cast<long long>(st.newton_conv_fails));
    r.add("error_test_failures", static_cast<long long>(st.err_test_fails));
    if (*prof) {
      const auto p = flow.profile();
      std::vector<std::vector<double>> rows;
      for (std::size_t i = 0; i < p.x_in.size(); ++i) rows.push_back({p.x_in[i], p.p_psia[i], p.p_psia[i] / res.truth.p0_psia, p.mach[i]});
      r.add_table("profile", {"x_in", "p_psia", "p_over_p0", "mach"}, rows);
    }
    r.print(std::cout, a->json);
    if (!res.converged)
      throw std::runtime_error("no steady state within " + std::to_string(a->max_time_s) + " s of simulated time");
  });
}

struct MapFitArgs {
  std::string out, dynamics;
  double x_min_in = 2.5;
};

/// The control nonlinearity of this operating point as MODEL.yaml: the steady map's monotone branch fitted
/// (controller/sysid/static_branch.hpp), the dynamics of `dynamics` kept, the branch as the input range (stc
/// design takes it as the command limits).
void write_map_model(const MapFitArgs& f, const PlantArgs& a, const std::vector<double>& phi,
                     const std::vector<double>& x, Report& r) {
  if (f.dynamics.empty()) throw InputError("dynamics", "is required with --fit (the MODEL.yaml whose ARX to keep)");
  const control::StaticBranchFit b = control::fit_static_branch(phi, x, f.x_min_in);
  scenario::ModelFile m = scenario::read_model_file(f.dynamics);
  m.static_coefficients = b.forward.polynomial.coefficients();
  m.inverse_coefficients = b.inverse.polynomial.coefficients();
  m.static_input_min = b.phi_lo_deg;
  m.static_input_max = b.phi_hi_deg;
  m.static_method = "steady_map";
  m.output_source = "steady truth/x_le_in of `stc plant static-map` at P0 " + std::to_string(a.p0_psia) +
                    " psia, T0 " + std::to_string(a.t0_R) + " R; dynamics from " + f.dynamics;
  m.data.push_back({f.dynamics, scenario::file_hash(f.dynamics)});
  m.stc_version = stc::kVersion;
  m.git_revision = stc::kGitRevision;
  scenario::write_model_file(f.out, m);
  r.add("model", f.out);
  r.add("branch_phi_lo_deg", b.phi_lo_deg);
  r.add("branch_phi_hi_deg", b.phi_hi_deg);
  r.add("branch_x_hi_in", b.x_hi_in);
  r.add("branch_x_lo_in", b.x_lo_in);
  r.add("forward_e_rms_in", b.forward.e_rms);
  r.add("inverse_e_rms_deg", b.inverse.e_rms);
}

void add_static_map(CLI::App& plant) {
  auto* cmd = plant.add_subcommand("static-map", "x_LE(phi) and P_BP(phi), the ramp raised step by step from the tare");
  auto a = std::make_shared<PlantArgs>();
  auto spec = std::make_shared<std::string>();
  auto fit = std::make_shared<MapFitArgs>();
  cmd->add_option("--ramp-deg", *spec, "angles START:STOP:STEP (deg), raised in this order")->required();
  cmd->add_option("--fit", fit->out, "also fit the control nonlinearity (x(phi) and its inverse on the monotone "
                                     "branch) and write it as MODEL.yaml with the ARX of --dynamics");
  cmd->add_option("--dynamics", fit->dynamics, "--fit: the MODEL.yaml whose ARX (shock-train dynamics) to keep");
  cmd->add_option("--x-min-in", fit->x_min_in, "--fit: the branch ends where x_LE falls to this (the unstart side)")
      ->check(number_in(0.0, 24.0, "a position in the duct, 0 <= x_min_in <= 24"))->capture_default_str();
  add_common(cmd, *a);
  cmd->callback([a, spec, fit] {
    const sim::FlowConfig cfg = flow_config(*a);
    const auto phis = parse_range(*spec);
    for (double p : phis) check_ramp(cfg, p, "ramp_deg");
    const auto solver = sim::make_flow_solver(cfg);
    sim::FlowSolver& flow = *solver;
    sim::ConstantInputs in(0.0, a->p0_psia);
    sim::SteadyCriteria crit;
    crit.max_time_s = a->max_time_s;
    const auto res = sim::static_map(flow, in, {a->p0_psia, a->t0_R}, phis, crit);
    Report r;
    r.add("p0_psia", a->p0_psia);
    r.add("t0_R", a->t0_R);
    r.add("cells", static_cast<long long>(flow.cells()));
    r.add("solver", std::string(flow.name()));
    std::vector<std::vector<double>> rows;
    bool all = true;
    for (std::size_t k = 0; k < res.size(); ++k) {
      const auto& t = res[k].truth;
      all = all && res[k].converged;
      rows.push_back({phis[k], t.x_le_in, t.p_bp_psia, t.p_bp_psia / t.p0_psia, t.formed ? 1.0 : 0.0,
                      t.unstarted ? 1.0 : 0.0, res[k].converged ? 1.0 : 0.0});
    }
    r.add_table("map", {"ramp_deg", "x_le_in", "p_bp_psia", "p_bp_over_p0", "formed", "unstarted", "converged"}, rows);
    if (!all) {
      r.print(std::cout, a->json);
      throw std::runtime_error("some points did not reach a steady state (converged = 0)");
    }
    if (!fit->out.empty()) {
      std::vector<double> x;
      for (const auto& p : res) x.push_back(p.truth.x_le_in);
      write_map_model(*fit, *a, phis, x, r);
    }
    r.print(std::cout, a->json);
  });
}

/// "T:V,T:V,...": (time s, value) pairs with increasing times (the first at 0 when `from_zero`).
std::vector<std::pair<double, double>> parse_pairs(const std::string& spec, const char* param, const char* unit,
                                                   bool from_zero) {
  std::vector<std::pair<double, double>> out;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    double t = 0, deg = 0;
    try {
      std::size_t u1 = 0, u2 = 0;
      if (colon == std::string::npos) throw std::invalid_argument(item);
      t = std::stod(item.substr(0, colon), &u1);
      deg = std::stod(item.substr(colon + 1), &u2);
      if (u1 != colon || u2 != item.size() - colon - 1) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(param, "'" + item + "' is not TIME_S:" + unit + " (e.g. 0:17,1:19)");
    }
    if (!(std::isfinite(t) && t >= 0) || (!out.empty() && t <= out.back().first) || (from_zero && out.empty() && t != 0.0))
      throw InputError(param, "'" + spec + "': times must " + (from_zero ? "start at 0 and " : "") + "increase");
    if (!std::isfinite(deg)) throw InputError(param, "'" + item + "': the value is not a finite number");
    if (t > scenario::kMaxRunTime_s)
      throw InputError(param, "'" + item + "': " + format_shortest(t) + " s is beyond any run; expected a time <= " +
                                  format_shortest(scenario::kMaxRunTime_s) + " s");
    out.emplace_back(t, deg);
  }
  if (out.empty()) throw InputError(param, std::string("is empty; expected TIME_S:") + unit + ",...");
  return out;
}

/// --sampling: auto (the default), dense (CVODE's dense output) or stop (a stop time at every sample).
void add_sampling(CLI::App* cmd, std::string& sampling, double& max_step_ms) {
  cmd->add_option("--max-step-ms", max_step_ms, "dense output: CVODE's step cap, ms")
      ->check(number_in(1e-3, 100.0, "0.001 <= max_step_ms <= 100"))->capture_default_str();
  cmd->add_option("--sampling", sampling, "dense: read each sample off CVODE's dense output, steps up to --max-step-ms "
                                          "across samples; stop: a CVODE stop at every sample; auto: dense, steps up to "
                                          "--max-step-ms or one sample period, whichever is longer (1 ms at 1 kHz)")
      ->check(CLI::IsMember({"auto", "dense", "stop"}))->capture_default_str();
}
sim::Sampling sampling_of(const std::string& s) {
  if (s == "stop") return sim::Sampling::stop_at_samples;
  return s == "dense" ? sim::Sampling::dense_output : sim::Sampling::automatic;
}

/// Noise on: the calibration's unsteadiness (its `unsteadiness` section); off: none.
void apply_noise(sim::PlantConfig& cfg, const std::string& noise, const std::string& calibration) {
  if (noise == "on") {
    const std::uint64_t seed = cfg.forcing.seed;
    cfg.forcing = scenario::calibrated_forcing(calibration);
    cfg.forcing.seed = seed;
  }
}

/// The options of `stc plant run` beyond the plant's own.
struct PlantRunArgs {
  std::string spec, out, noise = "on", sampling = "auto", p0_profile, sequence = "off";
  double duration = 0.0, rate = 1000.0, max_step_ms = 1e3 * sim::PlantConfig{}.dense_max_step_s;
  double hole_open_s = -1.0, hole_d_in = 0.2;
  std::uint64_t seed = 1;
  double ambient_s = sim::RunSequenceConfig{}.ambient_s, vacuum_s = sim::RunSequenceConfig{}.vacuum_s;
  double tare_s = sim::RunSequenceConfig{}.tare_s;
};

void add_run_options(CLI::App* cmd, PlantArgs& a, PlantRunArgs& r) {
  cmd->add_option("--ramp-program", r.spec, "ramp commands TIME_S:DEG,... from t = 0 (a step list)")->required();
  cmd->add_option("--duration", r.duration, "seconds to run (default: the last step + 1 s)")
      ->check(number_in(0.0, 600.0, "0 < duration <= 600", true));
  cmd->add_option("--seed", r.seed, "seed of every random stream")->check(seed_range())->capture_default_str();
  cmd->add_option("--noise", r.noise, "the calibration's unsteadiness (throat-area and P0 forcing) on or off")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd->add_option("--rate-hz", r.rate, "sampling rate: 1000 (Ch V-VI) or 10000 (Ch IV)")
      ->check(CLI::IsMember({1000.0, 10000.0}))->capture_default_str();
  cmd->add_option("--p0-profile", r.p0_profile, "disturbance II: P0 set point TIME_S:PSIA,... (smoothsteps between)");
  cmd->add_option("--hole-open-s", r.hole_open_s, "disturbance I: open the 13.258 in tap at this time")
      ->check(number_in(0.0, 600.0, "0 <= hole_open_s <= 600"));
  cmd->add_option("--hole-diameter-in", r.hole_d_in, "the tap's diameter")
      ->check(number_in(1e-3, 1.0, "0.001 <= hole_diameter_in <= 1"))->capture_default_str();
  cmd->add_option("-o,--output", r.out, "HDF5 file to write")->required();
  add_common(cmd, a);
  cmd->add_option("--sequence", r.sequence, "the run sequence of Sec 3.2.1 first (ambient, vacuum valve, tare flow "
                                            "with the ramp down); the ramp program's times then count from the "
                                            "deployment")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  const auto phase = number_in(0.0, 10.0, "0 <= seconds <= 10");
  cmd->add_option("--ambient-s", r.ambient_s, "run sequence: ambient readings, s")->check(phase)->capture_default_str();
  cmd->add_option("--vacuum-s", r.vacuum_s, "run sequence: vacuum valve open before the flow, s")->check(phase)
      ->capture_default_str();
  cmd->add_option("--tare-s", r.tare_s, "run sequence: tare flow with the ramp down, s")->check(phase)->capture_default_str();
  add_sampling(cmd, r.sampling, r.max_step_ms);
}

/// A list of (t, value) pairs as YAML's flow sequence, every number exact.
std::string yaml_pairs(const std::vector<std::pair<double, double>>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i ? ", [" : "[") + format_shortest(v[i].first) + ", " + format_shortest(v[i].second) + "]";
  return out + "]";
}

/// `stc plant run`'s options as an open-loop scenario (the log carries it as its `scenario` attribute), so the
/// run goes through the one pipeline — the loop, the sim backend, the run log — like `stc run`.
std::string plant_run_scenario(const PlantArgs& a, const PlantRunArgs& r, const std::vector<std::pair<double, double>>& prog,
                               const std::vector<std::pair<double, double>>& p0_profile, double duration_s) {
  std::ostringstream y;
  y << "name: plant-run\n"
    << "description: \"stc plant run --ramp-program " << r.spec << "\"\n"
    << "seed: " << r.seed << "\n"
    << "duration_s: " << format_shortest(duration_s) << "\n"
    << "sample_rate_hz: " << format_shortest(r.rate) << "\n"
    << "operating_point: {p0_psia: " << format_shortest(a.p0_psia) << ", t0_R: " << format_shortest(a.t0_R) << "}\n"
    << "plant:\n  calibration: '" << a.calibration << "'\n  sampling: " << r.sampling
    << "\n  max_step_ms: " << format_shortest(r.max_step_ms) << "\n";
  if (!a.solver.empty()) y << "  solver: " << a.solver << "\n";
  if (a.cells != 0) y << "  cells: " << a.cells << "\n";
  if (a.fitted_cells != 0) y << "  fitted_cells: " << a.fitted_cells << "\n";
  if (a.rtol != 0.0) y << "  rtol: " << format_shortest(a.rtol) << "\n";
  if (r.noise == "off") y << "noise: {throat_sigma: 0, p0_sigma: 0}\n";
  if (r.sequence == "on")
    y << "run_sequence: {ambient_s: " << format_shortest(r.ambient_s) << ", vacuum_s: " << format_shortest(r.vacuum_s)
      << ", tare_s: " << format_shortest(r.tare_s) << ", tare_deg: 0}\n";
  y << "ramp_program: {type: steps, steps: " << yaml_pairs(prog) << "}\n";
  if (r.hole_open_s >= 0.0 || !p0_profile.empty()) {
    y << "disturbances:\n";
    if (r.hole_open_s >= 0.0)
      y << "  hole: {open_s: " << format_shortest(r.hole_open_s) << ", diameter_in: " << format_shortest(r.hole_d_in) << "}\n";
    if (!p0_profile.empty()) y << "  p0_profile: " << yaml_pairs(p0_profile) << "\n";
  }
  return y.str();
}

/// The quasi-1D plant behind the sim backend (inside the run sequence when there is one).
const sim::Plant& quasi1d_plant(hal::SimDaq& daq) {
  sim::SampledPlant& p = daq.plant();
  if (auto* seq = dynamic_cast<sim::RunSequence*>(&p)) return seq->plant();
  return dynamic_cast<const sim::Plant&>(p);
}

void plant_run(const PlantArgs& a, const PlantRunArgs& r) {
  // The options are checked here first, so that a mistake is named by its option.
  const sim::FlowConfig flow = flow_config(a);
  const auto prog = parse_pairs(r.spec, "ramp_program", "DEG", true);
  std::vector<std::pair<double, double>> p0_profile;
  if (!r.p0_profile.empty()) p0_profile = parse_pairs(r.p0_profile, "p0_profile", "PSIA", false);
  for (const auto& [t, deg] : prog) check_ramp(flow, deg, "ramp_program");
  const double t_end = r.duration > 0 ? r.duration : prog.back().first + 1.0;
  if (!(t_end <= 600)) throw InputError("duration", format_shortest(t_end) + " s (the last step + 1 s) is out of range; expected 0 < duration <= 600");
  const double t_deploy = r.sequence == "on" ? r.ambient_s + r.vacuum_s + r.tare_s : 0.0;
  const scenario::Scenario s = scenario::parse_scenario(plant_run_scenario(a, r, prog, p0_profile, t_deploy + t_end), "<stc plant run>");

  hal::SimDaq daq(runner::sim_daq_config(s));
  hal::VirtualClock clock;
  runner::RunOptions o;
  o.log_path = r.out;
  o.extra.add("ramp_program", r.spec);  // the plant-run log's own attributes, for its readers
  o.extra.add("noise", r.noise);
  o.extra.add("sequence", r.sequence);
  o.extra.add("deploy_time_s", t_deploy);
  const auto wall0 = std::chrono::steady_clock::now();
  const runner::RunResult res = runner::run_with(s, daq, clock, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  Report rep;
  rep.add("output", res.log_path);
  rep.add("samples", static_cast<long long>(res.summary.samples));
  rep.add("duration_s", t_end);
  rep.add("rtf", (t_deploy + t_end) / wall);
  rep.add("wall_s", wall);
  const sim::IntegratorStats st = quasi1d_plant(daq).flow().stats();
  rep.add("steps", static_cast<long long>(st.steps));
  rep.add("jacobians", static_cast<long long>(st.jac_evals));
  rep.add("error_test_failures", static_cast<long long>(st.err_test_fails));
  rep.add("x_le_final_in", res.x_le_last_in);
  rep.print(std::cout, a.json);
  if (res.summary.exit_code() != 0) throw ExitWith{res.summary.exit_code()};
}

void add_run(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("run", "a plant-only run: a ramp program through the actuator, noise on, "
                                          "readings and truth written to HDF5");
  auto a = std::make_shared<PlantArgs>();
  auto r = std::make_shared<PlantRunArgs>();
  add_run_options(cmd, *a, *r);
  cmd->callback([a, r] { plant_run(*a, *r); });
}

void add_bench(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("bench", "the plant's speed: the 17 -> 19 deg ramp step from a settled state "
                                            "(actuator, forcing, flow and transducers), one core");
  auto a = std::make_shared<PlantArgs>();
  auto noise = std::make_shared<std::string>("on");
  auto duration = std::make_shared<double>(2.0);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto rate = std::make_shared<double>(1000.0);
  auto sampling = std::make_shared<std::string>("auto");
  auto max_step_ms = std::make_shared<double>(1e3 * sim::PlantConfig{}.dense_max_step_s);
  cmd->add_option("--noise", *noise, "the calibration's unsteadiness (throat-area and P0 forcing) on or off")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd->add_option("--duration", *duration, "timed seconds after the step")
      ->check(number_in(0.1, 600.0, "0.1 <= duration <= 600"))->capture_default_str();
  cmd->add_option("--seed", *seed, "seed of every random stream")->check(seed_range())->capture_default_str();
  cmd->add_option("--rate-hz", *rate, "sampling rate: 1000 (Ch V-VI) or 10000 (Ch IV)")
      ->check(CLI::IsMember({1000.0, 10000.0}))->capture_default_str();
  add_sampling(cmd, *sampling, *max_step_ms);
  add_common(cmd, *a);
  cmd->callback([a, noise, duration, seed, rate, sampling, max_step_ms] {
    sim::PlantConfig cfg;
    cfg.sampling = sampling_of(*sampling);
    cfg.dense_max_step_s = 1e-3 * *max_step_ms;
    cfg.actuator.sample_period_s = 1.0 / *rate;
    cfg.transducers.sample_rate_hz = *rate;
    cfg.flow = flow_config(*a);
    scenario::apply_transducer_calibration(a->calibration, cfg.transducers);
    cfg.op = {a->p0_psia, a->t0_R};
    cfg.forcing.seed = *seed;
    apply_noise(cfg, *noise, a->calibration);
    sim::RampStepBench b;
    b.duration_s = *duration;
    const auto res = sim::run_ramp_step_bench(cfg, b);
    Report r;
    r.add("solver", res.solver);
    r.add("cells", static_cast<long long>(res.cells));
    r.add("noise", *noise);
    r.add("sampling", res.sampling);
    r.add("rate_hz", *rate);
    r.add("duration_s", *duration);
    r.add("rtf", res.rtf);
    r.add("us_per_sample", 1e6 * res.wall_s / (*rate * *duration));
    r.add("wall_s", res.wall_s);
    r.add("rtf_cpu", res.rtf_cpu);
    r.add("steps", static_cast<long long>(res.steps));
    r.add("newton_failures", static_cast<long long>(res.newton_failures));
    r.add("error_test_failures", static_cast<long long>(res.error_test_failures));
    r.add("rhs_evals", static_cast<long long>(res.rhs_evals));
    r.add("jacobians", static_cast<long long>(res.jac_evals));
    r.add("mean_step_ms", res.steps > 0 ? 1e3 * *duration / static_cast<double>(res.steps) : 0.0);
    r.add("x_le_before_in", res.x_le_before_in);
    r.add("x_le_mean_in", res.x_le_mean_in);
    r.add("x_le_rms_in", res.x_le_rms_in);
    r.add("t63_ms", res.t63_ms);
    r.print(std::cout, a->json);
  });
}

}  // namespace

void add_plant_commands(CLI::App& app) {
  auto* plant = app.add_subcommand("plant", "the quasi-1D plant: steady states, static maps, plant-only runs");
  plant->require_subcommand(1);
  add_steady(*plant);
  add_static_map(*plant);
  add_run(*plant);
  add_bench(*plant);
}

}  // namespace stc::app
