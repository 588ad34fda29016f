#pragma once
// What a subcommand prints: an ordered list of named results, written as aligned text for people or as one
// JSON object (--json) for scripts — the one JSON writer of the command line. Keys are the quantities' names
// (`p_p0`, `x_le_in`, ...). A non-finite number is a bug, never output: adding one throws; a quantity that may
// have no value is added with add_number_or_null (JSON null, text "-"). Objects nest (add_object), lists of
// objects are arrays (add_list), and so are lists of numbers (add_numbers) and of strings (add_strings).
// print_json_lines writes the same JSON one top-level item and one listed object per line, for files that people
// review as diffs (the regression baseline).
#include <iosfwd>
#include <memory>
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
  /// A number that may be missing (NaN, infinite): JSON null, text "-".
  void add_number_or_null(std::string key, double value);
  /// A list of numbers: JSON an array (null where not finite), text comma-separated.
  void add_numbers(std::string key, std::vector<double> values);
  /// A list of strings: JSON an array, text comma-separated.
  void add_strings(std::string key, std::vector<std::string> values);
  /// A nested object.
  void add_object(std::string key, Report object);
  /// An array of objects (JSON); text, one line per object.
  void add_list(std::string key, std::vector<Report> objects);
  /// Appends another report's results after these.
  void append(const Report& other);
  /// A numeric table: JSON an array of objects (one per row), text an aligned table after the scalars.
  void add_table(std::string key, std::vector<std::string> columns, std::vector<std::vector<double>> rows);

  void print(std::ostream& os, bool json) const;
  /// The JSON of print(os, true), with a line break before each top-level item but the first and before each
  /// object of a top-level list (a list of objects: `[`, its objects one per line indented by two, `\n ]`).
  void print_json_lines(std::ostream& os) const;

 private:
  struct Null {};
  using Numbers = std::shared_ptr<const std::vector<double>>;
  using Strings = std::shared_ptr<const std::vector<std::string>>;
  using Value = std::variant<double, long long, bool, std::string, Null, std::shared_ptr<const Report>,
                             std::shared_ptr<const std::vector<Report>>, Numbers, Strings>;
  void print_json(std::ostream& os, bool lines = false) const;
  void print_text(std::ostream& os, const std::string& indent) const;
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
