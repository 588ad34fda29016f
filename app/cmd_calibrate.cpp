// `stc calibrate --targets FILE`: fits the plant's calibration parameters to the dissertation's statistics.
// The statistics are the validation report's (validation/report/targets.py evaluates a target file with the
// same code that writes REPORT.md), so the fit lives beside them in validation/calibrate/calibrate.py; this
// command checks the arguments, then hands the process to that script with this binary as its `stc`.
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
  std::string targets, params, base, output, work;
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

[[noreturn]] void hand_over(const CalibrateArgs& a) {
  const std::string script = STC_SOURCE_DIR "/validation/calibrate/calibrate.py";
  require_file(script, "targets");  // a build tree without its sources cannot calibrate
  std::vector<std::string> args = {"/usr/bin/python3", script, "--targets", a.targets, "-o", a.output,
                                   "--stc", self_path(), "--seeds", std::to_string(a.seeds),
                                   "--max-evals", std::to_string(a.max_evals)};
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
  auto* cmd = app.add_subcommand("calibrate", "fit the plant's calibration (unsteadiness, dispersion, ...) to the "
                                              "dissertation's statistics in a target file");
  cmd->add_option("--targets", a->targets, "target file (validation/targets/fidelity.yaml)")->required();
  cmd->add_option("--params", a->params,
                  "calibration keys to fit, KEY[:LO:HI],... (default: unsteadiness.throat_sigma, "
                  "unsteadiness.throat_tau_s)");
  cmd->add_option("--base", a->base, "the calibration to start from (default: the build's data/plant_calibration.yaml)");
  cmd->add_option("-o,--output", a->output, "the calibration file to write")->required();
  cmd->add_option("--seeds", a->seeds, "seeds per scenario (the shipped one, then seed + 1000 k)")
      ->check(CLI::Range(1, 20))->capture_default_str();
  cmd->add_option("--max-evals", a->max_evals, "most evaluations of the target set")
      ->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->add_option("--work", a->work, "work folder: run logs and the evaluation cache (a rerun resumes)");
  cmd->add_flag("--json", a->json, "a JSON summary on stdout");
  cmd->callback([a] {
    require_file(a->targets, "targets");
    if (!a->base.empty()) require_file(a->base, "base");
    hand_over(*a);
  });
}

}  // namespace stc::app
