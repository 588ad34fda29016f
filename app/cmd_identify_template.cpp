// `stc identify template RUN.h5 [RUN.h5 ...] -o LE_TEMPLATE.yaml`: the template method's wall-pressure template
// (controller/measure/le_template.hpp) from run logs whose LE is known. The stations' pressures, P0 and the
// measured angle are what the controller saw (the log's sample/ and actuator/phi_meas_deg datasets); the LE is
// the plant's truth or, from a rig, an optical track named with --truth. Each run's tare is its samples before
// the measured angle leaves rest (at most the last 2 s of them), as `stc measure` takes it.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/arg_checks.hpp"
#include "app/commands.hpp"
#include "app/measure_scoring.hpp"
#include "app/report.hpp"
#include "controller/measure/le_template.hpp"
#include "controller/measure/tare.hpp"
#include "core/error.hpp"
#include "hal/h5_reader.hpp"
#include "scenarios/le_template_file.hpp"

namespace stc::app {
namespace {

struct TemplateArgs {
  std::vector<std::string> runs;
  std::string out;
  std::string truth = "truth/x_le_in";
  std::string formed = "truth/formed";
  double tare_max_deg = 1.0;
  double xi_step_in = 0.1;
  bool json = false;
};

/// One log as an identification run: the samples the controller saw, the known LE, the formed flag, the tare.
control::TemplateRun read_template_run(const std::string& path, const TemplateArgs& a) {
  const hal::H5Reader h5(path);
  control::TemplateRun r;
  r.sample_rate_hz = h5.attribute_number("sample_rate_hz");
  const hal::H5Table p = h5.read("sample/p_psia");
  const std::vector<double> p0 = h5.read_vector("sample/p0_psia"), phi = h5.read_vector("actuator/phi_meas_deg");
  const std::vector<double> t = h5.read_vector("time_s");
  for (const std::string& name : {a.truth, a.formed})
    if (!h5.has(name)) throw InputError("truth", "'" + path + "' has no dataset " + name + "; expected a log with the LE known (output.truth, or an optical track)");
  r.x_true_in = h5.read_vector(a.truth);
  const std::vector<double> formed = h5.read_vector(a.formed);
  const std::vector<double> unstarted = h5.has("truth/unstarted") ? h5.read_vector("truth/unstarted") : std::vector<double>(t.size(), 0.0);
  const std::size_t n = t.size();
  if (p.rows != n || p.columns != control::kStations || p0.size() != n || phi.size() != n || r.x_true_in.size() != n ||
      formed.size() != n || unstarted.size() != n)
    throw InputError("runs", "'" + path + "': its datasets are not all " + std::to_string(n) + " samples long");
  control::MeasureConfig cfg;
  control::TareEstimator tare(cfg.screen);
  const auto [tare_begin, tare_end] = rest_window(n, r.sample_rate_hz, a.tare_max_deg, [&phi](std::size_t k) { return phi[k]; });
  double p0_sum = 0.0;
  r.samples.resize(n);
  r.formed.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    control::Sample& s = r.samples[k];
    s.t_s = t[k];
    for (std::size_t i = 0; i < control::kStations; ++i) s.p_psia[i] = p.at(k, i);
    s.p0_psia = p0[k];
    s.phi_meas_deg = phi[k];
    r.formed[k] = formed[k] > 0.5 && unstarted[k] < 0.5 ? 1 : 0;
    if (k >= tare_begin && k < tare_end) {
      tare.add(s);
      p0_sum += p0[k];
    }
  }
  if (tare.samples() < 10)
    throw InputError("runs", "'" + path + "' has " + std::to_string(tare.samples()) + " tare samples; expected a run that starts with the ramp at rest");
  r.tare = tare.result();
  r.tare_p0_psia = p0_sum / static_cast<double>(tare.samples());
  return r;
}

void run_identify_template(const TemplateArgs& a) {
  std::vector<control::TemplateRun> runs;
  for (const std::string& path : a.runs) runs.push_back(read_template_run(path, a));
  control::TemplateIdentifyOptions o;
  o.xi_step_in = a.xi_step_in;
  o.measure.sample_rate_hz = runs.front().sample_rate_hz;
  const control::LeTemplate t = control::identify_le_template(runs, o);
  std::string prov = "stc identify template";
  for (const std::string& path : a.runs) prov += " " + path;
  scenario::write_le_template(a.out, t, prov);
  Report r;
  r.add("template", a.out);
  r.add("runs", static_cast<long long>(a.runs.size()));
  r.add("profiles", static_cast<long long>(t.profiles.size()));
  r.add("points", static_cast<long long>(t.profiles.front().ratio.size()));
  r.add("residual_sigma", t.residual_sigma);
  r.add("no_train_below_deg", t.no_train_below_deg);
  r.add("tau_s", t.filter.tau_s);
  r.add("q_in_per_sqrt_s", t.filter.q_in_per_sqrt_s);
  r.add("r_scale", t.filter.r_scale);
  r.print(std::cout, a.json);
}

}  // namespace

void add_identify_template(CLI::App& identify) {
  auto* cmd = identify.add_subcommand("template", "the template method's LE template (p/p_tare against x_station - "
                                                  "x_LE, the filter's noise and the LE's dynamics) from run logs "
                                                  "whose LE is known; write LE_TEMPLATE.yaml");
  auto a = std::make_shared<TemplateArgs>();
  cmd->add_option("runs", a->runs, "run logs (HDF5) that start with a tare and have the LE known")
      ->required()->check(existing_not_directory());
  cmd->add_option("-o,--output", a->out, "LE_TEMPLATE.yaml to write")->required();
  cmd->add_option("--truth", a->truth, "the dataset of the known LE, in (the plant's truth, or a rig's optical track)")
      ->capture_default_str();
  cmd->add_option("--formed", a->formed, "the dataset saying a train is formed (1) or not (0)")->capture_default_str();
  cmd->add_option("--tare-max-deg", a->tare_max_deg, "the tare ends when |phi_meas| reaches this")->capture_default_str();
  cmd->add_option("--xi-step-in", a->xi_step_in, "the template's spacing in xi, in")
      ->check(number_in(0.01, 1.0, "0.01 <= xi_step_in <= 1"))->capture_default_str();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] { run_identify_template(*a); });
}

}  // namespace stc::app
