// The App D sequence (controller/sysid/aprbs.hpp): its parameters checked (a prime modulus, a non-zero initial state),
// the period found by Floyd's cycle detection (capped at 10^7 symbols), and the symbols held `hold_s` each, as a ramp
// program or sampled at a fixed rate.
#include "controller/sysid/aprbs.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {
namespace {

bool is_prime(int q) {
  if (q < 2) return false;
  for (int d = 2; d * d <= q; ++d)
    if (q % d == 0) return false;
  return true;
}

int mod(long long v, int q) {
  const long long r = v % q;
  return static_cast<int>(r < 0 ? r + q : r);
}

const AprbsParams& checked(const AprbsParams& p) {
  require_param(p.modulus >= 2 && p.modulus <= 97 && is_prime(p.modulus), "modulus", p.modulus,
                "a prime 2 <= modulus <= 97 (App D: 5)");
  const std::size_t n = p.coefficients.size();
  require_param(n >= 1 && n <= 16, "coefficients", static_cast<double>(n),
                "1 to 16 coefficients (App D: [1, -1, 1, 2])");
  if (p.initial_state.size() != n)
    throw InputError("initial_state", std::to_string(p.initial_state.size()) + " values; expected " +
                                          std::to_string(n) + ", one per coefficient");
  bool any = false;
  for (int s : p.initial_state) {
    require_param(s >= 0 && s < p.modulus, "initial_state", s, "symbols 0 <= s < modulus");
    any = any || s != 0;
  }
  if (!any) throw InputError("initial_state", "is all zero; expected at least one non-zero symbol");
  if (!p.levels.empty() && p.levels.size() != static_cast<std::size_t>(p.modulus))
    throw InputError("levels", std::to_string(p.levels.size()) + " levels; expected " + std::to_string(p.modulus) +
                                   " (one per symbol) or none");
  for (double l : p.levels) require_param(std::isfinite(l), "levels", l, "finite levels");
  require_param(std::isfinite(p.hold_s) && p.hold_s > 0.0 && p.hold_s <= 3600.0, "hold_s", p.hold_s,
                "0 < hold_s <= 3600 (App D: 0.1)");
  return p;
}

/// One step: returns the new symbol and shifts it into `state` ([s(k−1), …, s(k−n)]).
int advance(const std::vector<int>& c, std::vector<int>& state, int q) {
  long long acc = 0;
  for (std::size_t i = 0; i < c.size(); ++i) acc += static_cast<long long>(c[i]) * state[i];
  const int s = mod(acc, q);
  for (std::size_t i = state.size() - 1; i > 0; --i) state[i] = state[i - 1];
  state[0] = s;
  return s;
}

std::size_t compute_period(const AprbsParams& p) {
  // The state sequence of an invertible recurrence (cn != 0 mod q) is purely periodic; otherwise it may enter
  // a cycle after a transient. Either way the symbol period is the state cycle's length, found by Floyd's
  // cycle detection (O(1) memory), capped at 10^7 steps.
  std::vector<int> slow = p.initial_state, fast = p.initial_state;
  auto step = [&](std::vector<int>& s) { advance(p.coefficients, s, p.modulus); };
  constexpr std::size_t kCap = 10'000'000;
  std::size_t i = 0;
  do {
    step(slow);
    step(fast);
    step(fast);
    if (++i > kCap) throw InputError("coefficients", "period longer than 10^7 symbols; expected a shorter recurrence");
  } while (slow != fast);
  std::size_t lambda = 0;
  std::vector<int> probe = slow;
  do {
    step(probe);
    ++lambda;
  } while (probe != slow);
  return lambda;
}

}  // namespace

Aprbs::Aprbs(const AprbsParams& params) : params_(checked(params)), period_(compute_period(params)) {}

bool Aprbs::maximal() const {
  double full = 1.0;
  for (std::size_t i = 0; i < params_.coefficients.size(); ++i) full *= params_.modulus;
  return static_cast<double>(period_) == full - 1.0;
}

std::vector<int> Aprbs::symbols(std::size_t n) const {
  std::vector<int> state = params_.initial_state, out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(advance(params_.coefficients, state, params_.modulus));
  return out;
}

std::vector<std::size_t> Aprbs::counts_per_period() const {
  // Skip a possible transient (non-invertible recurrences) by counting the second period.
  const auto s = symbols(2 * period_);
  std::vector<std::size_t> c(static_cast<std::size_t>(params_.modulus), 0);
  for (std::size_t k = period_; k < 2 * period_; ++k) ++c[static_cast<std::size_t>(s[k])];
  return c;
}

std::vector<double> Aprbs::levels(std::size_t n) const {
  std::vector<double> out;
  out.reserve(n);
  for (int s : symbols(n)) out.push_back(params_.levels.empty() ? s : params_.levels[static_cast<std::size_t>(s)]);
  return out;
}

std::vector<std::pair<double, double>> Aprbs::program(double duration_s) const {
  require_param(std::isfinite(duration_s) && duration_s > 0.0 && duration_s <= 1e5, "duration_s", duration_s,
                "0 < duration_s <= 1e5");
  const auto n = static_cast<std::size_t>(std::ceil(duration_s / params_.hold_s - 1e-9));
  const auto lv = levels(n);
  std::vector<std::pair<double, double>> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.emplace_back(static_cast<double>(k) * params_.hold_s, lv[k]);
  return out;
}

std::vector<double> Aprbs::sampled(double duration_s, double sample_period_s) const {
  require_param(std::isfinite(sample_period_s) && sample_period_s > 0.0, "sample_period_s", sample_period_s,
                "sample_period_s > 0");
  const auto prog = program(duration_s);
  const auto n = static_cast<std::size_t>(std::llround(duration_s / sample_period_s));
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * sample_period_s;
    auto j = static_cast<std::size_t>(std::floor(t / params_.hold_s + 1e-9));
    if (j >= prog.size()) j = prog.size() - 1;
    out[k] = prog[j].second;
  }
  return out;
}

}  // namespace stc::control
