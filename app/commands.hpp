#pragma once
// Each subcommand family registers itself on the top-level CLI11 app. Callbacks print their results and
// throw stc::InputError for bad input (exit 2) or anything else for a failure while running (exit 1).
namespace CLI {
class App;
}

#include <string>

namespace stc::app {

/// The whole `stc` command line; returns the exit code (0, 1 a failure while running, 2 bad input).
int run_stc(int argc, char** argv);

/// Thrown by a subcommand to end `stc` with this exit code after its message (main catches it).
struct ExitWith {
  int code;
};

/// `stc schema FORMAT`'s page (`stc run --schema` prints the scenario's).
std::string schema_page(const std::string& format);

void add_gas_commands(CLI::App& app);
void add_plant_commands(CLI::App& app);
void add_measure_commands(CLI::App& app);
void add_identify_commands(CLI::App& app);
/// `stc identify template` under `identify` (app/cmd_identify_template.cpp).
void add_identify_template(CLI::App& identify);
void add_design_commands(CLI::App& app);
void add_run_commands(CLI::App& app);  ///< run, replay, export, summary, view
void add_sweep_commands(CLI::App& app);    ///< sweep (merge, diff, show)
void add_regress_commands(CLI::App& app);  ///< regress
void add_calibrate_commands(CLI::App& app);  ///< calibrate (validation/calibrate/calibrate.py)
void add_schema_commands(CLI::App& app);     ///< schema: the file formats' reference pages

}  // namespace stc::app
