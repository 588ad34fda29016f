#pragma once
// Shared test helper: `f()` must throw an stc::InputError naming `param` and saying what was expected.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"

namespace stc::testing {

template <class F>
void expect_input_error(F&& f, const std::string& param) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << param;
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), param) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
  }
}

}  // namespace stc::testing
