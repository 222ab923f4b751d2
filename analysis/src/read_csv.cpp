// Generic delimited-text reader: delimiter detection, header names, optional units row,
// columns by name or index.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "table.hpp"
#include "wavetank/analysis/readers.hpp"

namespace wavetank::analysis {

namespace {
using detail::Line;

char detect_delimiter(const std::string& header) {
  std::size_t best = 0;
  char d = ',';
  for (char c : {';', '\t', ','}) {
    const auto n = static_cast<std::size_t>(std::count(header.begin(), header.end(), c));
    if (n > best) {
      best = n;
      d = c;
    }
  }
  return d;
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

std::size_t find_column(const std::string& name, const detail::Table& t, const std::string& spec,
                        unsigned header_line) {
  for (std::size_t i = 0; i < t.names.size(); ++i)
    if (t.names[i] == spec) return i;
  for (std::size_t i = 0; i < t.names.size(); ++i)
    if (detail::iequals(t.names[i], spec) ||
        detail::iequals(t.names[i] + " [" + t.units[i] + "]", spec))
      return i;
  if (all_digits(spec)) {
    const std::size_t i = std::stoul(spec);
    if (i < t.names.size()) return i;
  }
  std::string avail;
  for (const auto& n : t.names) avail += (avail.empty() ? "'" : ", '") + n + "'";
  detail::fail(name, header_line, 1, "no column '" + spec + "' (columns: " + avail + ")");
}

TimeSeries read_csv_lines(const std::string& name, const std::vector<Line>& all_lines,
                          const CsvOptions& o) {
  // '#' comment lines, wherever they are (line numbers in messages stay the file's).
  std::vector<Line> lines;
  std::size_t comments = 0;
  for (const auto& l : all_lines) {
    const auto c = l.text.find_first_not_of(" \t\r");
    if (c != std::string::npos && l.text[c] == '#')
      ++comments;
    else
      lines.push_back(l);
  }
  std::size_t h = 0;
  while (h < lines.size() && lines[h].text.find_first_not_of(" \t\r") == std::string::npos) ++h;
  if (h >= lines.size()) detail::fail(name, 1, 1, "empty file (no header line)");
  const Line& header = lines[h];
  const char delim = o.delimiter ? o.delimiter : detect_delimiter(header.text);
  if (o.decimal_comma && delim == ',')
    detail::fail(name, header.number, 1,
                 "a decimal comma needs ';' or a tab between the columns, and this header is "
                 "split at ','");
  detail::Table t;
  const auto cells = detail::split(header.text, delim);
  for (const auto& c : cells) {
    std::string n, u;
    detail::split_name_unit(c, n, u);
    t.names.push_back(n);
    t.units.push_back(u);
  }
  std::size_t first = h + 1;
  bool units_row = o.units_row == CsvOptions::UnitsRow::present;
  if (o.units_row == CsvOptions::UnitsRow::detect && first < lines.size()) {
    const auto next = detail::split(lines[first].text, delim);
    units_row = next.size() == cells.size() &&
                std::none_of(next.begin(), next.end(), [](const std::string& f) {
                  return detail::parse_number(f).has_value() || f.empty();
                });
  }
  if (units_row) {
    if (first >= lines.size()) detail::fail(name, header.number, 1, "units row missing");
    const auto u = detail::split(lines[first].text, delim);
    if (u.size() != cells.size()) {
      detail::fail(name, lines[first].number, std::min(u.size(), cells.size()) + 1,
                   "units row has " + std::to_string(u.size()) + " cells where the header has " +
                       std::to_string(cells.size()));
    }
    for (std::size_t i = 0; i < u.size(); ++i) {
      std::string unit = u[i];
      if (unit.size() >= 2 && (unit.front() == '[' || unit.front() == '('))
        unit = unit.substr(1, unit.size() - 2);
      t.units[i] = unit;
    }
    ++first;
  }
  std::size_t time_col = 0;
  if (!o.time_column.empty()) {
    time_col = find_column(name, t, o.time_column, header.number);
  } else {
    for (std::size_t i = 0; i < t.names.size(); ++i) {
      if (detail::iequals(t.names[i], "time") || detail::iequals(t.names[i], "t")) {
        time_col = i;
        break;
      }
    }
  }
  // The columns read must be numbers; with none asked for, every column whose first data
  // row is numeric (a text column, such as a tracker's status, is left out and said).
  std::vector<std::size_t> keep;
  std::vector<std::string> text_columns;
  if (o.columns.empty()) {
    std::vector<std::string> row1;
    for (std::size_t i = first; i < lines.size() && row1.empty(); ++i)
      if (lines[i].text.find_first_not_of(" \t\r") != std::string::npos)
        row1 = detail::split(lines[i].text, delim);
    for (std::size_t i = 0; i < t.names.size(); ++i) {
      if (i == time_col) continue;
      // A number with a decimal comma is a number in the wrong locale, not text: kept, so
      // that the rows' parse says so.
      if (i < row1.size() && !row1[i].empty() &&
          !detail::parse_number(row1[i], o.decimal_comma).has_value() &&
          !detail::parse_number(row1[i], true).has_value())
        text_columns.push_back(t.names[i]);
      else
        keep.push_back(i);
    }
  } else {
    for (const auto& spec : o.columns) keep.push_back(find_column(name, t, spec, header.number));
  }
  std::vector<bool> numeric(t.names.size(), false);
  numeric[time_col] = true;
  for (auto k : keep) numeric[k] = true;
  detail::parse_rows(name, lines, first, delim, o.decimal_comma, false, t,
                     static_cast<std::size_t>(-1), &numeric);
  TimeSeries ts = detail::build_series(name, t, time_col, keep, o.time_scale);
  ts.format = "csv";
  if (comments) ts.notes.push_back("csv: " + std::to_string(comments) + " '#' comment lines");
  for (const auto& c : text_columns)
    ts.notes.push_back("csv: column '" + c + "' holds text: not a channel");
  ts.notes.push_back(
      std::string("csv: delimiter '") +
      (delim == '\t' ? std::string("\\t") : std::string(1, delim)) + "', time column '" +
      t.names[time_col] + "'" +
      (units_row ? ", units row on line " + std::to_string(lines[h + 1].number) : "") +
      (o.decimal_comma ? ", decimal comma" : ""));
  return ts;
}
}  // namespace

TimeSeries read_csv(const std::string& path, const CsvOptions& options) {
  return read_csv_lines(path, detail::read_lines(path, nullptr), options);
}

TimeSeries read_csv_text(const std::string& name, const std::string& text,
                         const CsvOptions& options) {
  return read_csv_lines(name, detail::read_lines(name, &text), options);
}

}  // namespace wavetank::analysis
