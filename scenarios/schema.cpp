// The schema's lookups and its reference table (scenarios/schema.hpp): a path's list indices dropped before the match
// (runs[2].file → runs[].file), a field's numeric default and choice options read from its declaration, and the
// markdown table, `|` escaped.
#include "scenarios/schema.hpp"

#include <cstdlib>
#include <sstream>

namespace stc::scenario {

Schema::Schema(std::string name, std::vector<Field> fields) : name_(std::move(name)), fields_(std::move(fields)) {}

std::string schema_path(std::string_view path) {
  std::string out;
  out.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    out += path[i];
    if (path[i] == '[') {
      while (i + 1 < path.size() && path[i + 1] != ']') ++i;
    }
  }
  return out;
}

const Field* Schema::find(std::string_view path) const {
  const std::string p = schema_path(path);
  for (const Field& f : fields_)
    if (f.path == p) return &f;
  return nullptr;
}

std::vector<std::string> Schema::children(std::string_view parent) const {
  const std::string p = schema_path(parent);
  std::vector<std::string> out;
  for (const Field& f : fields_) {
    const auto dot = f.path.rfind('.');
    const std::string up = dot == std::string::npos ? "" : f.path.substr(0, dot);
    if (up == p) out.push_back(dot == std::string::npos ? f.path : f.path.substr(dot + 1));
  }
  return out;
}

namespace {
/// A table cell: a `|` inside (a choice's "a | b") would end the cell.
std::string cell(const std::string& s) {
  if (s.empty()) return "—";
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}
}  // namespace

std::string Schema::markdown() const {
  std::ostringstream o;
  o << "| key | type | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const Field& f : fields_)
    o << "| `" << f.path << "` | " << cell(f.type) << " | " << cell(f.def) << " | " << cell(f.range) << " | "
      << cell(f.help) << " |\n";
  return o.str();
}

std::optional<double> numeric_default(const Field& f) {
  if (f.def.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(f.def.c_str(), &end);
  if (end != f.def.c_str() + f.def.size()) return std::nullopt;
  return v;
}

std::vector<std::string> choice_options(const Field& f) {
  std::vector<std::string> out;
  if (f.type.find(" | ") == std::string::npos) return out;
  std::size_t i = 0;
  while (i <= f.type.size()) {
    const std::size_t j = f.type.find(" | ", i);
    out.push_back(f.type.substr(i, j == std::string::npos ? std::string::npos : j - i));
    if (j == std::string::npos) break;
    i = j + 3;
  }
  return out;
}

}  // namespace stc::scenario
