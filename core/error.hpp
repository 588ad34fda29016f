#pragma once
// Error types shared by every layer. An InputError is the user's fault (a bad argument or parameter): the
// command line reports it in one line and exits 2, before anything runs. Anything else escaping a
// command is a failure while running (exit 1).
#include <cstdio>
#include <stdexcept>
#include <string>
#include "core/format.hpp"

namespace stc {

class InputError : public std::invalid_argument {
 public:
  /// `param` names the offending argument or key in snake_case (`p0_psia`; the command line shows it as
  /// `--p0-psia`); `message` says what was wrong and what was expected.
  InputError(std::string param, const std::string& message)
      : std::invalid_argument(param + ": " + message), param_(std::move(param)), message_(message) {}

  const std::string& param() const noexcept { return param_; }
  const std::string& message() const noexcept { return message_; }

 private:
  std::string param_;
  std::string message_;
};

/// Throws the InputError every parameter check uses: "<param>: <value> is out of range; expected <range>".
[[noreturn]] inline void throw_out_of_range(const char* param, double value, const std::string& expected) {
  throw InputError(param, format_g(value, 10) + " is out of range; expected " + expected);
}

/// A parameter check: `ok` false → throw_out_of_range.
inline void require_param(bool ok, const char* param, double value, const std::string& expected) {
  if (!ok) throw_out_of_range(param, value, expected);
}

}  // namespace stc
