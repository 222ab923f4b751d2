// Report sections of the waves: the free surface at the gauge (theory vs SPH vs experiment,
// seed figs. 6.3, 6.5, 6.7), the orbital velocities against Stokes 2nd order, and the
// reflection of the numerical and of the physical flume (Healy 1953 envelope).
#include <cmath>

#include "context.hpp"
#include "wavetank/analysis/compare.hpp"
#include "wavetank/analysis/reflection.hpp"
#include "wavetank/analysis/waves.hpp"

namespace wavetank::pipeline {
namespace {

const analysis::Signal* near(const std::map<double, analysis::Signal>& m, double x) {
  for (const auto& [gx, s] : m)
    if (std::abs(gx - x) < 1e-6) return &s;
  return nullptr;
}

}  // namespace

bool covers(const analysis::Signal& s, double t0, double t1) {
  return !s.t.empty() && s.t.front() <= t0 + 1e-9 && s.t.back() >= t1 - 1e-9;
}

void compare_all(Context& ctx, const std::string& section, const std::string& unit,
                 const std::vector<Named>& recs, double t0, double t1, double period,
                 nlohmann::json& js) {
  std::vector<Named> on;
  for (const auto& r : recs) {
    if (!covers(r.s, t0, t1)) continue;
    Named c = r;
    c.s = resample(r.s, time_base(t0, t1, kCompareDt));
    on.push_back(std::move(c));
  }
  analysis::Table t;
  t.caption = section + ": metrics on one time base (" + num(kCompareDt) +
              " s) over t = " + num(t0, 3) + " to " + num(t1, 3) + " s (docs/analysis.md, compare)";
  t.header = {"reference",         "model",   "amplitude ratio [-]",
              "phase error [deg]", "lag [s]", "RMSE [" + unit + "]",
              "NRMSE [-]",         "r [-]",   "skill (Willmott) [-]"};
  std::vector<std::string> warn;
  for (std::size_t i = 0; i < on.size(); ++i)
    for (std::size_t j = i + 1; j < on.size(); ++j) {
      analysis::CompareOptions co;
      co.period = period;
      const auto m = analysis::compare(on[i].s, on[j].s, co);
      t.rows.push_back({on[i].label, on[j].label, num(m.amplitude_ratio, 3),
                        num(m.phase_error_deg, 3), num(m.lag, 3), num(m.rmse, 3), num(m.nrmse, 3),
                        num(m.correlation, 3), num(m.skill, 3)});
      // A synthetic record on either side makes the pair's agreement a check of the
      // pipeline, not of the physics: flagged in the key's object.
      js[on[i].key + "_vs_" + on[j].key] = {{"reference", on[i].label},
                                            {"model", on[j].label},
                                            {"synthetic", on[i].synthetic || on[j].synthetic},
                                            {"amplitude_ratio", m.amplitude_ratio},
                                            {"phase_error_deg", m.phase_error_deg},
                                            {"lag", m.lag},
                                            {"rmse", m.rmse},
                                            {"nrmse", m.nrmse},
                                            {"correlation", m.correlation},
                                            {"skill", m.skill}};
      for (const auto& s : m.warnings) warn.push_back(on[j].label + ": " + s);
    }
  for (const auto& r : recs)
    if (!covers(r.s, t0, t1))
      warn.push_back(r.label + " does not cover the window (record " +
                     (r.s.t.empty()
                          ? std::string("empty")
                          : num(r.s.t.front(), 3) + " to " + num(r.s.t.back(), 3) + " s") +
                     "): left out of the metrics");
  if (!t.rows.empty()) ctx.report.add_table(t);
  if (!warn.empty()) ctx.report.add_list(warn);
}

namespace {
std::vector<double> grid(double t0, double t1, double dt) { return time_base(t0, t1, dt); }

}  // namespace

void section_free_surface(Context& ctx, WaveState& w) {
  const auto& f = ctx.campaign->flume;
  const WaveTheory& th = *w.theory;
  const double T = th.paddle.period;
  const auto [t0, t1] = comparison_window(ctx, w);
  std::vector<Named> recs;
  const double tend = std::max(t1, w.exp.eta ? std::min(w.exp.eta->t.back(), t1) : t1);
  const auto tt = grid(0.0, tend + 0.01, 0.005);
  recs.push_back(named(Role::theory, theory_eta(th, f.gauge_x, tt), false, "theory (Stokes 2)"));
  if (th.stream)
    recs.push_back(named(Role::recommended, stream_eta(th, f.gauge_x, tt), false,
                         "theory (stream function)", "stream_function"));
  const analysis::Signal* sph = w.sph ? near(w.sph->eta, f.gauge_x) : nullptr;
  if (sph) recs.push_back(named(Role::sph, *sph));
  const bool syn = w.wave->experiment && w.wave->experiment->synthetic;
  if (w.exp.eta) recs.push_back(named(Role::experiment, *w.exp.eta, syn));
  std::string text =
      "x = " + num(f.gauge_x) +
      " m from the paddle; theory: Stokes 2nd order with the paddle's phase, "
      "switched on by the paddle's ramp when the front arrives at the group "
      "velocity" +
      (th.stream ? std::string(", and the stream function the regime recommends") : std::string()) +
      ".";
  if (sph)
    text += " SPH datum: the gauge's still-water reading " + num(w.sph->datum * 1000, 3) +
            " mm subtracted.";
  if (w.exp.eta)
    text += std::string(" Experiment") +
            (syn ? " (SYNTHETIC: made by our own theory, so its "
                   "agreement with the theory checks the pipeline "
                   "only)"
                 : "") +
            " on the SPH clock (see Time alignment).";
  if (!w.wave->sph_skipped.empty()) text += " " + w.wave->sph_skipped + ".";
  ctx.report.add_section("Free surface at the gauge, wave " + w.wave->name, text);
  analysis::Figure fig;
  fig.name = "eta_wave" + figure_id(w.wave->name);
  fig.title = "Free surface at x = " + num(f.gauge_x) + " m, wave " + w.wave->name;
  fig.xlabel = "t [s]";
  fig.ylabel = "eta [m]";
  const double p0 = std::max(0.0, t0 - 2.0 * T);
  for (const auto& r : recs) fig.add(curve(r, p0, t1));
  ctx.report.add_figure(fig);
  auto& js = ctx.summary["waves"][w.wave->name]["free_surface"];
  js["window"] = {t0, t1};
  for (const auto& r : recs) {
    if (!covers(r.s, t0, t1)) continue;
    js["series"][r.key] = {{"label", r.label}, {"synthetic", r.synthetic}};
    try {
      const auto z = analysis::zero_crossing(clip(r.s, t0, t1));
      js["series"][r.key]["mean_height"] = z.mean_height;
      js["series"][r.key]["mean_period"] = z.tz;
    } catch (const std::exception& e) {
      // A record shorter than one wave in the window (a run of a second, a front that has
      // not arrived) has no mean height: null, and the report says why.
      js["series"][r.key]["mean_height"] = nullptr;
      js["series"][r.key]["mean_period"] = nullptr;
      ctx.report.add_paragraph(r.label + ": no mean height or period over [" + num(t0) + ", " +
                               num(t1) + "] s: " + e.what() + ".");
    }
  }
  compare_all(ctx, "Free surface, wave " + w.wave->name, "m", recs, t0, t1, T, js["metrics"]);
}

void section_orbital(Context& ctx, WaveState& w) {
  if (!w.sph || !w.sph->u) throw std::runtime_error("no SPH velocity probe record");
  const auto& f = ctx.campaign->flume;
  const WaveTheory& th = *w.theory;
  const double T = th.paddle.period;
  const auto [t0, t1] = comparison_window(ctx, w);
  // Theory u, w with the same switch-on as theory_eta (the ratio eta_ramped / eta).
  const auto t = grid(0.0, t1 + 0.01, 0.005);  // past t1: the base must cover the window
  const std::size_t n = t.size();
  analysis::Signal u{t, std::vector<double>(n)}, wv{t, std::vector<double>(n)};
  analysis::Signal su{t, std::vector<double>(n)}, sw{t, std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    const double r = switch_on(th, f.gauge_x, t[i]);
    u.x[i] = r * th.stokes.u(f.gauge_x, f.probe_z, t[i]);
    wv.x[i] = r * th.stokes.w(f.gauge_x, f.probe_z, t[i]);
    if (th.stream) {
      su.x[i] = r * th.stream->u(f.gauge_x, f.probe_z, t[i]);
      sw.x[i] = r * th.stream->w(f.gauge_x, f.probe_z, t[i]);
    }
  }
  ctx.report.add_section(
      "Orbital velocities, wave " + w.wave->name,
      "At x = " + num(f.gauge_x) + " m, z = " + num(f.probe_z) +
          " m: SPH probe against Stokes 2nd order (Dean & Dalrymple 1991, "
          "eqs. 11.34-11.35)" +
          (th.stream ? std::string(" and the stream function (Fenton 1988)") : std::string()) +
          ".");
  auto& js = ctx.summary["waves"][w.wave->name]["orbital"];
  for (int k = 0; k < 2; ++k) {
    const std::string q = k == 0 ? "u" : "w";
    std::vector<Named> recs{named(Role::theory, k == 0 ? u : wv, false, "theory (Stokes 2)")};
    if (th.stream)
      recs.push_back(named(Role::recommended, k == 0 ? su : sw, false, "theory (stream function)",
                           "stream_function"));
    recs.push_back(named(Role::sph, k == 0 ? *w.sph->u : *w.sph->w));
    analysis::Figure fig;
    fig.name = q + "_wave" + figure_id(w.wave->name);
    fig.title = "Orbital velocity " + q + ", wave " + w.wave->name;
    fig.xlabel = "t [s]";
    fig.ylabel = q + " [m/s]";
    const double p0 = std::max(0.0, t0 - 2.0 * T);
    for (const auto& r : recs) fig.add(curve(r, p0, t1));
    ctx.report.add_figure(fig);
    compare_all(ctx, "Orbital velocity " + q + ", wave " + w.wave->name, "m/s", recs, t0, t1, T,
                js[q]);
  }
}

HealyOverWindow healy_over_window(const Context& ctx, const WaveState& w, const std::string& label,
                                  const std::map<double, analysis::Signal>& recs, double length,
                                  bool to_record_end) {
  const auto& f = ctx.campaign->flume;
  const WaveTheory& th = *w.theory;
  const double T = th.paddle.period;
  const auto [t0, t1] = comparison_window(ctx, w);
  HealyOverWindow h;
  // The reflected wave from x = length is back at the first gauge after about
  // (2 length - x_min) / c_g plus the ramp; measure after it when the record allows.
  double xmin = f.gauge_x;
  for (double x : f.reflection_gauges) xmin = std::min(xmin, x);
  const double back = length > 0.0 ? (2.0 * length - xmin) / th.stokes.wave.group_celerity +
                                         th.paddle.ramp_periods * T
                                   : 0.0;
  double a0 = t0, a1 = t1;
  double rec_end = 1e300;
  for (const auto& [x, s] : recs) rec_end = std::min(rec_end, s.t.back());
  // A record of its own length (not the one the comparison window ends with): from the
  // window's start to its end, unless the campaign gave the window.
  if (to_record_end && !w.wave->window) a1 = rec_end;
  if (back > 0.0 && rec_end > back + 4.0 * T) {
    a0 = std::max(t0, back + T);
    a1 = std::min(rec_end, a0 + 10.0 * T);
  } else if (back > 0.0) {
    a1 = std::min(a1, rec_end);
    h.notes.push_back(label + ": the record ends at " + num(rec_end, 3) +
                      " s, before a wave "
                      "reflected at x = " +
                      num(length) + " m is back at the gauges (about " + num(back, 3) +
                      " s at the group velocity): K_R here measures the local "
                      "disturbance, not the absorber (profile fine: 12 s)");
  }
  h.t0 = a0, h.t1 = a1;
  for (double x : f.reflection_gauges)
    if (const auto* s = near(recs, x); s && covers(*s, a0, a1))
      h.gauges.push_back({x, clip(*s, a0, a1)});
  if (h.gauges.size() < 3) {
    h.notes.push_back(label + ": " + std::to_string(h.gauges.size()) +
                      " gauge records cover the window; Healy needs 3 or more");
    return h;
  }
  analysis::ReflectionOptions ro;
  ro.depth = f.depth;
  ro.period = T;
  h.result = analysis::healy(h.gauges, ro);
  return h;
}

void section_reflection(Context& ctx, WaveState& w) {
  analysis::Table t;
  t.caption = "Reflection, wave " + w.wave->name + " (Healy 1953, envelope fit)";
  t.header = {"flume",   "gauges", "window [s]", "K_R [-]", "K_R raw max/min [-]",
              "H_i [m]", "H_r [m]"};
  analysis::Figure fig;
  fig.name = "reflection_wave" + figure_id(w.wave->name);
  fig.title = "Wave-height envelope along the flume, wave " + w.wave->name;
  fig.xlabel = "x [m]";
  fig.ylabel = "H [m]";
  std::vector<std::string> notes;
  auto& js = ctx.summary["waves"][w.wave->name]["reflection"];
  const auto& f = ctx.campaign->flume;
  auto one = [&](const std::string& label, const std::string& key, Role role, bool synthetic,
                 const std::map<double, analysis::Signal>& recs, double length, int dash = 0,
                 bool to_record_end = false) {
    const HealyOverWindow h = healy_over_window(ctx, w, label, recs, length, to_record_end);
    notes.insert(notes.end(), h.notes.begin(), h.notes.end());
    if (!h.result) return;
    const auto& r = *h.result;
    const double a0 = h.t0, a1 = h.t1;
    const auto& g = h.gauges;
    t.rows.push_back({label, std::to_string(g.size()), num(a0, 3) + " to " + num(a1, 3),
                      num(r.kr, 3), num(r.kr_raw, 3), num(r.incident_height, 3),
                      num(r.reflected_height, 3)});
    js[key] = {{"label", label},
               {"synthetic", synthetic},
               {"method", "healy"},
               {"kr", r.kr},
               {"kr_raw", r.kr_raw},
               {"incident_height", r.incident_height},
               {"reflected_height", r.reflected_height},
               {"window", {a0, a1}}};
    analysis::Curve pts{label + " gauges", {}, r.gauge_heights, "points"};
    for (const auto& gg : g) pts.x.push_back(gg.x);
    analysis::Curve fit = styled(role, {label + " envelope fit", r.envelope_x, r.envelope_h});
    if (dash > 0) fit.dash = dash;  // a second record of the role: its colour, other dashes
    fig.add(styled(role, pts)).add(fit);
    for (const auto& s : r.validity) notes.push_back(label + ": " + s);
    for (const auto& s : r.warnings) notes.push_back(label + ": " + s);
  };
  if (w.sph)
    one("numerical (SPH)", "numerical_sph", Role::sph, false, w.sph->eta, f.numerical_length);
  if (!w.wave->sph3d_gauges.empty()) {
    // The 3D flume's run ([[wave]] sph3d_gauges): its own gauges at the same positions, from
    // the comparison window's start to its record's end (its absorber is not the 2D flume's).
    one("numerical 3D (SPH)", "numerical_sph3d", Role::sph, false,
        read_eta_gauges(w.wave->sph3d_gauges), 0.0, 2, true);
    if (!w.wave->sph3d_about.empty()) notes.push_back("numerical 3D (SPH): " + w.wave->sph3d_about);
  }
  const bool syn = w.wave->experiment && w.wave->experiment->synthetic;
  if (!w.exp.eta_array.empty())
    one(syn ? "physical (experiment, synthetic)" : "physical (experiment)", "physical_experiment",
        Role::experiment, syn, w.exp.eta_array, f.length);
  ctx.report.add_section("Reflection, wave " + w.wave->name,
                         "Incident and reflected heights from the gauges along the flume by "
                         "Healy's (1953) envelope method, the study's: K_R = (H_max - H_min) / "
                         "(H_max + H_min) of the envelope fitted to the gauges' heights "
                         "(`wavetank reflection --method healy`). Seed: K_R < 4.5 % in the 2D "
                         "numerical flume, 6.65 % in the 3D one, < 10 % in all runs." +
                             std::string(syn ? " The physical flume's gauges are SYNTHETIC here: "
                                               "their K_R checks the pipeline, not the flume."
                                             : ""));
  if (!t.rows.empty()) {
    ctx.report.add_table(t);
    ctx.report.add_figure(fig);
  }
  if (!notes.empty()) ctx.report.add_list(notes);
  if (t.rows.empty()) throw std::runtime_error("no flume has 3 gauge records over the window");
}

}  // namespace wavetank::pipeline
