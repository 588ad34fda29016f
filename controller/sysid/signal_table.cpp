// The CSV signal table of controller/sysid/signal_table.hpp: a strict parser (every field a finite number, one per
// header column, unique column names; errors give file:line and the column) and the uniform-sampling check of t_s.
#include "controller/sysid/signal_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace stc::control {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string tok;
  while (std::getline(ss, tok, ',')) out.push_back(trim(tok));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

SignalTable::SignalTable(std::vector<std::string> names, std::vector<std::vector<double>> columns)
    : names_(std::move(names)), columns_(std::move(columns)) {
  if (names_.size() != columns_.size()) throw InputError("data", "column names and columns differ in number");
}

bool SignalTable::has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& SignalTable::column(const std::string& name, const std::string& param,
                                               const std::string& file) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    std::string list;
    for (const auto& n : names_) list += (list.empty() ? "" : ", ") + n;
    throw InputError(param, "no column '" + name + "' in " + file + "; expected one of " + list);
  }
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

double SignalTable::sample_time_s(const std::string& file) const {
  const auto& t = column("t_s", "data", file);
  if (t.size() < 2) throw InputError("data", file + ": too short; expected at least 2 samples");
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(dt > 0.0)) throw InputError("data", file + ": t_s does not increase; expected increasing sample times");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (std::fabs(t[k] - t[k - 1] - dt) > 1e-6 * dt + 1e-9 * std::fabs(t[k]))
      throw InputError("data", file + ": t_s is not uniform at row " + std::to_string(k + 1) +
                                   "; expected uniformly sampled data");
  return dt;
}

SignalTable parse_csv(std::string_view text, const std::string& file) {
  std::stringstream in{std::string(text)};
  std::string line;
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto f = split(t);
    if (names.empty()) {
      for (const auto& n : f) {
        if (n.empty()) throw InputError("data", file + ":" + std::to_string(lineno) + ": an empty column name; expected a header row naming every column");
        if (std::find(names.begin(), names.end(), n) != names.end())
          throw InputError("data", file + ":" + std::to_string(lineno) + ": column '" + n + "' appears twice; expected unique names");
        names.push_back(n);
      }
      cols.assign(names.size(), {});
      continue;
    }
    if (f.size() != names.size())
      throw InputError("data", file + ":" + std::to_string(lineno) + ": " + std::to_string(f.size()) + " fields; expected " +
                                   std::to_string(names.size()) + " (one per header column)");
    for (std::size_t j = 0; j < f.size(); ++j) {
      char* end = nullptr;
      const double v = std::strtod(f[j].c_str(), &end);
      if (f[j].empty() || end != f[j].c_str() + f[j].size())
        throw InputError("data", file + ":" + std::to_string(lineno) + ": column '" + names[j] + "': '" + f[j] +
                                     "' is not a number; expected a finite number");
      if (!std::isfinite(v))
        throw InputError("data", file + ":" + std::to_string(lineno) + ": column '" + names[j] +
                                     "': NaN or inf; expected a finite number");
      cols[j].push_back(v);
    }
  }
  if (names.empty()) throw InputError("data", file + ": empty; expected a header row and data rows");
  return SignalTable(std::move(names), std::move(cols));
}

SignalTable read_csv(const std::string& path) {
  return parse_csv(read_input_file(path, "data", kCsvMaxBytes), path);
}

}  // namespace stc::control
