// The ARX order and NARX structure searches of controller/sysid/order_search.hpp: one row per model, fitted and scored
// one-step and in free run in an OpenMP loop of one row per iteration; a fit that throws is recorded in its row, and a
// free run that diverges is flagged.
#include "controller/sysid/order_search.hpp"

#include <cmath>
#include <exception>

#include "core/error.hpp"

namespace stc::control {
namespace {

void score(SearchRow& row, std::span<const IoRecord> est, std::span<const IoRecord> val) {
  try {
    const NarxFit f = fit_narx(row.terms, est);
    row.coefficients = f.model.coefficients();
    row.one_step = evaluate(f.model, val, 1);
    row.simulation = evaluate(f.model, val, 0);
    // A free run that diverges (an unstable NARX) has no finite error: report it as a failure to simulate.
    if (!std::isfinite(row.simulation.e_rms)) row.simulation_diverged = true;
    row.dominant_pole = f.model.linear() ? f.model.dominant_pole_magnitude() : 0.0;
    row.ok = true;
  } catch (const std::exception& e) {
    row.ok = false;
    row.error = e.what();
  }
}

std::vector<SearchRow> run(std::vector<SearchRow> rows, std::span<const IoRecord> est, std::span<const IoRecord> val) {
  if (est.empty() || val.empty()) throw InputError("data", "no records; expected estimation and validation data");
  const auto n = static_cast<long>(rows.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long i = 0; i < n; ++i) score(rows[static_cast<std::size_t>(i)], est, val);
  return rows;
}

}  // namespace

std::vector<SearchRow> arx_order_search(std::span<const IoRecord> est, std::span<const IoRecord> val, int max_na,
                                        int max_nb, int nk) {
  require_param(max_na >= 1 && max_na <= 20, "max_na", max_na, "1 <= max_na <= 20");
  require_param(max_nb >= 1 && max_nb <= 20, "max_nb", max_nb, "1 <= max_nb <= 20");
  std::vector<SearchRow> rows;
  for (int na = 1; na <= max_na; ++na)
    for (int nb = 1; nb <= max_nb; ++nb) {
      SearchRow r;
      r.number = rows.size() + 1;
      r.orders = {na, nb, nk};
      r.terms = arx_terms(r.orders);
      rows.push_back(std::move(r));
    }
  return run(std::move(rows), est, val);
}

std::vector<SearchRow> narx_structure_search(const std::vector<std::vector<Term>>& structures,
                                             std::span<const IoRecord> est, std::span<const IoRecord> val) {
  std::vector<SearchRow> rows;
  for (const auto& s : structures) {
    SearchRow r;
    r.number = rows.size() + 1;
    r.terms = s;
    rows.push_back(std::move(r));
  }
  return run(std::move(rows), est, val);
}

}  // namespace stc::control
