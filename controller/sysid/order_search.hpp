#pragma once
// The order searches of §5.3–5.4: every ARX(n_a, n_b) with n_a, n_b ∈ 1…5 (Table 5.3's 25 models) or every
// NARX structure of a list (Table 5.4's 54), each fitted on the estimation records and scored on the
// validation records, one-step and in simulation (Tables 5.3–5.4 are simulation e_RMS with measured seeds).
// The models are fitted in parallel (OpenMP, one model per thread, each fit serial): the table is the same
// whatever the thread count. A model whose fit fails (rank-deficient) is reported, not thrown.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "controller/sysid/metrics.hpp"

namespace stc::control {

struct SearchRow {
  std::size_t number = 0;  ///< 1-based position in the search (Table 5.4's model number)
  ArxOrders orders{};      ///< ARX searches
  std::vector<Term> terms;
  std::vector<double> coefficients;
  bool ok = false;
  std::string error;  ///< why the fit failed (ok false)
  PredictionMetrics one_step, simulation;
  bool simulation_diverged = false;  ///< the free run left the finite numbers (its metrics are not finite)
  double dominant_pole = 0.0;  ///< linear models; 0 otherwise
};

std::vector<SearchRow> arx_order_search(std::span<const IoRecord> estimation, std::span<const IoRecord> validation,
                                        int max_na = 5, int max_nb = 5, int nk = 1);
std::vector<SearchRow> narx_structure_search(const std::vector<std::vector<Term>>& structures,
                                             std::span<const IoRecord> estimation,
                                             std::span<const IoRecord> validation);

}  // namespace stc::control
