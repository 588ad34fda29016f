#pragma once
// The one YAML reader of stc's input files, with errors a person can act on (as Cantera's InputFileError): every
// failure names the file, the 1-based line and column, the key path (`ramp_program.steps[2]`) and what was
// expected. yaml-cpp 0.7's own messages carry no file name and its marks are 0-based; a missing key has no
// mark, so the parent map's is used (docs/notes.md).
//
// A file format may declare its keys once, as a Schema (scenarios/schema.hpp): then the reader refuses unknown
// keys by that list, takes each key's default and range from its declaration, and the same list prints the
// format's reference page. Files without a schema list their keys with only_keys() and give defaults in code.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace stc::scenario {

class Schema;
struct Field;

/// The longest run (the scenario's duration_s limit): the latest time a program, schedule or profile may name.
inline constexpr double kMaxRunTime_s = 600.0;

/// An input-file error: InputError whose param() is the key path.
class YamlError : public InputError {
 public:
  YamlError(const std::string& file, const YAML::Mark& mark, const std::string& key_path, const std::string& what);
};

/// A node with its file and key path, for typed reads with located errors. A key that is absent or null (`key:`
/// with nothing after it) is not given; a default applies.
class YamlNode {
 public:
  YamlNode(std::string file, YAML::Node node, std::string path = "", const Schema* schema = nullptr)
      : file_(std::move(file)), node_(std::move(node)), path_(std::move(path)), schema_(schema) {}
  YamlNode(const YamlNode&) = default;
  /// Rebinds this node to the other's (YAML::Node's own `=` would overwrite the node it refers to, in the tree).
  YamlNode& operator=(const YamlNode& other) {
    if (this == &other) return *this;
    file_ = other.file_;
    node_.reset(other.node_);
    path_ = other.path_;
    schema_ = other.schema_;
    schema_from_ = other.schema_from_;
    schema_to_ = other.schema_to_;
    return *this;
  }

  /// Parses text (a syntax error becomes a YamlError at yaml-cpp's own position); `file` names it in errors. One
  /// document of at most kYamlMaxBytes, no explicit tags (`!!str 4.0` is not a number). With a schema the top
  /// level must be a map of its keys.
  static YamlNode parse(const std::string& text, const std::string& file, const Schema* schema = nullptr);
  /// Reads and parses a file: one that is absent, a directory or over the size limit (core/input_file.hpp) is an
  /// InputError naming `param` (the argument that gave the path) and the file, before anything is parsed.
  static YamlNode load_file(const std::string& file, const Schema* schema = nullptr, const std::string& param = "file");

  bool has(const std::string& key) const;
  /// A required map (with a schema: its keys checked).
  YamlNode child(const std::string& key) const;

  /// Entry i of the list at `key` (`key[i]`; a map's keys checked against the schema).
  YamlNode entry(const std::string& key, std::size_t i) const;
  /// The entries of a required, non-empty list of maps (`key[i]`, with a schema: their keys checked).
  std::vector<YamlNode> maps(const std::string& key, const std::string& expected) const;

  /// Numbers: a finite value in range. Without a fallback the key is required unless the schema gives a numeric
  /// default; the range is the schema's, or the one given.
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double number(const std::string& key, double fallback, double lo, double hi, const std::string& range) const;
  /// Integers in range (without a schema: any int).
  long long integer(const std::string& key) const;
  long long integer(const std::string& key, long long fallback) const;
  /// An int field (without a schema its range is int's).
  int integer(const std::string& key, int fallback) const {
    return static_cast<int>(integer(key, static_cast<long long>(fallback)));
  }
  bool boolean(const std::string& key) const;
  bool boolean(const std::string& key, bool fallback) const;
  /// A scalar as text; a map or list is an error.
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// One of the schema's options (its type "a | b | c"), or of those given. Absent: the declared default, ""
  /// when the declaration names a default taken from elsewhere, an error when it declares none.
  std::string choice(const std::string& key) const;
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& options) const;
  /// A list of finite numbers; each bad entry is located (`key[i]`).
  std::vector<double> numbers(const std::string& key) const;
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback) const;
  /// A non-empty list of [t_s, value] pairs: times increase (from 0 when `from_zero`) and are at most kMaxRunTime_s
  /// (a time no run reaches is a mistake, not a step that never happens), values in [lo, hi].
  std::vector<std::pair<double, double>> pairs(const std::string& key, bool from_zero, double lo, double hi,
                                               const std::string& range) const;

  /// Every key of this map must be one of `allowed` (a misspelt key is an error, not silently ignored).
  void only_keys(std::initializer_list<const char*> allowed) const;
  /// The same against the schema's keys under this node's path; duplicate keys are refused too.
  void check_keys() const;

  /// Fails at `key`: a key of this map or a path below it (`filter.tau_s`, `profiles[1].p0_psia`), named in full
  /// and located at the deepest part of it the file has (this map where none is).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  /// Fails at this node.
  [[noreturn]] void fail_here(const std::string& what) const;
  /// Fails at `at` (an entry of a list, a key), naming `key_path`.
  [[noreturn]] void fail_at(const YAML::Node& at, const std::string& key_path, const std::string& what) const;

  /// "'text'", "a map", "a list" or "nothing", for messages.
  static std::string describe(const YAML::Node& v);

  const YAML::Node& node() const { return node_; }
  YAML::Node get(const std::string& key) const { return node_[key]; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  const Schema* schema() const { return schema_; }
  /// This node read by `schema`, as if its path were `schema_path` (the inline controller of a scenario, at
  /// `controller.stack`, is read by CONTROLLER.yaml's schema at `controller`); errors keep the real path.
  YamlNode with_schema(const Schema* schema, const std::string& schema_path) const;
  std::string sub(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  /// The schema's declaration of `key` under this node (logic_error when the code reads an undeclared key).
  const Field& field(const std::string& key) const;
  double checked_number(const std::string& key, double lo, double hi, const std::string& range) const;
  void check_against(const std::vector<std::string>& allowed) const;
  /// A key path as the schema names it (the real path with schema_from_ replaced by schema_to_).
  std::string schema_key(const std::string& full_path) const;

  std::string file_;
  YAML::Node node_;
  std::string path_;
  const Schema* schema_ = nullptr;
  std::string schema_from_, schema_to_;
};

}  // namespace stc::scenario
