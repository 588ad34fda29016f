#pragma once
// The command lines' error text made one line: a control character (a newline or a NUL of a garbled input echoed
// back in a message) is written as \xNN, so that every refusal stays the one line on stderr the exit codes promise.
#include <cstdio>
#include <string>

namespace stc::app {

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

}  // namespace stc::app
