#pragma once
// A file format's keys, each declared once (as Drake's Serialize names a field once): its path, type, default,
// range and meaning. The declaration drives the reader (unknown keys, defaults, range checks in
// scenarios/yaml_input.hpp) and the format's reference page (`stc schema FORMAT`, docs/reference/), so the page
// cannot drift from the code.
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace stc::scenario {

struct Field {
  Field(std::string path_, std::string type_, std::string def_, std::string help_)
      : path(std::move(path_)), type(std::move(type_)), def(std::move(def_)), help(std::move(help_)) {}
  Field(std::string path_, std::string type_, std::string def_, std::string help_, double lo_, double hi_,
        std::string range_, bool open_ = false)
      : path(std::move(path_)), type(std::move(type_)), def(std::move(def_)), help(std::move(help_)), lo(lo_),
        hi(hi_), range(std::move(range_)), open(open_) {}

  /// The dotted key path ("loop.overrun_limit"); the entries of a list of maps as "schedule[].p0_psia".
  std::string path;
  /// "number", "integer", "bool", "string", "path", "map", a list ("list of [t_s, deg]") or a choice "a | b | c".
  std::string type;
  /// The default as the reference shows it; "" when the key is required or has none. A number, true/false, one
  /// of a choice's options or `""` (the empty string) is also the value the reader falls back to; any other text
  /// ("the calibration's") names a default the reader takes from elsewhere.
  std::string def;
  std::string help;
  /// Numbers and integers: the accepted range, and the way errors and the reference write it.
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  std::string range;
  /// A map whose keys another schema or reader checks (the inline controller of a scenario).
  bool open = false;
};

class Schema {
 public:
  Schema(std::string name, std::vector<Field> fields);

  const std::string& name() const { return name_; }
  const std::vector<Field>& fields() const { return fields_; }
  /// The declaration of a path (list indices written "[]" or "[3]" alike); nullptr when undeclared.
  const Field* find(std::string_view path) const;
  /// The keys directly under a map's path ("" for the top level), in declaration order.
  std::vector<std::string> children(std::string_view parent) const;

  /// The reference page's table (Markdown): key, type, default, range, meaning.
  std::string markdown() const;

 private:
  std::string name_;
  std::vector<Field> fields_;
};

/// A default that is a number ("0.5", "1e6"), exactly as the compiler would read the literal.
std::optional<double> numeric_default(const Field& f);
/// The options of a choice type "a | b | c" (empty for other types).
std::vector<std::string> choice_options(const Field& f);
/// A path with its list indices written "[]" ("runs[2].file" → "runs[].file").
std::string schema_path(std::string_view path);

}  // namespace stc::scenario
