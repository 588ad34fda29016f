#pragma once
// What a subcommand prints: an ordered list of named results, written as aligned text for people or as one
// JSON object (--json) for scripts. Keys are the quantities' names (`p_p0`, `x_le_in`, ...). A non-finite
// number is a bug, never output: adding one throws.
#include <iosfwd>
#include <string>
#include <variant>
#include <vector>

namespace stc::app {

class Report {
 public:
  void add(std::string key, double value);
  void add(std::string key, long long value);
  void add(std::string key, bool value);
  void add(std::string key, std::string value);

  void print(std::ostream& os, bool json) const;

 private:
  using Value = std::variant<double, long long, bool, std::string>;
  std::vector<std::pair<std::string, Value>> items_;
};

/// Shortest decimal that reads back to the same double (std::to_chars).
std::string format_double(double v);
/// A JSON string literal with the necessary escapes.
std::string json_quote(const std::string& s);

}  // namespace stc::app
