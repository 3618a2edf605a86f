// Checks of option values with one style of message for every option:
// "--vmax: must be a number > 0, not "-1"" (the option, what is allowed,
// the value given). CLI11 prefixes the option's name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace stplan::cli {

/// A finite number > 0.
CLI::Validator positiveNumber();
/// A finite number >= 0.
CLI::Validator nonNegativeNumber();
/// An integer within [lo, hi] (written without sign tricks: "-1" is not 2^64 - 1).
CLI::Validator integerIn(std::int64_t lo, std::int64_t hi);
/// An unsigned 64-bit integer (a seed).
CLI::Validator unsignedInteger();
/// One of `choices` (listed once: in the message, not again in --help).
CLI::Validator oneOf(const std::vector<std::string>& choices);

/// The subcommand nearest to a mistyped `name` (edit distance), "" when
/// none is close.
std::string nearestName(const std::string& name, const std::vector<std::string>& names);

}  // namespace stplan::cli
