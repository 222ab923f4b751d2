// `wavetank spectrum`: PSD (Welch or periodogram), Hm0, Tp, Tm01, Tm02, and the zero-crossing
// statistics of one channel.
#include <cmath>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "analysis_options.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "wavetank/analysis/report.hpp"
#include "wavetank/analysis/spectrum.hpp"
#include "wavetank/analysis/waves.hpp"

namespace wavetank::cli {

namespace an = wavetank::analysis;

namespace {
struct SpectrumOptions {
  std::string file;
  std::string column;
  SeriesInput in;
  std::string method = "welch";
  std::string window_function = "hann";
  std::optional<std::size_t> segment;  ///< [samples]; absent: N/4 (at least 16)
  double overlap = 0.5;
  double fmin = 0.0;
  double fmax = INFINITY;
  std::optional<double> period;
  std::string csv;
  std::string report;
  bool json = false;
};

void run_spectrum(const SpectrumOptions& o) {
  // 0 is the library's "N/4"; a length the user gives is taken as written.
  if (o.segment && *o.segment < 8)
    throw UsageError(fmt::format("spectrum: --segment must be >= 8 samples, got {}", *o.segment));
  if (o.segment && o.method == "periodogram")
    throw UsageError("spectrum: --segment is for --method welch (a periodogram has one segment)");
  const an::TimeSeries ts = load_series(o.file, o.in);
  const an::Channel* ch = nullptr;
  const an::Signal s = signal_of(ts, o.column, parse_window(o.in.window), &ch);
  const std::string unit = unit_or(*ch, "unit");
  const an::Window w = an::parse_window(o.window_function);
  const an::Spectrum sp = o.method == "periodogram"
                              ? an::periodogram(s, w)
                              : an::welch(s, o.segment.value_or(0), w, o.overlap);
  const an::SpectralParameters p = an::spectral_parameters(sp, o.fmin, o.fmax);
  std::vector<std::string> warnings = sp.warnings;
  nlohmann::json waves = nullptr;
  try {
    const an::WaveStatistics zc = an::zero_crossing(s, an::Crossing::up);
    waves = {{"count", zc.count}, {"mean_height", zc.mean_height},
             {"h13", zc.h13},     {"hmax", zc.hmax},
             {"h_rms", zc.h_rms}, {"tz", zc.tz},
             {"t13", zc.t13}};
    warnings.insert(warnings.end(), zc.warnings.begin(), zc.warnings.end());
  } catch (const std::invalid_argument& e) {
    warnings.push_back(std::string("zero crossings: ") + e.what());
  }
  nlohmann::json harmonics = nullptr;
  if (o.period) {
    if (!(*o.period > 0.0)) throw UsageError("spectrum: --period must be > 0 s");
    const an::HarmonicFit hf = an::harmonic_fit(s, 1.0 / *o.period, 3);
    harmonics = nlohmann::json::array();
    for (const auto& h : hf.harmonics)
      harmonics.push_back({{"order", h.order},
                           {"frequency", h.frequency},
                           {"amplitude", h.amplitude},
                           {"phase", h.phase}});
  }
  if (!o.csv.empty()) {
    auto out = open_csv(o.csv);
    out << "f [Hz],S [" << unit << "^2/Hz]\n";
    for (std::size_t k = 0; k < sp.frequency.size(); ++k)
      out << sp.frequency[k] << ',' << sp.density[k] << '\n';
  }
  if (!o.report.empty()) {
    fmt::print(stderr, "wavetank: spectrum: writing the report to {} (gnuplot)\n", o.report);
    an::Figure rec{"record",
                   "Record: " + ch->name,
                   "t [s]",
                   ch->name + " [" + unit + "]",
                   {{ch->name, s.t, s.x, "lines"}}};
    an::Figure psd{"psd",
                   "Power spectral density (" + sp.method + ", " + an::to_string(sp.window) + ")",
                   "f [Hz]",
                   "S [" + unit + "^2/Hz]",
                   {}};
    an::Curve c{"S(f)", {}, {}, "lines"};
    for (std::size_t k = 1; k < sp.frequency.size(); ++k) {
      if (sp.density[k] <= 0.0) continue;
      c.x.push_back(sp.frequency[k]);
      c.y.push_back(sp.density[k]);
    }
    psd.add(c);
    psd.logy = true;
    an::Report r("Spectrum of " + o.file + ":" + ch->name);
    r.add_section("Record", fmt::format("{} samples from t = {:.4f} s to {:.4f} s ({}).",
                                        s.t.size(), s.t.front(), s.t.back(), ts.format))
        .add_figure(rec)
        .add_section("Spectrum")
        .add_figure(psd)
        .add_table({"Spectral parameters",
                    {"quantity", "value"},
                    {{"Hm0 [" + unit + "]", fmt::format("{:.6g}", p.hm0)},
                     {"Tp [s]", fmt::format("{:.5g}", p.tp)},
                     {"Tm01 [s]", fmt::format("{:.5g}", p.tm01)},
                     {"Tm02 [s]", fmt::format("{:.5g}", p.tm02)},
                     {"segments", std::to_string(sp.segments)},
                     {"df [Hz]", fmt::format("{:.5g}", sp.df)}}});
    if (!warnings.empty()) r.add_section("Warnings").add_list(warnings);
    r.write(o.report, {an::default_gnuplot()});
  }
  nlohmann::json doc = {{"file", o.file},
                        {"column", ch->name},
                        {"unit", ch->unit},
                        {"method", sp.method},
                        {"window", an::to_string(sp.window)},
                        {"segments", sp.segments},
                        {"df", sp.df},
                        {"resampled", sp.resampled},
                        {"hm0", p.hm0},
                        {"tp", p.tp},
                        {"fp", p.fp},
                        {"tm01", p.tm01},
                        {"tm02", p.tm02},
                        {"m0", p.m0},
                        {"zero_crossing", waves},
                        {"harmonics", harmonics},
                        {"warnings", warnings}};
  if (o.json) {
    const std::string u = ch->unit.empty() ? "unit of the series" : ch->unit;
    print_json(doc, {{"segments", "1"},
                     {"df", "Hz"},
                     {"hm0", u},
                     {"tp", "s"},
                     {"fp", "Hz"},
                     {"tm01", "s"},
                     {"tm02", "s"},
                     {"m0", u + "^2"},
                     {"count", "1"},
                     {"mean_height", u},
                     {"h13", u},
                     {"hmax", u},
                     {"h_rms", u},
                     {"tz", "s"},
                     {"t13", "s"},
                     {"order", "1"},
                     {"frequency", "Hz"},
                     {"amplitude", u},
                     {"phase", "rad"}});
    return;
  }
  print_warnings(warnings);
  fmt::print("spectrum of {}:{} ({} samples, {} with {} window, {} segment(s), df = {:.4g} Hz)\n",
             o.file, ch->name, s.t.size(), sp.method, an::to_string(sp.window), sp.segments, sp.df);
  fmt::print("  Hm0   {:.6g} {}\n  Tp    {:.5g} s\n  Tm01  {:.5g} s\n  Tm02  {:.5g} s\n", p.hm0,
             unit, p.tp, p.tm01, p.tm02);
  if (!harmonics.is_null()) {
    for (const auto& h : harmonics)
      fmt::print("  harmonic {} ({:.4g} Hz): amplitude {:.6g} {}, phase {:.4f} rad\n",
                 h["order"].get<int>(), h["frequency"].get<double>(), h["amplitude"].get<double>(),
                 unit, h["phase"].get<double>());
  }
  if (!waves.is_null()) {
    fmt::print("  zero up-crossing: {} waves, H1/3 {:.6g} {}, Hmax {:.6g} {}, Tz {:.5g} s\n",
               waves["count"].get<std::size_t>(), waves["h13"].get<double>(), unit,
               waves["hmax"].get<double>(), unit, waves["tz"].get<double>());
  }
}
}  // namespace

void add_spectrum(CLI::App& app) {
  auto o = std::make_shared<SpectrumOptions>();
  CLI::App* sub = app.add_subcommand(
      "spectrum", "Wave spectrum (FFTW): Hm0, Tp, Tm01, Tm02 and zero-crossing H, T");
  sub->add_option("FILE", o->file, "Series file (CSV, DualSPHysics CSV, wavemaker .dat)")
      ->required();
  sub->add_option("--column", o->column, "Channel (name or 0-based index; default: the only one)");
  add_series_input_options(sub, o->in);
  sub->add_option("--method", o->method, "welch or periodogram")
      ->check(CLI::IsMember({"welch", "periodogram"}));
  sub->add_option("--window-function", o->window_function, "rectangular, hann, hamming or blackman")
      ->check(CLI::IsMember({"rectangular", "hann", "hamming", "blackman"}));
  sub->add_option("--segment", o->segment, "Welch segment length [samples] (default N/4)");
  sub->add_option("--overlap", o->overlap, "Welch segment overlap [0..0.9]")
      ->check(CLI::Range(0.0, 0.9));
  sub->add_option("--fmin", o->fmin, "Lower frequency of the moments [Hz]");
  sub->add_option("--fmax", o->fmax, "Upper frequency of the moments [Hz]");
  sub->add_option("--period", o->period,
                  "Also fit the harmonics at 1/T, 2/T, 3/T (least squares) [s]");
  sub->add_option("--csv", o->csv, "Write the PSD to this CSV (f [Hz],S [unit^2/Hz])");
  sub->add_option("--report", o->report, "Write an HTML report with figures to this folder");
  sub->add_flag("--json", o->json, "Print one JSON object (SI units)");
  sub->footer(
      "Example:\n  wavetank spectrum gauges.csv --column eta --window 5,60 --json\n"
      "  wavetank spectrum run.dat --dat-columns time=0,paddle=1:m,eta=2:m --column eta --report "
      "out/");
  sub->callback([o] { run_spectrum(*o); });
}

}  // namespace wavetank::cli
