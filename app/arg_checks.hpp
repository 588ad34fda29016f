#pragma once
// The command line's checks of numeric and file arguments, as CLI11 validators: they run on the argument's text
// before it is converted, so a refusal is a CLI11 ValidationError naming the option (exit 2, one line) and
// nothing runs. CLI11 itself takes `nan`, `inf` and (for an unsigned option) `-1` as numbers; these do not.
#include <CLI/CLI.hpp>

#include <string>

namespace stc::app {

/// A finite number x with lo <= x <= hi (lo < x when `lo_open`); `range` is how the refusal writes the range
/// ("0 < duration_s <= 600").
CLI::Validator number_in(double lo, double hi, const std::string& range, bool lo_open = false);
/// An integer (no fraction, no exponent, no wrap-around of a negative into an unsigned) with lo <= n <= hi.
CLI::Validator integer_in(long long lo, long long hi);
/// A seed: the scenario's range, 0 <= seed < 2^53 (a seed is written into the run's scenario and read back).
CLI::Validator seed_range();
/// An input file given by path (a run log, a results file): a path that exists must be a regular file, so a
/// directory is refused by name here instead of by the HDF5 library; a missing path is left to the reader, which
/// names it. The text formats' readers check their files themselves (core/input_file.hpp).
CLI::Validator existing_not_directory();

/// Gives every numeric option of `app` and its subcommands that has no range of its own the generic check: a
/// floating option a finite number, an integer option an integer that fits its type (CLI11's type names FLOAT,
/// INT, UINT). Called once the command line is declared, so no option is left unchecked.
void guard_numeric_options(CLI::App& app);

}  // namespace stc::app
