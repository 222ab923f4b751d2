// Report sections of the buoy: the heave decay test (seed fig. 6.10, table 6.3), surge and
// heave of the free and of the moored buoy in waves (figs. 6.13-6.15, 6.19-6.21) and the
// mooring tension (fig. 6.22). SPH records are bodies.csv / mooring.csv (ours) or
// FloatingInfo / MoorDynPlus (DualSPHysics); the experiment is a tracked trajectory.
#include <algorithm>
#include <cmath>

#include "buoy_records.hpp"
#include "buoy_theory.hpp"
#include "context.hpp"
#include "wavetank/analysis/decay.hpp"
#include "wavetank/wavetheory/sphere.hpp"

namespace wavetank::pipeline {
namespace {

/// The record from its largest excursion from the final level (the mean of its last quarter)
/// on: the release. A body held before its release sits at that excursion for a while: the
/// release is the last sample of the hold.
analysis::Signal from_release(const analysis::Signal& s) {
  const std::size_t n = s.x.size(), q = n - n / 4;
  double last = 0.0;
  for (std::size_t i = q; i < n; ++i) last += s.x[i];
  last /= static_cast<double>(n - q);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(s.x[i] - last) > std::abs(s.x[k] - last)) k = i;
  const double held = std::abs(s.x[k] - last) * (1.0 - 1e-9);
  while (k + 1 < n && std::abs(s.x[k + 1] - last) >= held) ++k;
  return {std::vector<double>(s.t.begin() + static_cast<long>(k), s.t.end()),
          std::vector<double>(s.x.begin() + static_cast<long>(k), s.x.end())};
}

}  // namespace

/// Theory surge and heave of a small floating body that follows the water at the surface
/// (buoy_theory.hpp): the mean drift u_d (Stokes drift at z = 0 and the closed flume's return
/// current, Dean & Dalrymple 1991 eqs. 11.41, 11.47) carries it from x; heave = eta (Stokes 2nd
/// order) and surge = the linear horizontal particle excursion -(H/2)/tanh(kd) sin(k x_d - wt)
/// at its drifted mean position x_d = x + D, plus D. The wave is switched on with the paddle's
/// ramp r at the front's arrival; the drift grows as r^2 (it is of second order), so D = u_d
/// int r^2 dtau: tau^3 / (3 ramp^2) within the ramp, tau - 2 ramp / 3 after it. Over a 12 s
/// run D is a sizeable part of a wavelength (wave A: about 0.25 m of 0.65 m), so heave at the
/// start's x alone would drift out of phase with the body.
std::pair<analysis::Signal, analysis::Signal> theory_buoy(const WaveTheory& th, double x,
                                                          double t1) {
  const auto t = time_base(0.0, t1 + 0.01, 0.005);  // past t1: covers the window
  analysis::Signal heave{t, std::vector<double>(t.size())};
  analysis::Signal surge{t, std::vector<double>(t.size())};
  const auto& lw = th.stokes.wave;
  const double front = x / lw.group_celerity, ramp = th.paddle.ramp_periods * th.paddle.period;
  const double drift = th.stokes.stokes_drift(0.0) + th.stokes.return_current();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double tau = t[i] - front;
    const double r = tau <= 0.0 ? 0.0 : (tau < ramp ? tau / ramp : 1.0);
    const double r2_time = tau <= 0.0   ? 0.0
                           : tau < ramp ? tau * tau * tau / (3.0 * ramp * ramp)
                                        : tau - 2.0 * ramp / 3.0;
    const double d = drift * r2_time;  // D [m]
    const double xd = x + d;
    heave.x[i] = switch_on(th, x, t[i]) * th.stokes.eta(xd, t[i]);
    surge.x[i] =
        -r * 0.5 * th.height / std::tanh(lw.kd) * std::sin(lw.k * xd - lw.omega * t[i]) + d;
  }
  return {surge, heave};
}

namespace {

void buoy_section(Context& ctx, WaveState& w, const BuoyRun* run, bool moored) {
  const WaveTheory& th = *w.theory;
  const double T = th.paddle.period;
  double xb = moored ? ctx.campaign->buoy.moored_x : ctx.campaign->buoy.x;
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
  const std::string who = std::string(moored ? "moored" : "free") + " buoy";
  // The further SPH records ([[wave.*_buoy.sph_run]]): in the figures beside the first (the
  // SPH colour, other dashes) and in the table of SPH records, not in the pairwise metrics.
  std::vector<BuoyRecord> more;
  for (std::size_t i = 0; run && i < run->more_sph.size(); ++i) {
    const BuoySphRun& m = run->more_sph[i];
    const std::string role =
        who + " SPH record " + std::to_string(i + 2) + ", wave " + w.wave->name;
    ctx.hash_input(role + " bodies", m.sph_bodies);
    BuoyRecord r{named(Role::sph, {}, run->synthetic, m.label).label, m.dp,
                 read_body_motion(m.sph_bodies, m.mk), std::nullopt, m.sph_gauges};
    if (!m.sph_mooring.empty()) {
      ctx.hash_input(role + " mooring tension", m.sph_mooring);
      r.tension = read_mooring_tension(m.sph_mooring);
    }
    if (!m.sph_gauges.empty()) ctx.hash_input(role + " gauges", m.sph_gauges);
    more.push_back(std::move(r));
  }
  if (sph) t1 = std::max(t1, sph->heave.t.back());
  if (exp) t1 = std::max(t1, exp->heave.t.back());
  // The theory where the SPH buoy is: its start, which a case may place away from the
  // campaign's nominal x (a phase of 2 pi dx / L otherwise).
  const double x_campaign = xb;
  if (sph && std::isfinite(sph->x0) && sph->x0 > 0.0) xb = sph->x0;
  const bool apart = std::abs(xb - x_campaign) > 1e-3;
  if (!moored) {
    auto [ts, thv] = theory_buoy(th, xb, t1);
    const std::string at = apart ? "theory at the SPH buoy's x = " + num(xb) + " m" : "theory";
    surge.push_back(named(Role::theory, ts, false, at));
    heave.push_back(named(Role::theory, thv, false, at));
  }
  if (!moored && apart && exp) {
    // The experiment's buoy is where the campaign says: its own theory curve (dashed).
    auto [te, tve] = theory_buoy(th, x_campaign, t1);
    const std::string at = "theory at the campaign's buoy x = " + num(x_campaign) + " m";
    surge.push_back(named(Role::theory, te, false, at, "theory_campaign_x"));
    heave.push_back(named(Role::theory, tve, false, at, "theory_campaign_x"));
  }
  const bool syn_sph = run && run->synthetic;
  const bool from_file = run && !run->experiment.empty();
  const bool syn_exp = from_file ? run->synthetic || run->experiment_synthetic
                                 : (w.wave->experiment && w.wave->experiment->synthetic);
  // A trajectory file is the experiment's; the wave's video or trajectory went through the
  // tracking stage.
  const Role exp_role = from_file ? Role::experiment : Role::tracked;
  if (exp) {
    surge.push_back(named(exp_role, exp->surge, syn_exp));
    heave.push_back(named(exp_role, exp->heave, syn_exp));
  }
  // With further records, the first one's legend carries its own label (its key stays sph).
  const std::string sph_name = run && !run->sph_label.empty() ? "SPH, " + run->sph_label : "";
  if (sph) {
    surge.push_back(named(Role::sph, sph->surge, syn_sph, sph_name));
    heave.push_back(named(Role::sph, sph->heave, syn_sph, sph_name));
  }
  const std::string kind = moored ? "Moored buoy" : "Free buoy";
  std::string text = kind + " at x = " + num(xb) + " m, wave " + w.wave->name + ". ";
  if (apart)
    text += "The SPH buoy starts at x = " + num(xb) + " m, the campaign's buoy x is " +
            num(x_campaign) + " m: a phase of " +
            num(360.0 * std::abs(xb - x_campaign) / th.stokes.wave.wavelength, 3) +
            " degrees between them" +
            (moored ? std::string(". ")
                    : std::string(": the theory is drawn at both places (dashed: the "
                                  "campaign's). ")) +
            "";
  const double limit = run ? run->published_excursion : 0.0;  // [m]
  if (moored && limit > 0.0)
    text +=
        "Study: the moored buoy never moves more than " + num(limit * 100, 3) + " cm from rest. ";
  if (!moored)
    text +=
        "Theory: a small body following the surface, drifting with the Stokes drift less "
        "the closed flume's return current (heave = eta and surge = the particle excursion "
        "at z = 0, both where the drift has carried it, plus the drift). Seed: surge drifts "
        "forward each period; SPH and experiment agree "
        "on surge, heave differs by the side-wall reflection. ";
  if (sph) text += "SPH: " + sph->source + ". ";
  if (sph && !run->sph_about.empty()) text += "SPH run: " + run->sph_about + ". ";
  for (std::size_t i = 0; run && i < run->more_sph.size(); ++i)
    text += "SPH, " + run->more_sph[i].label + ": " + more[i].motion.source +
            (run->more_sph[i].sph_about.empty() ? "" : ", " + run->more_sph[i].sph_about) + ". ";
  if (exp) text += "Experiment: " + exp->source + ". ";
  ctx.report.add_section(kind + ", wave " + w.wave->name, text);
  // Window: the overlap after the front reaches the buoy plus the ramp and one period.
  double a0 = xb / th.stokes.wave.group_celerity + (th.paddle.ramp_periods + 1.0) * T;
  double a1 = t1;
  for (const auto& r : heave) a1 = std::min(a1, r.s.t.back()), a0 = std::max(a0, r.s.t.front());
  auto& js = ctx.summary["waves"][w.wave->name][moored ? "moored_buoy" : "free_buoy"];
  if (!moored) js["theory_x"] = xb;
  for (int k = 0; k < 2; ++k) {
    const auto& recs = k == 0 ? surge : heave;
    const std::string q = k == 0 ? "surge" : "heave";
    analysis::Figure fig;
    fig.name = std::string(moored ? "moored_" : "free_") + q + "_wave" + figure_id(w.wave->name);
    fig.title = kind + " " + q + ", wave " + w.wave->name;
    fig.xlabel = "t [s]";
    fig.ylabel = q + " [m]";
    for (const auto& r : recs) fig.add(curve(r));
    // Dashed, dot-dashed, dotted: the dashes the first record's solid line leaves.
    static constexpr int more_dashes[] = {2, 4, 5};
    for (std::size_t i = 0; i < more.size(); ++i) {
      const auto& m = more[i].motion;
      analysis::Curve c = curve(
          named(Role::sph, k == 0 ? m.surge : m.heave, syn_sph, "SPH, " + run->more_sph[i].label));
      c.dash = more_dashes[i % std::size(more_dashes)];
      fig.add(c);
    }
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
    const std::string key = m == &*sph ? "sph" : (from_file ? "experiment" : "tracked");
    std::string note =
        m->source + ": largest distance from the start " + num(dmax * 100, 3) + " cm";
    if (limit > 0.0) {
      const bool within = dmax <= limit;
      note += within ? ", within the study's " : ", beyond the study's ";
      note += num(limit * 100, 3) + " cm";
      js["excursion_within_published"][key] = within;
    }
    notes.push_back(note);
    js["max_excursion"][key] = dmax;
  }
  if (limit > 0.0) js["published_excursion"] = limit;
  if (!notes.empty()) ctx.report.add_list(notes);

  std::optional<MooringTension> main_tension;
  if (moored && run && !run->sph_mooring.empty()) {
    ctx.hash_input("mooring tension, wave " + w.wave->name, run->sph_mooring);
    main_tension = read_mooring_tension(run->sph_mooring);
    const MooringTension& mt = *main_tension;
    analysis::Figure fig;
    fig.name = "tension_wave" + figure_id(w.wave->name);
    fig.title = "Mooring line tension, wave " + w.wave->name + (syn_sph ? " (synthetic)" : "");
    fig.xlabel = "t [s]";
    fig.ylabel = "T [N]";
    analysis::Table t;
    t.caption = "Line tension, wave " + w.wave->name +
                ": the peak of each wave period after the "
                "wave reaches the buoy (t >= " +
                num(a0, 3) +
                " s), from the interval peaks "
                "where the file has them" +
                (run->published.empty() ? "" : "; study: " + run->published);
    t.header = {"line end",
                "max of samples [N]",
                "max of interval peaks [N]",
                "mean [N]",
                "periods [-]",
                "peak per period: mean [N]",
                "min [N]",
                "max [N]",
                "samples' peak per period: mean [N]"};
    if (run->published_peak > 0.0) {
      t.header.push_back("mean / study's " + num(run->published_peak, 3) + " N [-]");
      t.header.push_back("samples' mean / study's [-]");
    }
    std::vector<std::string> verdicts;
    for (std::size_t i = 0; i < mt.names.size(); ++i) {
      const std::string key = identifier(mt.names[i]);
      // Every line end is an SPH record: the SPH colour, one dash type per end.
      auto end_style = [&](analysis::Curve c) {
        c = styled(Role::sph, std::move(c));
        c.dash = 1 + static_cast<int>(i % 5);
        return c;
      };
      fig.add(end_style(curve(mt.names[i], mt.tension[i])));
      // A slack line's snap loads last less than an output interval, so the samples miss
      // them: our mooring.csv's peak over each interval (at the line's own time step) is drawn
      // as points where it stands above both samples of its interval by more than 2 % of the
      // record's peak; elsewhere it lies on the line and its markers would only hide it.
      const auto& v = mt.tension[i].x;
      const double mx = *std::max_element(v.begin(), v.end());
      const bool has_peaks = !mt.peak[i].x.empty();
      const auto& pv = has_peaks ? mt.peak[i] : mt.tension[i];
      const double pk = *std::max_element(pv.x.begin(), pv.x.end());
      if (has_peaks) {
        analysis::Curve pc{mt.names[i] + ", interval peaks above the samples", {}, {}, "points"};
        for (std::size_t k = 0; k < pv.x.size(); ++k) {
          const double prev = k > 0 ? v[std::min(k - 1, v.size() - 1)] : 0.0;
          const double here = v[std::min(k, v.size() - 1)];
          if (pv.x[k] > std::max(prev, here) + 0.02 * pk) {
            pc.x.push_back(pv.t[k]);
            pc.y.push_back(pv.x[k]);
          }
        }
        if (!pc.x.empty()) fig.add(end_style(std::move(pc)));
      }
      // Peaks per wave period from the window's start: of the interval peaks (the line's
      // own time step) and of the samples alone, as the study read them (every 0.02 s).
      const std::vector<double> per = peaks_per_period(pv, a0, T),
                                per_s = peaks_per_period(mt.tension[i], a0, T);
      std::vector<std::string> row{mt.names[i], num(mx, 3), has_peaks ? num(pk, 3) : "n/a",
                                   num(analysis::mean(v), 3), std::to_string(per.size())};
      auto& jt = js["tension"][key];
      jt = {{"label", mt.names[i]}, {"synthetic", syn_sph}, {"max", mx}, {"peak", pk}};
      // The study quotes the fairlead's peak; other line ends get no ratio.
      const bool fair = mt.names[i].find("fairlead") != std::string::npos ||
                        mt.names[i].find("Fairlead") != std::string::npos;
      const bool ratio = run->published_peak > 0.0 && fair;
      if (!per.empty()) {
        const double pm = analysis::mean(per), ps = analysis::mean(per_s);
        const auto [lo, hi] = std::minmax_element(per.begin(), per.end());
        row.insert(row.end(), {num(pm, 3), num(*lo, 3), num(*hi, 3), num(ps, 3)});
        jt["peak_per_period"] = {{"periods", per.size()},
                                 {"mean", pm},
                                 {"min", *lo},
                                 {"max", *hi},
                                 {"mean_of_samples", ps}};
        if (run->published_peak > 0.0) {
          row.push_back(ratio ? num(pm / run->published_peak, 3) : "");
          row.push_back(ratio ? num(ps / run->published_peak, 3) : "");
        }
        if (ratio) {
          // Agreement: the ratio within [1 / f, f], both for the true peaks and for the
          // peaks the study's own sampling could see.
          const double f = run->agreement_factor, r = pm / run->published_peak,
                       rs = ps / run->published_peak;
          const double lo = run->published_peak_below ? 0.0 : 1.0 / f;
          const bool ok = r <= f && r >= lo, ok_s = rs <= f && rs >= lo;
          auto& jp = jt["peak_per_period"];
          jp["ratio_to_published"] = r;
          jp["samples_ratio_to_published"] = rs;
          jp["agrees_with_published"] = ok;
          jp["samples_agree_with_published"] = ok_s;
          auto says = [&](double x, bool a) {
            return num(x, 3) + " times the study's" +
                   (run->published_peak_below ? " upper bound" : "") +
                   (a ? " (agrees" : " (does not agree") + " within a factor " + num(f, 3) + ")";
          };
          verdicts.push_back(mt.names[i] + ": the mean peak per period is " + says(r, ok) +
                             " at the line's own step, and " + says(rs, ok_s) +
                             " in the samples alone (what an output every interval sees)");
        }
      } else {
        row.insert(row.end(), {"n/a", "n/a", "n/a", "n/a"});
        if (run->published_peak > 0.0) row.insert(row.end(), {"", ""});
      }
      t.rows.push_back(row);
    }
    if (run->published_peak > 0.0) js["tension_published_peak"] = run->published_peak;
    ctx.report.add_figure(fig);
    ctx.report.add_table(t);
    if (!verdicts.empty()) ctx.report.add_list(verdicts);
  }

  // The table of the SPH records, the first one's then the further ones', and the change
  // between the two finest resolutions.
  std::vector<BuoyRecord> records;
  if (sph) {
    if (!run->sph_gauges.empty())
      ctx.hash_input(who + " SPH gauges, wave " + w.wave->name, run->sph_gauges);
    records.push_back({named(Role::sph, {}, syn_sph, run->sph_label).label, run->sph_dp, *sph,
                       main_tension, run->sph_gauges});
  }
  records.insert(records.end(), std::make_move_iterator(more.begin()),
                 std::make_move_iterator(more.end()));
  buoy_records_table(ctx, w, moored, syn_sph, records, {a0, a1, T}, js);
}

}  // namespace

std::vector<double> peaks_per_period(const analysis::Signal& r, double t0, double period) {
  std::vector<double> per;
  if (r.t.empty()) return per;
  for (double p0 = t0; p0 + period <= r.t.back() + 1e-9; p0 += period) {
    double m = -1e300;
    for (std::size_t k = 0; k < r.t.size(); ++k)
      if (r.t[k] >= p0 && r.t[k] < p0 + period) m = std::max(m, r.x[k]);
    if (m > -1e300) per.push_back(m);
  }
  return per;
}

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
  // One datum and one clock for every record: heave about its own equilibrium (the fit's
  // offset), time from its own release (its largest excursion).
  analysis::Figure fig;
  fig.name = "decay";
  fig.title = "Heave decay test: heave about equilibrium from the release";
  fig.xlabel = "t - t_release [s]";
  fig.ylabel = "z - z_equilibrium [m]";
  auto& js = ctx.summary["decay"];
  // The first record's window (times from its release), for the release model.
  std::optional<analysis::Signal> first;
  // Further SPH records keep the role's colour (docs/pipeline.md, "Figures") and take other
  // dashes than the first record's solid line and the fits' short dashes: dashed, dot-dash.
  static constexpr int more_dashes[] = {2, 4, 5};
  auto analyse = [&](Role role, bool synthetic, analysis::Signal s, const std::string& name = "",
                     const std::string& key = "", int dash = 1) {
    if (d.window) s = clip(s, d.window->first, d.window->second);
    s = from_release(s);
    const auto r = analysis::analyse_decay(s, opt);
    const double t_rel = s.t.front(), rest = r.equilibrium;
    analysis::Signal rel = s;
    for (std::size_t i = 0; i < rel.t.size(); ++i) rel.t[i] -= t_rel, rel.x[i] -= rest;
    if (!first) first = rel;
    const Named rec = named(role, rel, synthetic, name, key);
    analysis::Curve rc = curve(rec);
    rc.dash = dash;
    fig.add(rc);
    if (r.fit.converged) {
      analysis::Signal f{rel.t, std::vector<double>(s.t.size())};
      for (std::size_t i = 0; i < s.t.size(); ++i) {
        const double tt = s.t[i] - r.fit.t0;
        f.x[i] = r.fit.offset.value - rest +
                 r.fit.amplitude.value * std::exp(-r.fit.decay_rate.value * tt) *
                     std::cos(r.fit.omega_d.value * tt + r.fit.phase.value);
      }
      analysis::Curve fc = rc;
      fc.label = rec.label + " damped-sine fit";
      fc.x = f.t, fc.y = f.x, fc.dash = 3;
      fig.add(fc);
    }
    const std::string& label = rec.label;
    t.rows.push_back({label, num(r.damped_period, 4), num(r.fit.damped_period.ci95, 2),
                      num(r.damping_ratio, 3), num(r.natural_period, 4), dev(r.damped_period)});
    js[rec.key] = {{"label", label},
                   {"synthetic", synthetic},
                   {"release_time", t_rel},
                   {"equilibrium", rest},
                   {"damped_period", r.damped_period},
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
    auto w = analyse(Role::sph, d.synthetic, m.heave);
    notes.insert(notes.end(), w.begin(), w.end());
  }
  std::string about_more;
  for (std::size_t i = 0; i < d.more_sph.size(); ++i) {
    const DecayRun& run = d.more_sph[i];
    ctx.hash_input("decay SPH bodies " + std::to_string(i + 2), run.bodies);
    const auto m = read_body_motion(run.bodies, run.mk);
    auto w = analyse(Role::sph, d.synthetic, m.heave, "SPH, " + run.label,
                     "sph_" + identifier(run.label), more_dashes[i % std::size(more_dashes)]);
    notes.insert(notes.end(), w.begin(), w.end());
    if (!run.about.empty()) about_more += " SPH, " + run.label + ": " + run.about;
  }
  if (!d.experiment.empty()) {
    ctx.hash_input("decay experiment", d.experiment);
    const analysis::Signal h = d.experiment_column == "heave"
                                   ? read_trajectory(d.experiment).heave
                                   : read_column(d.experiment, d.experiment_column);
    auto w = analyse(Role::experiment, d.synthetic || d.experiment_synthetic, h);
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
    const auto m = analysis::analyse_sphere_release(sphere, d.release, first->t, opt);
    fig.add(curve(named(Role::theory, {first->t, m.series.x}, false, "theory, large amplitude")));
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
  js["theory"] = {{"label", "theory (Hulme 1982 added mass, radiation damping)"},
                  {"synthetic", false},
                  {"damped_period", sphere.damped_period},
                  {"damping_ratio", sphere.damping_ratio}};
  ctx.report.add_section(
      "Decay test",
      "Heave free decay of the buoy (R = " + num(b.radius) + " m, M = " + num(b.mass) +
          " kg), analysed from the largest excursion on by "
          "analysis::analyse_decay (damped-sine fit, log decrement)." +
          (d.sph_about.empty() ? std::string() : " SPH run: " + d.sph_about) + about_more);
  ctx.report.add_figure(fig);
  ctx.report.add_table(t);
  if (!notes.empty()) ctx.report.add_list(notes);
}

}  // namespace wavetank::pipeline
