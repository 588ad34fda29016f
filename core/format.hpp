#pragma once
// Numbers as text, in the two forms stc writes: the shortest decimal that reads back to the same double (files
// for machines: YAML, JSON), and printf's %g with a chosen number of significant digits (17: every digit a double
// holds, in CSV exports and campaign overrides; 10: values in error messages; 6: tables for people).
#include <charconv>
#include <cstdio>
#include <string>

namespace stc {

inline std::string format_shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// Text made one line for an error message: a control character (a newline or a NUL in a garbled input echoed
/// back) is written as \xNN, so that every refusal stays the one line the command line promises.
inline std::string one_line(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
      continue;
    }
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", u);
    out += buf;
  }
  return out;
}

inline std::string format_g(double v, int significant_digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, v);
  return buf;
}

}  // namespace stc
