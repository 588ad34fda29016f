#pragma once
// Reading YAML input with errors a person can act on (as Cantera's InputFileError): every failure names the
// file, the 1-based line and column, the key path (`ramp.cd`) and what was expected. yaml-cpp 0.7's own
// messages carry no file name and its marks are 0-based; a missing key has no mark, so the parent map's is
// used (docs/notes.md).
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace stc::scenario {

/// An input-file error: InputError whose param() is the key path.
class YamlError : public InputError {
 public:
  YamlError(const std::string& file, const YAML::Mark& mark, const std::string& key_path, const std::string& what);
};

/// A node with its file and key path, for typed reads with located errors.
class YamlNode {
 public:
  YamlNode(std::string file, YAML::Node node, std::string path = "")
      : file_(std::move(file)), node_(std::move(node)), path_(std::move(path)) {}

  /// Loads a file (a syntax error becomes a YamlError at its position).
  static YamlNode load_file(const std::string& file);

  bool has(const std::string& key) const;
  YamlNode child(const std::string& key) const;  ///< required map key
  double number(const std::string& key) const;   ///< required finite number
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  /// A required list of finite numbers; each bad entry is located (`key[i]`).
  std::vector<double> numbers(const std::string& key) const;
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback) const;
  /// A scalar as text (fallback when absent); a map or list is an error.
  std::string text(const std::string& key, const std::string& fallback) const;
  /// Every key of this map must be one of `allowed` (a misspelt key is an error, not silently ignored).
  void only_keys(std::initializer_list<const char*> allowed) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

 private:
  std::string sub(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string file_;
  YAML::Node node_;
  std::string path_;
};

}  // namespace stc::scenario
