// The wavemaker acquisition .dat (nanoCIEM flume, seed sec. 4.2): whitespace-separated numbers
// (time, paddle position, free-surface level...), possibly with a comma decimal mark and a few
// header lines. Read with an explicit column mapping, never guessed.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "table.hpp"
#include "wavetank/analysis/readers.hpp"

namespace wavetank::analysis {

namespace {
using detail::Line;

bool numeric_line(const std::string& text, bool comma) {
  const auto f = detail::split(text, ' ');
  if (f.empty()) return false;
  return std::all_of(f.begin(), f.end(), [&](const std::string& s) {
    return detail::parse_number(s, comma).has_value();
  });
}

TimeSeries read_dat_lines(const std::string& name, const std::vector<Line>& lines,
                          const DatOptions& o) {
  if (o.columns.empty()) {
    throw std::invalid_argument(name +
                                ": the .dat reader needs an explicit column mapping "
                                "(e.g. time=0,paddle=1,eta=2)");
  }
  std::size_t first = 0;
  while (first < lines.size() && lines[first].text.find_first_not_of(" \t\r") == std::string::npos)
    ++first;
  if (first >= lines.size()) detail::fail(name, 1, 1, "empty file");
  // Decimal mark.
  bool comma = o.decimal == DatOptions::Decimal::comma;
  if (o.decimal == DatOptions::Decimal::detect) {
    bool any_comma = false, any_point = false;
    for (std::size_t i = first; i < lines.size(); ++i) {
      if (!numeric_line(lines[i].text, true)) continue;
      any_comma = any_comma || lines[i].text.find(',') != std::string::npos;
      any_point = any_point || lines[i].text.find('.') != std::string::npos;
    }
    if (any_comma && any_point) {
      detail::fail(name, lines[first].number, 1,
                   "both ',' and '.' appear in the numbers: give the decimal mark explicitly");
    }
    comma = any_comma;
  }
  // Header lines: the non-numeric lines before the first numeric one.
  std::size_t h = first;
  std::vector<std::string> header;
  while (h < lines.size() && !numeric_line(lines[h].text, comma)) {
    if (lines[h].text.find_first_not_of(" \t\r") != std::string::npos)
      header.push_back(lines[h].text);
    ++h;
  }
  if (h >= lines.size()) {
    // Name the first line that was skipped as a header, and what a data line must look like.
    const detail::Line& l = lines[first];
    std::string why = "is the decimal mark right?";
    if (l.text.find(',') != std::string::npos || l.text.find(';') != std::string::npos)
      why = "fields must be separated by blanks or tabs, not ',' or ';'";
    detail::fail(name, l.number, 1,
                 "no numeric data line: expected lines of numbers separated by blanks after the "
                 "header lines (" +
                     why + ")");
  }
  const std::size_t nfield = detail::split(lines[h].text, ' ').size();
  detail::Table t;
  for (std::size_t i = 0; i < nfield; ++i) {
    t.names.push_back("field" + std::to_string(i));
    t.units.push_back("");
  }
  auto check_index = [&](std::size_t idx, const std::string& what) {
    if (idx >= nfield) {
      detail::fail(name, lines[h].number, nfield + 1,
                   what + " mapped to field " + std::to_string(idx) +
                       " but the first data line has " + std::to_string(nfield) + " fields (0.." +
                       std::to_string(nfield - 1) + ")");
    }
  };
  check_index(o.time_index, "time");
  for (const auto& c : o.columns) check_index(c.index, "'" + c.name + "'");
  t.names[o.time_index] = "time";
  for (const auto& c : o.columns) {
    t.names[c.index] = c.name;
    t.units[c.index] = c.unit;
  }
  detail::parse_rows(name, lines, h, ' ', comma, false, t);
  std::vector<std::size_t> keep;
  for (const auto& c : o.columns) keep.push_back(c.index);
  TimeSeries ts = detail::build_series(name, t, o.time_index, keep, o.time_scale);
  for (std::size_t k = 0; k < o.columns.size(); ++k)
    for (double& v : ts.channels[k].values) v *= o.columns[k].scale;
  ts.format = "dat";
  ts.notes.push_back("wavemaker .dat: " + std::to_string(header.size()) + " header line(s), " +
                     (comma ? "comma" : "point") + " decimal mark, " + std::to_string(nfield) +
                     " fields per line");
  for (const auto& l : header) ts.notes.push_back("header: " + l);
  return ts;
}
}  // namespace

TimeSeries read_wavemaker_dat(const std::string& path, const DatOptions& options) {
  return read_dat_lines(path, detail::read_lines(path, nullptr), options);
}

TimeSeries read_wavemaker_dat_text(const std::string& name, const std::string& text,
                                   const DatOptions& options) {
  return read_dat_lines(name, detail::read_lines(name, &text), options);
}

DatOptions parse_dat_mapping(const std::string& text) {
  DatOptions o;
  bool have_time = false;
  for (const auto& item : detail::split(text, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("column mapping '" + text + "': item '" + item +
                                  "' is not name=index[:unit][*scale]");
    }
    DatColumn c;
    c.name = item.substr(0, eq);
    std::string rest = item.substr(eq + 1);
    const auto star = rest.find('*');
    if (star != std::string::npos) {
      const auto s = detail::parse_number(rest.substr(star + 1));
      if (!s || !std::isfinite(*s))
        throw std::invalid_argument("column mapping: bad scale in '" + item +
                                    "' (expected a finite number)");
      c.scale = *s;
      rest = rest.substr(0, star);
    }
    const auto colon = rest.find(':');
    if (colon != std::string::npos) {
      c.unit = rest.substr(colon + 1);
      rest = rest.substr(0, colon);
    }
    const auto idx = detail::parse_number(rest);
    // Range first: casting a double beyond size_t (1e34) is undefined behaviour (fuzz_dat).
    if (!idx || !(*idx >= 0.0) || *idx > 1e6 || *idx != std::floor(*idx)) {
      throw std::invalid_argument("column mapping: '" + rest + "' in '" + item +
                                  "' is not a zero-based field number");
    }
    c.index = static_cast<std::size_t>(*idx);
    if (c.name == "time") {
      o.time_index = c.index;
      o.time_scale = c.scale;
      have_time = true;
    } else {
      o.columns.push_back(c);
    }
  }
  if (!have_time) throw std::invalid_argument("column mapping '" + text + "' has no time=INDEX");
  if (o.columns.empty())
    throw std::invalid_argument("column mapping '" + text + "' has no channel");
  return o;
}

TimeSeries read_series(const std::string& path, FileFormat format, const CsvOptions& csv,
                       const DatOptions& dat) {
  if (format == FileFormat::detect) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (detail::iequals(ext, ".dat")) {
      format = FileFormat::dat;
    } else {
      const auto lines = detail::read_lines(path, nullptr);
      format = FileFormat::csv;
      for (const auto& l : lines) {
        if (l.text.find_first_not_of(" \t\r") == std::string::npos) continue;
        // DualSPHysics writes ';' tables with a "time [s]" column, or MeasureTool Pos lines.
        std::string low = l.text;
        for (char& ch : low) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        const bool semi = low.find(';') != std::string::npos;
        if (semi &&
            (low.find("time [s]") != std::string::npos || low.find(";pos") != std::string::npos))
          format = FileFormat::dualsphysics;
        break;
      }
    }
  }
  switch (format) {
    case FileFormat::dat:
      return read_wavemaker_dat(path, dat);
    case FileFormat::dualsphysics:
      return read_dualsphysics(path);
    default:
      return read_csv(path, csv);
  }
}

}  // namespace wavetank::analysis
