// Private helpers of the readers: lines of a file or of text (LineReader's rules), field
// splitting, number parsing and the "FILE:LINE:COLUMN: message" errors.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "wavetank/analysis/series.hpp"

namespace wavetank::analysis::detail {

struct Line {
  unsigned number = 0;  ///< 1-based line number in the file
  std::string text;     ///< without the line end
};

/// All lines of a file (path) or of text in memory (when `text` is given).
std::vector<Line> read_lines(const std::string& name, const std::string* text);

/// Throws std::runtime_error("NAME:LINE:COLUMN: MSG").
[[noreturn]] void fail(const std::string& name, unsigned line, std::size_t column,
                       const std::string& msg);

/// Splits a line at `delim`; delim ' ' splits at runs of blanks/tabs. Fields are trimmed and
/// a pair of surrounding double quotes is removed. Also returns the 1-based character column
/// where each field starts (for messages).
std::vector<std::string> split(const std::string& line, char delim,
                               std::vector<std::size_t>* starts = nullptr);

/// Parses a whole field as a number (comma_decimal: ',' is the decimal mark). nullopt when it
/// is not a number; NaN/inf are returned as parsed (the caller rejects them).
std::optional<double> parse_number(std::string field, bool comma_decimal = false);

/// Splits "name [unit]" or "name (unit)" into its parts (unit empty when absent).
void split_name_unit(const std::string& cell, std::string& name, std::string& unit);

bool iequals(const std::string& a, const std::string& b);

/// A parsed table: one header (names, units) and numeric rows with their line numbers.
struct Table {
  std::vector<std::string> names;
  std::vector<std::string> units;
  std::vector<std::vector<double>> rows;
  std::vector<unsigned> row_lines;
  std::vector<std::vector<std::size_t>> row_starts;  ///< character column of each field
};

/// Parses the numeric rows of lines[first..] into `table` (names already set), checking field
/// counts, numbers and finiteness. `sentinel_check` rejects DualSPHysics's no-data value.
/// Column `bool_col` (if < names.size()) holds True/False, stored as 1/0.
/// `numeric` (when given, one flag per column) marks the columns that must be numbers; the
/// others are stored as NaN when they hold text.
void parse_rows(const std::string& name, const std::vector<Line>& lines, std::size_t first,
                char delim, bool comma_decimal, bool sentinel_check, Table& table,
                std::size_t bool_col = static_cast<std::size_t>(-1),
                const std::vector<bool>* numeric = nullptr);

/// Builds the series from table column `time_col` and the channel columns `keep`, checking that
/// time increases strictly (error at the offending line).
TimeSeries build_series(const std::string& name, const Table& table, std::size_t time_col,
                        const std::vector<std::size_t>& keep, double time_scale);

}  // namespace wavetank::analysis::detail
