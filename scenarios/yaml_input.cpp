#include "scenarios/yaml_input.hpp"

#include <cmath>
#include <fstream>

namespace stc::scenario {

namespace {
std::string where(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}
}  // namespace

YamlError::YamlError(const std::string& file, const YAML::Mark& mark, const std::string& key_path,
                     const std::string& what)
    : InputError(key_path, where(file, mark) + ": " + (key_path.empty() ? "" : key_path + ": ") + what) {}

YamlNode YamlNode::load_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError("file", "cannot open '" + file + "'");
  try {
    return YamlNode(file, YAML::Load(in));
  } catch (const YAML::Exception& e) {
    throw YamlError(file, e.mark, "", e.msg);
  }
}

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

void YamlNode::fail(const std::string& key, const std::string& what) const {
  const YAML::Node n = has(key) ? node_[key] : node_;
  throw YamlError(file_, n.Mark(), sub(key), what);
}

YamlNode YamlNode::child(const std::string& key) const {
  if (!node_.IsMap()) throw YamlError(file_, node_.Mark(), path_, "expected a map");
  if (!has(key)) fail(key, "missing; expected a map");
  const YAML::Node n = node_[key];
  if (!n.IsMap()) throw YamlError(file_, n.Mark(), sub(key), "expected a map");
  return YamlNode(file_, n, sub(key));
}

double YamlNode::number(const std::string& key) const {
  if (!has(key)) fail(key, "missing; expected a number");
  const YAML::Node n = node_[key];
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    throw YamlError(file_, n.Mark(), sub(key), "expected a finite number, got '" + (n.IsScalar() ? n.Scalar() : std::string("a ") + (n.IsMap() ? "map" : "list")) + "'");
  return v;
}

double YamlNode::number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }

std::vector<double> YamlNode::numbers(const std::string& key) const {
  if (!has(key)) fail(key, "missing; expected a list of numbers");
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) throw YamlError(file_, n.Mark(), sub(key), "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v))
      throw YamlError(file_, n[i].Mark(), sub(key) + "[" + std::to_string(i) + "]", "expected a finite number");
    out.push_back(v);
  }
  return out;
}

std::vector<double> YamlNode::numbers(const std::string& key, const std::vector<double>& fallback) const {
  return has(key) ? numbers(key) : fallback;
}

std::string YamlNode::text(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) throw YamlError(file_, n.Mark(), sub(key), "expected a string");
  return n.Scalar();
}

int YamlNode::integer(const std::string& key, int fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  int v = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v))
    throw YamlError(file_, n.Mark(), sub(key), "expected an integer, got '" + (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "'");
  return v;
}

void YamlNode::only_keys(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) throw YamlError(file_, node_.Mark(), path_, "expected a map");
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok = ok || k == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok) throw YamlError(file_, kv.first.Mark(), sub(k), "unknown key; expected one of " + list);
  }
}

}  // namespace stc::scenario
