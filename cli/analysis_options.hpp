// Options shared by the analysis subcommands (reflection, decay, compare, spectrum): how to
// read a series file, the time window, FILE:COLUMN specs. Header-only; no logic beyond
// turning flags into library calls.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/core.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "output.hpp"
#include "wavetank/analysis/readers.hpp"
#include "wavetank/analysis/series.hpp"

namespace wavetank::cli {

struct SeriesInput {
  std::string format = "auto";  ///< auto | csv | dsph | dat
  std::string dat_columns;      ///< mapping for .dat files
  std::string time_column;      ///< generic CSV: time column name or index
  std::string window;           ///< "t0,t1" [s]
  bool decimal_comma = false;   ///< CSV: ',' is the decimal mark (';' or tab between columns)
};

inline void add_series_input_options(CLI::App* sub, SeriesInput& in) {
  sub->add_option("--format", in.format, "Input format: auto (by extension/header), csv, dsph, dat")
      ->check(CLI::IsMember({"auto", "csv", "dsph", "dat"}));
  sub->add_option("--dat-columns", in.dat_columns,
                  "Wavemaker .dat column mapping, e.g. time=0,paddle=1:m,eta=2:cm*0.01");
  sub->add_option("--time-column", in.time_column, "CSV: time column (name or 0-based index)");
  sub->add_option("--window", in.window, "Time window t0,t1 [s] (skip the ramp / reflections)");
  sub->add_flag("--decimal-comma", in.decimal_comma,
                "CSV: ',' is the decimal mark (a Spanish or German spreadsheet; columns split at "
                "';' or tabs)");
}

inline analysis::TimeSeries load_series(const std::string& path, const SeriesInput& in) {
  namespace an = analysis;
  an::FileFormat f = an::FileFormat::detect;
  if (in.format == "csv") f = an::FileFormat::csv;
  if (in.format == "dsph") f = an::FileFormat::dualsphysics;
  if (in.format == "dat") f = an::FileFormat::dat;
  an::CsvOptions csv;
  csv.time_column = in.time_column;
  csv.decimal_comma = in.decimal_comma;
  an::DatOptions dat;
  const bool is_dat =
      f == an::FileFormat::dat ||
      (f == an::FileFormat::detect && path.size() > 4 &&
       (path.substr(path.size() - 4) == ".dat" || path.substr(path.size() - 4) == ".DAT"));
  if (is_dat) {
    if (in.dat_columns.empty()) {
      throw UsageError(path +
                       ": a wavemaker .dat needs --dat-columns (e.g. time=0,paddle=1:m,eta=2:m)");
    }
    try {
      dat = an::parse_dat_mapping(in.dat_columns);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--dat-columns: ") + e.what());
    }
  }
  return an::read_series(path, f, csv, dat);
}

inline std::optional<std::pair<double, double>> parse_window(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const auto v = parse_numbers(text, 2, "--window");
  if (!(v[0] < v[1]))
    throw UsageError(fmt::format("--window: t0 = {} s must be below t1 = {} s", v[0], v[1]));
  return std::make_pair(v[0], v[1]);
}

/// The channel `spec` (name or index; empty = the only channel) of `ts`, windowed.
inline analysis::Signal signal_of(const analysis::TimeSeries& ts, const std::string& spec,
                                  const std::optional<std::pair<double, double>>& win,
                                  const analysis::Channel** picked = nullptr) {
  const analysis::Channel* ch = nullptr;
  if (spec.empty()) {
    if (ts.channels.size() != 1) {
      std::string names;
      for (const auto& c : ts.channels) names += (names.empty() ? "" : ", ") + c.name;
      throw UsageError(ts.source + " has " + std::to_string(ts.channels.size()) + " channels (" +
                       names + "): choose one with --column");
    }
    ch = &ts.channels.front();
  } else {
    ch = &ts.select(spec);
  }
  if (picked) *picked = ch;
  if (win) return analysis::window(ts.time, ch->values, win->first, win->second);
  return analysis::Signal{ts.time, ch->values};
}

inline void print_warnings(const std::vector<std::string>& w) {
  for (const auto& s : w) warn(s);
}

inline std::string unit_or(const analysis::Channel& c, const std::string& fallback) {
  return c.unit.empty() ? fallback : c.unit;
}

}  // namespace wavetank::cli
