#include "sim/gas/checks.hpp"

#include <cstdio>

namespace stc::sim::gas {

void throw_out_of_range(const char* name, double value, const std::string& expected) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  throw InputError(name, std::string(buf) + " is out of range; expected " + expected);
}

}  // namespace stc::sim::gas
