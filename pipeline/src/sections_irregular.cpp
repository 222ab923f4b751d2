// Report sections of the waves that are not regular: an irregular sea state (the gauge spectra
// against the target spectrum, spectral and zero-crossing statistics) and a solitary wave (the
// crest's height and arrival at each gauge against the theory's profile and celerity).
#include <algorithm>
#include <cmath>

#include "context.hpp"
#include "wavetank/analysis/spectrum.hpp"
#include "wavetank/analysis/waves.hpp"
#include "wavetank/wavetheory/dispersion.hpp"
#include "wavetank/wavetheory/spectrum.hpp"

namespace wavetank::pipeline {
namespace {

/// Group celerity [m/s] of frequency f [Hz] in depth d [m].
double group_celerity(double f, double d) {
  return wavetheory::linear_wave(1.0 / f, d).group_celerity;
}

/// The window of an irregular wave [s]: the campaign's, else from the arrival of the band's
/// slowest component at x (its group velocity) plus two peak periods of ramp, to the record's end.
std::pair<double, double> sea_window(const Wave& wave, double x, double d, double t_end) {
  if (wave.window) return *wave.window;
  const SeaState& s = *wave.sea;
  const double t0 = x / group_celerity(s.band.second / s.tp, d) + 2.0 * s.tp;
  return {t0, t_end};
}

/// Welch segments of about 20 peak periods (at least 4 segments when the record is longer than
/// 80 Tp), never longer than the record: the bin df = 1 / segment.
std::size_t segment_samples(const analysis::Signal& s, double tp) {
  const double dt = (s.t.back() - s.t.front()) / static_cast<double>(s.t.size() - 1);
  const auto n = s.t.size();
  const auto want = static_cast<std::size_t>(std::lround(20.0 * tp / dt));
  return std::clamp<std::size_t>(std::max(want, n / 4), std::min<std::size_t>(16, n), n);
}

/// The time [s] and value of a record's largest sample, refined by a parabola through the three
/// samples around it.
std::pair<double, double> crest_of(const analysis::Signal& s) {
  const auto i = static_cast<std::size_t>(std::max_element(s.x.begin(), s.x.end()) - s.x.begin());
  if (i == 0 || i + 1 >= s.x.size()) return {s.t[i], s.x[i]};
  const double a = s.x[i - 1], b = s.x[i], c = s.x[i + 1];
  const double den = a - 2.0 * b + c;
  const double u = den < 0.0 ? 0.5 * (a - c) / den : 0.0;  // in samples
  const double h = u >= 0.0 ? s.t[i + 1] - s.t[i] : s.t[i] - s.t[i - 1];
  return {s.t[i] + u * h, b - 0.25 * (a - c) * u};
}

}  // namespace

void section_other_wave_table(Context& ctx) {
  const double d = ctx.campaign->flume.depth;
  analysis::Table irr, sol;
  irr.caption =
      "Irregular waves: the target spectrum (JONSWAP: Hasselmann et al. 1973; Pierson & "
      "Moskowitz 1964), its mean periods (IAHR/PIANC 1986), the peak wave by linear dispersion "
      "and the paddle's band";
  irr.header = {"wave",      "spectrum",   "Hm0 [m]",   "Tp [s]",
                "gamma [-]", "Tm01 [s]",   "Tm02 [s]",  "Lp [m]",
                "kp d [-]",  "Hm0/Lp [-]", "band [fp]", "Hm0 over the band [m]"};
  sol.caption =
      "Solitary waves: the profile H sech^2(K (x - c t)) of the theory, and the paddle's timing "
      "(Goring 1978: the crest leaves the paddle half-way through its stroke)";
  sol.header = {"wave",
                "theory",
                "H [m]",
                "H/d [-]",
                "c [m/s]",
                "K [1/m]",
                "crest leaves the paddle at t [s]"};
  auto& js = ctx.summary["waves"];
  for (const auto& w : ctx.waves) {
    if (w.wave->kind == WaveKind::regular) continue;
    if (!w.theory) {
      (w.wave->kind == WaveKind::irregular ? irr : sol)
          .rows.push_back({w.wave->name, "theory failed"});
      continue;
    }
    const WaveTheory& th = *w.theory;
    if (th.spectrum) {
      const SeaState& s = *w.wave->sea;
      const auto& lw = th.stokes.wave;
      const double fp = 1.0 / s.tp;
      const double m0_band =
          wavetheory::spectral_moment(*th.spectrum, 0, s.band.first * fp, s.band.second * fp);
      irr.rows.push_back({w.wave->name, s.spectrum, num(s.hm0), num(s.tp),
                          s.spectrum == "jonswap" ? num(s.gamma, 3) : "-",
                          num(wavetheory::mean_period_m01(*th.spectrum)),
                          num(wavetheory::mean_period_m02(*th.spectrum)), num(lw.wavelength),
                          num(lw.kd, 3), num(s.hm0 / lw.wavelength, 3),
                          num(s.band.first, 3) + "-" + num(s.band.second, 3),
                          num(4.0 * std::sqrt(m0_band))});
      js[w.wave->name]["theory"] = {{"kind", "irregular"},
                                    {"hm0", s.hm0},
                                    {"tp", s.tp},
                                    {"tm01", wavetheory::mean_period_m01(*th.spectrum)},
                                    {"tm02", wavetheory::mean_period_m02(*th.spectrum)},
                                    {"wavelength", lw.wavelength},
                                    {"kd", lw.kd},
                                    {"hm0_band", 4.0 * std::sqrt(m0_band)}};
    } else if (th.solitary) {
      const auto& sw = th.solitary->wave;
      sol.rows.push_back({w.wave->name, w.wave->solitary_theory, num(sw.height),
                          num(sw.height / d, 3), num(sw.celerity), num(sw.K),
                          num(th.solitary->crest_time)});
      js[w.wave->name]["theory"] = {{"kind", "solitary"},
                                    {"height", sw.height},
                                    {"celerity", sw.celerity},
                                    {"crest_time", th.solitary->crest_time}};
    }
  }
  if (irr.rows.empty() && sol.rows.empty()) return;
  ctx.report.add_section("Irregular and solitary waves (theory)",
                         "From the campaign's targets in d = " + num(d) + " m of water.");
  if (!irr.rows.empty()) ctx.report.add_table(irr);
  if (!sol.rows.empty()) ctx.report.add_table(sol);
}

void section_sea_state(Context& ctx, WaveState& w) {
  const auto& f = ctx.campaign->flume;
  const WaveTheory& th = *w.theory;
  const SeaState& sea = *w.wave->sea;
  const double fp = 1.0 / sea.tp, f_lo = sea.band.first * fp, f_hi = sea.band.second * fp;
  std::vector<Named> recs;
  const bool syn = w.wave->experiment && w.wave->experiment->synthetic;
  if (w.sph) {
    auto it = w.sph->eta.find(f.gauge_x);
    for (auto i = w.sph->eta.begin(); i != w.sph->eta.end(); ++i)
      if (std::abs(i->first - f.gauge_x) < 1e-6) it = i;
    if (it == w.sph->eta.end())
      throw std::runtime_error("the SPH records have no gauge at x = " + num(f.gauge_x) + " m");
    recs.push_back(named(Role::sph, it->second));
  }
  if (w.exp.eta) recs.push_back(named(Role::experiment, *w.exp.eta, syn));
  if (recs.empty()) throw std::runtime_error("no SPH or experiment record of the sea state");
  const double hm0_band = 4.0 * std::sqrt(wavetheory::spectral_moment(*th.spectrum, 0, f_lo, f_hi));

  ctx.report.add_section(
      "Sea state at the gauge, wave " + w.wave->name,
      "x = " + num(f.gauge_x) + " m from the paddle. Target: " + sea.spectrum +
          ", Hm0 = " + num(sea.hm0) + " m, Tp = " + num(sea.tp) + " s" +
          (sea.spectrum == "jonswap" ? ", gamma = " + num(sea.gamma, 3) : std::string()) +
          "; its Hm0 over the paddle's band " + num(f_lo, 3) + "-" + num(f_hi, 3) + " Hz is " +
          num(hm0_band) +
          " m. Spectra by Welch's method (Hann windows of about 20 peak periods, half "
          "overlapping); Hm0 = 4 sqrt(m0) over the band, Tp from the peak refined by a parabola; "
          "H1/3, Hmax and Tz from the zero up-crossings. The statistics need no common clock: "
          "each record is analysed over its own window." +
          (syn ? " The experiment is SYNTHETIC." : std::string()));
  analysis::Table t;
  t.caption = "Spectral and zero-crossing statistics (docs/analysis.md, spectrum and waves)";
  t.header = {"record",   "window [s]",         "Hm0 [m]",  "Hm0 / target [-]",
              "Tp [s]",   "fp - target [bins]", "Tm01 [s]", "Tm02 [s]",
              "H1/3 [m]", "Hmax [m]",           "Tz [s]",   "waves"};
  analysis::Figure fig;
  fig.name = "spectrum_wave" + figure_id(w.wave->name);
  fig.title = "Spectrum at x = " + num(f.gauge_x) + " m, wave " + w.wave->name;
  fig.xlabel = "f [Hz]";
  fig.ylabel = "S(f) [m^2/Hz]";
  {
    analysis::Signal target;
    for (double fr = 0.2 * fp; fr <= f_hi + 1e-12; fr += fp / 100.0) {
      target.t.push_back(fr);
      target.x.push_back(th.spectrum->density(fr));
    }
    fig.add(styled(Role::theory, curve("target (" + sea.spectrum + ")", target)));
  }
  analysis::Figure series;
  series.name = "eta_wave" + figure_id(w.wave->name);
  series.title = "Free surface at x = " + num(f.gauge_x) + " m, wave " + w.wave->name +
                 " (the first 20 peak periods of each window)";
  series.xlabel = "t [s]";
  series.ylabel = "eta [m]";
  auto& js = ctx.summary["waves"][w.wave->name]["sea_state"];
  std::vector<std::string> warn;
  for (const auto& r : recs) {
    const auto [t0, t1] = sea_window(*w.wave, f.gauge_x, f.depth, r.s.t.back());
    if (t1 - t0 < 5.0 * sea.tp) {
      warn.push_back(r.label + ": the window " + num(t0, 3) + "-" + num(t1, 3) +
                     " s is shorter than 5 peak periods: no statistics");
      continue;
    }
    const analysis::Signal s = clip(r.s, t0, t1);
    const analysis::Spectrum sp = analysis::welch(s, segment_samples(s, sea.tp));
    const analysis::SpectralParameters p = analysis::spectral_parameters(sp, f_lo, f_hi);
    const analysis::WaveStatistics z = analysis::zero_crossing(s);
    const double bins = (p.fp - fp) / sp.df;
    t.rows.push_back({r.label, num(t0, 3) + "-" + num(t1, 3), num(p.hm0), num(p.hm0 / hm0_band, 3),
                      num(p.tp), num(bins, 2), num(p.tm01), num(p.tm02), num(z.h13), num(z.hmax),
                      num(z.tz), std::to_string(z.count)});
    js[r.key] = {{"label", r.label},   {"synthetic", r.synthetic},
                 {"window", {t0, t1}}, {"hm0", p.hm0},
                 {"tp", p.tp},         {"df", sp.df},
                 {"tm01", p.tm01},     {"tm02", p.tm02},
                 {"h13", z.h13},       {"hmax", z.hmax},
                 {"tz", z.tz},         {"waves_counted", z.count}};
    if (std::abs(bins) > 1.0)
      warn.push_back(r.label + ": the peak is " + num(bins, 2) + " bins (" + num(sp.df, 3) +
                     " Hz) from the target's");
    analysis::Signal dens;
    for (std::size_t k = 0; k < sp.frequency.size(); ++k)
      if (sp.frequency[k] > 0.0 && sp.frequency[k] <= f_hi) {
        dens.t.push_back(sp.frequency[k]);
        dens.x.push_back(sp.density[k]);
      }
    fig.add(styled(r.role, curve(r.label, dens)));
    series.add(curve(r, t0, std::min(t1, t0 + 20.0 * sea.tp)));
  }
  js["target"] = {{"hm0_band", hm0_band}, {"tp", sea.tp}};
  ctx.report.add_table(t);
  ctx.report.add_figure(fig);
  ctx.report.add_figure(series);
  if (!warn.empty()) ctx.report.add_list(warn);
}

void section_solitary(Context& ctx, WaveState& w) {
  const auto& f = ctx.campaign->flume;
  const SolitaryPrediction& sol = *w.theory->solitary;
  const double H = sol.wave.height;
  analysis::Table t;
  t.caption =
      "The crest at each SPH gauge (the record's largest value, refined by a parabola) "
      "against the theory's height H and arrival time x / c after the crest left the "
      "paddle";
  t.header = {"x [m]",       "crest [m]",          "crest / H [-]",
              "arrival [s]", "theory arrival [s]", "difference [s]"};
  auto& js = ctx.summary["waves"][w.wave->name]["solitary"];
  double sx = 0, st = 0, sxx = 0, sxt = 0;
  int n = 0;
  const bool syn = w.wave->experiment && w.wave->experiment->synthetic;
  // The paddle's stroke is twice its position when the crest leaves it (Goring's motion is
  // odd about that instant): gauges it sweeps over are left out.
  const double stroke = 2.0 * sol.crest_position;
  std::vector<std::string> swept;
  if (w.sph)
    for (const auto& [x, rec] : w.sph->eta) {
      if (x <= stroke) {
        swept.push_back(num(x));
        continue;
      }
      const analysis::Signal s =
          w.wave->window ? clip(rec, w.wave->window->first, w.wave->window->second) : rec;
      if (s.t.size() < 3) continue;
      const auto [tc, crest] = crest_of(s);
      t.rows.push_back({num(x), num(crest), num(crest / H, 3), num(tc), num(sol.arrival(x)),
                        num(tc - sol.arrival(x), 3)});
      js["sph"]["gauges"].push_back(
          {{"x", x}, {"crest", crest}, {"crest_time", tc}, {"theory_crest_time", sol.arrival(x)}});
      if (x >= 2.0 * f.depth) {  // past the paddle's near field
        sx += x, st += tc, sxx += x * x, sxt += x * tc;
        ++n;
      }
    }
  std::string cel;
  if (n >= 2) {
    const double slope = (n * sxt - sx * st) / (n * sxx - sx * sx);
    js["sph"]["celerity"] = 1.0 / slope;
    cel = " Celerity from the SPH arrival times at the " + std::to_string(n) +
          " gauges beyond 2 d (least squares): " + num(1.0 / slope) + " m/s, " +
          num(100.0 * (1.0 / slope / sol.wave.celerity - 1.0), 3) + " % from the theory's " +
          num(sol.wave.celerity) + " m/s.";
  }
  std::string exp_text;
  std::optional<std::pair<double, double>> exp_crest;
  if (w.exp.eta) {
    exp_crest = crest_of(*w.exp.eta);
    js["experiment"] = {
        {"crest", exp_crest->second}, {"crest_time", exp_crest->first}, {"synthetic", syn}};
    exp_text = " Experiment at x = " + num(f.gauge_x) + " m" + (syn ? " (SYNTHETIC)" : "") +
               ": crest " + num(exp_crest->second) + " m (" + num(exp_crest->second / H, 3) +
               " H); in the figure it is moved in time to put its crest on the theory's.";
  }
  std::string swept_text;
  if (!swept.empty()) {
    swept_text =
        " Left out: the gauges within the paddle's stroke of " + num(stroke, 3) + " m (x =";
    for (const auto& x : swept) swept_text += " " + x;
    swept_text += " m).";
  }
  ctx.report.add_section("Solitary wave, wave " + w.wave->name,
                         w.wave->solitary_theory + " solitary wave of H = " + num(H) + " m (" +
                             num(H / f.depth, 3) + " d), c = " + num(sol.wave.celerity) + " m/s." +
                             cel + swept_text + exp_text);
  if (!t.rows.empty()) ctx.report.add_table(t);
  // The profile at the gauge: theory on the SPH clock, SPH, experiment crest-aligned.
  const double ta = sol.arrival(f.gauge_x), half = 3.8 / (sol.wave.K * sol.wave.celerity);
  analysis::Signal th;
  for (double tt = std::max(0.0, ta - 2.0 * half); tt <= ta + 2.0 * half; tt += 0.005) {
    th.t.push_back(tt);
    th.x.push_back(sol.eta(f.gauge_x, tt));
  }
  analysis::Figure fig;
  fig.name = "eta_wave" + figure_id(w.wave->name);
  fig.title = "Solitary wave at x = " + num(f.gauge_x) + " m, wave " + w.wave->name;
  fig.xlabel = "t [s]";
  fig.ylabel = "eta [m]";
  fig.add(curve(named(Role::theory, th, false, "theory (" + w.wave->solitary_theory + ")")));
  if (w.sph)
    for (const auto& [x, rec] : w.sph->eta)
      if (std::abs(x - f.gauge_x) < 1e-6)
        fig.add(curve(named(Role::sph, rec), th.t.front(), th.t.back()));
  if (exp_crest) {
    const double shift_by = ta - exp_crest->first;
    analysis::Signal e = *w.exp.eta;
    for (double& tt : e.t) tt += shift_by;
    fig.add(curve(named(Role::experiment, e, syn, "experiment (crest-aligned)"), th.t.front(),
                  th.t.back()));
  }
  ctx.report.add_figure(fig);
}

}  // namespace wavetank::pipeline
