// `stc calibrate --targets FILE` fits the plant's calibration parameters to the dissertation's statistics;
// `stc calibrate --logs RUN.h5 ...` fits them to a rig's own run logs. The statistics are computed in Python
// beside the validation report's (validation/report/targets.py for the targets; validation/calibrate/
// calibrate_logs.py for the logs), so the fits live there; this command checks the arguments and the files,
// then hands the process to the script with this binary as its `stc`.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "core/error.hpp"

namespace stc::app {
namespace {

struct CalibrateArgs {
  std::string targets, params, base, output, work, report;
  std::vector<std::string> logs, holdout;
  int seeds = 1;
  int max_evals = 40;
  bool json = false;
};

std::string self_path() {
  std::vector<char> buf(PATH_MAX + 1, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), PATH_MAX);
  if (n <= 0) throw std::runtime_error(std::string("cannot find this executable: ") + std::strerror(errno));
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

void require_file(const std::string& path, const std::string& param) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(param, "'" + path + "' is not a readable file");
}

[[noreturn]] void hand_over(const CalibrateArgs& a, bool max_evals_given) {
  const bool from_logs = !a.logs.empty();
  const std::string script = std::string(STC_SOURCE_DIR "/validation/calibrate/") +
                             (from_logs ? "calibrate_logs.py" : "calibrate.py");
  require_file(script, from_logs ? "logs" : "targets");  // a build tree without its sources cannot calibrate
  std::vector<std::string> args = {"/usr/bin/python3", script, "-o", a.output, "--stc", self_path()};
  if (from_logs) {
    args.emplace_back("--logs");
    args.insert(args.end(), a.logs.begin(), a.logs.end());
    if (!a.holdout.empty()) {
      args.emplace_back("--holdout");
      args.insert(args.end(), a.holdout.begin(), a.holdout.end());
    }
    if (!a.report.empty()) args.insert(args.end(), {"--report", a.report});
    if (max_evals_given) args.insert(args.end(), {"--max-evals", std::to_string(a.max_evals)});
  } else {
    args.insert(args.end(), {"--targets", a.targets, "--seeds", std::to_string(a.seeds), "--max-evals",
                             std::to_string(a.max_evals)});
  }
  if (!a.params.empty()) args.insert(args.end(), {"--params", a.params});
  if (!a.base.empty()) args.insert(args.end(), {"--base", a.base});
  if (!a.work.empty()) args.insert(args.end(), {"--work", a.work});
  if (a.json) args.emplace_back("--json");
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  throw std::runtime_error(std::string("cannot run /usr/bin/python3: ") + std::strerror(errno));
}

}  // namespace

void add_calibrate_commands(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  auto* cmd = app.add_subcommand("calibrate", "fit the plant's calibration to the dissertation's statistics in a "
                                              "target file (--targets) or to a rig's run logs (--logs)");
  auto* targets = cmd->add_option("--targets", a->targets, "target file (validation/targets/fidelity.yaml)");
  auto* logs = cmd->add_option("--logs", a->logs, "run logs of the rig (stc-rig, stc run) to calibrate from")
                   ->excludes(targets);
  cmd->add_option("--holdout", a->holdout, "with --logs: logs scored at the fit, not fitted")->needs(logs);
  cmd->add_option("--report", a->report, "with --logs: write DIR/REPORT.md (residual table, figures)")->needs(logs);
  cmd->add_option("--params", a->params,
                  "calibration keys to fit, KEY[:LO:HI],... (default: --targets unsteadiness.throat_sigma, "
                  "unsteadiness.throat_tau_s; --logs every key the logs inform, docs/cli/calibrate.md)");
  cmd->add_option("--base", a->base, "the calibration to start from (default: the build's data/plant_calibration.yaml)");
  cmd->add_option("-o,--output", a->output, "the calibration file to write")->required();
  cmd->add_option("--seeds", a->seeds, "with --targets: seeds per scenario (the shipped one, then seed + 1000 k)")
      ->check(CLI::Range(1, 20))->capture_default_str()->excludes(logs);
  auto* max_evals = cmd->add_option("--max-evals", a->max_evals,
                                    "most evaluations of the target set (--logs: per stage, default 150)")
                        ->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->add_option("--work", a->work, "work folder: run logs and the evaluation cache (a rerun resumes)");
  cmd->add_flag("--json", a->json, "a JSON summary on stdout");
  cmd->callback([a, max_evals] {
    if (a->logs.empty() && a->targets.empty()) throw InputError("targets", "give --targets FILE or --logs RUN.h5 ...");
    if (a->logs.empty()) require_file(a->targets, "targets");
    for (const auto& f : a->logs) require_file(f, "logs");
    for (const auto& f : a->holdout) require_file(f, "holdout");
    if (!a->base.empty()) require_file(a->base, "base");
    hand_over(*a, max_evals->count() > 0);
  });
}

}  // namespace stc::app
