// Report sections of the buoy: the heave decay test (seed fig. 6.10, table 6.3), surge and
// heave of the free and of the moored buoy in waves (figs. 6.13-6.15, 6.19-6.21) and the
// mooring tension (fig. 6.22). SPH records are bodies.csv / mooring.csv (ours) or
// FloatingInfo / MoorDynPlus (DualSPHysics); the experiment is a tracked trajectory.
#include <algorithm>
#include <cmath>

#include "context.hpp"
#include "wavetank/analysis/decay.hpp"
#include "wavetank/wavetheory/sphere.hpp"

namespace wavetank::pipeline {
namespace {

/// The record from its largest excursion from the final level on: the release.
analysis::Signal from_release(const analysis::Signal& s) {
  const double last = s.x.back();
  std::size_t k = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (std::abs(s.x[i] - last) > std::abs(s.x[k] - last)) k = i;
  return {std::vector<double>(s.t.begin() + static_cast<long>(k), s.t.end()),
          std::vector<double>(s.x.begin() + static_cast<long>(k), s.x.end())};
}

std::string label_of(const std::string& base, bool synthetic) {
  return synthetic ? base + " (synthetic)" : base;
}

/// Theory surge and heave of a small floating body that follows the water at the surface:
/// heave = eta (Stokes 2nd order), surge = the linear horizontal particle excursion
/// -(H/2)/tanh(kd) sin(kx - wt) plus the mean drift (Stokes drift at z = 0 and the closed
/// flume's return current, Dean & Dalrymple 1991 eqs. 11.41, 11.47), switched on with the
/// paddle's ramp at the front's arrival.
std::pair<analysis::Signal, analysis::Signal> theory_buoy(const WaveTheory& th, double x,
                                                          double t1) {
  const auto t = time_base(0.0, t1 + 0.01, 0.005);  // past t1: covers the window
  analysis::Signal heave = theory_eta(th, x, t), surge{t, std::vector<double>(t.size())};
  const auto& lw = th.stokes.wave;
  const double front = x / lw.group_celerity, ramp = th.paddle.ramp_periods * th.paddle.period;
  const double drift = th.stokes.stokes_drift(0.0) + th.stokes.return_current();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double tau = t[i] - front;
    const double r = tau <= 0.0 ? 0.0 : (tau < ramp ? tau / ramp : 1.0);
    const double since = std::max(0.0, tau - 0.5 * ramp);
    surge.x[i] = -r * 0.5 * th.height / std::tanh(lw.kd) * std::sin(lw.k * x - lw.omega * t[i]) +
                 drift * since;
  }
  return {surge, heave};
}

void buoy_section(Context& ctx, WaveState& w, const BuoyRun* run, bool moored) {
  const WaveTheory& th = *w.theory;
  const double T = th.paddle.period;
  const double xb = moored ? ctx.campaign->buoy.moored_x : ctx.campaign->buoy.x;
  std::vector<Named> surge, heave;
  double t1 = 0.0;
  std::optional<BodyMotion> sph, exp;
  if (run && !run->sph_bodies.empty()) {
    ctx.hash_input(
        std::string(moored ? "moored" : "free") + " buoy SPH bodies, wave " + w.wave->name,
        run->sph_bodies);
    sph = read_body_motion(run->sph_bodies, run->mk);
  }
  if (run && !run->experiment.empty()) {
    ctx.hash_input(
        std::string(moored ? "moored" : "free") + " buoy trajectory, wave " + w.wave->name,
        run->experiment);
    exp = read_trajectory(run->experiment);
    const double off = run->experiment_offset.value_or(0.0);
    exp->surge = shift(exp->surge, off);
    exp->heave = shift(exp->heave, off);
  } else if (!moored && w.exp.buoy) {
    exp = *w.exp.buoy;
  }
  if (!sph && !exp) throw std::runtime_error("neither SPH bodies nor an experiment trajectory");
  if (sph) t1 = std::max(t1, sph->heave.t.back());
  if (exp) t1 = std::max(t1, exp->heave.t.back());
  auto [ts, thv] = theory_buoy(th, xb, t1);
  if (!moored) {
    surge.push_back({"theory", ts});
    heave.push_back({"theory", thv});
  }
  const bool syn_sph = run && run->synthetic;
  const bool syn_exp = run && !run->experiment.empty()
                           ? run->synthetic || run->experiment_synthetic
                           : (w.wave->experiment && w.wave->experiment->synthetic);
  if (exp) {
    surge.push_back({label_of("experiment", syn_exp), exp->surge});
    heave.push_back({label_of("experiment", syn_exp), exp->heave});
  }
  if (sph) {
    surge.push_back({label_of("SPH", syn_sph), sph->surge});
    heave.push_back({label_of("SPH", syn_sph), sph->heave});
  }
  const std::string kind = moored ? "Moored buoy" : "Free buoy";
  std::string text = kind + " at x = " + num(xb) + " m, wave " + w.wave->name + ". ";
  text += moored ? "Seed: the moored buoy never moves more than 4 cm from rest. "
                 : "Theory: a small body following the surface (heave = eta, surge = particle "
                   "excursion at z = 0 plus the Stokes drift less the closed flume's return "
                   "current). Seed: surge drifts forward each period; SPH and experiment agree "
                   "on surge, heave differs by the side-wall reflection. ";
  if (sph) text += "SPH: " + sph->source + ". ";
  if (sph && !run->sph_about.empty()) text += "SPH run: " + run->sph_about + ". ";
  if (exp) text += "Experiment: " + exp->source + ". ";
  ctx.report.add_section(kind + ", wave " + w.wave->name, text);
  // Window: the overlap after the front reaches the buoy plus the ramp and one period.
  double a0 = xb / th.stokes.wave.group_celerity + (th.paddle.ramp_periods + 1.0) * T;
  double a1 = t1;
  for (const auto& r : heave) a1 = std::min(a1, r.s.t.back()), a0 = std::max(a0, r.s.t.front());
  auto& js = ctx.summary["waves"][w.wave->name][moored ? "moored_buoy" : "free_buoy"];
  for (int k = 0; k < 2; ++k) {
    const auto& recs = k == 0 ? surge : heave;
    const std::string q = k == 0 ? "surge" : "heave";
    analysis::Figure fig;
    fig.name = std::string(moored ? "moored_" : "free_") + q + "_wave" + w.wave->name;
    fig.title = kind + " " + q + ", wave " + w.wave->name;
    fig.xlabel = "t [s]";
    fig.ylabel = q + " [m]";
    for (const auto& r : recs) fig.add(curve(r.label, r.s));
    ctx.report.add_figure(fig);
    if (a1 > a0 + 2.0 * T)
      compare_all(ctx, kind + " " + q + ", wave " + w.wave->name, "m", recs, a0, a1, T, js[q]);
  }
  if (!(a1 > a0 + 2.0 * T))
    ctx.report.add_list(
        {"the records overlap for less than two periods after the wave "
         "reaches the buoy: no metrics"});
  std::vector<std::string> notes;
  for (const auto* m : {sph ? &*sph : nullptr, exp ? &*exp : nullptr}) {
    if (!m) continue;
    double dmax = 0.0;
    for (std::size_t i = 0; i < m->heave.x.size(); ++i)
      dmax = std::max(dmax, std::hypot(m->surge.x[i], m->heave.x[i]));
    notes.push_back(m->source + ": largest distance from the start " + num(dmax * 100, 3) + " cm");
    js["max_excursion"][m == &*sph ? "SPH" : "experiment"] = dmax;
  }
  if (!notes.empty()) ctx.report.add_list(notes);

  if (moored && run && !run->sph_mooring.empty()) {
    ctx.hash_input("mooring tension, wave " + w.wave->name, run->sph_mooring);
    const MooringTension mt = read_mooring_tension(run->sph_mooring);
    analysis::Figure fig;
    fig.name = "tension_wave" + w.wave->name;
    fig.title = "Mooring line tension, wave " + w.wave->name + (syn_sph ? " (synthetic)" : "");
    fig.xlabel = "t [s]";
    fig.ylabel = "T [N]";
    analysis::Table t;
    t.caption = "Line tension, wave " + w.wave->name +
                (run->published.empty() ? "" : "; seed: " + run->published);
    t.header = {"line end", "max of samples [N]", "max of interval peaks [N]", "mean [N]"};
    for (std::size_t i = 0; i < mt.names.size(); ++i) {
      fig.add(curve(mt.names[i], mt.tension[i]));
      // A slack line's snap loads last less than an output interval, so the samples miss
      // them: our mooring.csv's peak over each interval (at the line's own time step) is drawn
      // as points beside the samples.
      if (!mt.peak[i].x.empty()) {
        analysis::Curve pc = curve(mt.names[i] + ", interval peaks", mt.peak[i]);
        pc.style = "points";
        fig.add(std::move(pc));
      }
      const auto& v = mt.tension[i].x;
      const double mx = *std::max_element(v.begin(), v.end());
      const double pk = mt.peak[i].x.empty()
                            ? std::nan("")
                            : *std::max_element(mt.peak[i].x.begin(), mt.peak[i].x.end());
      t.rows.push_back({mt.names[i], num(mx, 3), num(pk, 3), num(analysis::mean(v), 3)});
      js["tension"][mt.names[i]] = {{"max", mx}, {"peak", std::isnan(pk) ? mx : pk}};
    }
    ctx.report.add_figure(fig);
    ctx.report.add_table(t);
  }
}

}  // namespace

void section_free_buoy(Context& ctx, WaveState& w) {
  buoy_section(ctx, w, w.wave->free_buoy ? &*w.wave->free_buoy : nullptr, false);
}

void section_moored_buoy(Context& ctx, WaveState& w) {
  buoy_section(ctx, w, &*w.wave->moored_buoy, true);
}

void section_decay(Context& ctx) {
  const Decay& d = *ctx.campaign->decay;
  const Buoy& b = ctx.campaign->buoy;
  const auto sphere = wavetheory::floating_sphere_heave(b.radius, b.mass);
  analysis::DecayOptions opt;
  opt.mass = b.mass;
  opt.added_mass = sphere.added_mass;
  analysis::Table t;
  t.caption =
      "Heave decay test (seed table 6.3): damped period T_d, damping ratio zeta, natural "
      "period T_n; deviation from the experiment's published " +
      num(d.experiment_period) + " s";
  t.header = {"source",   "T_d [s]", "T_d 95 % [s]",
              "zeta [-]", "T_n [s]", "T_d vs " + num(d.experiment_period) + " s"};
  auto dev = [&](double td) {
    return d.experiment_period > 0 ? num(100.0 * (td / d.experiment_period - 1.0), 3) + " %" : "";
  };
  analysis::Figure fig;
  fig.name = "decay";
  fig.title = "Heave decay test";
  fig.xlabel = "t [s]";
  fig.ylabel = "heave [m]";
  auto& js = ctx.summary["decay"];
  // The first record's window (times from its release) and rest level, for the release model.
  std::optional<analysis::Signal> first;
  double first_rest = 0.0;
  auto analyse = [&](const std::string& label, analysis::Signal s) {
    if (d.window) s = clip(s, d.window->first, d.window->second);
    s = from_release(s);
    const auto r = analysis::analyse_decay(s, opt);
    if (!first) {
      first = s;
      first_rest = r.equilibrium;
    }
    fig.add(curve(label, s));
    if (r.fit.converged) {
      analysis::Signal f{s.t, std::vector<double>(s.t.size())};
      for (std::size_t i = 0; i < s.t.size(); ++i) {
        const double tt = s.t[i] - r.fit.t0;
        f.x[i] = r.fit.offset.value + r.fit.amplitude.value *
                                          std::exp(-r.fit.decay_rate.value * tt) *
                                          std::cos(r.fit.omega_d.value * tt + r.fit.phase.value);
      }
      fig.add(curve(label + " damped-sine fit", f));
    }
    t.rows.push_back({label, num(r.damped_period, 4), num(r.fit.damped_period.ci95, 2),
                      num(r.damping_ratio, 3), num(r.natural_period, 4), dev(r.damped_period)});
    js[label] = {{"damped_period", r.damped_period},
                 {"damping_ratio", r.damping_ratio},
                 {"natural_period", r.natural_period}};
    std::vector<std::string> warn;
    for (const auto& s2 : r.warnings) warn.push_back(label + ": " + s2);
    return warn;
  };
  std::vector<std::string> notes;
  if (!d.sph_bodies.empty()) {
    ctx.hash_input("decay SPH bodies", d.sph_bodies);
    const auto m = read_body_motion(d.sph_bodies, d.mk);
    auto w = analyse(label_of("SPH", d.synthetic), m.heave);
    notes.insert(notes.end(), w.begin(), w.end());
  }
  if (!d.experiment.empty()) {
    ctx.hash_input("decay experiment", d.experiment);
    const analysis::Signal h = d.experiment_column == "heave"
                                   ? read_trajectory(d.experiment).heave
                                   : read_column(d.experiment, d.experiment_column);
    auto w = analyse(label_of("experiment", d.synthetic || d.experiment_synthetic), h);
    notes.insert(notes.end(), w.begin(), w.end());
  }
  t.rows.push_back({"theory (Hulme 1982 added mass, radiation damping)",
                    num(sphere.damped_period, 4), "", num(sphere.damping_ratio, 3),
                    num(sphere.natural_period, 4), dev(sphere.damped_period)});
  if (d.release > 0.0 && !first)
    notes.push_back("[decay] release = " + num(d.release) +
                    " m: no record (sph_bodies, experiment) to take the model's window from");
  if (d.release > 0.0 && first) {
    // Released d.release above equilibrium: the cap's hydrostatic force softens as the buoy
    // leaves its equator, which lengthens the period over the first cycles; sampled at the
    // first record's times from its release and analysed by the same method.
    std::vector<double> tt;
    for (double x : first->t) tt.push_back(x - first->t.front());
    const auto m = analysis::analyse_sphere_release(sphere, d.release, tt, opt);
    analysis::Signal c{first->t, m.series.x};
    for (double& x : c.x) x += first_rest;
    fig.add(curve("theory, large amplitude", c));
    t.rows.push_back({"theory, large amplitude (release " + num(d.release) +
                          " m: the cap's hydrostatic force; same window)",
                      num(m.decay.damped_period, 4), "", num(m.decay.damping_ratio, 3),
                      num(m.decay.natural_period, 4), dev(m.decay.damped_period)});
    js["theory_release"] = {{"release", d.release},
                            {"damped_period", m.decay.damped_period},
                            {"damping_ratio", m.decay.damping_ratio}};
  }
  if (d.sph_period > 0)
    t.rows.push_back({"published: SPH", num(d.sph_period, 4), "", "", "", dev(d.sph_period)});
  if (d.experiment_period > 0)
    t.rows.push_back({"published: experiment", num(d.experiment_period, 4), "", "", "",
                      dev(d.experiment_period)});
  js["theory"] = {{"damped_period", sphere.damped_period}, {"damping_ratio", sphere.damping_ratio}};
  ctx.report.add_section("Decay test",
                         "Heave free decay of the buoy (R = " + num(b.radius) +
                             " m, M = " + num(b.mass) +
                             " kg), analysed from the largest excursion on by "
                             "analysis::analyse_decay (damped-sine fit, log decrement)." +
                             (d.sph_about.empty() ? std::string() : " SPH run: " + d.sph_about));
  ctx.report.add_figure(fig);
  ctx.report.add_table(t);
  if (!notes.empty()) ctx.report.add_list(notes);
}

}  // namespace wavetank::pipeline
