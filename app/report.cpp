// The report writer of app/report.hpp: scalars, nested objects, lists and numeric tables as aligned text for people
// or as one JSON object (strings escaped, numbers in their shortest round-trip form, missing numbers as null).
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

void Report::add_number_or_null(std::string key, double value) {
  if (std::isfinite(value)) {
    items_.emplace_back(std::move(key), value);
  } else {
    items_.emplace_back(std::move(key), Null{});
  }
}

void Report::add_numbers(std::string key, std::vector<double> values) {
  items_.emplace_back(std::move(key), std::make_shared<const std::vector<double>>(std::move(values)));
}

void Report::add_strings(std::string key, std::vector<std::string> values) {
  items_.emplace_back(std::move(key), std::make_shared<const std::vector<std::string>>(std::move(values)));
}

void Report::add_object(std::string key, Report object) {
  items_.emplace_back(std::move(key), std::make_shared<const Report>(std::move(object)));
}

void Report::add_list(std::string key, std::vector<Report> objects) {
  items_.emplace_back(std::move(key), std::make_shared<const std::vector<Report>>(std::move(objects)));
}

void Report::append(const Report& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  tables_.insert(tables_.end(), other.tables_.begin(), other.tables_.end());
}

void Report::add_table(std::string key, std::vector<std::string> columns, std::vector<std::vector<double>> rows) {
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c)
      if (!std::isfinite(r[c]))
        throw std::logic_error("internal error: table '" + key + "' column '" + columns.at(c) + "' is not finite");
  tables_.push_back({std::move(key), std::move(columns), std::move(rows)});
}

namespace {

/// A scalar's text (JSON or for people); objects and lists are written by the callers.
template <class Value>
std::string scalar_text(const Value& v, bool json) {
  if (auto d = std::get_if<double>(&v)) return format_double(*d);
  if (auto i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto s = std::get_if<std::string>(&v)) return json ? json_quote(*s) : *s;
  if (auto l = std::get_if<std::shared_ptr<const std::vector<double>>>(&v)) {
    std::string out = json ? "[" : "";
    for (std::size_t i = 0; i < (*l)->size(); ++i) {
      const double x = (**l)[i];
      out += (i ? (json ? ", " : ",") : "") + (std::isfinite(x) ? format_double(x) : std::string(json ? "null" : "-"));
    }
    return json ? out + "]" : out;
  }
  if (auto l = std::get_if<std::shared_ptr<const std::vector<std::string>>>(&v)) {
    std::string out = json ? "[" : "";
    for (std::size_t i = 0; i < (*l)->size(); ++i)
      out += (i ? (json ? ", " : ",") : "") + (json ? json_quote((**l)[i]) : (**l)[i]);
    return json ? out + "]" : out;
  }
  return json ? "null" : "-";
}

}  // namespace

void Report::print_json(std::ostream& os, bool lines) const {
  os << '{';
  for (std::size_t i = 0; i < items_.size(); ++i) {
    os << (i ? (lines ? ",\n " : ", ") : "") << json_quote(items_[i].first) << ": ";
    const Value& v = items_[i].second;
    if (auto o = std::get_if<std::shared_ptr<const Report>>(&v)) {
      (*o)->print_json(os);
    } else if (auto l = std::get_if<std::shared_ptr<const std::vector<Report>>>(&v)) {
      os << '[';
      for (std::size_t k = 0; k < (*l)->size(); ++k) {
        os << (lines ? (k ? ",\n  " : "\n  ") : (k ? ", " : ""));
        (**l)[k].print_json(os);
      }
      os << (lines ? "\n ]" : "]");
    } else {
      os << scalar_text(v, true);
    }
  }
  for (std::size_t t = 0; t < tables_.size(); ++t) {
    const Table& tb = tables_[t];
    os << (items_.empty() && t == 0 ? "" : (lines ? ",\n " : ", ")) << json_quote(tb.key) << ": [";
    for (std::size_t r = 0; r < tb.rows.size(); ++r) {
      os << (r ? ", " : "") << '{';
      for (std::size_t c = 0; c < tb.columns.size(); ++c)
        os << (c ? ", " : "") << json_quote(tb.columns[c]) << ": " << format_double(tb.rows[r][c]);
      os << '}';
    }
    os << ']';
  }
  os << '}';
}

void Report::print_text(std::ostream& os, const std::string& indent) const {
  std::size_t width = 0;
  for (const auto& [k, v] : items_) width = std::max(width, k.size());
  for (const auto& [k, v] : items_) {
    if (auto o = std::get_if<std::shared_ptr<const Report>>(&v)) {
      os << indent << k << ":\n";
      (*o)->print_text(os, indent + "  ");
    } else if (auto l = std::get_if<std::shared_ptr<const std::vector<Report>>>(&v)) {
      os << indent << k << ":\n";
      for (const Report& r : **l) {
        os << indent << " ";
        for (const auto& [rk, rv] : r.items_) os << ' ' << rk << '=' << scalar_text(rv, false);
        os << '\n';
      }
    } else {
      os << indent << k << std::string(width + 2 - k.size(), ' ') << scalar_text(v, false) << '\n';
    }
  }
  for (const Table& tb : tables_) {
    os << '\n' << indent << tb.key << ":\n";
    for (const auto& c : tb.columns) os << std::setw(15) << c;
    os << '\n';
    for (const auto& r : tb.rows) {
      for (double v : r) os << std::setw(15) << format_g(v, 6);
      os << '\n';
    }
  }
}

void Report::print_json_lines(std::ostream& os) const {
  print_json(os, true);
  os << '\n';
}

void Report::print(std::ostream& os, bool json) const {
  if (json) {
    print_json(os);
    os << '\n';
    return;
  }
  print_text(os, "");
}

}  // namespace stc::app
