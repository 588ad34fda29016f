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
  /// A numeric table: JSON an array of objects (one per row), text an aligned table after the scalars.
  void add_table(std::string key, std::vector<std::string> columns, std::vector<std::vector<double>> rows);

  void print(std::ostream& os, bool json) const;

 private:
  using Value = std::variant<double, long long, bool, std::string>;
  struct Table {
    std::string key;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
  };
  std::vector<std::pair<std::string, Value>> items_;
  std::vector<Table> tables_;
};

/// Shortest decimal that reads back to the same double (std::to_chars).
std::string format_double(double v);
/// A JSON string literal with the necessary escapes.
std::string json_quote(const std::string& s);

}  // namespace stc::app
