// `stc identify`: Hammerstein ARX/NARX models from run logs or CSV files (Ch V), and `stc identify aprbs`, the
// App D excitation as a ramp program for `stc plant run --ramp-program`.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/arg_checks.hpp"
#include "app/commands.hpp"
#include "app/report.hpp"
#include "controller/sysid/aprbs.hpp"
#include "controller/sysid/continuous_fit.hpp"
#include "controller/sysid/frols.hpp"
#include "controller/sysid/hammerstein.hpp"
#include "controller/sysid/metrics.hpp"
#include "controller/sysid/order_search.hpp"
#include "controller/sysid/signal_table.hpp"
#include "core/error.hpp"
#include "hal/h5_reader.hpp"
#include "scenarios/model_file.hpp"
#include "stc_version.hpp"

namespace stc::app {
namespace {

using control::IoRecord;

struct IdentifyArgs {
  std::vector<std::string> data, validate;
  std::string input, output = "x_meas", out, terms, static_method = "two-stage";
  int static_order = -1, inverse_order = -1, na = 2, nb = 2, nk = 1;
  bool sweep = false, frols = false, json = false;
  double t_start_s = 0.5, t_end_s = -1.0;
};

/// A record read from a file, trimmed to the window.
struct Loaded {
  IoRecord rec;
  double sample_time_s = 0.0;
  std::string output_source, input_unit, output_unit;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The run-log signals by name. x_meas is the controller's logged estimate (control/x_meas_in, `stc run` with a
/// measurement method); a log without one (`stc plant run`) falls back to the plant's truth/x_le_in, and the
/// model's provenance says which it was. x_le is always the truth (the "optical" LE).
std::vector<double> h5_signal(const hal::H5Reader& h5, const std::string& name, const char* param, std::string* source,
                              std::string* unit) {
  auto set = [&](const char* src, const char* u) {
    if (source) *source = src;
    if (unit) *unit = u;
  };
  if (name == "phi_meas") return set("actuator/phi_meas_deg", "deg"), h5.read_vector("actuator/phi_meas_deg");
  if (name == "phi") return set("actuator/phi_deg", "deg"), h5.read_vector("actuator/phi_deg");
  if (name == "phi_cmd") return set("actuator/phi_cmd_deg", "deg"), h5.read_vector("actuator/phi_cmd_deg");
  if (name == "p_bp") return set("truth/p_bp_psia", "psia"), h5.read_vector("truth/p_bp_psia");
  if (name == "p0") return set("truth/p0_psia", "psia"), h5.read_vector("truth/p0_psia");
  if (name == "p_bp_over_p0") {
    set("truth/p_bp_psia / truth/p0_psia", "1");
    auto a = h5.read_vector("truth/p_bp_psia");
    const auto b = h5.read_vector("truth/p0_psia");
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) a[k] /= b[k];
    return a;
  }
  if (name == "x_meas" && h5.has("control/x_meas_in")) {
    auto x = h5.read_vector("control/x_meas_in");
    if (std::any_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); }))
      return set("control/x_meas_in (the run's LE estimate)", "in"), x;
  }
  if (name == "x_meas")
    return set("truth/x_le_in (this log has no LE estimate: the plant's LE stands in for x_Meas)", "in"),
           h5.read_vector("truth/x_le_in");
  if (name == "x_le") return set("truth/x_le_in (the plant's LE)", "in"), h5.read_vector("truth/x_le_in");
  throw InputError(param, "unknown signal '" + name + "' for a run log; expected one of phi_meas, phi, phi_cmd, p_bp, "
                          "p0, p_bp_over_p0 (inputs), x_meas, x_le (outputs)");
}

Loaded load(const std::string& path, const IdentifyArgs& a) {
  Loaded l;
  std::vector<double> t, u, y;
  if (ends_with(path, ".csv")) {
    const auto tab = control::read_csv(path);
    l.sample_time_s = tab.sample_time_s(path);
    t = tab.column("t_s", "data", path);
    u = tab.column(a.input, "input", path);
    y = tab.column(a.output, "output", path);
    l.output_source = path + ":" + a.output;
  } else {
    const hal::H5Reader h5(path);
    t = h5.read_vector("time_s");
    if (t.size() < 2) throw InputError("data", path + ": too short; expected a run log with samples");
    l.sample_time_s = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    u = h5_signal(h5, a.input, "input", nullptr, &l.input_unit);
    y = h5_signal(h5, a.output, "output", &l.output_source, &l.output_unit);
  }
  if (u.size() != t.size() || y.size() != t.size())
    throw InputError("data", path + ": signals of different lengths; expected one value per sample");
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(u[k])) throw InputError("input", path + ": NaN or inf at sample " + std::to_string(k) + "; expected finite data");
    if (!std::isfinite(y[k])) throw InputError("output", path + ": NaN or inf at sample " + std::to_string(k) + "; expected finite data");
    const bool in = t[k] >= a.t_start_s - 1e-12 && (a.t_end_s < 0 || t[k] <= a.t_end_s + 1e-12);
    if (!in) continue;
    l.rec.u.push_back(u[k]);
    l.rec.y.push_back(y[k]);
  }
  if (l.rec.u.size() < 50)
    throw InputError("data", path + ": too short: " + std::to_string(l.rec.u.size()) +
                                 " samples in the window; expected at least 50 (check --t-start-s, --t-end-s)");
  return l;
}

/// Table cells: a failed fit or a diverged simulation prints as -1.
double cell(bool ok, double v) { return ok && std::isfinite(v) ? v : -1.0; }

void add_metrics(Report& r, const std::string& prefix, const control::PredictionMetrics& m) {
  r.add(prefix + "_e_rms", cell(true, m.e_rms));
  r.add(prefix + "_bias", cell(true, m.bias));
  r.add(prefix + "_fit_percent", cell(true, m.fit_percent));
}

control::HammersteinOptions hammerstein_options(const IdentifyArgs& a) {
  if (a.data.empty()) throw InputError("data", "missing; expected --data RUN.h5|FILE.csv");
  if (a.input.empty()) throw InputError("input", "missing; expected --input phi_meas|p_bp|p_bp_over_p0 (or a CSV column)");
  if (a.out.empty()) throw InputError("model", "missing; expected -o MODEL.yaml");
  if (!a.terms.empty() && a.frols) throw InputError("terms", "given with --frols; expected one of them");
  const bool phi_input = a.input.rfind("phi", 0) == 0;
  control::HammersteinOptions o;
  o.static_order = a.static_order >= 0 ? a.static_order : (phi_input ? 3 : 2);  // Eq 5.16–5.19 / Eq 5.4–5.6, 5.15
  o.inverse_order = a.inverse_order >= 0 ? a.inverse_order : 3;                // Eq 5.20–5.23
  o.orders = {a.na, a.nb, a.nk};
  o.method = a.static_method == "regress" ? control::StaticMethod::regress : control::StaticMethod::two_stage;
  if (!a.terms.empty()) o.terms = control::parse_terms(a.terms);
  return o;
}

/// The estimation and validation files, all at one sample time.
void load_all(const IdentifyArgs& a, std::vector<Loaded>& le, std::vector<Loaded>& lv) {
  for (const auto& p : a.data) le.push_back(load(p, a));
  for (const auto& p : a.validate) lv.push_back(load(p, a));
  const double dt = le.front().sample_time_s;
  for (const auto* set : {&le, &lv})
    for (const auto& l : *set) {
      if (std::fabs(l.sample_time_s - dt) > 1e-6 * dt)
        throw InputError("data", "sample times differ between files; expected one rate");
    }
}

/// The static map fitted with the ARX first stage; with --frols, FROLS then picks the dynamic terms on u_NL.
control::HammersteinFit fit(const IdentifyArgs& a, const std::vector<IoRecord>& est, const control::HammersteinOptions& o) {
  control::HammersteinFit h = control::fit_hammerstein(est, o);
  if (!a.frols) return h;
  std::vector<IoRecord> mapped;
  for (const auto& r : est) mapped.push_back({h.model.forward()(r.u), r.y});
  const auto fr = control::frols(control::ch5_candidate_terms(), mapped, {0, control::InformationCriterion::bic, 0.0});
  return control::HammersteinFit{control::HammersteinModel(h.model.forward(), h.model.inverse(), fr.fit.model), fr.fit,
                                 h.inverse, h.static_regression, h.first_stage_rank1};
}

/// The two-stage method's first stage fits one coefficient per lag and power, a matrix of rank one for an exact
/// Hammerstein system. Far from rank one the map and the dynamics do not separate, and the polynomial can be
/// meaningless while the fit still looks fine (measured: 0.9991–0.99996 on the library's APRBS runs; 0.990 on an
/// APRBS of 0.4°, whose cubic came out 137801 − 21986 φ + 1169 φ² − 20.7 φ³; 0.9916 on one seed of a 2° APRBS,
/// free run 1.83 in against 0.86–0.98 for three other seeds). Empty when there is nothing to say.
std::string separation_warning(const IdentifyArgs& a, const control::HammersteinFit& h) {
  constexpr double kRank1Min = 0.995;
  if (a.static_method != "two-stage" || h.first_stage_rank1 >= kRank1Min) return {};
  std::ostringstream w;
  w << "the first stage is far from rank one (sigma_1 share " << h.first_stage_rank1 << " < " << kRank1Min
    << "): the static map and the dynamics do not separate and the polynomial may be meaningless (an input range "
       "too narrow for its order?); --static-method regress fits both in one least squares";
  return w.str();
}

/// MODEL.yaml's content: the fit, the input's range, the provenance; metrics are added by the caller.
scenario::ModelFile model_file(const IdentifyArgs& a, const control::HammersteinOptions& o,
                               const control::HammersteinFit& h, const std::vector<Loaded>& le,
                               const std::vector<IoRecord>& est, double dt) {
  const control::NarxModel& dyn = h.model.dynamic();
  scenario::ModelFile mf;
  mf.sample_time_s = dt;
  mf.input = a.input;
  mf.input_unit = le.front().input_unit.empty() ? "" : le.front().input_unit;
  mf.output = a.output;
  mf.output_unit = le.front().output_unit.empty() ? "" : le.front().output_unit;
  mf.static_coefficients = h.model.forward().coefficients();
  mf.inverse_coefficients = h.model.inverse().coefficients();
  double vmin = 1e300, vmax = -1e300;  // the static map's input range (the inverse's input is u_NL)
  for (const auto& r : est)
    for (double v : r.u) {
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
  mf.static_input_min = vmin;
  mf.static_input_max = vmax;
  mf.static_method = a.static_method;
  mf.dynamic_type = (o.terms.empty() && !a.frols) ? "arx" : "narx";
  mf.orders = o.orders;
  mf.terms = dyn.terms();
  mf.coefficients = dyn.coefficients();
  const auto& fit_ls = h.dynamic.ls;
  mf.ci95.assign(fit_ls.ci95.data(), fit_ls.ci95.data() + fit_ls.ci95.size());
  for (const auto& p : a.data) mf.data.emplace_back(p, scenario::file_hash(p));
  for (const auto& p : a.validate) mf.validation_data.emplace_back(p, scenario::file_hash(p));
  mf.output_source = le.front().output_source;
  mf.t_start_s = a.t_start_s;
  mf.t_end_s = a.t_end_s;
  for (const auto& r : est) mf.samples += r.u.size();
  const bool lin = dyn.linear();
  mf.dominant_pole = lin ? dyn.dominant_pole_magnitude() : 0.0;
  mf.dc_gain = lin ? dyn.dc_gain() : 0.0;
  mf.stc_version = kVersion;
  mf.git_revision = kGitRevision;
  return mf;
}

/// Residual whiteness of the one-step errors on the estimation data (99 % band).
void add_residual_whiteness(Report& r, const control::NarxModel& dyn, const std::vector<IoRecord>& est_m) {
  std::vector<double> e;
  for (const auto& rec : est_m) {
    const auto p = dyn.predict(rec.y, rec.u, 1);
    for (std::size_t k = p.first; k < rec.y.size(); ++k) e.push_back(rec.y[k] - p.y[k]);
  }
  const auto ac = control::residual_autocorrelation(e, 25);
  r.add("residual_acf_band99", ac.band99);
  r.add("residual_acf_lag1", ac.r[1]);
  r.add("residual_acf_lags_outside", static_cast<long long>(ac.outside));
}

/// --sweep: Table 5.3's ARX orders, Table 5.4's NARX structures, Table 5.2's continuous fits.
void add_sweep_tables(Report& r, const std::vector<IoRecord>& est_m, const std::vector<IoRecord>& sval, double dt) {
  const auto rows = control::arx_order_search(est_m, sval);
  std::vector<std::vector<double>> t;
  for (const auto& row : rows)
    t.push_back({static_cast<double>(row.orders.na), static_cast<double>(row.orders.nb),
                 cell(row.ok, row.one_step.e_rms), cell(row.ok, row.simulation.e_rms),
                 cell(row.ok, row.simulation.fit_percent), cell(row.ok, row.dominant_pole)});
  r.add_table("arx_orders", {"na", "nb", "one_step_rms", "sim_rms", "sim_fit_pct", "pole"}, t);
  const auto nrows = control::narx_structure_search(control::ch5_narx_structures(), est_m, sval);
  std::vector<std::vector<double>> nt;
  for (const auto& row : nrows)
    nt.push_back({static_cast<double>(row.number), static_cast<double>(row.terms.size()),
                  cell(row.ok, row.one_step.e_rms), cell(row.ok, row.simulation.e_rms)});
  r.add_table("narx_structures", {"model", "parameters", "one_step_rms", "sim_rms"}, nt);
  std::vector<std::vector<double>> ct;
  int idx = 1;
  for (auto s : {control::ContinuousStructure::lag, control::ContinuousStructure::lead_lag,
                 control::ContinuousStructure::integrator}) {
    control::ContinuousFitOptions co;
    co.sample_time_s = dt;
    const auto& rec = est_m.front();
    const auto cf = control::fit_continuous(s, rec.u, rec.y, co);
    ct.push_back({static_cast<double>(idx++), cf.model.gain, cf.model.pole, cf.model.zero, cf.bias, cf.e_rms});
  }
  r.add_table("continuous", {"table5_2", "gain", "pole_per_s", "zero_per_s", "bias", "e_rms"}, ct);
}

/// The model's coefficients with their 95 % intervals, and the static map beside its inverse.
void add_coefficient_tables(Report& r, const scenario::ModelFile& mf) {
  std::vector<std::vector<double>> coef;
  for (std::size_t i = 0; i < mf.coefficients.size(); ++i)
    coef.push_back({static_cast<double>(i + 1), mf.coefficients[i], mf.ci95.empty() ? 0.0 : mf.ci95[i]});
  r.add_table("coefficients", {"term", "value", "ci95"}, coef);
  std::vector<std::vector<double>> st;
  for (std::size_t i = 0; i < mf.static_coefficients.size(); ++i)
    st.push_back({static_cast<double>(i), mf.static_coefficients[i],
                  i < mf.inverse_coefficients.size() ? mf.inverse_coefficients[i] : 0.0});
  r.add_table("static", {"power", "forward", "inverse"}, st);
}

void identify(const IdentifyArgs& a) {
  const control::HammersteinOptions o = hammerstein_options(a);
  std::vector<Loaded> le, lv;
  load_all(a, le, lv);
  const double dt = le.front().sample_time_s;
  std::vector<IoRecord> est, val;
  for (const auto& l : le) est.push_back(l.rec);
  for (const auto& l : lv) val.push_back(l.rec);
  const control::HammersteinFit h = fit(a, est, o);
  const control::NarxModel& dyn = h.model.dynamic();
  auto mapped = [&](const std::vector<IoRecord>& rs) {
    std::vector<IoRecord> m;
    for (const auto& r : rs) m.push_back({h.model.forward()(r.u), r.y});
    return m;
  };
  const auto est_m = mapped(est), val_m = mapped(val);
  const auto e1 = control::evaluate(dyn, est_m, 1), e0 = control::evaluate(dyn, est_m, 0);
  scenario::ModelFile mf = model_file(a, o, h, le, est, dt);
  mf.metrics.push_back({"estimation_one_step", e1});
  mf.metrics.push_back({"estimation_simulation", e0});
  control::PredictionMetrics v1{}, v0{};
  if (!val.empty()) {
    v1 = control::evaluate(dyn, val_m, 1);
    v0 = control::evaluate(dyn, val_m, 0);
    mf.metrics.push_back({"validation_one_step", v1});
    mf.metrics.push_back({"validation_simulation", v0});
  }
  scenario::write_model_file(a.out, mf);

  Report r;
  r.add("model", a.out);
  r.add("input", a.input);
  r.add("output", a.output);
  r.add("output_source", mf.output_source);
  r.add("samples", static_cast<long long>(mf.samples));
  r.add("sample_time_s", dt);
  r.add("static_order", static_cast<long long>(o.static_order));
  r.add("static_method", a.static_method);
  r.add("first_stage_rank1", h.first_stage_rank1);
  if (const std::string w = separation_warning(a, h); !w.empty()) {
    std::cerr << "identify: warning: " << w << "\n";
    r.add("static_warning", w);
  }
  r.add("terms", control::format_terms(dyn.terms()));
  if (dyn.linear()) {
    r.add("dominant_pole", mf.dominant_pole);
    r.add("dc_gain", mf.dc_gain);
  }
  add_metrics(r, "one_step", e1);
  add_metrics(r, "simulation", e0);
  if (!val.empty()) {
    add_metrics(r, "validation_one_step", v1);
    add_metrics(r, "validation_simulation", v0);
  }
  add_residual_whiteness(r, dyn, est_m);
  add_coefficient_tables(r, mf);
  if (a.sweep) add_sweep_tables(r, est_m, val.empty() ? est_m : val_m, dt);
  r.print(std::cout, a.json);
}

std::vector<int> parse_ints(const std::string& s, const char* param) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    try {
      std::size_t used = 0;
      out.push_back(std::stoi(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw InputError(param, "'" + s + "' is not a comma-separated list of integers");
    }
  }
  return out;
}

void add_aprbs(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("aprbs", "the App D APRBS as a ramp program TIME_S:DEG,... for `stc plant run "
                                             "--ramp-program` (text: the program alone; --json: with its period)");
  struct A {
    std::string coefficients = "1,-1,1,2", state = "1,0,0,0", levels = "16,17,18,19,20";
    double hold_s = 0.1, duration_s = 30.0;
    bool json = false;
  };
  auto a = std::make_shared<A>();
  cmd->add_option("--coefficients", a->coefficients, "c1,...,cn of the GF(5) recurrence")->capture_default_str();
  cmd->add_option("--state", a->state, "initial state s(k-1),...,s(k-n)")->capture_default_str();
  cmd->add_option("--levels", a->levels, "the five levels (deg)")->capture_default_str();
  cmd->add_option("--hold-s", a->hold_s, "hold time per level")->capture_default_str();
  cmd->add_option("--duration-s", a->duration_s, "program length")->capture_default_str();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] {
    control::AprbsParams p;
    p.coefficients = parse_ints(a->coefficients, "coefficients");
    p.initial_state = parse_ints(a->state, "state");
    p.levels.clear();
    std::stringstream ss(a->levels);
    std::string tok;
    while (std::getline(ss, tok, ',')) {
      try {
        p.levels.push_back(std::stod(tok));
      } catch (const std::exception&) {
        throw InputError("levels", "'" + a->levels + "' is not a comma-separated list of numbers");
      }
    }
    p.hold_s = a->hold_s;
    const control::Aprbs seq(p);
    std::string prog;
    for (const auto& [t, v] : seq.program(a->duration_s))
      prog += (prog.empty() ? "" : ",") + format_double(std::round(t * 1e9) / 1e9) + ":" + format_double(v);
    if (!a->json) {
      std::cout << prog << "\n";
      return;
    }
    Report r;
    r.add("period", static_cast<long long>(seq.period()));
    r.add("maximal", seq.maximal());
    r.add("holds", static_cast<long long>(seq.program(a->duration_s).size()));
    r.add("program", prog);
    r.print(std::cout, true);
  });
}

}  // namespace

void add_identify_commands(CLI::App& app) {
  auto* cmd = app.add_subcommand("identify", "fit a Hammerstein model (static polynomial + ARX/NARX) to run logs "
                                             "or CSV files; write MODEL.yaml");
  cmd->require_subcommand(0, 1);
  auto a = std::make_shared<IdentifyArgs>();
  cmd->add_option("--data", a->data, "estimation data: RUN.h5 (stc plant run) or FILE.csv (header t_s,...); "
                                     "repeat to stack records")->check(existing_not_directory());
  cmd->add_option("--input", a->input, "input signal: phi_meas | phi | p_bp | p_bp_over_p0 (run logs) or a CSV column");
  cmd->add_option("--output", a->output, "output signal: x_meas (run logs: control/x_meas_in, or truth/x_le_in when the log has no estimate), x_le (the truth) or a CSV column")
      ->capture_default_str();
  // -1, the default of both, stands for "not given": a given order is checked here, so -1 cannot be given.
  cmd->add_option("--static-order", a->static_order, "order of the static polynomial (default 3 for phi, 2 for p_bp)")
      ->check(integer_in(1, 10));
  cmd->add_option("--inverse-order", a->inverse_order, "order of the inverse polynomial (default 3)")
      ->check(integer_in(0, 10));
  cmd->add_option("--static-method", a->static_method, "two-stage (from the dynamic data) or regress (y on f(v))")
      ->check(CLI::IsMember({"two-stage", "regress"}))->capture_default_str();
  cmd->add_option("--na", a->na, "ARX output lags")->capture_default_str();
  cmd->add_option("--nb", a->nb, "ARX input lags")->capture_default_str();
  cmd->add_option("--nk", a->nk, "ARX input delay, samples")->capture_default_str();
  cmd->add_option("--terms", a->terms, "explicit NARX terms, e.g. 'y(k-1),y(k-2),u(k-1),u(k-2),u(k-1)^2'");
  cmd->add_flag("--frols", a->frols, "select the NARX terms from §5.4's 14 candidates by FROLS (BIC)");
  cmd->add_flag("--sweep", a->sweep, "also the 25 ARX orders (Table 5.3), the 54 NARX structures (Table 5.4) and "
                                     "the 3 continuous models (Table 5.2), on the validation data");
  cmd->add_option("--validate", a->validate, "validation data (repeatable)")->check(existing_not_directory());
  cmd->add_option("--t-start-s", a->t_start_s, "use samples from this time (skips the start transient)")
      ->check(number_in(0.0, 1e6, "0 <= t_start_s <= 1e6"))->capture_default_str();
  cmd->add_option("--t-end-s", a->t_end_s, "use samples up to this time (default: the end)")
      ->check(number_in(0.0, 1e6, "0 < t_end_s <= 1e6", true));
  cmd->add_option("-o,--model", a->out, "MODEL.yaml to write");
  cmd->add_flag("--json", a->json, "print one JSON object");
  add_aprbs(*cmd);
  add_identify_template(*cmd);
  cmd->callback([cmd, a] {
    if (!cmd->get_subcommands().empty()) return;
    identify(*a);
  });
}

}  // namespace stc::app
