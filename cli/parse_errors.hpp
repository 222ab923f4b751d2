// CLI11's own parse errors (unknown flag, missing or malformed value) in wavetank's format:
// one line "wavetank: error: SUBCOMMAND: ..." on stderr and exit code 2, the mistyped flag
// named and the closest valid one suggested.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace wavetank::cli {

/// Levenshtein (1966) edit distance between `a` and `b`: insertions, deletions, substitutions.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The entry of `names` closest to `word` by edit distance, or "" when none is close (more
/// than a third of the word's length, at least 2 edits, away).
std::string closest_name(const std::string& word, const std::vector<std::string>& names);

/// Reports `e`, raised by `app.parse`, and returns the exit code: 0 for --help and --version
/// (CLI11 prints them), 2 for every usage error.
int report_parse_error(CLI::App& app, const CLI::ParseError& e);

}  // namespace wavetank::cli
