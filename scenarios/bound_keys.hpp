#pragma once
// Keys bound to the members they set, for formats whose keys map one to one onto a config struct (as Drake's
// Serialize names a field once): a binding names the key, its meaning and the member; the reader, the writer
// and the reference page all follow it, and the documented default is the member's own.
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "controller/sysid/polynomial.hpp"
#include "core/format.hpp"
#include "scenarios/schema.hpp"
#include "scenarios/yaml_input.hpp"

namespace stc::scenario {

template <class T>
struct Bound {
  const char* path;  ///< relative to the bound map; "unstart.debounce" is `debounce` in the map `unstart`
  const char* help;
  double& (*number)(T&) = nullptr;
  int& (*integer)(T&) = nullptr;
  std::vector<double>& (*list)(T&) = nullptr;
  std::string& (*text)(T&) = nullptr;
  control::StaticPolynomial& (*polynomial)(T&) = nullptr;  ///< a list of ascending coefficients
  bool& (*boolean)(T&) = nullptr;
  bool required = false;
};

namespace bound_detail {

inline std::string list_text(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format_shortest(v[i]);
  return out + "]";
}

/// The map that holds a binding's key (its path up to the last dot), or nothing when a map on the way is absent.
inline bool locate(const YamlNode& root, const std::string& path, YamlNode& map, std::string& key) {
  map = root;
  std::size_t i = 0;
  for (std::size_t dot; (dot = path.find('.', i)) != std::string::npos; i = dot + 1) {
    const std::string part = path.substr(i, dot - i);
    if (!map.has(part)) return false;
    map = map.child(part);
  }
  key = path.substr(i);
  return true;
}

}  // namespace bound_detail

/// The reference's entries of the bindings under `prefix` ("controller."), defaults from `defaults`.
template <class T>
std::vector<Field> bound_fields(const std::string& prefix, const std::vector<Bound<T>>& keys, T defaults) {
  std::vector<Field> out;
  for (const Bound<T>& k : keys) {
    std::string type, def;
    if (k.number) type = "number", def = format_shortest(k.number(defaults));
    if (k.integer) type = "integer", def = std::to_string(k.integer(defaults));
    if (k.list) type = "list of numbers", def = bound_detail::list_text(k.list(defaults));
    if (k.text) type = "string", def = k.text(defaults);
    if (k.polynomial) type = "list of numbers", def = bound_detail::list_text(k.polynomial(defaults).coefficients());
    if (k.boolean) type = "bool", def = k.boolean(defaults) ? "true" : "false";
    if (k.required) def = "";
    out.push_back({prefix + k.path, type, def, (k.required ? std::string("required: ") : std::string()) + k.help});
  }
  return out;
}

/// Inserts each map's own entry (path, meaning) before the first entry under it.
inline void insert_maps(std::vector<Field>& fields, const std::vector<std::pair<std::string, std::string>>& maps) {
  for (const auto& [path, help] : maps) {
    auto at = fields.begin();
    while (at != fields.end() && at->path.rfind(path + ".", 0) != 0) ++at;
    fields.insert(at, Field{path, "map", "", help});
  }
}

/// Reads every binding under `map` into `obj`; a key that is absent keeps the member's value (a required one is
/// an error).
template <class T>
void read_bound(const YamlNode& map, const std::vector<Bound<T>>& keys, T& obj) {
  for (const Bound<T>& k : keys) {
    YamlNode n = map;
    std::string key;
    if (!bound_detail::locate(map, k.path, n, key) || !n.has(key)) {
      if (k.required) n.fail(key, "missing; expected " + std::string(k.help));
      continue;
    }
    if (k.number) k.number(obj) = n.number(key, k.number(obj));
    if (k.integer) k.integer(obj) = n.integer(key, k.integer(obj));
    if (k.list) k.list(obj) = n.numbers(key);
    if (k.text) k.text(obj) = n.text(key);
    if (k.boolean) k.boolean(obj) = n.boolean(key, k.boolean(obj));
    if (k.polynomial) {
      try {
        k.polynomial(obj) = control::StaticPolynomial(n.numbers(key));
      } catch (const InputError& e) {
        n.fail(key, e.message());
      }
    }
  }
}

/// Writes the bindings' values in their order, nested maps opened and closed as the paths go (a map's keys
/// must be listed together).
template <class T>
void write_bound(YAML::Emitter& e, const std::vector<Bound<T>>& keys, T obj) {
  std::string open;  // the nested map now open ("" for none); one level deep
  for (const Bound<T>& k : keys) {
    const std::string path = k.path;
    const auto dot = path.find('.');
    const std::string parent = dot == std::string::npos ? "" : path.substr(0, dot);
    if (parent != open) {
      if (!open.empty()) e << YAML::EndMap;
      if (!parent.empty()) e << YAML::Key << parent << YAML::Value << YAML::BeginMap;
      open = parent;
    }
    e << YAML::Key << (dot == std::string::npos ? path : path.substr(dot + 1)) << YAML::Value;
    auto flow_list = [&e](const std::vector<double>& v) {
      e << YAML::Flow << YAML::BeginSeq;
      for (double x : v) e << format_shortest(x);
      e << YAML::EndSeq;
    };
    if (k.number) e << format_shortest(k.number(obj));
    if (k.integer) e << k.integer(obj);
    if (k.list) flow_list(k.list(obj));
    if (k.text) e << k.text(obj);
    if (k.polynomial) flow_list(k.polynomial(obj).coefficients());
    if (k.boolean) e << (k.boolean(obj) ? "true" : "false");
  }
  if (!open.empty()) e << YAML::EndMap;
}

}  // namespace stc::scenario
