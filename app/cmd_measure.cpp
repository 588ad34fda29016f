// `stc measure RUN.h5`: the leading-edge methods of Ch IV (controller/measure) on a recorded run, sample by
// sample as in real time, against the truth at the shadowgraph's 500 frames/s (Eq 4.1–4.2, Table 4.2).
//
// The run log is the one `stc plant run` writes: readings/volts [n × 17] are what the DAQ saw; the stations'
// pressures come from them through Table G.1 (as the rig's LabVIEW did), never from truth/. A channel at the
// ADC's end code is out of range (the screen's p_max is that code's pressure). The tare (§3.2.1) is the time
// average of the run's first samples while the measured ramp angle is still at rest (below --tare-max-deg,
// at most the last 2 s of them), or --tare-s A:B. Frames are every (rate / 500)-th sample from --from-s
// (default: the first sample with a shock train formed inside the array, by the truth) on which the truth has a
// formed, started shock train. The default --from-s adds the longest window (the PSD's 512 samples) to the
// formation time: at 1 kHz the σ and PSD windows span 0.25 and 0.51 s, and before they fill they still hold tare
// data, which would score the formation transient rather than the methods.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/arg_checks.hpp"
#include "app/commands.hpp"
#include "app/report.hpp"
#include "controller/measure/le_estimator.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "hal/h5_reader.hpp"
#include "sim/transducers/adc.hpp"
#include "sim/transducers/calibration.hpp"
#include "sim/transducers/stations.hpp"
#include "sim/transducers/transducer_chain.hpp"

namespace stc::app {
namespace {

// The controller keeps its own copy of the rig's stations (it may not include sim/): they must agree.
static_assert(control::kRigStationX_in == sim::kStationX_in, "controller and plant disagree on the stations");
static_assert(control::kStations == sim::kStations && control::kBackPressureStation == sim::kBackPressureStation);

struct MeasureArgs {
  std::string run;
  std::string method = "all";
  std::string tare_s;
  std::string stations = "all";
  double tare_max_deg = 1.0;
  double from_s = -1.0;
  double frame_rate_hz = 500.0;
  std::string series;  // CSV of the frames: t_s, x_true_in, one column per method
  bool json = false;
};

/// What one method did over the frames.
struct Score {
  std::string name;
  double e_rms_in = 0, bias_in = 0, max_abs_in = 0, edge_frac = 0, excluded_frac = 0;
};

/// Table 4.2's e_RMS (in) for the methods it lists, run 4.9 / 4.10 (NaN: not in the table).
std::pair<double, double> table_4_2(const std::string& m) {
  const double na = NAN;
  if (m == "p_sum") return {0.27, 0.34};
  if (m == "rise_50") return {0.30, 0.23};
  if (m == "ratio_150") return {0.30, 0.48};
  if (m == "psd_25") return {0.46, 0.38};  // "Ψ_RMS 125 %": §4.1.4's 25 % interpolation point
  if (m == "p_bp") return {0.79, na};
  if (m == "sigma") return {1.10, na};
  return {na, na};
}

std::pair<double, double> parse_window(const std::string& spec) {
  double a = 0, b = 0;
  char tail = 0;
  if (std::sscanf(spec.c_str(), "%lf:%lf%c", &a, &b, &tail) != 2 || !std::isfinite(a) || !std::isfinite(b) ||
      !(b > a) || a < 0)
    throw InputError("tare_s", "'" + spec + "' is not a window START:END in seconds with 0 <= START < END");
  return {a, b};
}

/// What measure reads of a run log: the DAQ's volts and the truth the frames are scored against.
struct RunData {
  double rate = 0;
  std::vector<double> t_s, x_true, formed, unstarted;
  hal::H5Table volts;
  std::size_t n = 0;
};

RunData read_run(const MeasureArgs& a) {
  const hal::H5Reader h5(a.run);
  RunData d;
  d.rate = h5.attribute_number("sample_rate_hz");
  if (!(std::isfinite(d.rate) && d.rate > 0))
    throw InputError("file", "'" + a.run + "': sample_rate_hz is not a positive rate");
  d.t_s = h5.read_vector("time_s");
  d.volts = h5.read("readings/volts");
  d.x_true = h5.read_vector("truth/x_le_in");
  d.formed = h5.read_vector("truth/formed");
  d.unstarted = h5.read_vector("truth/unstarted");
  d.n = d.t_s.size();
  const std::size_t n = d.n;
  if (d.volts.rows != n || d.volts.columns != sim::kDaqChannels || d.x_true.size() != n || d.formed.size() != n ||
      d.unstarted.size() != n)
    throw InputError("file", "'" + a.run + "': readings/volts must be " + std::to_string(n) + " x " +
                                 std::to_string(sim::kDaqChannels) + " and the truth " + std::to_string(n) +
                                 " samples, as `stc plant run` writes them");
  if (n < 2) throw InputError("file", "'" + a.run + "' has fewer than 2 samples");
  require_param(std::isfinite(a.frame_rate_hz) && a.frame_rate_hz > 0 && a.frame_rate_hz <= d.rate, "frame_rate_hz",
                a.frame_rate_hz, "0 < frame_rate_hz <= the run's sample rate");
  require_param(std::isfinite(a.tare_max_deg) && a.tare_max_deg > 0, "tare_max_deg", a.tare_max_deg,
                "a positive angle");
  return d;
}

/// The rig's stations, the ADC's end codes as the range, the run's rate.
control::MeasureConfig measure_config(const MeasureArgs& a, double rate) {
  control::MeasureConfig cfg;
  cfg.stations.x_in = sim::kStationX_in;
  if (a.stations == "odd") cfg.stations.used = 0b01'0101'0101'0101;  // §4.2: every other station removed
  const sim::Adc adc{sim::AdcParams{}};
  for (std::size_t i = 0; i < control::kStations; ++i) {
    const auto& cal = sim::kTableG1[i];
    cfg.screen.p_max_psia[i] = sim::psia_from_volts(cal, adc.volts(adc.max_counts()));
    cfg.screen.p_min_psia[i] = std::max(0.0, sim::psia_from_volts(cal, adc.volts(adc.min_counts())));
  }
  cfg.sample_rate_hz = rate;
  control::validate(cfg);
  return cfg;
}

/// Volts → Sample (Table G.1 for the 14 stations and P0; the chain's conditioner scales for T0 and φ).
control::Sample sample_at(const RunData& d, std::size_t k) {
  static const sim::TransducerChainParams chain;
  control::Sample s;
  s.t_s = d.t_s[k];
  for (std::size_t i = 0; i < control::kStations; ++i) s.p_psia[i] = sim::psia_from_volts(sim::kTableG1[i], d.volts.at(k, i));
  s.p0_psia = sim::psia_from_volts(sim::kTableG1[sim::kP0CalibrationRow], d.volts.at(k, sim::daq_channel::kP0));
  s.t0_R = chain.t0_R_at_zero_volts + chain.t0_R_per_volt * d.volts.at(k, sim::daq_channel::kT0);
  s.phi_meas_deg = chain.phi_deg_at_zero_volts + chain.phi_deg_per_volt * d.volts.at(k, sim::daq_channel::kPhi);
  return s;
}

/// The tare window [begin, end): --tare-s, or the samples before the measured angle moves (at most the last 2 s).
std::pair<std::size_t, std::size_t> tare_window(const MeasureArgs& a, const RunData& d) {
  std::size_t tare_begin = 0, tare_end = 0;
  if (!a.tare_s.empty()) {
    const auto [t0, t1] = parse_window(a.tare_s);
    while (tare_begin < d.n && d.t_s[tare_begin] < t0) ++tare_begin;
    tare_end = tare_begin;
    while (tare_end < d.n && d.t_s[tare_end] < t1) ++tare_end;
  } else {
    while (tare_end < d.n && std::abs(sample_at(d, tare_end).phi_meas_deg) < a.tare_max_deg) ++tare_end;
    const auto two_s = static_cast<std::size_t>(std::llround(2.0 * d.rate));
    tare_begin = tare_end > two_s ? tare_end - two_s : 0;
  }
  if (tare_end - tare_begin < 10)
    throw InputError("tare_s", "the run has " + std::to_string(tare_end - tare_begin) +
                                   " tare samples; expected a run that starts with the ramp at rest (e.g. "
                                   "--ramp-program 0:0,1:17.5,...) or a window --tare-s START:END of 10 or more");
  return {tare_begin, tare_end};
}

/// The first frame: --from-s, or the first formed LE inside the array plus the PSD's 512-sample window, so that
/// every method's window holds shock-train data only.
double first_frame_s(const MeasureArgs& a, const RunData& d) {
  if (!(a.from_s < 0)) return a.from_s;
  const double x_lo = sim::kStationX_in.front(), x_hi = sim::kStationX_in.back();
  std::size_t k = 0;
  while (k < d.n && !(d.formed[k] > 0.5 && d.unstarted[k] < 0.5 && d.x_true[k] >= x_lo && d.x_true[k] <= x_hi)) ++k;
  if (k == d.n) throw InputError("from_s", "the truth never has a shock train inside the array; expected a run "
                                           "in which one forms (or give --from-s)");
  return d.t_s[k] + static_cast<double>(control::PsdParams{}.window) / d.rate;
}

/// Every method over every sample, scored on the frames (Eq 4.1–4.2); the frames also go to --series.
struct Scoring {
  std::vector<Score> scores;
  std::size_t frames = 0;
  double truth_min_in = INFINITY, truth_max_in = -INFINITY;
};

Scoring score(const MeasureArgs& a, const RunData& d, const std::vector<std::string>& names,
              std::vector<std::unique_ptr<control::LeEstimator>>& est, std::size_t step, double from_s) {
  const std::size_t m = est.size();
  std::vector<double> sum2(m, 0), sum(m, 0), maxabs(m, 0), edges(m, 0), excl(m, 0);
  Scoring out;
  std::unique_ptr<AtomicFile> csv;  // whole or not at all
  if (!a.series.empty()) {
    csv = std::make_unique<AtomicFile>(a.series);
    csv->stream() << "t_s,x_true_in";
    for (const auto& nm : names) csv->stream() << "," << nm;
    csv->stream() << "\n";
  }
  constexpr std::uint32_t kEdge = control::kLeNoCrossing | control::kLeFirstStation | control::kLeLastStation;
  for (std::size_t k = 0; k < d.n; ++k) {
    const control::Sample s = sample_at(d, k);
    for (auto& e : est) e->update(s);
    const bool frame = k % step == 0 && d.t_s[k] >= from_s - 1e-12 && d.formed[k] > 0.5 && d.unstarted[k] < 0.5;
    if (!frame) continue;
    ++out.frames;
    if (csv) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6f,%.9g", d.t_s[k], d.x_true[k]);
      csv->stream() << buf;
      for (const auto& e : est) {
        std::snprintf(buf, sizeof buf, ",%.9g", e->last_in());
        csv->stream() << buf;
      }
      csv->stream() << "\n";
    }
    out.truth_min_in = std::min(out.truth_min_in, d.x_true[k]);
    out.truth_max_in = std::max(out.truth_max_in, d.x_true[k]);
    for (std::size_t j = 0; j < m; ++j) {
      const double e = est[j]->last_in() - d.x_true[k];  // Eq 4.1
      sum2[j] += e * e;
      sum[j] += e;
      maxabs[j] = std::max(maxabs[j], std::abs(e));
      if (est[j]->flags() & kEdge) edges[j] += 1;
      if (est[j]->flags() & control::kLeStationExcluded) excl[j] += 1;
    }
  }
  if (csv) csv->commit();
  if (out.frames == 0) throw InputError("from_s", "no frame with a formed, started shock train from " +
                                                      format_double(from_s) + " s; expected an earlier time");
  const double nf = static_cast<double>(out.frames);
  for (std::size_t j = 0; j < m; ++j)
    out.scores.push_back({names[j], std::sqrt(sum2[j] / nf), sum[j] / nf, maxabs[j], edges[j] / nf, excl[j] / nf});
  return out;
}

/// A table like Table 4.2, with the published e_RMS beside.
void print_table(const std::vector<Score>& scores) {
  auto num = [](double v, int prec) {
    if (!std::isfinite(v)) return std::string("-");
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", prec, v);
    return std::string(b);
  };
  std::printf("\n%-10s %9s %7s %8s %10s %6s %6s %11s %12s\n", "method", "e_rms_in", "%_of_D", "bias_in",
              "max_abs_in", "edge", "excl", "T4.2_r4.9", "T4.2_r4.10");
  for (const auto& sc : scores) {
    const auto [r49, r410] = table_4_2(sc.name);
    std::printf("%-10s %9s %7s %8s %10s %6s %6s %11s %12s\n", sc.name.c_str(), num(sc.e_rms_in, 3).c_str(),
                num(100.0 * sc.e_rms_in / sim::kDuctHeight_in, 1).c_str(), num(sc.bias_in, 3).c_str(),
                num(sc.max_abs_in, 2).c_str(), num(sc.edge_frac, 3).c_str(), num(sc.excluded_frac, 3).c_str(),
                num(r49, 2).c_str(), num(r410, 2).c_str());
  }
  std::fflush(stdout);
}

void run_measure(const MeasureArgs& a) {
  const RunData d = read_run(a);
  const control::MeasureConfig cfg = measure_config(a, d.rate);
  const auto [tare_begin, tare_end] = tare_window(a, d);
  control::TareEstimator tare_est(cfg.screen);
  for (std::size_t k = tare_begin; k < tare_end; ++k) tare_est.add(sample_at(d, k));
  const control::Tare tare = tare_est.result();

  const std::vector<std::string> names = a.method == "all" ? control::estimator_names() : std::vector<std::string>{a.method};
  std::vector<std::unique_ptr<control::LeEstimator>> est;
  for (const auto& m : names) est.push_back(control::make_estimator(m, cfg, &tare));
  const double from_s = first_frame_s(a, d);
  const auto step = static_cast<std::size_t>(std::max(1.0, std::round(d.rate / a.frame_rate_hz)));
  const Scoring sc = score(a, d, names, est, step, from_s);

  Report r;
  r.add("run", a.run);
  r.add("samples", static_cast<long long>(d.n));
  r.add("sample_rate_hz", d.rate);
  r.add("stations", a.stations);
  r.add("tare_from_s", d.t_s[tare_begin]);
  r.add("tare_to_s", d.t_s[tare_end - 1]);
  long long tare_stations = 0;
  for (double p : tare.p_psia) tare_stations += std::isfinite(p) ? 1 : 0;
  r.add("tare_stations", tare_stations);
  r.add("from_s", from_s);
  r.add("frames", static_cast<long long>(sc.frames));
  r.add("frame_rate_hz", d.rate / static_cast<double>(step));
  r.add("truth_min_in", sc.truth_min_in);
  r.add("truth_max_in", sc.truth_max_in);
  if (!a.json) {
    r.print(std::cout, false);
    print_table(sc.scores);
    return;
  }
  for (const auto& s : sc.scores) {
    r.add(s.name + "_e_rms_in", s.e_rms_in);
    r.add(s.name + "_e_rms_pct_d", 100.0 * s.e_rms_in / sim::kDuctHeight_in);
    r.add(s.name + "_bias_in", s.bias_in);
    r.add(s.name + "_max_abs_in", s.max_abs_in);
    r.add(s.name + "_edge_frac", s.edge_frac);
    r.add(s.name + "_excluded_frac", s.excluded_frac);
  }
  r.print(std::cout, true);
}

}  // namespace

void add_measure_commands(CLI::App& app) {
  auto* cmd = app.add_subcommand("measure", "the leading-edge methods of Ch IV on a recorded run: e_RMS and bias "
                                            "against the truth at 500 frames/s (Table 4.2)");
  auto a = std::make_shared<MeasureArgs>();
  cmd->add_option("run", a->run, "run log (HDF5) written by `stc plant run`")->required()->check(existing_not_directory());
  std::string names = "all";
  for (const auto& m : control::estimator_names()) names += "|" + m;
  cmd->add_option("--method", a->method, "one method or all: " + names)->capture_default_str();
  cmd->add_option("--stations", a->stations, "stations the array methods use: all, or odd (1, 3, ..., 13: §4.2's "
                                             "half array)")
      ->check(CLI::IsMember({"all", "odd"}))->capture_default_str();
  cmd->add_option("--tare-s", a->tare_s, "tare window START:END, s (default: the samples before the ramp moves)");
  cmd->add_option("--tare-max-deg", a->tare_max_deg, "the default tare ends when |phi_meas| reaches this")
      ->capture_default_str();
  cmd->add_option("--from-s", a->from_s, "first frame time, s (default: the first formed LE inside the array plus "
                                          "512 samples)")->check(number_in(0.0, 1e6, "0 <= from_s <= 1e6"));
  cmd->add_option("--frame-rate-hz", a->frame_rate_hz, "truth frames per second (the shadowgraph's 500)")
      ->capture_default_str();
  cmd->add_option("--series", a->series, "also write the frames (t_s, x_true_in, each method's x_in) to this CSV");
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] {
    const auto& known = control::estimator_names();
    if (a->method != "all" && std::find(known.begin(), known.end(), a->method) == known.end()) {
      std::string list;
      for (const auto& m : known) list += ", " + m;
      throw InputError("method", "'" + a->method + "' is unknown; expected all" + list);
    }
    run_measure(*a);
  });
}

}  // namespace stc::app
