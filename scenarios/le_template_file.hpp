#pragma once
// LE_TEMPLATE.yaml: the template method's identified wall-pressure template (controller/measure/le_template.hpp),
// written by `stc measure --identify-template` and read wherever a scenario or `stc measure` names one. Errors are
// located (file:line:column, key path); the template's own checks report at the file's root.
#include <memory>
#include <string>

#include "controller/measure/le_template.hpp"
#include "scenarios/schema.hpp"

namespace stc::scenario {

/// The file's keys (`stc schema le-template`).
const Schema& le_template_schema();
std::shared_ptr<const control::LeTemplate> read_le_template(const std::string& path);
/// Writes `t` (atomically: whole or not at all); `provenance` goes into the header comment.
void write_le_template(const std::string& path, const control::LeTemplate& t, const std::string& provenance);

}  // namespace stc::scenario
