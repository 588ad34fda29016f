#pragma once
// Uniformly sampled signals by name, read from CSV: a header row naming the columns (`t_s` — the sample
// times in seconds — plus the signals), one row per sample, comma-separated numbers; blank lines and lines
// starting with '#' are skipped. Errors name the file, the line and the column.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace stc::control {

class SignalTable {
 public:
  SignalTable(std::vector<std::string> names, std::vector<std::vector<double>> columns);

  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  bool has(const std::string& name) const;
  /// The column; throws InputError(param, "no column 'x' in FILE; expected one of …").
  const std::vector<double>& column(const std::string& name, const std::string& param, const std::string& file) const;
  /// The sample time from `t_s`: its mean step; throws InputError if `t_s` is absent, not increasing or not
  /// uniform to 1e-6 relative.
  double sample_time_s(const std::string& file) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

SignalTable parse_csv(std::string_view text, const std::string& file);
SignalTable read_csv(const std::string& path);

}  // namespace stc::control
