#pragma once
// The flow solver FlowConfig::solver names (fitted by default, captured as the reference).
#include <memory>

#include "sim/flow/flow_solver.hpp"

namespace stc::sim {

std::unique_ptr<FlowSolver> make_flow_solver(const FlowConfig& config);

}  // namespace stc::sim
