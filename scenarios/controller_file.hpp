#pragma once
// CONTROLLER.yaml: the control stack's configuration (controller/stack/control_stack.hpp) as `stc design`
// writes it and a scenario loads it (a file, or the same keys inline under `controller:`). The gains are
// recomputed from the models on load (they are written beside them for the record only), so a file cannot
// carry gains inconsistent with its models. Errors are located: file:line:column, key path, what was expected.
#include <string>

#include "controller/stack/control_stack.hpp"
#include "scenarios/schema.hpp"
#include "scenarios/yaml_input.hpp"

namespace stc::scenario {

/// CONTROLLER.yaml's keys, each declared once; the defaults shown are StackConfig's (`stc schema controller`).
const Schema& controller_schema();

/// The stack configuration under `node` (the keys of CONTROLLER.yaml's `controller:` map).
control::StackConfig parse_stack_config(const YamlNode& node);
control::StackConfig read_controller_file(const std::string& path);

/// What `stc design` records beside the configuration.
struct DesignRecord {
  std::string model_path, model_hash;
  double controllability_cond = 0, observability_cond_shock = 0, observability_cond_ramp = 0;
};
void write_controller_file(const std::string& path, const control::StackConfig& c, const control::ControlStack& s,
                           const DesignRecord& record);

}  // namespace stc::scenario
