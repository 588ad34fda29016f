#pragma once
// Shared test helper: the whitespace-separated numbers of a test-vector CSV field ("1.5 -2 3e-4").
#include <sstream>
#include <string>
#include <vector>

namespace stc::testing {

inline std::vector<double> numbers(const std::string& field) {
  std::vector<double> v;
  std::stringstream ss(field);
  for (double x; ss >> x;) v.push_back(x);
  return v;
}

}  // namespace stc::testing
