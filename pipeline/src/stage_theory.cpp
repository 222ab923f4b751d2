// Stage "theory": the wave from the paddle settings (Biesel, dispersion, Stokes 2nd order,
// Madsen's paddle, the regime), and the wave-table section of the report.
#include <cmath>
#include <cstdio>

#include "context.hpp"
#include "wavetank/wavetheory/biesel.hpp"
#include "wavetank/wavetheory/dispersion.hpp"

namespace wavetank::pipeline {

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char s[64];
  std::snprintf(s, sizeof s, "%.*g", digits, v);
  return s;
}

analysis::Curve curve(const std::string& label, const analysis::Signal& s) {
  return analysis::Curve{label, s.t, s.x, "lines"};
}

analysis::Signal clip(const analysis::Signal& s, double t0, double t1) {
  analysis::Signal o;
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t[i] >= t0 && s.t[i] <= t1) {
      o.t.push_back(s.t[i]);
      o.x.push_back(s.x[i]);
    }
  return o;
}

void stage_theory(Context& ctx, WaveState& w) {
  const Wave& wave = *w.wave;
  const double d = ctx.campaign->flume.depth;
  WaveTheory th;
  // The paddle moves as in the SPH case (Madsen 1971, one period of linear ramp; the flume2d
  // cases' <piston> has waveorder 2, ramp 1): the same function drives the SPH piston.
  th.paddle = wave.stroke ? wavetheory::madsen_from_stroke(*wave.stroke, wave.period, d, 0.0, 1.0)
                          : wavetheory::madsen_from_height(*wave.height, wave.period, d, 0.0, 1.0);
  th.height = th.paddle.height;
  th.stroke = th.paddle.stroke;
  th.stokes = wavetheory::make_stokes2(th.height, wave.period, d);
  th.regime = wavetheory::classify_regime(th.height, wave.period, d);
  // nanoCIEM machine limit (REFERENCE.md sec. 4.2): S0_max = 0.1 T - 0.01 m up to T = 1.1 s.
  th.max_stroke = (wave.period <= 1.1) ? 0.1 * wave.period - 0.01 : 0.10;
  w.theory = th;
}

analysis::Signal theory_eta(const WaveTheory& th, double x, const std::vector<double>& t) {
  // Piston displacement (S0/2) sin(wt) makes eta = (H/2) cos(kx - wt) far from the paddle
  // (Dean & Dalrymple 1991, sec. 6.2: the surface follows the paddle's velocity).
  analysis::Signal s{t, std::vector<double>(t.size())};
  const double front = x / th.stokes.wave.group_celerity;
  const double ramp = th.paddle.ramp_periods * th.paddle.period;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double tau = t[i] - front;
    const double r = tau <= 0.0 ? 0.0 : (ramp > 0.0 && tau < ramp ? tau / ramp : 1.0);
    s.x[i] = r * th.stokes.eta(x, t[i]);
  }
  return s;
}

std::pair<double, double> comparison_window(const Context& ctx, const WaveState& w) {
  if (w.wave->window) return *w.wave->window;
  const auto& f = ctx.campaign->flume;
  double xmax = f.gauge_x;
  for (double x : f.reflection_gauges) xmax = std::max(xmax, x);
  const WaveTheory& th = *w.theory;
  // The front (group velocity) and the paddle's ramp behind it, plus half a period.
  const double t0 =
      xmax / th.stokes.wave.group_celerity + (th.paddle.ramp_periods + 0.5) * th.paddle.period;
  double t1 = t0 + 8.0 * th.paddle.period;
  if (w.sph && !w.sph->eta.empty()) t1 = w.sph->eta.begin()->second.t.back();
  return {t0, t1};
}

void section_wave_table(Context& ctx) {
  analysis::Table t;
  t.caption =
      "The waves from the paddle settings: H from the stroke (Biesel 1951), L from linear "
      "dispersion, the regime on Le Mehaute's chart, Madsen's (1971) second-order paddle "
      "and its validity H L^2/d^3 < 8 pi^2/3 = " +
      num(wavetheory::kMadsenLimit, 4);
  t.header = {"wave",
              "T [s]",
              "S0 [m]",
              "H [m]",
              "L [m]",
              "kd [-]",
              "d/L [-]",
              "depth",
              "Ursell [-]",
              "theory (Le Mehaute)",
              "Madsen HL^2/d^3 [-]",
              "Madsen valid",
              "2nd-order stroke [m]",
              "S0 <= S0_max"};
  auto& js = ctx.summary["waves"];
  for (const auto& w : ctx.waves) {
    if (!w.theory) {
      t.rows.push_back({w.wave->name, num(w.wave->period), "theory failed"});
      continue;
    }
    const WaveTheory& th = *w.theory;
    const auto& lw = th.stokes.wave;
    t.rows.push_back(
        {w.wave->name, num(w.wave->period), num(th.stroke), num(th.height), num(lw.wavelength),
         num(lw.kd, 3), num(th.regime.relative_depth, 3), th.regime.depth_regime,
         num(th.regime.ursell, 3), th.regime.recommended_theory, num(th.paddle.validity, 3),
         th.paddle.valid ? "yes" : "NO", num(2.0 * th.paddle.second_amp, 3),
         th.stroke <= th.max_stroke + 1e-12 ? "yes" : "NO (" + num(th.max_stroke, 3) + ")"});
    js[w.wave->name]["theory"] = {{"height", th.height},
                                  {"stroke", th.stroke},
                                  {"wavelength", lw.wavelength},
                                  {"kd", lw.kd},
                                  {"ursell", th.regime.ursell},
                                  {"regime", th.regime.depth_regime},
                                  {"theory", th.regime.recommended_theory},
                                  {"madsen_validity", th.paddle.validity},
                                  {"madsen_valid", th.paddle.valid}};
  }
  ctx.report.add_section("Wave table (theory)", "From the campaign's paddle settings in d = " +
                                                    num(ctx.campaign->flume.depth) +
                                                    " m of water.");
  ctx.report.add_table(t);
  std::vector<std::string> warn;
  for (const auto& w : ctx.waves)
    if (w.theory)
      for (const auto& s : w.theory->regime.warnings)
        warn.push_back("wave " + w.wave->name + ": " + s);
  if (!warn.empty()) ctx.report.add_list(warn);
}

}  // namespace wavetank::pipeline
