// Command-line checks CLI11 does not phrase as a user needs: integers that are not
// integers, numbers out of range (CLI11 passes NaN and prints DBL_MAX in full), and
// subcommands that do not exist.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::app {

// An integer option in [lo, hi]: "abc" and "12.5" are "not an integer", 0 for a width
// "not in range 1 to 16384".
CLI::Validator integerIn(std::int64_t lo, std::int64_t hi);

// A number option in [lo, hi]: "nan" and "abc" are "not a number", 2 for a fraction "not
// in range 0 to 1", and so are inf and what does not fit a double (1e400, 1e-400).
CLI::Validator numberIn(double lo, double hi);

// "unknown subcommand bogus (subcommands: capture, view, shader, info)" when the words
// before the first option name no subcommand of `app` (or of the one they lead to).
std::optional<std::string> unknownSubcommand(const CLI::App& app, const std::vector<std::string>& args);

}  // namespace vkphong::app
