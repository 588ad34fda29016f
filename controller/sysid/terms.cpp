// Regressor terms (controller/sysid/terms.hpp): the term parser and printer (factors kept sorted, powers of a repeated
// factor merged), the ARX term lists, the Ch 5 candidates and Table 5.4's 54 NARX structures, and the regressor matrix.
#include "controller/sysid/terms.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace stc::control {
namespace {

constexpr int kMaxLag = 1000;
constexpr int kMaxPower = 10;

std::vector<Factor> canonical(std::vector<Factor> f) {
  for (const auto& x : f) {
    if (x.signal == Signal::output && x.lag < 1)
      throw InputError("terms", "an output lag of " + std::to_string(x.lag) +
                                    " is out of range; expected y(k-L) with L >= 1 (y(k) is what is predicted)");
    if (x.lag < 0 || x.lag > kMaxLag)
      throw InputError("terms", "lag " + std::to_string(x.lag) + " is out of range; expected 0 <= lag <= 1000");
    if (x.power < 1 || x.power > kMaxPower)
      throw InputError("terms", "power " + std::to_string(x.power) + " is out of range; expected 1 <= power <= 10");
  }
  std::sort(f.begin(), f.end(), [](const Factor& a, const Factor& b) {
    if (a.signal != b.signal) return a.signal == Signal::output;
    return a.lag < b.lag;
  });
  std::vector<Factor> out;
  for (const auto& x : f) {
    if (!out.empty() && out.back().signal == x.signal && out.back().lag == x.lag)
      out.back().power += x.power;
    else
      out.push_back(x);
  }
  return out;
}

[[noreturn]] void bad(std::string_view text, const std::string& why) {
  throw InputError("terms", "'" + std::string(text) + "' " + why +
                                "; expected products of y(k-L) (L >= 1) and u(k-L) (L >= 0) with optional ^P, "
                                "joined by '*', e.g. y(k-1)*u(k-1)^2, or 1");
}

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

int parse_int(std::string_view whole, const std::string& s) {
  if (s.empty() || s.size() > 6 || !std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    bad(whole, "has a bad number '" + s + "'");
  return std::stoi(s);
}

Factor parse_factor(std::string_view whole, const std::string& f) {
  // signal '(' 'k' [ '-' lag ] ')' [ '^' power ]
  if (f.size() < 4) bad(whole, "has a bad factor '" + f + "'");
  Factor x;
  if (f[0] == 'y') x.signal = Signal::output;
  else if (f[0] == 'u') x.signal = Signal::input;
  else bad(whole, "has a factor '" + f + "' that is neither y(...) nor u(...)");
  if (f[1] != '(' || f[2] != 'k') bad(whole, "has a bad factor '" + f + "'");
  const auto close = f.find(')');
  if (close == std::string::npos) bad(whole, "has an unclosed '(' in '" + f + "'");
  const std::string inner = f.substr(3, close - 3);
  if (inner.empty()) x.lag = 0;
  else if (inner[0] == '-') x.lag = parse_int(whole, inner.substr(1));
  else bad(whole, "has a bad lag in '" + f + "'");
  const std::string rest = f.substr(close + 1);
  if (rest.empty()) x.power = 1;
  else if (rest[0] == '^') x.power = parse_int(whole, rest.substr(1));
  else bad(whole, "has trailing text in '" + f + "'");
  return x;
}

std::string factor_name(const Factor& f) {
  std::string s = f.signal == Signal::output ? "y(k" : "u(k";
  if (f.lag > 0) s += "-" + std::to_string(f.lag);
  s += ")";
  if (f.power > 1) s += "^" + std::to_string(f.power);
  return s;
}

Factor fy(int lag, int power = 1) { return {Signal::output, lag, power}; }
Factor fu(int lag, int power = 1) { return {Signal::input, lag, power}; }

}  // namespace

Term::Term(std::vector<Factor> factors) : factors_(canonical(std::move(factors))) {}

int Term::degree() const {
  int d = 0;
  for (const auto& f : factors_) d += f.power;
  return d;
}

int Term::max_lag() const {
  int m = 0;
  for (const auto& f : factors_) m = std::max(m, f.lag);
  return m;
}

std::string Term::name() const {
  if (factors_.empty()) return "1";
  std::string s;
  for (const auto& f : factors_) s += (s.empty() ? "" : "*") + factor_name(f);
  return s;
}

double Term::value(std::span<const double> y, std::span<const double> u, std::size_t k) const {
  double v = 1.0;
  for (const auto& f : factors_) {
    const double x = (f.signal == Signal::output ? y : u)[k - static_cast<std::size_t>(f.lag)];
    double p = x;
    for (int i = 1; i < f.power; ++i) p *= x;
    v *= p;
  }
  return v;
}

Term parse_term(std::string_view text) {
  std::string t;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) t += c;
  if (t.empty()) bad(text, "is empty");
  if (t == "1") return Term();
  std::vector<Factor> f;
  std::size_t start = 0;
  while (start <= t.size()) {
    const auto star = t.find('*', start);
    const std::string part = t.substr(start, star == std::string::npos ? std::string::npos : star - start);
    if (part.empty()) bad(text, "has an empty factor");
    f.push_back(parse_factor(text, part));
    if (star == std::string::npos) break;
    start = star + 1;
  }
  return Term(std::move(f));
}

std::vector<Term> parse_terms(std::string_view text) {
  std::vector<Term> out;
  std::size_t start = 0;
  const std::string s(text);
  while (true) {
    const auto comma = s.find(',', start);
    const std::string part = trim(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    Term t = parse_term(part);
    if (std::find(out.begin(), out.end(), t) != out.end())
      throw InputError("terms", "'" + t.name() + "' appears twice; expected each term once");
    out.push_back(std::move(t));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string format_terms(const std::vector<Term>& terms) {
  std::string s;
  for (const auto& t : terms) s += (s.empty() ? "" : ",") + t.name();
  return s;
}

void validate(const ArxOrders& o) {
  require_param(o.na >= 0 && o.na <= 100, "na", o.na, "0 <= na <= 100");
  require_param(o.nb >= 1 && o.nb <= 100, "nb", o.nb, "1 <= nb <= 100");
  require_param(o.nk >= 0 && o.nk <= 1000, "nk", o.nk, "0 <= nk <= 1000");
}

std::vector<Term> arx_terms(const ArxOrders& o) {
  validate(o);
  std::vector<Term> t;
  for (int i = 1; i <= o.na; ++i) t.emplace_back(std::vector<Factor>{fy(i)});
  for (int j = 0; j < o.nb; ++j) t.emplace_back(std::vector<Factor>{fu(o.nk + j)});
  return t;
}

std::vector<Term> ch5_candidate_terms() {
  using V = std::vector<Factor>;
  return {Term(V{fy(1)}),        Term(V{fy(2)}),        Term(V{fu(1)}),        Term(V{fu(2)}),
          Term(V{fy(1, 2)}),     Term(V{fy(2, 2)}),     Term(V{fu(1, 2)}),     Term(V{fu(2, 2)}),
          Term(V{fy(1), fy(2)}), Term(V{fu(1), fu(2)}), Term(V{fy(1), fu(1)}), Term(V{fy(2), fu(2)}),
          Term(V{fy(1), fu(2)}), Term(V{fy(2), fu(1)})};
}

std::vector<std::vector<Term>> ch5_narx_structures() {
  using V = std::vector<Factor>;
  // Table 5.4 in this file's notation (x_s(k) → y(k−1), x_s(k−1) → y(k−2), u_NL(k) → u(k−1), u_NL(k−1) → u(k−2)).
  const Term y1(V{fy(1)}), y2(V{fy(2)}), u1(V{fu(1)}), u2(V{fu(2)});
  // The extra term of models 3–15 (after y2 and u2 as the third term in models 1–2), and of 16–28, 29–41, 42–54.
  const std::vector<Term> extra13 = {
      Term(V{fy(1, 2)}),         Term(V{fu(1, 2)}),         Term(V{fy(2, 2)}),         Term(V{fu(2, 2)}),
      Term(V{fy(1), fu(1)}),     Term(V{fy(1), fu(2)}),     Term(V{fy(1, 2), fu(1)}),  Term(V{fy(1, 2), fu(2)}),
      Term(V{fy(1), fu(1, 2)}),  Term(V{fy(2), fu(1, 2)}),  Term(V{fy(1), fu(2, 2)}),  Term(V{fy(2), fu(2, 2)}),
      Term(V{fy(2, 2), fu(2, 2)})};
  std::vector<std::vector<Term>> s;
  s.push_back({y1, u1, y2});  // 1
  s.push_back({y1, u1, u2});  // 2
  for (const auto& e : extra13) s.push_back({y1, u1, e});          // 3–15
  for (const auto& e : extra13) s.push_back({y1, u1, y2, e});      // 16–28
  for (const auto& e : extra13) s.push_back({y1, u1, u2, e});      // 29–41
  for (const auto& e : extra13) s.push_back({y1, u1, y2, u2, e});  // 42–54
  return s;
}

int max_lag(const std::vector<Term>& terms) {
  int m = 1;
  for (const auto& t : terms) m = std::max(m, t.max_lag());
  return m;
}

std::vector<std::string> term_names(const std::vector<Term>& terms) {
  std::vector<std::string> n;
  for (const auto& t : terms) n.push_back(t.name());
  return n;
}

Eigen::MatrixXd regressor_matrix(const std::vector<Term>& terms, std::span<const double> y, std::span<const double> u,
                                 std::size_t first) {
  if (u.size() != y.size())
    throw InputError("data", std::to_string(u.size()) + " input samples for " + std::to_string(y.size()) +
                                 " output samples; expected equal lengths");
  if (first < static_cast<std::size_t>(max_lag(terms)))
    throw InputError("data", "first regression sample " + std::to_string(first) + " is before the largest lag; expected >= " +
                                 std::to_string(max_lag(terms)));
  const std::size_t n = y.size() > first ? y.size() - first : 0;
  Eigen::MatrixXd x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(terms.size()));
  for (std::size_t j = 0; j < terms.size(); ++j)
    for (std::size_t r = 0; r < n; ++r)
      x(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = terms[j].value(y, u, first + r);
  return x;
}

}  // namespace stc::control
