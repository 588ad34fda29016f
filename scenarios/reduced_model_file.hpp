#pragma once
// data/reduced_plant.yaml (validation/reduced/make_reduced_model.py writes it): the reduced-order plant's
// static maps, wall-pressure profile and noise statistics, and through `dynamics_file` the identified
// Hammerstein/ARX dynamics (a MODEL.yaml of `stc identify`). Errors are located (file:line:column, key path).
#include <memory>
#include <string>

#include "scenarios/schema.hpp"
#include "sim/plant/reduced_plant.hpp"

namespace stc::scenario {

/// STC_DATA_DIR/reduced_plant.yaml
std::string default_reduced_model_path();
/// The file's keys (`stc schema reduced-model`).
const Schema& reduced_model_schema();
std::shared_ptr<const sim::ReducedModel> read_reduced_model(const std::string& path);

}  // namespace stc::scenario
