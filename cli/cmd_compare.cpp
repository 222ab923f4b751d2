// `wavetank compare`: agreement of series (theory vs SPH vs experiment): lag, amplitude ratio,
// phase error, RMSE, NRMSE, correlation, Willmott skill, drift rates. The first series is the
// reference; every other one is compared with it.
#include <memory>
#include <string>

#include <fmt/core.h>

#include "analysis_options.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "wavetank/analysis/compare.hpp"
#include "wavetank/analysis/report.hpp"

namespace wavetank::cli {

namespace an = wavetank::analysis;

namespace {
struct CompareCmd {
  std::vector<std::string> specs;
  SeriesInput in;
  std::optional<double> period;
  std::optional<double> max_lag;
  std::string csv;
  std::string report;
  bool json = false;
};

struct Loaded {
  std::string spec;
  std::string label;
  an::Signal s;
  std::string unit;
};

Loaded load(const std::string& spec, const SeriesInput& in) {
  // FILE:COLUMN, split at the last ':' when what follows names a column of the file.
  std::string file = spec, col;
  const auto c = spec.rfind(':');
  if (c != std::string::npos && c > 0) {
    file = spec.substr(0, c);
    col = spec.substr(c + 1);
  }
  const an::TimeSeries ts = load_series(file, in);
  const an::Channel* ch = nullptr;
  an::Signal s = signal_of(ts, col, std::nullopt, &ch);
  return {spec, file + ":" + ch->name, std::move(s), ch->unit};
}

void run_compare(const CompareCmd& o) {
  if (o.specs.size() < 2) throw UsageError("compare: give at least two series, FILE:COLUMN each");
  const auto win = parse_window(o.in.window);
  std::vector<Loaded> series;
  for (const auto& s : o.specs) series.push_back(load(s, o.in));
  an::CompareOptions co;
  if (win) {
    co.t0 = win->first;
    co.t1 = win->second;
  }
  co.period = o.period;
  co.max_lag = o.max_lag;
  nlohmann::json pairs = nlohmann::json::array();
  std::vector<an::ComparisonMetrics> ms;
  for (std::size_t i = 1; i < series.size(); ++i) {
    const an::ComparisonMetrics m = an::compare(series[0].s, series[i].s, co);
    ms.push_back(m);
    pairs.push_back({{"reference", series[0].label},
                     {"model", series[i].label},
                     {"window", {m.t0, m.t1}},
                     {"samples", m.samples},
                     {"period", m.period},
                     {"lag", m.lag},
                     {"amplitude_ratio", m.amplitude_ratio},
                     {"phase_error_deg", m.phase_error_deg},
                     {"phase_error_fraction", m.phase_error_fraction},
                     {"rmse", m.rmse},
                     {"nrmse", m.nrmse},
                     {"correlation", m.correlation},
                     {"skill", m.skill},
                     {"drift_rate_reference", m.drift_rate_reference},
                     {"drift_rate_model", m.drift_rate_model},
                     {"resampled", m.resampled},
                     {"warnings", m.warnings}});
  }
  const std::string unit = series[0].unit.empty() ? "unit" : series[0].unit;
  if (!o.csv.empty()) {
    auto out = open_csv(o.csv);
    out << "model [-],lag [s],amplitude_ratio [-],phase_error [deg],rmse [" << unit
        << "],nrmse [-],correlation [-],skill [-],drift_rate_reference [" << unit
        << "/s],drift_rate_model [" << unit << "/s]\n";
    for (std::size_t i = 0; i < ms.size(); ++i) {
      const auto& m = ms[i];
      out << '"' << series[i + 1].label << "\"," << m.lag << ',' << m.amplitude_ratio << ','
          << m.phase_error_deg << ',' << m.rmse << ',' << m.nrmse << ',' << m.correlation << ','
          << m.skill << ',' << m.drift_rate_reference << ',' << m.drift_rate_model << '\n';
    }
  }
  if (!o.report.empty()) {
    fmt::print(stderr, "wavetank: compare: writing the report to {} (gnuplot)\n", o.report);
    an::Figure f{"series", "Series in the comparison window", "t [s]", "[" + unit + "]", {}};
    for (const auto& s : series) {
      const auto w = an::window(s.s.t, s.s.x, ms.front().t0, ms.front().t1);
      f.add({s.label, w.t, w.x, "lines"});
    }
    an::Table t{"Metrics against " + series[0].label,
                {"model", "lag [s]", "amplitude ratio", "phase [deg]", "RMSE [" + unit + "]",
                 "NRMSE", "r", "skill"},
                {}};
    for (std::size_t i = 0; i < ms.size(); ++i) {
      const auto& m = ms[i];
      t.rows.push_back({series[i + 1].label, fmt::format("{:.4f}", m.lag),
                        fmt::format("{:.3f}", m.amplitude_ratio),
                        fmt::format("{:.1f}", m.phase_error_deg), fmt::format("{:.4g}", m.rmse),
                        fmt::format("{:.3f}", m.nrmse), fmt::format("{:.3f}", m.correlation),
                        fmt::format("{:.3f}", m.skill)});
    }
    an::Report("Comparison")
        .add_section("Series")
        .add_figure(f)
        .add_table(t)
        .write(o.report, {an::default_gnuplot()});
  }
  if (o.json) {
    // The metrics in the reference series' unit (rmse) and per second (drift rates).
    const std::string u = series[0].unit.empty() ? "unit of the series" : series[0].unit;
    print_json({{"reference", series[0].label}, {"pairs", pairs}},
               {{"window", "s"},
                {"samples", "1"},
                {"period", "s"},
                {"lag", "s"},
                {"amplitude_ratio", "1"},
                {"phase_error_deg", "deg"},
                {"phase_error_fraction", "1"},
                {"rmse", u},
                {"nrmse", "1"},
                {"correlation", "1"},
                {"skill", "1"},
                {"drift_rate_reference", u + "/s"},
                {"drift_rate_model", u + "/s"}});
    return;
  }
  for (const auto& m : ms) print_warnings(m.warnings);
  fmt::print("reference {} (window {:.3f}..{:.3f} s, period {:.4f} s)\n", series[0].label, ms[0].t0,
             ms[0].t1, ms[0].period);
  fmt::print("  {:<32}{:>9}{:>8}{:>9}{:>11}{:>7}{:>7}{:>7}\n", "model", "lag [s]", "A ratio",
             "phase", "RMSE", "NRMSE", "r", "skill");
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const auto& m = ms[i];
    fmt::print("  {:<32}{:>9.4f}{:>8.3f}{:>8.1f}°{:>11.4g}{:>7.3f}{:>7.3f}{:>7.3f}\n",
               series[i + 1].label, m.lag, m.amplitude_ratio, m.phase_error_deg, m.rmse, m.nrmse,
               m.correlation, m.skill);
  }
}
}  // namespace

void add_compare(CLI::App& app) {
  auto o = std::make_shared<CompareCmd>();
  CLI::App* sub =
      app.add_subcommand("compare", "Compare series: lag, amplitude, phase, RMSE, skill");
  sub->add_option("SERIES", o->specs, "FILE:COLUMN ... (the first is the reference)")
      ->required()
      ->expected(2, -1);
  add_series_input_options(sub, o->in);
  sub->add_option("--period", o->period,
                  "Period for amplitude and phase [s] (default: reference's Tp)");
  sub->add_option("--max-lag", o->max_lag, "Largest lag searched [s] (default: half the period)");
  sub->add_option("--csv", o->csv, "Write the metrics table to this CSV");
  sub->add_option("--report", o->report, "Write an HTML report with figures to this folder");
  sub->add_flag("--json", o->json, "Print one JSON object (SI units)");
  sub->footer(
      "Example:\n  wavetank compare experiment.csv:heave sph/FloatingInfo.csv:Heave theory.csv:eta "
      "--window 5,12 --period 0.9 --json");
  sub->callback([o] { run_compare(*o); });
}

}  // namespace wavetank::cli
