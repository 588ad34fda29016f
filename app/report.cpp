#include "app/report.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <stdexcept>

#include "core/format.hpp"
namespace stc::app {

std::string format_double(double v) { return format_shortest(v); }

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

void Report::add(std::string key, double value) {
  if (!std::isfinite(value))
    throw std::logic_error("internal error: result '" + key + "' is not a finite number");
  items_.emplace_back(std::move(key), value);
}
void Report::add(std::string key, long long value) { items_.emplace_back(std::move(key), value); }
void Report::add(std::string key, bool value) { items_.emplace_back(std::move(key), value); }
void Report::add(std::string key, std::string value) {
  items_.emplace_back(std::move(key), std::move(value));
}

void Report::add_table(std::string key, std::vector<std::string> columns, std::vector<std::vector<double>> rows) {
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c)
      if (!std::isfinite(r[c]))
        throw std::logic_error("internal error: table '" + key + "' column '" + columns.at(c) + "' is not finite");
  tables_.push_back({std::move(key), std::move(columns), std::move(rows)});
}

void Report::print(std::ostream& os, bool json) const {
  auto text_of = [json](const Value& v) -> std::string {
    if (auto d = std::get_if<double>(&v)) return format_double(*d);
    if (auto i = std::get_if<long long>(&v)) return std::to_string(*i);
    if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    const auto& s = std::get<std::string>(v);
    return json ? json_quote(s) : s;
  };
  if (json) {
    os << '{';
    for (std::size_t i = 0; i < items_.size(); ++i)
      os << (i ? ", " : "") << json_quote(items_[i].first) << ": " << text_of(items_[i].second);
    for (std::size_t t = 0; t < tables_.size(); ++t) {
      const Table& tb = tables_[t];
      os << (items_.empty() && t == 0 ? "" : ", ") << json_quote(tb.key) << ": [";
      for (std::size_t r = 0; r < tb.rows.size(); ++r) {
        os << (r ? ", " : "") << '{';
        for (std::size_t c = 0; c < tb.columns.size(); ++c)
          os << (c ? ", " : "") << json_quote(tb.columns[c]) << ": " << format_double(tb.rows[r][c]);
        os << '}';
      }
      os << ']';
    }
    os << "}\n";
    return;
  }
  std::size_t width = 0;
  for (const auto& [k, v] : items_) width = std::max(width, k.size());
  for (const auto& [k, v] : items_)
    os << k << std::string(width + 2 - k.size(), ' ') << text_of(v) << '\n';
  for (const Table& tb : tables_) {
    os << '\n' << tb.key << ":\n";
    for (const auto& c : tb.columns) os << std::setw(15) << c;
    os << '\n';
    for (const auto& r : tb.rows) {
      for (double v : r) {
        os << std::setw(15) << format_g(v, 6);
      }
      os << '\n';
    }
  }
}

}  // namespace stc::app
