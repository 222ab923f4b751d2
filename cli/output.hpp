// Shared output helpers of the CLI: the JSON document printer, CSV writing with a header of
// names and units, warnings on stderr, the usage-error type, and library field names as flags.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace wavetank::cli {

/// A command-line value that is out of range or inconsistent (exit code 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The "schema_version" of every `--json` document (docs/json.md): raised when a key changes
/// meaning or goes away; new keys do not raise it.
inline constexpr int kJsonSchemaVersion = 1;

/// Prints a JSON document on stdout (indented, one trailing newline) with "schema_version"
/// and "units": the SI unit of every numeric key, by key name at any depth ("1" for a
/// dimensionless number or a count; docs/json.md). A NaN or infinite number becomes null, with
/// a line in "notes" naming its key (JSON has no such numbers).
void print_json(nlohmann::json doc, const nlohmann::json& units);

/// Prints "wavetank: warning: MSG" on stderr.
void warn(const std::string& msg);

/// Opens FILE for writing a CSV, creating parent folders; throws with the path on failure.
std::ofstream open_csv(const std::filesystem::path& file);

/// A library field (or argument) and the flag that sets it: {"TrackOptions::roi", "--roi"}.
using FieldFlag = std::pair<std::string_view, std::string_view>;

/// `message` with every field of `fields` replaced by its flag, where it is not the start of a
/// longer name ("TrackOptions::colour" is not replaced inside "TrackOptions::colour_region").
/// Library messages name the option field that holds a value; the command's user knows it by
/// its flag.
std::string with_flags(std::string message, std::span<const FieldFlag> fields);

/// Parses "a,b[,c...]" into exactly `n` numbers (n = 0: any count >= 1); the flag's name is
/// used in the error message.
std::vector<double> parse_numbers(const std::string& text, std::size_t n, const std::string& flag);

}  // namespace wavetank::cli
