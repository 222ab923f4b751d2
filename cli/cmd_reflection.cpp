// `wavetank reflection`: incident and reflected waves from gauges along the flume (Healy,
// Goda-Suzuki, Mansard-Funke, Zelt-Skjelbreia).
#include <cmath>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "analysis_options.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "wavetank/analysis/reflection.hpp"
#include "wavetank/analysis/report.hpp"
#include "wavetank/wavetheory/dispersion.hpp"

namespace wavetank::cli {

namespace an = wavetank::analysis;

namespace {
struct ReflectionCmd {
  std::string file;
  std::string gauges;
  std::string columns;
  double depth = 0.0;
  std::optional<double> period;
  std::string method = "auto";
  bool raw = false;
  SeriesInput in;
  std::string csv;
  std::string report;
  bool json = false;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (b <= s.size()) {
    const auto e = std::min(s.find(',', b), s.size());
    out.push_back(s.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

an::Report make_report(const ReflectionCmd& o, const std::vector<an::Gauge>& g,
                       const std::vector<std::string>& names, const an::ReflectionResult& r) {
  an::Report rep("Reflection: " + o.file);
  an::Figure rec{"gauges", "Free surface at the gauges", "t [s]", "eta [m]", {}};
  for (std::size_t j = 0; j < g.size(); ++j)
    rec.add({fmt::format("{} (x = {:.3f} m)", names[j], g[j].x), g[j].eta.t, g[j].eta.x, "lines"});
  rep.add_section("Records", fmt::format("{} gauges, depth {} m.", g.size(), o.depth))
      .add_figure(rec);
  if (r.method == "healy") {
    an::Figure env{"envelope", "Wave height along the flume (Healy 1953)", "x [m]", "H [m]", {}};
    an::Curve pts{"measured (2 x first harmonic)", {}, r.gauge_heights, "points"};
    for (const auto& gg : g) pts.x.push_back(gg.x);
    env.add(pts);
    env.add({"least-squares envelope", r.envelope_x, r.envelope_h, "lines"});
    rep.add_section("Envelope").add_figure(env);
  } else if (!r.regular) {
    an::Figure f{
        "amplitudes", "Incident and reflected amplitude per frequency", "f [Hz]", "a [m]", {}};
    an::Curve ci{"incident", {}, {}, "linespoints"}, cr{"reflected", {}, {}, "linespoints"};
    for (const auto& c : r.per_frequency) {
      ci.x.push_back(c.frequency);
      ci.y.push_back(c.incident_amplitude);
      cr.x.push_back(c.frequency);
      cr.y.push_back(c.reflected_amplitude);
    }
    f.add(ci).add(cr);
    rep.add_section("Per frequency").add_figure(f);
  }
  rep.add_table({"Result",
                 {"quantity", "value"},
                 {{"method", r.method},
                  {"K_R [-]", fmt::format("{:.4f}", r.kr)},
                  {"H_i [m]", fmt::format("{:.5f}", r.incident_height)},
                  {"H_r [m]", fmt::format("{:.5f}", r.reflected_height)},
                  {"T [s]", fmt::format("{:.4f}", r.period)},
                  {"L [m]", fmt::format("{:.4f}", r.wavelength)}}});
  rep.add_section("Validity").add_list(r.validity);
  if (!r.warnings.empty()) rep.add_section("Warnings").add_list(r.warnings);
  return rep;
}

void run_reflection(const ReflectionCmd& o) {
  if (!(o.depth > 0.0)) throw UsageError("reflection: --depth must be > 0 m");
  if (o.period && !(*o.period > 0.0)) throw UsageError("reflection: --period must be > 0 s");
  const an::TimeSeries ts = load_series(o.file, o.in);
  const auto win = parse_window(o.in.window);
  std::vector<const an::Channel*> chans;
  if (o.columns.empty()) {
    for (const auto& c : ts.channels) chans.push_back(&c);
  } else {
    for (const auto& c : split_list(o.columns)) chans.push_back(&ts.select(c));
  }
  std::vector<double> xs;
  std::vector<std::string> notes;
  if (!o.gauges.empty()) {
    xs = parse_numbers(o.gauges, 0, "--gauges");
  } else {
    for (const auto* c : chans) {
      if (c->position.empty())
        throw UsageError(
            "reflection: give --gauges x1,x2,... [m] (the file has no probe positions)");
      xs.push_back(c->position[0]);
    }
    notes.push_back("gauge positions x from the file's probe positions");
  }
  if (xs.size() != chans.size()) {
    throw UsageError(
        fmt::format("reflection: {} gauge positions for {} columns (give --columns to choose)",
                    xs.size(), chans.size()));
  }
  std::vector<an::Gauge> g;
  std::vector<std::string> names;
  for (std::size_t j = 0; j < chans.size(); ++j) {
    an::Gauge gauge{xs[j], win ? an::window(ts.time, chans[j]->values, win->first, win->second)
                               : an::Signal{ts.time, chans[j]->values}};
    g.push_back(std::move(gauge));
    names.push_back(chans[j]->name);
  }
  an::ReflectionOptions ro;
  ro.depth = o.depth;
  ro.period = o.period;
  const auto method = an::parse_reflection_method(o.method);
  const an::ReflectionResult r = method == an::ReflectionMethod::healy
                                     ? an::healy(g, ro, o.raw)
                                     : an::reflection(g, method, ro);
  std::vector<std::string> warnings = r.warnings;
  if (!o.csv.empty()) {
    auto out = open_csv(o.csv);
    out << "f [Hz],a_i [m],a_r [m],K_R [-]\n";
    for (const auto& c : r.per_frequency)
      out << c.frequency << ',' << c.incident_amplitude << ',' << c.reflected_amplitude << ','
          << c.kr << '\n';
  }
  if (!o.report.empty()) {
    fmt::print(stderr, "wavetank: reflection: writing the report to {} (gnuplot)\n", o.report);
    make_report(o, g, names, r).write(o.report, {an::default_gnuplot()});
  }
  nlohmann::json per = nlohmann::json::array();
  for (const auto& c : r.per_frequency)
    per.push_back({{"frequency", c.frequency},
                   {"incident_amplitude", c.incident_amplitude},
                   {"reflected_amplitude", c.reflected_amplitude},
                   {"kr", c.kr}});
  nlohmann::json doc = {{"file", o.file},
                        {"method", r.method},
                        {"kr", r.kr},
                        {"incident_height", r.incident_height},
                        {"reflected_height", r.reflected_height},
                        {"period", r.period},
                        {"wavelength", r.wavelength},
                        {"regular", r.regular},
                        {"gauges", xs},
                        {"columns", names},
                        {"per_frequency", per},
                        {"validity", r.validity},
                        {"notes", notes},
                        {"warnings", warnings}};
  if (r.method == "healy") {
    doc["gauge_heights"] = r.gauge_heights;
    doc["hmax"] = r.hmax;
    doc["hmin"] = r.hmin;
    doc["kr_raw"] = r.kr_raw;
    doc["kr_fit"] = r.kr_fit;
  }
  if (o.json) {
    // Heights in the gauges' unit (m for our series and DualSPHysics's).
    const std::string u = chans.front()->unit.empty() ? "unit of the series" : chans.front()->unit;
    print_json(doc, {{"kr", "1"},
                     {"incident_height", u},
                     {"reflected_height", u},
                     {"period", "s"},
                     {"wavelength", "m"},
                     {"gauges", "m"},
                     {"frequency", "Hz"},
                     {"incident_amplitude", u},
                     {"reflected_amplitude", u},
                     {"gauge_heights", u},
                     {"hmax", u},
                     {"hmin", u},
                     {"kr_raw", "1"},
                     {"kr_fit", "1"},
                     {"validity", "1"}});
    return;
  }
  print_warnings(warnings);
  fmt::print("reflection ({}, {} gauges, {}):\n", r.method, g.size(),
             r.regular ? "regular wave" : "per frequency");
  fmt::print("  K_R   {:.4f}\n  H_i   {:.5f} m\n  H_r   {:.5f} m\n  T     {:.4f} s, L = {:.4f} m\n",
             r.kr, r.incident_height, r.reflected_height, r.period, r.wavelength);
  if (r.method == "healy")
    fmt::print("  K_R raw max/min {:.4f}, envelope fit {:.4f}\n", r.kr_raw, r.kr_fit);
  for (const auto& v : r.validity) fmt::print("  {}\n", v);
}
}  // namespace

void add_reflection(CLI::App& app) {
  auto o = std::make_shared<ReflectionCmd>();
  CLI::App* sub =
      app.add_subcommand("reflection", "Reflection coefficient from gauges along the flume");
  sub->add_option("FILE", o->file, "Series file with one column per gauge")->required();
  sub->add_option("--gauges", o->gauges,
                  "Gauge positions x1,x2,... [m] (default: the file's probe x)");
  sub->add_option("--columns", o->columns,
                  "Gauge columns, comma-separated (names or indices; default all)");
  sub->add_option("--depth", o->depth, "Still-water depth d [m]")->required();
  sub->add_option("--period", o->period, "Regular-wave period T [s] (absent: per frequency)");
  sub->add_option("--method", o->method,
                  "healy (the study's envelope method, as the pipeline's report), goda, "
                  "mansard-funke, zelt, or auto (the default: Goda-Suzuki for 2 gauges, "
                  "Mansard-Funke for 3, Zelt-Skjelbreia for 4 or more)")
      ->check(CLI::IsMember({"healy", "goda", "mansard-funke", "zelt", "auto"}));
  sub->add_flag("--healy-raw", o->raw,
                "Healy: K_R from the raw max/min instead of the envelope fit");
  add_series_input_options(sub, o->in);
  sub->add_option("--csv", o->csv, "Write the per-frequency result to this CSV");
  sub->add_option("--report", o->report, "Write an HTML report with figures to this folder");
  sub->add_flag("--json", o->json, "Print one JSON object (SI units)");
  sub->footer(
      "Example:\n  wavetank reflection Flume_Elevation.csv --gauges 1.0,1.09,1.23 --depth 0.13 "
      "--period 0.9 "
      "--window 4,14 --json\n"
      "  wavetank reflection gauges.csv --columns wg1,wg2 --gauges 1.0,1.2 --depth 0.13 --method "
      "goda");
  sub->callback([o] { run_reflection(*o); });
}

}  // namespace wavetank::cli
