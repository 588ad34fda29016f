// stc — the shock-train rig's command-line tool (run_stc: `stc` and the MPI build's `stc-mpi` share it).
// Thin: it parses arguments and calls the libraries.
// Exit codes: 0 success, 1 a failure while running, 2 a usage or input error (one line on stderr).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>

#include "app/arg_checks.hpp"
#include "app/commands.hpp"
#include "app/one_line.hpp"
#include "scenarios/yaml_input.hpp"
#include "core/error.hpp"
#include "stc_version.hpp"

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

/// The command line spells a parameter `p0_psia` as `--p0-psia`.
std::string option_name(std::string param) {
  std::replace(param.begin(), param.end(), '_', '-');
  return "--" + param;
}

/// The names of the subcommands that were given, e.g. "stc gas fanno".
std::string command_path(const CLI::App& app) {
  std::string path = app.get_name();
  for (const CLI::App* sub = &app;;) {
    auto subs = sub->get_subcommands();
    if (subs.empty()) break;
    sub = subs.front();
    path += " " + sub->get_name();
  }
  return path;
}

}  // namespace

namespace stc::app {

int run_stc(int argc, char** argv) {
  CLI::App app{"stc: plant simulator and control stack for the Mach 1.8 shock-train rig", "stc"};
  app.set_version_flag("--version", std::string("stc ") + stc::kVersion + " (git " + stc::kGitRevision + ")");
  app.require_subcommand(1);
  app.fallthrough(false);
  stc::app::add_gas_commands(app);
  stc::app::add_plant_commands(app);
  stc::app::add_measure_commands(app);
  stc::app::add_identify_commands(app);
  stc::app::add_design_commands(app);
  stc::app::add_run_commands(app);
  stc::app::add_sweep_commands(app);
  stc::app::add_regress_commands(app);
  stc::app::add_calibrate_commands(app);
  stc::app::add_schema_commands(app);
  stc::app::guard_numeric_options(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForVersion&) {
    std::cout << app.version() << "\n";
    return 0;
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << command_path(app) << ": " << stc::app::one_line(e.what()) << " (see --help)\n";
    return kExitUsage;
  } catch (const stc::app::ExitWith& e) {  // a run that stopped (signal, fault): its message is printed
    return e.code;
  } catch (const stc::scenario::YamlError& e) {  // "file:line:column: key.path: what" names its own place
    std::cerr << command_path(app) << ": " << stc::app::one_line(e.message()) << "\n";
    return kExitUsage;
  } catch (const stc::InputError& e) {
    std::cerr << command_path(app) << ": " << option_name(e.param()) << ": " << stc::app::one_line(e.message()) << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << command_path(app) << ": error: " << stc::app::one_line(e.what()) << "\n";
    return kExitFailure;
  } catch (...) {  // a library's own exception type (not a std::exception) that no layer translated: a bug, not a crash
    std::cerr << command_path(app) << ": error: an unexpected failure inside a library (please report it)\n";
    return kExitFailure;
  }
  return 0;
}

}  // namespace stc::app
