// stc-rig — the rig's 1 kHz loop: the same scenario, controller and run log as `stc run`, on the backend
// STC_DAQ chose at compile time: `sim` (the plant paced by CLOCK_MONOTONIC, a rehearsal of the loop) or
// `comedi` (the board through comedilib, paced by its scan clock). Optional SCHED_FIFO / mlockall from the
// scenario's realtime keys. Exit codes as stc: 0 done, 1 a failure or a safe stop, 2 bad input, 3 a safe
// state the device did not confirm, 128 + signal.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <csignal>
#include <iostream>

#include "app/arg_checks.hpp"
#include "app/one_line.hpp"
#include "app/report.hpp"
#include "app/live/live_run.hpp"
#include "runner/run_scenario.hpp"
#include "core/error.hpp"
#include "hal/h5_failure.hpp"
#include "hal/clock.hpp"
#include "hal/realtime.hpp"
#include "scenarios/rig_file.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/yaml_input.hpp"
#include "stc_version.hpp"
#if defined(STC_DAQ_COMEDI)
#include "hal/comedi_daq.hpp"
#else
#include "hal/sim_daq.hpp"
#endif

namespace {
#if defined(STC_DAQ_COMEDI)
constexpr const char* kBackend = "comedi";
#else
constexpr const char* kBackend = "sim";
#endif

/// The run's outcome: the stop, the final command and the loop's timing (stdout, and the live view's end event).
stc::app::Report rig_report(const stc::runner::RunResult& res) {
  stc::app::Report r;
  r.add("backend", std::string(kBackend));
  r.add("log", res.log_path);
  r.add("samples", static_cast<long long>(res.summary.samples));
  r.add("stop_reason", std::string(stc::hal::to_string(res.summary.reason)));
  if (!res.summary.message.empty()) r.add("stop_message", res.summary.message);
  r.add("exit_code", static_cast<long long>(res.summary.exit_code()));
  r.add("final_command_deg", res.summary.final_command.phi_cmd_deg);
  r.add("overruns", static_cast<long long>(res.summary.stats.overruns));
  if (res.summary.stats.sets) {
    r.add("wake_latency_max_us", res.summary.stats.wake_latency_s.max * 1e6);
    r.add("exec_max_us", res.summary.stats.exec_s.max * 1e6);
    r.add("exec_cpu_max_us", res.summary.stats.exec_cpu_s.max * 1e6);
    r.add("exec_cpu_mean_us", res.summary.stats.exec_cpu_s.mean() * 1e6);
  }
  return r;
}
}  // namespace

/// The command line; main() only adds the exit that a failed HDF5 write needs (hal/h5_failure.hpp).
static int run_rig(int argc, char** argv) {
  CLI::App app{std::string("stc-rig: the fixed-rate control loop on the ") + kBackend + " backend", "stc-rig"};
  app.set_version_flag("--version", std::string("stc-rig ") + stc::kVersion + " (git " + stc::kGitRevision +
                                        ", backend " + kBackend + ")");
  std::string scenario_file, rig_file, out;
  bool no_rt = false, json = false;
  double watchdog_s = 0.2;
  app.add_option("scenario", scenario_file, "the scenario (its controller, schedule, loop and realtime keys)")->required();
  app.add_option("--rig", rig_file, "the rig file: comedi device, channel map, calibration (comedi backend)");
  app.add_option("-o,--output", out, "the run log (default: the scenario's output.log)");
  app.add_option("--watchdog-s", watchdog_s, "retract the ramp when a set takes longer (wall time; the scenario's "
                                             "loop.watchdog_s wins when set)")
      ->check(stc::app::number_in(1e-3, 60.0, "0.001 <= watchdog_s <= 60"))->capture_default_str();
  app.add_flag("--no-rt", no_rt, "ignore the scenario's realtime keys (no SCHED_FIFO, no mlockall)");
  app.add_flag("--json", json, "print one JSON object");
  std::string live;
  double live_hold_s = 1.0;
  auto* live_opt = app.add_option("--live", live, "serve the live view (docs/cli/live.md) on ADDR:PORT while the loop "
                                                  "runs (default 127.0.0.1:8765; port 0: any free one)")
                       ->expected(0, 1);
  app.add_option("--live-hold-s", live_hold_s, "with --live: keep serving this long after the run ends")
      ->check(stc::app::number_in(0.0, 86400.0, "0 <= live_hold_s <= 86400"))->capture_default_str();
  stc::app::guard_numeric_options(app);
  try {
    app.parse(argc, argv);
    stc::scenario::Scenario s = stc::scenario::load_scenario(scenario_file);
    if (s.watchdog_s == 0.0) s.watchdog_s = watchdog_s;
    stc::runner::RunOptions o;
    o.log_path = out;
    o.progress = false;
    if (!no_rt) {
      const auto rt = stc::hal::apply_realtime({s.fifo_priority, s.lock_memory});
      if (!rt.ok) {
        std::cerr << "stc-rig: " << rt.message << "\n";
        return 1;
      }
      if (!rt.message.empty()) std::cerr << "stc-rig: " << rt.message << "\n";
    }
    stc::hal::MonotonicClock clock;
#if defined(STC_DAQ_COMEDI)
    if (rig_file.empty()) throw stc::InputError("rig", "missing; the comedi backend needs a rig file (--rig RIG.yaml)");
    stc::hal::ComediConfig cc = stc::scenario::load_rig_file(rig_file);
    if (cc.sample_rate_hz != s.sample_rate_hz)
      throw stc::InputError("rig", "the rig file's sample_rate_hz differs from the scenario's");
    stc::hal::ComediDaq daq(cc, s.samples_per_set);
#else
    stc::hal::SimDaqConfig sim = stc::runner::sim_daq_config(s);
    sim.run_ahead = true;  // stc-rig is always paced by the clock: the plant computes ahead on its own thread
    stc::hal::SimDaq daq(sim);
#endif
    const std::string address = live.empty() ? std::string("127.0.0.1:8765") : live;
    const auto res = stc::app::run_with_live(
        s, o, live_opt->count() ? &address : nullptr, live_hold_s,
        [&](const stc::runner::RunOptions& ro) { return stc::runner::run_with(s, daq, clock, ro); }, rig_report);
    rig_report(res).print(std::cout, json);
    if (res.summary.exit_code() != 0) std::cerr << "stc-rig: " << stc::runner::stop_line(res) << "\n";
    return res.summary.exit_code();
  } catch (const CLI::CallForVersion&) {
    std::cout << app.version() << "\n";
    return 0;
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "stc-rig: " << stc::app::one_line(e.what()) << " (see --help)\n";
    return 2;
  } catch (const stc::scenario::YamlError& e) {
    std::cerr << "stc-rig: " << stc::app::one_line(e.message()) << "\n";
    return 2;
  } catch (const stc::InputError& e) {
    std::cerr << "stc-rig: " << stc::app::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "stc-rig: error: " << stc::app::one_line(e.what()) << "\n";
    return 1;
  }
}

int main(int argc, char** argv) { return stc::hal::exit_code_after_hdf5(run_rig(argc, argv)); }
