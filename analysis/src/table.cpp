// Private reader helpers: the lines of a file or of text in memory, and the checks shared by
// every format.
#include "table.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wavetank::analysis::detail {

// The line rules of fast-cpp-csv-parser's io::LineReader (a UTF-8 BOM skipped, lines split at
// '\n', one trailing '\r' removed, a last line without '\n' kept), in one pass over the text.
// LineReader itself allocates a 48 MB buffer per file, which made the readers 250 times slower
// under AddressSanitizer (fuzzing) and silently cut a line at a NUL byte; here a NUL byte is an
// error naming the line (a binary file read as text).
std::vector<Line> read_lines(const std::string& name, const std::string* text) {
  std::string file_text;
  if (!text) {
    if (std::filesystem::is_directory(name))
      throw std::runtime_error(name + ": is a folder, not a file");
    std::ifstream in(name, std::ios::binary);
    if (!in)
      throw std::runtime_error(name + ": cannot open the file (" + std::strerror(errno) + ")");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw std::runtime_error(name + ": read error");
    file_text = ss.str();
    text = &file_text;
  }
  const std::string& t = *text;
  std::vector<Line> lines;
  std::size_t b = t.size() >= 3 && t.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  unsigned number = 0;
  while (b < t.size()) {
    std::size_t e = t.find('\n', b);
    const std::size_t next = e == std::string::npos ? t.size() : e + 1;
    if (e == std::string::npos) e = t.size();
    ++number;
    std::size_t end = e;
    if (end > b && t[end - 1] == '\r') --end;
    if (const void* nul = std::memchr(t.data() + b, '\0', end - b))
      fail(name, number,
           static_cast<std::size_t>(static_cast<const char*>(nul) - (t.data() + b)) + 1,
           "a NUL byte: this is not a text file");
    lines.push_back({number, t.substr(b, end - b)});
    b = next;
  }
  return lines;
}

void fail(const std::string& name, unsigned line, std::size_t column, const std::string& msg) {
  throw std::runtime_error(name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                           msg);
}

namespace {
bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
}  // namespace

std::vector<std::string> split(const std::string& line, char delim,
                               std::vector<std::size_t>* starts) {
  std::vector<std::string> out;
  if (starts) starts->clear();
  const std::size_t n = line.size();
  std::size_t i = 0;
  if (delim == ' ') {
    while (i < n) {
      while (i < n && blank(line[i])) ++i;
      if (i >= n) break;
      const std::size_t b = i;
      while (i < n && !blank(line[i])) ++i;
      out.push_back(line.substr(b, i - b));
      if (starts) starts->push_back(b + 1);
    }
    return out;
  }
  while (true) {
    std::size_t e = line.find(delim, i);
    if (e == std::string::npos) e = n;
    std::size_t b = i;
    std::size_t f = e;
    while (b < f && blank(line[b])) ++b;
    while (f > b && blank(line[f - 1])) --f;
    std::string cell = line.substr(b, f - b);
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"')
      cell = cell.substr(1, cell.size() - 2);
    out.push_back(cell);
    if (starts) starts->push_back(b + 1);
    if (e >= n) break;
    i = e + 1;
  }
  return out;
}

std::optional<double> parse_number(std::string field, bool comma_decimal) {
  if (comma_decimal) {
    for (char& c : field)
      if (c == ',') c = '.';
  }
  if (field.empty()) return std::nullopt;
  const char* b = field.data();
  const char* e = b + field.size();
  if (*b == '+') ++b;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ptr != e) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return std::nullopt;
  if (ec != std::errc()) return std::nullopt;
  return v;
}

void split_name_unit(const std::string& cell, std::string& name, std::string& unit) {
  name = cell;
  unit.clear();
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    const auto o = cell.rfind(open);
    if (o != std::string::npos && !cell.empty() && cell.back() == close && o > 0) {
      unit = cell.substr(o + 1, cell.size() - o - 2);
      std::size_t f = o;
      while (f > 0 && blank(cell[f - 1])) --f;
      name = cell.substr(0, f);
      return;
    }
  }
}

bool iequals(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

void parse_rows(const std::string& name, const std::vector<Line>& lines, std::size_t first,
                char delim, bool comma_decimal, bool sentinel_check, Table& table,
                std::size_t bool_col, const std::vector<bool>* numeric) {
  const std::size_t ncol = table.names.size();
  std::vector<std::size_t> starts;
  for (std::size_t li = first; li < lines.size(); ++li) {
    const Line& line = lines[li];
    if (line.text.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank line
    const auto fields = split(line.text, delim, &starts);
    if (fields.size() != ncol) {
      const std::size_t col = std::min(fields.size(), ncol) + 1;
      // A row split by another delimiter than the header's (a ';' export under a ',' header)
      // is the usual cause: say so.
      std::string hint;
      for (const char d : {',', ';', '\t'})
        if (d != delim && line.text.find(d) != std::string::npos)
          hint = std::string("; the header is split at '") +
                 (delim == '\t' ? "\\t" : std::string(1, delim)) + "' but this row holds '" +
                 (d == '\t' ? "\\t" : std::string(1, d)) +
                 "': expected one delimiter throughout the file";
      fail(name, line.number, col,
           "ragged row: " + std::to_string(fields.size()) + " fields where the header has " +
               std::to_string(ncol) + hint);
    }
    std::vector<double> row(ncol);
    for (std::size_t c = 0; c < ncol; ++c) {
      if (c == bool_col) {
        if (iequals(fields[c], "true") || fields[c] == "1") {
          row[c] = 1.0;
        } else if (iequals(fields[c], "false") || fields[c] == "0") {
          row[c] = 0.0;
        } else {
          fail(name, line.number, c + 1,
               "'" + fields[c] + "' is not True/False in column " + std::to_string(c + 1) + " ('" +
                   table.names[c] + "')");
        }
        continue;
      }
      const auto v = parse_number(fields[c], comma_decimal);
      if (!v && numeric && !(*numeric)[c]) {  // a text column nobody reads
        row[c] = std::nan("");
        continue;
      }
      const std::string where =
          " in column " + std::to_string(c + 1) + " ('" + table.names[c] + "')";
      if (!v)
        fail(name, line.number, c + 1,
             "'" + fields[c] + "' is not a number" + where +
                 (!comma_decimal && parse_number(fields[c], true)
                      ? " (a decimal comma? the file's numbers need the decimal-comma option, "
                        "--decimal-comma on the command line)"
                      : ""));
      if (!std::isfinite(*v))
        fail(name, line.number, c + 1, "'" + fields[c] + "' is not a finite number" + where);
      if (sentinel_check && *v <= -3.4e38) {
        fail(name, line.number, c + 1,
             "DualSPHysics no-data value " + fields[c] + where +
                 " (the gauge found no fluid at this time)");
      }
      row[c] = *v;
    }
    table.rows.push_back(std::move(row));
    table.row_lines.push_back(line.number);
    table.row_starts.push_back(starts);
  }
  if (table.rows.empty()) {
    const unsigned at = lines.empty() ? 1 : lines.back().number;
    fail(name, at, 1, "no data rows");
  }
}

TimeSeries build_series(const std::string& name, const Table& table, std::size_t time_col,
                        const std::vector<std::size_t>& keep, double time_scale) {
  TimeSeries ts;
  ts.source = name;
  ts.time.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const double t = table.rows[r][time_col] * time_scale;
    if (r > 0 && !(t > ts.time.back())) {
      fail(name, table.row_lines[r], time_col + 1,
           "time " + std::to_string(t) + " s is not after " + std::to_string(ts.time.back()) +
               " s on line " + std::to_string(table.row_lines[r - 1]) +
               " (time must increase strictly)");
    }
    ts.time.push_back(t);
  }
  for (std::size_t c : keep) {
    Channel ch;
    ch.name = table.names[c];
    ch.unit = c < table.units.size() ? table.units[c] : "";
    ch.values.reserve(table.rows.size());
    for (const auto& row : table.rows) ch.values.push_back(row[c]);
    ts.channels.push_back(std::move(ch));
  }
  if (ts.time.size() < 2)
    fail(name, table.row_lines.front(), 1, "only one data row; need 2 or more");
  return ts;
}

}  // namespace wavetank::analysis::detail
