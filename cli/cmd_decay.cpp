// `wavetank decay`: free-decay test (damped period by three methods, log decrement, damping
// ratio, natural period, damped-sine fit with 95 % intervals), with the floating-sphere heave
// theory beside it when the sphere's radius and mass are given.
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include <fmt/core.h>

#include "analysis_options.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "wavetank/analysis/decay.hpp"
#include "wavetank/analysis/report.hpp"
#include "wavetank/wavetheory/sphere.hpp"

namespace wavetank::cli {

namespace an = wavetank::analysis;
namespace wt = wavetank::wavetheory;

namespace {
struct DecayCmd {
  std::string file;
  std::string column;
  SeriesInput in;
  std::optional<double> radius;
  std::optional<double> mass;
  std::optional<double> added_mass;
  std::optional<double> release;
  double rho = wt::kRhoWater;
  std::string csv;
  std::string report;
  bool json = false;
};

nlohmann::json param(const an::FitParameter& p) { return {{"value", p.value}, {"ci95", p.ci95}}; }

double fit_at(const an::DampedSineFit& f, double t) {
  const double tau = t - f.t0;
  return f.offset.value + f.amplitude.value * std::exp(-f.decay_rate.value * tau) *
                              std::cos(f.omega_d.value * tau + f.phase.value);
}

void run_decay(const DecayCmd& o) {
  const an::TimeSeries ts = load_series(o.file, o.in);
  const an::Channel* ch = nullptr;
  const an::Signal s = signal_of(ts, o.column, parse_window(o.in.window), &ch);
  const std::string unit = unit_or(*ch, "unit");
  std::optional<wt::FloatingSphere> sphere;
  if (o.radius) sphere = wt::floating_sphere_heave(*o.radius, *o.mass, o.rho);
  an::DecayOptions d;
  d.mass = o.mass;
  d.added_mass = o.added_mass;
  if (!d.added_mass && sphere) d.added_mass = sphere->added_mass;  // Hulme (1982) a(w_n)
  const an::DecayResult r = an::analyse_decay(s, d);
  // The large-amplitude model over the record's own sample times, t = 0 at the release.
  std::optional<an::SphereReleaseDecay> model;
  if (o.release) {
    if (!std::isfinite(*o.release) || std::abs(*o.release) >= sphere->draft)
      throw UsageError(fmt::format(
          "--release {} m: expected a height above equilibrium smaller than the draft {:.5f} m",
          *o.release, sphere->draft));
    if (s.t.front() < 0.0)
      throw UsageError(fmt::format(
          "--release: the record starts at t = {} s; the model needs t = 0 at the release",
          s.t.front()));
    model = an::analyse_sphere_release(*sphere, *o.release, s.t, d);
  }
  std::vector<std::string> warnings = r.warnings;
  if (sphere) warnings.insert(warnings.end(), sphere->warnings.begin(), sphere->warnings.end());

  if (!o.csv.empty()) {
    auto out = open_csv(o.csv);
    out << "t [s]," << ch->name << " [" << unit << "],extremum [-]\n";
    for (const auto& e : r.extrema)
      out << e.t << ',' << e.x << ',' << (e.maximum ? "crest" : "trough") << '\n';
  }
  if (!o.report.empty()) {
    fmt::print(stderr, "wavetank: decay: writing the report to {} (gnuplot)\n", o.report);
    an::Figure f{"decay",
                 "Free decay and the fitted damped sine",
                 "t [s]",
                 ch->name + " [" + unit + "]",
                 {}};
    f.add({"measured", s.t, s.x, "lines"});
    an::Curve fitc{"damped-sine fit", {}, {}, "lines"};
    for (double t : s.t)
      if (t >= r.fit.t0) {
        fitc.x.push_back(t);
        fitc.y.push_back(fit_at(r.fit, t));
      }
    f.add(fitc);
    an::Curve ex{"extrema", {}, {}, "points"};
    for (const auto& e : r.extrema) {
      ex.x.push_back(e.t);
      ex.y.push_back(e.x);
    }
    f.add(ex);
    if (model) {
      an::Curve mc{"large-amplitude sphere model", s.t, {}, "lines"};
      for (double x : model->series.x) mc.y.push_back(x + r.equilibrium);
      f.add(mc);
    }
    an::Table t{"Damped period by method",
                {"method", "T_d [s]"},
                {{"peak to peak", fmt::format("{:.5f}", r.period_peaks)},
                 {"zero crossings", fmt::format("{:.5f}", r.period_crossings)},
                 {"damped-sine fit",
                  fmt::format("{:.5f} +- {:.5f}", r.period_fit, r.fit.damped_period.ci95)}}};
    if (sphere)
      t.rows.push_back(
          {"sphere theory (Hulme 1982)", fmt::format("{:.5f}", sphere->damped_period)});
    if (model)
      t.rows.push_back({fmt::format("large-amplitude sphere model, release {} m", *o.release),
                        fmt::format("{:.5f}", model->decay.damped_period)});
    an::Report rep("Decay test: " + o.file + ":" + ch->name);
    rep.add_section("Record").add_figure(f).add_table(t).add_table(
        {"Damping",
         {"quantity", "value"},
         {{"log decrement [-]", fmt::format("{:.4f}", r.log_decrement)},
          {"zeta (log decrement) [-]", fmt::format("{:.4f}", r.damping_ratio_logdec)},
          {"zeta (fit) [-]",
           fmt::format("{:.4f} +- {:.4f}", r.fit.damping_ratio.value, r.fit.damping_ratio.ci95)},
          {"T_n [s]", fmt::format("{:.5f}", r.natural_period)}}});
    if (!warnings.empty()) rep.add_section("Warnings").add_list(warnings);
    rep.write(o.report, {an::default_gnuplot()});
  }

  nlohmann::json doc = {{"file", o.file},
                        {"column", ch->name},
                        {"unit", ch->unit},
                        {"damped_period", r.damped_period},
                        {"damping_ratio", r.damping_ratio},
                        {"natural_period", r.natural_period},
                        {"log_decrement", r.log_decrement},
                        {"damping_ratio_log_decrement", r.damping_ratio_logdec},
                        {"equilibrium", r.equilibrium},
                        {"extrema", r.extrema.size()},
                        {"methods",
                         {{"peak_to_peak", r.period_peaks},
                          {"zero_crossings", r.period_crossings},
                          {"fit", r.period_fit}}},
                        {"fit",
                         {{"converged", r.fit.converged},
                          {"t0", r.fit.t0},
                          {"amplitude", param(r.fit.amplitude)},
                          {"decay_rate", param(r.fit.decay_rate)},
                          {"omega_d", param(r.fit.omega_d)},
                          {"phase", param(r.fit.phase)},
                          {"offset", param(r.fit.offset)},
                          {"damped_period", param(r.fit.damped_period)},
                          {"damping_ratio", param(r.fit.damping_ratio)},
                          {"natural_period", param(r.fit.natural_period)},
                          {"rms_residual", r.fit.rms_residual}}},
                        {"warnings", warnings}};
  if (r.total_mass) {
    doc["mass"] = *o.mass;
    doc["added_mass"] = d.added_mass.value_or(0.0);
    doc["critical_damping"] = *r.critical_damping;
    doc["damping_coefficient"] = *r.damping_coefficient;
    doc["stiffness"] = *r.stiffness;
  }
  if (sphere) {
    doc["theory"] = {
        {"source", "floating sphere heave, Hulme (1982) added mass and radiation damping"},
        {"draft", sphere->draft},
        {"stiffness", sphere->stiffness},
        {"added_mass", sphere->added_mass},
        {"natural_period", sphere->natural_period},
        {"damped_period", sphere->damped_period},
        {"damping_ratio", sphere->damping_ratio}};
  }
  if (model) {
    doc["theory_release"] = {
        {"source",
         "floating sphere released from rest: the cap's hydrostatic force, Hulme (1982) a and b "
         "at w_n, sampled at the record's times from t = 0 and analysed as the record"},
        {"release", *o.release},
        {"damped_period", model->decay.damped_period},
        {"damping_ratio", model->decay.damping_ratio},
        {"natural_period", model->decay.natural_period}};
  }
  if (o.json) {
    // The record's unit for its amplitudes (a tracked heave: m).
    const std::string u = ch->unit.empty() ? "unit of the series" : ch->unit;
    print_json(doc, {{"damped_period", "s"},
                     {"damping_ratio", "1"},
                     {"natural_period", "s"},
                     {"log_decrement", "1"},
                     {"damping_ratio_log_decrement", "1"},
                     {"equilibrium", u},
                     {"extrema", "1"},
                     {"peak_to_peak", "s"},
                     {"zero_crossings", "s"},
                     {"methods.fit", "s"},
                     {"t0", "s"},
                     {"fit.amplitude.value", u},
                     {"fit.amplitude.ci95", u},
                     {"fit.decay_rate.value", "1/s"},
                     {"fit.decay_rate.ci95", "1/s"},
                     {"fit.omega_d.value", "rad/s"},
                     {"fit.omega_d.ci95", "rad/s"},
                     {"fit.phase.value", "rad"},
                     {"fit.phase.ci95", "rad"},
                     {"fit.offset.value", u},
                     {"fit.offset.ci95", u},
                     {"fit.damped_period.value", "s"},
                     {"fit.damped_period.ci95", "s"},
                     {"fit.damping_ratio.value", "1"},
                     {"fit.damping_ratio.ci95", "1"},
                     {"fit.natural_period.value", "s"},
                     {"fit.natural_period.ci95", "s"},
                     {"rms_residual", u},
                     {"mass", "kg"},
                     {"added_mass", "kg"},
                     {"critical_damping", "kg/s"},
                     {"damping_coefficient", "kg/s"},
                     {"stiffness", "N/m"},
                     {"draft", "m"},
                     {"release", "m"}});
    return;
  }
  print_warnings(warnings);
  fmt::print("decay of {}:{} ({} extrema, equilibrium {:.6g} {})\n", o.file, ch->name,
             r.extrema.size(), r.equilibrium, unit);
  fmt::print("  {:<26}{:>12}{:>14}\n", "", "measured", sphere ? "sphere theory" : "");
  auto row = [&](const std::string& name, double v, std::optional<double> th, const char* u) {
    fmt::print("  {:<26}{:>12.5f}{:>14} {}\n", name, v, th ? fmt::format("{:.5f}", *th) : "", u);
  };
  row("T_d peak to peak", r.period_peaks, std::nullopt, "s");
  row("T_d zero crossings", r.period_crossings, std::nullopt, "s");
  row("T_d damped-sine fit", r.period_fit,
      sphere ? std::optional(sphere->damped_period) : std::nullopt, "s");
  fmt::print("      (95 % interval +- {:.5f} s)\n", r.fit.damped_period.ci95);
  if (model)
    fmt::print("  {:<26}{:>12}{:>14.5f} s   (large-amplitude model, release {} m)\n",
               "T_d same window", "", model->decay.damped_period, *o.release);
  row("T_n natural", r.natural_period,
      sphere ? std::optional(sphere->natural_period) : std::nullopt, "s");
  row("zeta", r.damping_ratio, sphere ? std::optional(sphere->damping_ratio) : std::nullopt, "-");
  row("log decrement", r.log_decrement, std::nullopt, "-");
  if (r.total_mass) {
    fmt::print(
        "  with m + m_a = {:.5f} kg (m_a = {:.5f} kg): c_c = 2 (m + m_a) w_n = {:.5f} N s/m, "
        "c = {:.5f} N s/m, k = {:.4f} N/m\n",
        *r.total_mass, d.added_mass.value_or(0.0), *r.critical_damping, *r.damping_coefficient,
        *r.stiffness);
  }
}
}  // namespace

void add_decay(CLI::App& app) {
  auto o = std::make_shared<DecayCmd>();
  CLI::App* sub =
      app.add_subcommand("decay", "Free-decay test: damped and natural period, damping ratio");
  sub->add_option("FILE", o->file, "Series file (tracked heave CSV, FloatingInfo, ...)")
      ->required();
  sub->add_option("--column", o->column, "Channel (name or 0-based index; default: the only one)");
  add_series_input_options(sub, o->in);
  auto* r =
      sub->add_option("--sphere-radius", o->radius, "Floating sphere radius R [m]: theory beside");
  auto* m =
      sub->add_option("--mass", o->mass, "Body mass m [kg] (critical damping 2 (m + m_a) w_n)");
  r->needs(m);
  sub->add_option("--added-mass", o->added_mass,
                  "Added mass m_a [kg] (default with --sphere-radius: Hulme's a(w_n))");
  sub->add_option("--release", o->release,
                  "Release height above equilibrium [m]: the large-amplitude sphere model "
                  "(the cap's hydrostatic force) over the same window, t = 0 at the release")
      ->needs(r);
  sub->add_option("--rho", o->rho, "Water density [kg/m^3]");
  sub->add_option("--csv", o->csv, "Write the extrema to this CSV");
  sub->add_option("--report", o->report, "Write an HTML report with figures to this folder");
  sub->add_flag("--json", o->json, "Print one JSON object (SI units)");
  sub->footer(
      "Example:\n  wavetank decay heave.csv --column heave --window 0.2,3 --sphere-radius 0.030795 "
      "--mass 0.06078\n  wavetank decay bodies.csv --column \"z(mk50) [m]\" --sphere-radius 0.0308 "
      "--mass "
      "0.06078 --release 0.02\n  wavetank decay FloatingInfo_mk61.csv --column Heave --json");
  sub->callback([o] { run_decay(*o); });
}

}  // namespace wavetank::cli
