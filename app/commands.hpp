#pragma once
// Each subcommand family registers itself on the top-level CLI11 app. Callbacks print their results and
// throw stc::InputError for bad input (exit 2) or anything else for a failure while running (exit 1).
namespace CLI {
class App;
}

namespace stc::app {

void add_gas_commands(CLI::App& app);
void add_plant_commands(CLI::App& app);
void add_measure_commands(CLI::App& app);
void add_identify_commands(CLI::App& app);
void add_design_commands(CLI::App& app);
void add_run_commands(CLI::App& app);  ///< run, replay, export, summary

}  // namespace stc::app
