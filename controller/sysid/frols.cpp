// FROLS structure selection (controller/sysid/frols.hpp): the candidates orthogonalised by modified Gram–Schmidt as
// terms are chosen (one with no new direction is skipped), the criterion from a QR refit of each prefix of the ordered
// terms, and the chosen terms refitted by fit_narx.
#include "controller/sysid/frols.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace stc::control {

FrolsResult frols(const std::vector<Term>& candidates, std::span<const IoRecord> data, const FrolsOptions& options) {
  if (candidates.empty()) throw InputError("terms", "no candidate terms; expected at least one");
  Eigen::MatrixXd p;
  Eigen::VectorXd y;
  stacked_regressors(candidates, data, 0, p, y);
  const Eigen::Index n = p.rows(), m = p.cols();
  if (n <= m)
    throw InputError("data", "too short: " + std::to_string(n) + " usable samples for " + std::to_string(m) +
                                 " candidate terms; expected more samples than candidates");
  const double yy = y.squaredNorm();
  if (!(yy > 0.0)) throw InputError("data", "the output is identically zero; expected a varying output");
  const std::size_t max_terms = options.max_terms == 0 ? static_cast<std::size_t>(m)
                                                       : std::min<std::size_t>(options.max_terms, static_cast<std::size_t>(m));
  Eigen::MatrixXd w = p;  // the remaining candidates, orthogonalised against the chosen ones
  const Eigen::VectorXd norm0 = p.colwise().squaredNorm().transpose();
  std::vector<bool> used(static_cast<std::size_t>(m), false);
  std::vector<Eigen::Index> order;
  std::vector<double> errs;
  double err_sum = 0.0;
  for (std::size_t s = 0; s < max_terms; ++s) {
    Eigen::Index best = -1;
    double best_err = -1.0;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (used[static_cast<std::size_t>(j)]) continue;
      const double ww = w.col(j).squaredNorm();
      if (!(ww > 1e-20 * norm0(j))) continue;  // a combination of the chosen terms: no new direction
      const double wy = w.col(j).dot(y);
      const double err = wy * wy / (ww * yy);
      if (err > best_err) {
        best_err = err;
        best = j;
      }
    }
    if (best < 0) break;
    used[static_cast<std::size_t>(best)] = true;
    order.push_back(best);
    errs.push_back(best_err);
    err_sum += best_err;
    const Eigen::VectorXd q = w.col(best);
    const double qq = q.squaredNorm();
    for (Eigen::Index j = 0; j < m; ++j)
      if (!used[static_cast<std::size_t>(j)]) w.col(j) -= (q.dot(w.col(j)) / qq) * q;
    if (options.criterion == InformationCriterion::none && 1.0 - err_sum < options.err_tolerance) break;
  }
  std::vector<FrolsStep> steps;
  const double nn = static_cast<double>(n);
  double best_ic = std::numeric_limits<double>::infinity();
  std::size_t chosen = order.size();
  for (std::size_t s = 0; s < order.size(); ++s) {
    FrolsStep st;
    st.term = candidates[static_cast<std::size_t>(order[s])];
    st.err = errs[s];
    if (options.criterion != InformationCriterion::none) {
      Eigen::MatrixXd xs(n, static_cast<Eigen::Index>(s + 1));
      for (std::size_t i = 0; i <= s; ++i) xs.col(static_cast<Eigen::Index>(i)) = p.col(order[i]);
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(xs);
      const double rss = (y - xs * qr.solve(y)).squaredNorm();
      const double sig = std::max(rss / nn, std::numeric_limits<double>::min());
      const double k = static_cast<double>(s + 1);
      st.criterion = nn * std::log(sig) + (options.criterion == InformationCriterion::aic ? 2.0 * k : k * std::log(nn));
      if (st.criterion < best_ic) {
        best_ic = st.criterion;
        chosen = s + 1;
      }
    }
    steps.push_back(st);
  }
  std::vector<Term> terms;
  for (std::size_t s = 0; s < chosen; ++s) terms.push_back(steps[s].term);
  NarxFit fit = fit_narx(terms, data);
  return FrolsResult{std::move(steps), chosen, std::move(fit)};
}

}  // namespace stc::control
