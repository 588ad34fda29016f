#include "scenarios/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "controller/measure/le_estimator.hpp"
#include "controller/sysid/aprbs.hpp"
#include "scenarios/controller_file.hpp"
#include "scenarios/reduced_model_file.hpp"
#include "scenarios/flow_calibration.hpp"
#include "scenarios/yaml_input.hpp"
#include "sim/gas/reynolds.hpp"

namespace stc::scenario {

// The schema. The loader accepts exactly these keys (a key's parent is its path up to the last dot), so the
// reference cannot drift from the code.
const std::vector<KeyDoc>& scenario_keys() {
  static const std::vector<KeyDoc> keys = {
      {"name", "string", "", "required; names the run (the default log is runs/NAME.h5)"},
      {"description", "string", "\"\"", "free text, copied to the log"},
      {"family", "string", "\"\"", "the dissertation's run this reproduces, e.g. \"4.9\" (Tables 4.1, 5.1, 6.1-6.7)"},
      {"seed", "integer", "1", "seed of every random stream (forcing, transducers); 0 <= seed < 2^53"},
      {"duration_s", "number", "", "required; simulated seconds, 0 < duration_s <= 600"},
      {"sample_rate_hz", "1000 | 10000", "1000", "the DAQ rate: 1 kHz (Ch V-VI, the control loop) or 10 kHz (Ch IV)"},
      {"samples_per_set", "integer", "1", "I/O in sets of N samples (Table 6.6: 20, 30, 40, 60), 1 <= N <= 1000"},
      {"set_boundary_glitch", "bool", "false", "the first sample of each set holds the previous set's last command, dipped by set_boundary_glitch_deg"},
      {"set_boundary_glitch_deg", "number", "0.5", "the glitch's dip, 0 <= deg <= 5"},
      {"operating_point", "map", "", "the stagnation conditions"},
      {"operating_point.p0_psia", "number", "23.64", "P0 set point, psia, 5 <= p0_psia <= 30 (exclusive with re_per_ft)"},
      {"operating_point.re_per_ft", "number", "", "unit Reynolds number of the test section (App A, isentropic M 1.8), 1e6 <= re <= 1e7; sets P0"},
      {"operating_point.t0_R", "number", "520", "T0, deg R, 400 <= t0_R <= 600"},
      {"plant", "map", "", "the plant model"},
      {"plant.solver", "fitted | captured", "the calibration's", "flow solver (fitted: fast default; captured: reference)"},
      {"plant.calibration", "path", "data/plant_calibration.yaml", "plant calibration file, relative to the scenario's folder"},
      {"plant.cells", "integer", "the calibration's", "finite-volume cells, 40 <= cells <= 4000"},
      {"plant.fitted_cells", "integer", "the calibration's", "fitted solver: cells from the shock to the hinge, 10 <= n <= 1000"},
      {"plant.sampling", "auto | dense | stop", "auto", "quasi1d: dense: read each sample off CVODE's dense output (steps up to 0.5 ms across samples); stop: stop CVODE at every sample; auto: dense at 10 kHz, stop at 1 kHz"},
      {"plant.model", "quasi1d | reduced", "quasi1d", "quasi1d: the quasi-1D flow (the reference); reduced: the identified Hammerstein/ARX plant with its noise statistics (screening campaigns, >= 1e4 x real time)"},
      {"plant.reduced_model", "path", "data/reduced_plant.yaml", "model reduced: the reduced plant's file (validation/reduced/make_reduced_model.py), relative to the scenario's folder"},
      {"noise", "map", "", "the plant's stochastic inputs"},
      {"noise.throat_sigma", "number", "the calibration's", "relative throat-area forcing, 0 <= sigma <= 0.05 (0: off)"},
      {"noise.throat_tau_s", "number", "the calibration's", "its correlation time, 0.001 <= tau <= 1 s"},
      {"noise.p0_sigma", "number", "the calibration's", "relative P0 regulator noise, 0 <= sigma <= 0.05"},
      {"noise.p0_tau_s", "number", "the calibration's", "its correlation time, 0.001 <= tau <= 1 s"},
      {"noise.transducers", "bool", "true", "false: the transducer chain without fluctuations, white noise and gain errors"},
      {"run_sequence", "map", "", "what happens before the ramp program (§3.2.1)"},
      {"run_sequence.tare_s", "number", "0", "seconds of started flow with the ramp at tare_deg before the program, 0 <= tare_s <= 10"},
      {"run_sequence.tare_deg", "number", "0", "the ramp angle of the tare (0: flat), inside the actuator's 0-25 deg"},
      {"ramp_program", "map", "", "the ramp command, deg (times from the end of the tare)"},
      {"ramp_program.type", "steps | stairs | aprbs", "", "required in ramp_program"},
      {"ramp_program.steps", "list of [t_s, deg]", "", "type steps: the command from each time on; times increase, the first is 0"},
      {"ramp_program.start_deg", "number", "", "type stairs: first angle"},
      {"ramp_program.stop_deg", "number", "", "type stairs: last angle (reached within half a step)"},
      {"ramp_program.step_deg", "number", "", "type stairs: increment, 0 < step <= 25"},
      {"ramp_program.dwell_s", "number", "", "type stairs: time at each angle, 0.01 <= dwell <= 60"},
      {"ramp_program.levels_deg", "list of 5 numbers", "[16, 17, 18, 19, 20]", "type aprbs: the angle of each symbol 0-4 (App D)"},
      {"ramp_program.hold_s", "number", "0.1", "type aprbs: time each level is held, 0.001 <= hold <= 10"},
      {"ramp_program.initial_state", "list of 4 integers", "[1, 0, 0, 0]", "type aprbs: [s(k-1) .. s(k-4)], values 0-4, not all 0"},
      {"x_des", "map", "", "the desired LE position, in (times from the start of the run)"},
      {"x_des.steps", "list of [t_s, in]", "", "x_Des from each time on (exclusive with schedule_in)"},
      {"x_des.schedule_in", "list of numbers", "", "set points held dwell_s each, from start_s (Table 6.3: [4, 8, 6, 12, 10, 16, 14, 18])"},
      {"x_des.dwell_s", "number", "2", "time per set point of schedule_in, 0.01 <= dwell <= 60"},
      {"x_des.start_s", "number", "0", "when schedule_in starts (before: its first value)"},
      {"controller", "map", "", "what computes the ramp command"},
      {"controller.mode", "open_loop | integral | stack", "open_loop", "open_loop plays ramp_program; integral closes a plain integral loop on x_Meas after start_s; stack runs the Ch VI control stack (controller/stack) after start_s"},
      {"controller.file", "path", "", "stack: a CONTROLLER.yaml (stc design), relative to the scenario file"},
      {"controller.stack", "map", "", "stack: the keys of CONTROLLER.yaml's controller map, inline (README, Control)"},
      {"controller.ki", "number", "the file's", "stack: the integral gain per sample in u_NL units, replacing the file's (Table 6.1: 0.005, 0.0075, 0.01), 0 <= ki <= 1"},
      {"controller.open_s", "number", "never", "stack: the loop opens at this time and the command is held (the control-off runs of §6.7); the stack goes on measuring for the log"},
      {"controller.model_error", "map", "none", "stack: the controller's model against the plant (robustness campaigns), replacing the file's"},
      {"controller.model_error.gain_scale", "number", "1", "the believed static gain / the map's, about the branch's middle (every variant), 0.1 <= s <= 10"},
      {"controller.model_error.tau_scale", "number", "1", "lqr, lqg: the model's tau_LE / the identified, 0.1 <= s <= 10"},
      {"controller.model_error.delay_offset_samples", "integer", "0", "lqr, lqg: added to the model's delay, -50..50"},
      {"controller.ki_deg_per_in_s", "number", "1.5", "integral: dphi/dt = ki (x_Meas - x_Des), 0 <= ki <= 100"},
      {"controller.phi_min_deg", "number", "9", "integral: lowest command, deg"},
      {"controller.phi_max_deg", "number", "21", "integral: highest command, deg"},
      {"controller.start_s", "number", "the end of the tare", "integral: when the loop closes (before: ramp_program)"},
      {"controller.safe_angle_deg", "number", "0", "the safe state's ramp angle (0: retracted)"},
      {"measurement", "map", "", "the leading-edge estimate the controller runs (logged as control/x_meas_in)"},
      {"measurement.method", "string", "rise_50", "rise_25|rise_50|rise_75|sigma|psd_25|psd_50|psd_75|p_sum|p_bp|none"},
      {"measurement.no_crossing_in", "number", "0", "App H's edge rule: no station reaches the level (0 there; a closed loop holding the LE near the P_BP port wants a position just downstream of it, e.g. 19)"},
      {"measurement.at_first_station_in", "number", "24", "App H's edge rule: the first station already reaches the level"},
      {"measurement.min_rise_ratio", "number", "0", "rise methods: P_max / P_1 below this means no shock in view (→ no_crossing_in); 0 off (App H), 1.6 for closed loops"},
      {"disturbances", "map", "", "Disturbances I and II (§6.7)"},
      {"disturbances.hole", "map", "", "Disturbance I: the top-wall tap at 13.258 in opened"},
      {"disturbances.hole.open_s", "number", "", "required in hole; when it opens, 0 <= t < duration_s"},
      {"disturbances.hole.diameter_in", "number", "0.2", "the tap's diameter, 0 < d <= 1 in"},
      {"disturbances.hole.opening_s", "number", "0.05", "how long the opening takes (smoothstep), 0.001 <= t <= 5"},
      {"disturbances.p0_profile", "list of [t_s, psia]", "", "Disturbance II: P0 set point points, smoothsteps between; times increase"},
      {"loop", "map", "", "the fixed-rate loop"},
      {"loop.clock", "virtual | realtime", "virtual", "virtual: as fast as possible; realtime: paced by CLOCK_MONOTONIC"},
      {"loop.overrun_policy", "warn | skip | safe", "warn", "what an overrun does (see README, the loop)"},
      {"loop.overrun_limit", "integer", "10", "policy safe: the K-th overrun retracts the ramp and ends the run, 1 <= K <= 1e6"},
      {"loop.watchdog_s", "number", "0", "retract the ramp when a set takes longer than this (wall time); 0: off, else 0.001-60"},
      {"realtime", "map", "", "optional real-time setup (loop.clock realtime)"},
      {"realtime.fifo_priority", "integer", "0", "SCHED_FIFO priority 1-99; 0: off"},
      {"realtime.lock_memory", "bool", "false", "mlockall(MCL_CURRENT | MCL_FUTURE)"},
      {"output", "map", "", "what the run writes"},
      {"output.log", "path", "runs/NAME.h5", "the HDF5 run log (`stc run -o` overrides)"},
      {"output.truth", "bool", "true", "write the simulated truth (truth/...) to the log"},
  };
  return keys;
}

std::string scenario_reference() {
  std::ostringstream o;
  o << "| key | type | default | meaning |\n|---|---|---|---|\n";
  for (const auto& k : scenario_keys())
    o << "| `" << k.path << "` | " << k.type << " | " << (*k.default_value ? k.default_value : "—") << " | " << k.doc
      << " |\n";
  return o.str();
}

std::vector<std::string> scenario_measurement_methods() {
  return {"rise_25", "rise_50", "rise_75", "sigma", "psd_25", "psd_50", "psd_75", "p_sum", "p_bp", "none"};
}

std::uint64_t Scenario::samples() const {
  return static_cast<std::uint64_t>(std::llround(duration_s * sample_rate_hz));
}

control::OpenLoopConfig Scenario::open_loop() const {
  control::OpenLoopConfig c;
  c.program = ramp;
  c.sample_period_s = 1.0 / sample_rate_hz;
  c.safe_angle_deg = safe_angle_deg;
  c.phi_min_deg = plant.actuator.phi_min_deg;
  c.phi_max_deg = plant.actuator.phi_max_deg;
  return c;
}

namespace {

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

/// A node with its file and key path (the located-error reader of this schema).
struct Node {
  const std::string* file;
  YAML::Node n;
  std::string path;

  std::string sub(const std::string& k) const { return path.empty() ? k : path + "." + k; }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key_path, const std::string& what) const {
    throw YamlError(*file, at.Mark(), key_path, what);
  }
  [[noreturn]] void fail_here(const std::string& what) const { fail(n, path, what); }
  bool has(const std::string& k) const { return n.IsMap() && n[k].IsDefined() && !n[k].IsNull(); }
  YAML::Node get(const std::string& k) const { return n[k]; }
  Node child(const std::string& k) const {
    const YAML::Node c = n[k];
    if (!c.IsMap()) fail(c, sub(k), "expected a map");
    Node out{file, c, sub(k)};
    out.check_keys();
    return out;
  }
  [[noreturn]] void missing(const std::string& k, const std::string& what) const {
    fail(n, sub(k), "missing; expected " + what);
  }

  /// Unknown and duplicate keys (yaml-cpp keeps the first of two equal keys without a word).
  void check_keys() const {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) fail(kv.first, path, "expected a plain key");
      const std::string k = kv.first.Scalar();
      if (!seen.insert(k).second) fail(kv.first, sub(k), "duplicate key");
      bool ok = false;
      std::string list;
      for (const auto& d : scenario_keys()) {
        const std::string p = d.path;
        const auto dot = p.rfind('.');
        const std::string parent = dot == std::string::npos ? "" : p.substr(0, dot);
        if (parent != path) continue;
        const std::string leaf = dot == std::string::npos ? p : p.substr(dot + 1);
        ok = ok || leaf == k;
        list += (list.empty() ? "" : ", ") + leaf;
      }
      if (!ok) fail(kv.first, sub(k), "unknown key; expected one of " + list);
    }
  }

  double number(const std::string& k, double lo, double hi, const std::string& range) const {
    const YAML::Node v = n[k];
    double x = 0.0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x))
      fail(v, sub(k), "expected a finite number, got " + describe(v));
    if (!(x >= lo && x <= hi)) fail(v, sub(k), fmt(x) + " is out of range; expected " + range);
    return x;
  }
  double number(const std::string& k, double fallback, double lo, double hi, const std::string& range) const {
    return has(k) ? number(k, lo, hi, range) : fallback;
  }
  long long integer(const std::string& k, long long fallback, long long lo, long long hi, const std::string& range) const {
    if (!has(k)) return fallback;
    const YAML::Node v = n[k];
    long long x = 0;
    if (!v.IsScalar() || !YAML::convert<long long>::decode(v, x))
      fail(v, sub(k), "expected an integer, got " + describe(v));
    if (x < lo || x > hi) fail(v, sub(k), std::to_string(x) + " is out of range; expected " + range);
    return x;
  }
  bool boolean(const std::string& k, bool fallback) const {
    if (!has(k)) return fallback;
    const YAML::Node v = n[k];
    bool b = false;
    if (!v.IsScalar() || !YAML::convert<bool>::decode(v, b)) fail(v, sub(k), "expected true or false, got " + describe(v));
    return b;
  }
  std::string text(const std::string& k, const std::string& fallback) const {
    if (!has(k)) return fallback;
    const YAML::Node v = n[k];
    if (!v.IsScalar()) fail(v, sub(k), "expected a string, got " + describe(v));
    return v.Scalar();
  }
  std::string choice(const std::string& k, const std::string& fallback, const std::vector<std::string>& options) const {
    if (!has(k)) return fallback;
    const std::string s = text(k, fallback);
    std::string list;
    for (const auto& o : options) {
      if (o == s) return s;
      list += (list.empty() ? "" : ", ") + o;
    }
    fail(n[k], sub(k), "'" + s + "' is not one of " + list);
  }
  std::vector<double> numbers(const std::string& k, const std::string& what) const {
    const YAML::Node v = n[k];
    if (!v.IsSequence()) fail(v, sub(k), "expected a list of " + what + ", got " + describe(v));
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      double x = 0.0;
      if (!v[i].IsScalar() || !YAML::convert<double>::decode(v[i], x) || !std::isfinite(x))
        fail(v[i], sub(k) + "[" + std::to_string(i) + "]", "expected a finite number, got " + describe(v[i]));
      out.push_back(x);
    }
    return out;
  }
  /// A list of [t_s, value] pairs: times increase (from 0 when `from_zero`), values in [lo, hi].
  control::RampProgram pairs(const std::string& k, bool from_zero, double lo, double hi, const std::string& range) const {
    const YAML::Node v = n[k];
    if (!v.IsSequence() || v.size() == 0) fail(v, sub(k), "expected a non-empty list of [t_s, value] pairs, got " + describe(v));
    control::RampProgram out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = sub(k) + "[" + std::to_string(i) + "]";
      const YAML::Node e = v[i];
      if (!e.IsSequence() || e.size() != 2) fail(e, p, "expected a pair [t_s, value], got " + describe(e));
      double t = 0.0, x = 0.0;
      if (!e[0].IsScalar() || !YAML::convert<double>::decode(e[0], t) || !std::isfinite(t))
        fail(e[0], p, "expected a time in s, got " + describe(e[0]));
      if (!e[1].IsScalar() || !YAML::convert<double>::decode(e[1], x) || !std::isfinite(x))
        fail(e[1], p, "expected a finite number, got " + describe(e[1]));
      if (i == 0 && from_zero && t != 0.0) fail(e[0], p, "the first time must be 0, got " + fmt(t));
      if (t < 0.0 || (i > 0 && !(t > out.back().first)))
        fail(e[0], p, "times must increase; " + fmt(t) + " follows " + (i ? fmt(out.back().first) : std::string("0")));
      if (!(x >= lo && x <= hi)) fail(e[1], p, fmt(x) + " is out of range; expected " + range);
      out.emplace_back(t, x);
    }
    return out;
  }
  static std::string describe(const YAML::Node& v) {
    if (!v.IsDefined() || v.IsNull()) return "nothing";
    if (v.IsScalar()) return "'" + v.Scalar() + "'";
    return v.IsMap() ? "a map" : "a list";
  }
};

void load_ramp(const Node& root, Scenario& s, double tare_s, double tare_deg, double phi_max) {
  s.ramp = {{0.0, tare_deg}};
  s.ramp_kind = "constant";
  if (!root.has("ramp_program")) return;
  const Node r = root.child("ramp_program");
  if (!r.has("type")) r.missing("type", "one of steps, stairs, aprbs");
  s.ramp_kind = r.choice("type", "", {"steps", "stairs", "aprbs"});
  const std::string range = "an angle in the actuator's range 0 to " + fmt(phi_max) + " deg";
  auto require_only = [&](std::initializer_list<const char*> keys) {
    for (const auto& kv : r.n) {
      const std::string k = kv.first.Scalar();
      bool ok = k == "type";
      for (const char* a : keys) ok = ok || k == a;
      if (!ok) r.fail(kv.first, r.sub(k), "not a key of type " + s.ramp_kind);
    }
  };
  control::RampProgram prog;
  if (s.ramp_kind == "steps") {
    require_only({"steps"});
    if (!r.has("steps")) r.missing("steps", "a list of [t_s, deg] pairs");
    prog = r.pairs("steps", true, 0.0, phi_max, range);
  } else if (s.ramp_kind == "stairs") {
    require_only({"start_deg", "stop_deg", "step_deg", "dwell_s"});
    for (const char* k : {"start_deg", "stop_deg", "step_deg", "dwell_s"})
      if (!r.has(k)) r.missing(k, "a number");
    const double a = r.number("start_deg", 0.0, phi_max, range);
    const double b = r.number("stop_deg", 0.0, phi_max, range);
    const double st = r.number("step_deg", 1e-3, 25.0, "0.001 <= step_deg <= 25");
    const double dwell = r.number("dwell_s", 0.01, 60.0, "0.01 <= dwell_s <= 60");
    const int n = static_cast<int>(std::floor(std::fabs(b - a) / st + 0.5));
    if (n > 10000) r.fail(r.get("step_deg"), r.sub("step_deg"), "gives more than 10000 stairs");
    for (int i = 0; i <= n; ++i) prog.emplace_back(i * dwell, a + (b >= a ? 1 : -1) * i * st);
  } else {
    require_only({"levels_deg", "hold_s", "initial_state"});
    control::AprbsParams p;
    if (r.has("levels_deg")) {
      p.levels = r.numbers("levels_deg", "5 angles");
      if (p.levels.size() != 5)
        r.fail(r.get("levels_deg"), r.sub("levels_deg"), "expected 5 levels (one per symbol 0-4), got " + std::to_string(p.levels.size()));
      for (std::size_t i = 0; i < 5; ++i)
        if (!(p.levels[i] >= 0.0 && p.levels[i] <= phi_max))
          r.fail(r.get("levels_deg")[i], r.sub("levels_deg") + "[" + std::to_string(i) + "]", fmt(p.levels[i]) + " is out of range; expected " + range);
    }
    p.hold_s = r.number("hold_s", 0.1, 1e-3, 10.0, "0.001 <= hold_s <= 10");
    if (r.has("initial_state")) {
      const auto st = r.numbers("initial_state", "4 integers 0-4");
      bool nonzero = false;
      p.initial_state.clear();
      for (double x : st) {
        if (x != std::floor(x) || x < 0 || x > 4 || st.size() != 4)
          r.fail(r.get("initial_state"), r.sub("initial_state"), "expected 4 integers 0-4, not all 0");
        nonzero = nonzero || x != 0;
        p.initial_state.push_back(static_cast<int>(x));
      }
      if (!nonzero) r.fail(r.get("initial_state"), r.sub("initial_state"), "expected 4 integers 0-4, not all 0");
    }
    const control::Aprbs aprbs(p);
    prog = aprbs.program(std::max(s.duration_s - tare_s, p.hold_s));
  }
  if (tare_s > 0.0) {
    for (auto& [t, deg] : prog) s.ramp.emplace_back(t + tare_s, deg);
  } else {
    s.ramp = prog;
  }
}

void load_x_des(const Node& root, Scenario& s) {
  if (!root.has("x_des")) return;
  const Node x = root.child("x_des");
  const std::string duct = "a position in the duct, 0 <= x <= 24 in";
  if (x.has("steps") && x.has("schedule_in"))
    x.fail(x.get("schedule_in"), x.sub("schedule_in"), "give steps or schedule_in, not both");
  if (x.has("steps")) {
    for (const char* k : {"dwell_s", "start_s"})
      if (x.has(k)) x.fail(x.get(k), x.sub(k), "applies to schedule_in only");
    s.x_des = x.pairs("steps", true, 0.0, 24.0, duct);
  } else if (x.has("schedule_in")) {
    const auto v = x.numbers("schedule_in", "positions, in");
    if (v.empty()) x.fail(x.get("schedule_in"), x.sub("schedule_in"), "expected at least one position");
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!(v[i] >= 0.0 && v[i] <= 24.0))
        x.fail(x.get("schedule_in")[i], x.sub("schedule_in") + "[" + std::to_string(i) + "]", fmt(v[i]) + " is out of range; expected " + duct);
    const double dwell = x.number("dwell_s", 2.0, 0.01, 60.0, "0.01 <= dwell_s <= 60");
    const double t0 = x.number("start_s", 0.0, 0.0, 600.0, "0 <= start_s <= 600");
    s.x_des.emplace_back(0.0, v[0]);
    for (std::size_t i = 1; i < v.size(); ++i) s.x_des.emplace_back(t0 + static_cast<double>(i) * dwell, v[i]);
  } else {
    x.fail_here("expected steps or schedule_in");
  }
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw YamlError(file, e.mark, "", e.msg);
  }
  Node root{&file, doc, ""};
  if (!doc.IsMap()) {
    YAML::Mark m = doc.Mark();
    if (m.is_null()) m = YAML::Mark();  // an empty file: line 1, column 1
    throw YamlError(file, m, "", "expected a map of scenario keys (name, duration_s, ...), got " + Node::describe(doc));
  }
  root.check_keys();

  Scenario s;
  s.file = file;
  s.text = text;
  if (!root.has("name")) root.missing("name", "a string");
  s.name = root.text("name", "");
  for (char c : s.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      root.fail(root.get("name"), "name", "'" + s.name + "' is not a file-name-safe name; expected letters, digits, _ - .");
  if (s.name.empty()) root.fail(root.get("name"), "name", "expected a non-empty name");
  s.description = root.text("description", "");
  s.family = root.text("family", "");
  s.seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0, (1LL << 53) - 1, "0 <= seed < 2^53"));
  if (!root.has("duration_s")) root.missing("duration_s", "the run's duration in s");
  s.duration_s = root.number("duration_s", 1e-3, 600.0, "0 < duration_s <= 600");
  s.sample_rate_hz = root.number("sample_rate_hz", 1000.0, 0.0, 1e9, "1000 or 10000");
  if (s.sample_rate_hz != 1000.0 && s.sample_rate_hz != 10000.0)
    root.fail(root.get("sample_rate_hz"), "sample_rate_hz", fmt(s.sample_rate_hz) + " is out of range; expected 1000 or 10000");
  s.samples_per_set = static_cast<std::size_t>(root.integer("samples_per_set", 1, 1, 1000, "1 <= samples_per_set <= 1000"));
  s.set_boundary_glitch = root.boolean("set_boundary_glitch", false);
  s.glitch_deg = root.number("set_boundary_glitch_deg", 0.5, 0.0, 5.0, "0 <= set_boundary_glitch_deg <= 5");

  // The plant: calibration first, then the keys that override it.
  std::string calib = default_calibration_path();
  double p0 = 23.64, t0 = 520.0;
  if (root.has("operating_point")) {
    const Node op = root.child("operating_point");
    t0 = op.number("t0_R", 520.0, 400.0, 600.0, "400 <= t0_R <= 600");
    if (op.has("p0_psia") && op.has("re_per_ft"))
      op.fail(op.get("re_per_ft"), op.sub("re_per_ft"), "give p0_psia or re_per_ft, not both");
    if (op.has("re_per_ft")) {
      s.re_per_ft = op.number("re_per_ft", 1e6, 1e7, "1e6 <= re_per_ft <= 1e7");
      // Re is proportional to P0 at a fixed T0 (ρ ∝ P0; V and μ depend on T0 and M only).
      p0 = s.re_per_ft / sim::gas::unit_reynolds_isentropic(1.0, t0).re_per_ft;
      if (!(p0 >= 5.0 && p0 <= 30.0))
        op.fail(op.get("re_per_ft"), op.sub("re_per_ft"), "gives P0 " + fmt(p0) + " psia; expected 5 <= P0 <= 30");
    } else {
      p0 = op.number("p0_psia", 23.64, 5.0, 30.0, "5 <= p0_psia <= 30");
    }
  }
  s.plant.op = {p0, t0};
  int cells = 0, fitted_cells = 0;
  if (root.has("plant")) {
    const Node pl = root.child("plant");
    if (pl.has("calibration")) {
      std::filesystem::path c = pl.text("calibration", "");
      if (c.is_relative() && !file.empty()) c = std::filesystem::path(file).parent_path() / c;
      calib = c.string();
      if (!std::filesystem::exists(calib)) pl.fail(pl.get("calibration"), pl.sub("calibration"), "no such file '" + calib + "'");
    }
    s.solver = pl.choice("solver", "", {"fitted", "captured"});
    cells = static_cast<int>(pl.integer("cells", 0, 40, 4000, "40 <= cells <= 4000"));
    fitted_cells = static_cast<int>(pl.integer("fitted_cells", 0, 10, 1000, "10 <= fitted_cells <= 1000"));
    s.plant_model = pl.choice("model", "quasi1d", {"quasi1d", "reduced"});
    const std::string sampling = pl.choice("sampling", "auto", {"auto", "dense", "stop"});
    s.plant.sampling = sampling == "stop"    ? sim::Sampling::stop_at_samples
                       : sampling == "dense" ? sim::Sampling::dense_output
                                             : sim::Sampling::automatic;
    if (pl.has("reduced_model")) {
      if (s.plant_model != "reduced") pl.fail(pl.get("reduced_model"), pl.sub("reduced_model"), "applies to model reduced only");
      std::filesystem::path r = pl.text("reduced_model", "");
      if (r.is_relative() && !file.empty()) r = std::filesystem::path(file).parent_path() / r;
      if (!std::filesystem::exists(r)) pl.fail(pl.get("reduced_model"), pl.sub("reduced_model"), "no such file '" + r.string() + "'");
      s.reduced_model_file = r.string();
    }
  }
  if (s.plant_model == "reduced") {
    if (s.reduced_model_file.empty()) s.reduced_model_file = default_reduced_model_path();
    s.reduced = read_reduced_model(s.reduced_model_file);
  }
  s.calibration = calib;
  s.plant.flow = calibrated_flow_config(calib);
  if (cells) s.plant.flow.grid.cells = cells;
  if (fitted_cells) s.plant.flow.fitted.cells = fitted_cells;
  if (s.solver == "captured") s.plant.flow.solver = sim::SolverKind::captured;
  if (s.solver == "fitted") s.plant.flow.solver = sim::SolverKind::fitted;
  if (s.solver.empty()) s.solver = s.plant.flow.solver == sim::SolverKind::captured ? "captured" : "fitted";
  s.plant.actuator.sample_period_s = 1.0 / s.sample_rate_hz;
  s.plant.transducers.sample_rate_hz = s.sample_rate_hz;
  // The unsteadiness is part of the plant's calibration; the scenario's noise keys override it.
  s.plant.forcing = calibrated_forcing(calib);
  apply_transducer_calibration(calib, s.plant.transducers);
  s.plant.forcing.seed = s.seed;
  if (root.has("noise")) {
    const Node nz = root.child("noise");
    auto& f = s.plant.forcing;
    for (std::size_t i = 0; i < std::size(kForcingRanges); ++i) {
      const ForcingRange& r = kForcingRanges[i];
      double& v = forcing_field(f, i);
      v = nz.number(r.key, v, r.lo, r.hi, r.expected);
    }
    if (!nz.boolean("transducers", true)) {
      auto& t = s.plant.transducers;
      t.upstream_sigma_q = 0.0;
      t.downstream_sigma_q1 = 0.0;
      t.white_noise_psi = 0.0;
      t.gain_error_max = 0.0;
      t.t0_noise_R = 0.0;
      t.phi_noise_deg = 0.0;
      t.jitter_sigma_in = 0.0;
      // Noise-free channels repeat their codes exactly once the flow is steady: the stuck-station screen would
      // exclude every one of them within 50 samples, so it is off for them.
      s.measure.screen.stuck_samples = 0;
    }
  }
  const double phi_max = s.plant.actuator.phi_max_deg;
  const std::string angle = "an angle in the actuator's range 0 to " + fmt(phi_max) + " deg";

  double tare_s = 0.0, tare_deg = 0.0;
  if (root.has("run_sequence")) {
    const Node rs = root.child("run_sequence");
    tare_s = rs.number("tare_s", 0.0, 0.0, 10.0, "0 <= tare_s <= 10");
    tare_deg = rs.number("tare_deg", 0.0, 0.0, phi_max, angle);
    if (tare_s >= s.duration_s) rs.fail(rs.get("tare_s"), rs.sub("tare_s"), "is not shorter than duration_s (" + fmt(s.duration_s) + " s)");
  }
  load_ramp(root, s, tare_s, tare_deg, phi_max);
  load_x_des(root, s);

  s.integral.start_s = tare_s;
  if (root.has("controller")) {
    const Node c = root.child("controller");
    const std::string mode = c.choice("mode", "open_loop", {"open_loop", "integral", "stack"});
    s.controller = mode == "integral" ? ControllerMode::integral
                   : mode == "stack"  ? ControllerMode::stack
                                      : ControllerMode::open_loop;
    if (s.controller == ControllerMode::open_loop)
      for (const char* k : {"ki_deg_per_in_s", "phi_min_deg", "phi_max_deg", "start_s"})
        if (c.has(k)) c.fail(c.get(k), c.sub(k), "applies to mode integral or stack only");
    if (s.controller != ControllerMode::stack)
      for (const char* k : {"file", "stack"})
        if (c.has(k)) c.fail(c.get(k), c.sub(k), "applies to mode stack only");
    if (s.controller == ControllerMode::integral || s.controller == ControllerMode::open_loop) {
    } else if (c.has("file") == c.has("stack")) {
      c.fail(c.n, c.path, "mode stack needs exactly one of file (a CONTROLLER.yaml) or stack (the same keys inline)");
    } else if (c.has("file")) {
      const YAML::Node f = c.get("file");
      if (!f.IsScalar()) c.fail(f, c.sub("file"), "expected a path");
      std::filesystem::path path = f.Scalar();
      if (path.is_relative() && !file.empty()) path = std::filesystem::path(file).parent_path() / path;
      if (!std::filesystem::exists(path)) c.fail(f, c.sub("file"), "'" + path.string() + "' does not exist; expected a CONTROLLER.yaml");
      s.stack = read_controller_file(path.string());
    } else {
      const YAML::Node st = c.get("stack");
      if (!st.IsMap()) c.fail(st, c.sub("stack"), "expected a map");
      s.stack = parse_stack_config(YamlNode(file, st, c.sub("stack")));
    }
    if (s.controller != ControllerMode::stack)
      for (const char* k : {"ki", "open_s", "model_error"})
        if (c.has(k)) c.fail(c.get(k), c.sub(k), "applies to mode stack only");
    if (s.controller == ControllerMode::stack) {
      s.stack.ki = c.number("ki", s.stack.ki, 0.0, 1.0, "0 <= ki <= 1 (per sample)");
      if (c.has("model_error")) {
        const Node e = c.child("model_error");
        control::ModelError& me = s.stack.feedback.error;
        me.gain_scale = e.number("gain_scale", me.gain_scale, 0.1, 10.0, "0.1 <= gain_scale <= 10");
        me.tau_scale = e.number("tau_scale", me.tau_scale, 0.1, 10.0, "0.1 <= tau_scale <= 10");
        me.delay_offset_samples = static_cast<int>(e.integer("delay_offset_samples", me.delay_offset_samples, -50, 50, "-50..50 samples"));
      }
    }
    for (const char* k : {"ki_deg_per_in_s", "phi_min_deg", "phi_max_deg"})
      if (s.controller == ControllerMode::stack && c.has(k))
        c.fail(c.get(k), c.sub(k), "applies to mode integral only (the stack's gains and limits are in its file)");
    s.integral.ki_deg_per_in_s = c.number("ki_deg_per_in_s", 1.5, 0.0, 100.0, "0 <= ki_deg_per_in_s <= 100");
    s.integral.phi_min_deg = c.number("phi_min_deg", 9.0, 0.0, phi_max, angle);
    s.integral.phi_max_deg = c.number("phi_max_deg", 21.0, 0.0, phi_max, angle);
    if (!(s.integral.phi_min_deg < s.integral.phi_max_deg))
      c.fail(c.has("phi_max_deg") ? c.get("phi_max_deg") : c.n, c.sub("phi_max_deg"), "must exceed phi_min_deg (" + fmt(s.integral.phi_min_deg) + ")");
    s.integral.start_s = c.number("start_s", tare_s, 0.0, s.duration_s, "0 <= start_s <= duration_s");
    s.open_s = c.number("open_s", s.open_s, s.integral.start_s, s.duration_s, "start_s <= open_s <= duration_s");
    s.safe_angle_deg = c.number("safe_angle_deg", 0.0, 0.0, phi_max, angle);
  }
  if (root.has("measurement")) {
    const Node m = root.child("measurement");
    s.measurement = m.choice("method", "rise_50", scenario_measurement_methods());
    s.measure.edges.no_crossing_in = m.number("no_crossing_in", 0.0, -10.0, 40.0, "-10 <= no_crossing_in <= 40 in");
    s.measure.edges.at_first_station_in = m.number("at_first_station_in", 24.0, -10.0, 40.0, "-10 <= at_first_station_in <= 40 in");
    s.measure.edges.min_rise_ratio = m.number("min_rise_ratio", 0.0, 0.0, 10.0, "0 (off) or a ratio up to 10");
  }
  s.tare_end_s = tare_s;
  s.measure.sample_rate_hz = s.sample_rate_hz;
  if (s.controller == ControllerMode::stack) {
    s.stack.measure = s.measure;  // a CONTROLLER.yaml names the method, the scenario configures it
    if (s.x_des.empty()) root.fail(root.get("controller"), "x_des", "missing; the control stack needs an x_des schedule");
  }
  if (s.controller == ControllerMode::integral) {
    if (s.measurement == "none")
      root.fail(root.get("measurement"), "measurement.method", "'none' cannot close the loop; the integral controller needs an estimate");
    if (s.x_des.empty()) root.fail(root.get("controller"), "x_des", "missing; the integral controller needs an x_des schedule");
  }

  if (root.has("disturbances")) {
    const Node d = root.child("disturbances");
    if (d.has("hole")) {
      const Node h = d.child("hole");
      if (!h.has("open_s")) h.missing("open_s", "the time the hole opens, s");
      s.plant.hole.open_time_s = h.number("open_s", 0.0, s.duration_s, "0 <= open_s < duration_s");
      s.plant.hole.open_duration_s = h.number("opening_s", 0.05, 1e-3, 5.0, "0.001 <= opening_s <= 5");
      s.plant.flow.bleed.diameter_in = h.number("diameter_in", 0.2, 1e-3, 1.0, "0 < diameter_in <= 1");
    }
    if (d.has("p0_profile")) s.plant.p0_profile.points = d.pairs("p0_profile", false, 5.0, 30.0, "5 <= psia <= 30");
  }
  if (root.has("loop")) {
    const Node l = root.child("loop");
    s.clock = l.choice("clock", "virtual", {"virtual", "realtime"}) == "realtime" ? ClockMode::realtime : ClockMode::virtual_clock;
    const std::string pol = l.choice("overrun_policy", "warn", {"warn", "skip", "safe"});
    s.overrun_policy = pol == "skip" ? hal::OverrunPolicy::skip : pol == "safe" ? hal::OverrunPolicy::safe : hal::OverrunPolicy::warn;
    s.overrun_limit = static_cast<unsigned>(l.integer("overrun_limit", 10, 1, 1000000, "1 <= overrun_limit <= 1000000"));
    s.watchdog_s = l.number("watchdog_s", 0.0, 0.0, 60.0, "0 (off) or 0.001 <= watchdog_s <= 60");
    if (s.watchdog_s != 0.0 && s.watchdog_s < 1e-3) l.fail(l.get("watchdog_s"), l.sub("watchdog_s"), fmt(s.watchdog_s) + " is out of range; expected 0 (off) or 0.001 <= watchdog_s <= 60");
  }
  if (root.has("realtime")) {
    const Node r = root.child("realtime");
    s.fifo_priority = static_cast<int>(r.integer("fifo_priority", 0, 0, 99, "0 (off) or 1 <= fifo_priority <= 99"));
    s.lock_memory = r.boolean("lock_memory", false);
  }
  s.log_path = "runs/" + s.name + ".h5";
  if (root.has("output")) {
    const Node o = root.child("output");
    s.log_path = o.text("log", s.log_path);
    s.log_truth = o.boolean("truth", true);
  }
  // What the sim library validates itself (InputError without a position) is checked here, located.
  try {
    sim::validate(s.plant.flow);
  } catch (const InputError& e) {
    throw YamlError(file, root.n.Mark(), "plant", e.what());
  }
  return s;
}

Scenario load_scenario(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("scenario", "cannot open '" + file + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), file);
}

}  // namespace stc::scenario
