#pragma once
// Range checks of command-line values that say what is wrong in words (CLI11's own
// PositiveNumber prints "Value 0 not in range 0.000000 to 1.79769e+308"). A failed check is
// bad input: "--nev: must be a positive integer, got 0", exit status 2.
#include <CLI/CLI.hpp>

namespace granet::apps {

/// An integer >= 1.
CLI::Validator positive_integer();
/// A finite number > 0.
CLI::Validator positive_number();

}  // namespace granet::apps
