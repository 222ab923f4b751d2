// Stage "theory": the wave from the paddle settings (Biesel, dispersion, Stokes 2nd order,
// Madsen's paddle, the regime), and the wave-table section of the report.
#include <cctype>
#include <cmath>
#include <cstdio>

#include "context.hpp"
#include "wavetank/wavetheory/biesel.hpp"
#include "wavetank/wavetheory/dispersion.hpp"
#include "wavetank/wavetheory/spectrum.hpp"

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

analysis::Curve styled(Role role, analysis::Curve c) {
  switch (role) {
    case Role::theory:
      c.color = "#000000";
      break;
    case Role::recommended:
      c.color = "#CC79A7";
      c.dash = 2;
      break;
    case Role::sph:
      c.color = "#0072B2";
      break;
    case Role::experiment:
      c.color = "#D55E00";
      break;
    case Role::tracked:
      c.color = "#009E73";
      break;
  }
  return c;
}

Named named(Role role, analysis::Signal s, bool synthetic, std::string name, std::string key) {
  static const char* names[] = {"theory", "theory (recommended)", "SPH", "experiment",
                                "tracked video"};
  static const char* keys[] = {"theory", "recommended_theory", "sph", "experiment", "tracked"};
  const auto i = static_cast<std::size_t>(role);
  Named n{role, std::move(s), synthetic, name.empty() ? names[i] : std::move(name),
          key.empty() ? keys[i] : std::move(key)};
  if (synthetic) n.label += " (synthetic)";
  return n;
}

analysis::Curve curve(const Named& r, double t0, double t1) {
  return styled(r.role, curve(r.label, clip(r.s, t0, t1)));
}

std::string identifier(const std::string& text) {
  std::string o;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u))
      o += static_cast<char>(std::tolower(u));
    else if (!o.empty() && o.back() != '_')
      o += '_';
  }
  while (!o.empty() && o.back() == '_') o.pop_back();
  return o;
}

std::string figure_id(const std::string& wave) {
  std::string o = wave;
  for (char& c : o)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '-';
  return o;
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

namespace {

/// An irregular wave's target spectrum, or a solitary wave's profile and paddle timing.
WaveTheory other_theory(const Wave& wave, double d) {
  WaveTheory th;
  th.kind = wave.kind;
  if (wave.kind == WaveKind::irregular) {
    const SeaState& sea = *wave.sea;
    th.spectrum = sea.spectrum == "jonswap" ? wavetheory::make_jonswap(sea.hm0, sea.tp, sea.gamma)
                                            : wavetheory::make_pierson_moskowitz(sea.hm0, sea.tp);
    th.stokes.wave = wavetheory::linear_wave(sea.tp, d);  // the peak's wave
    th.height = sea.hm0;
    return th;
  }
  // The paddle law of the SPH case's <piston_solitary> (Goring 1978): where and when the crest
  // leaves the paddle, so that the theory's arrival times are on the SPH clock.
  wavetheory::SolitaryPaddleOptions so;
  so.paddle.depth = d;
  so.theory = wavetheory::parse_solitary_theory(wave.solitary_theory);
  so.pulses = {{*wave.height, 0.0}};
  const auto law = wavetheory::make_solitary_paddle(so);
  th.solitary = SolitaryPrediction{law->waves().at(0), law->crest_time(0), law->crest_position(0)};
  th.height = *wave.height;
  return th;
}

}  // namespace

void stage_theory(Context& ctx, WaveState& w) {
  const Wave& wave = *w.wave;
  const double d = ctx.campaign->flume.depth;
  if (wave.kind != WaveKind::regular) {
    w.theory = other_theory(wave, d);
    return;
  }
  WaveTheory th;
  // The paddle moves as in the SPH case (Madsen 1971, one period of linear ramp; the flume2d
  // cases' <piston> has waveorder 2, ramp 1): the same function drives the SPH piston.
  th.paddle = wave.stroke ? wavetheory::madsen_from_stroke(*wave.stroke, wave.period, d, 0.0, 1.0)
                          : wavetheory::madsen_from_height(*wave.height, wave.period, d, 0.0, 1.0);
  th.height = th.paddle.height;
  th.stroke = th.paddle.stroke;
  th.stokes = wavetheory::make_stokes2(th.height, wave.period, d);
  th.regime = wavetheory::classify_regime(th.height, wave.period, d);
  // Le Mehaute's chart puts the wave above Stokes 2: the stream function (Fenton 1988) is
  // drawn beside it. A closed flume has no net mass transport (Stokes's second definition).
  const std::string& rec = th.regime.recommended_theory;
  if (rec == "stokes3" || rec == "stokes4" || rec == "stream-function") {
    try {
      wavetheory::StreamFunctionOptions so;
      so.criterion = wavetheory::CurrentCriterion::mass_transport;
      th.stream = wavetheory::solve_stream_function(th.height, wave.period, d, so);
    } catch (const std::exception& e) {
      th.stream_error = e.what();
    }
  }
  // nanoCIEM machine limit (REFERENCE.md sec. 4.2): S0_max = 0.1 T - 0.01 m up to T = 1.1 s.
  th.max_stroke = (wave.period <= 1.1) ? 0.1 * wave.period - 0.01 : 0.10;
  w.theory = th;
}

analysis::Signal theory_eta(const WaveTheory& th, double x, const std::vector<double>& t) {
  // Piston displacement (S0/2) sin(wt) makes eta = (H/2) cos(kx - wt) far from the paddle
  // (Dean & Dalrymple 1991, sec. 6.2: the surface follows the paddle's velocity).
  analysis::Signal s{t, std::vector<double>(t.size())};
  for (std::size_t i = 0; i < t.size(); ++i)
    s.x[i] = switch_on(th, x, t[i]) * th.stokes.eta(x, t[i]);
  return s;
}

analysis::Signal stream_eta(const WaveTheory& th, double x, const std::vector<double>& t) {
  analysis::Signal s{t, std::vector<double>(t.size())};
  for (std::size_t i = 0; i < t.size(); ++i)
    s.x[i] = switch_on(th, x, t[i]) * th.stream->eta(x, t[i]);
  return s;
}

double switch_on(const WaveTheory& th, double x, double t) {
  const double tau = t - x / th.stokes.wave.group_celerity;
  const double ramp = th.paddle.ramp_periods * th.paddle.period;
  return tau <= 0.0 ? 0.0 : (ramp > 0.0 && tau < ramp ? tau / ramp : 1.0);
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
      "dispersion, the regime on Le Mehaute's chart (read to some 5-10 % in H), Madsen's (1971) "
      "second-order paddle and its validity: the Ursell number H L^2/d^3 < 8 pi^2/3 = " +
      num(wavetheory::kMadsenLimit, 4);
  t.header = {"wave",
              "T [s]",
              "S0 [m]",
              "H [m]",
              "L [m]",
              "kd [-]",
              "d/L [-]",
              "depth",
              "Ursell H L^2/d^3 [-]",
              "theory (Le Mehaute)",
              "Madsen valid",
              "2nd-order stroke [m]",
              "S0 <= S0_max"};
  auto& js = ctx.summary["waves"];
  for (const auto& w : ctx.waves) {
    if (w.wave->kind != WaveKind::regular) continue;  // section_other_wave_table
    if (!w.theory) {
      t.rows.push_back({w.wave->name, num(w.wave->period), "theory failed"});
      continue;
    }
    const WaveTheory& th = *w.theory;
    const auto& lw = th.stokes.wave;
    t.rows.push_back(
        {w.wave->name, num(w.wave->period), num(th.stroke), num(th.height), num(lw.wavelength),
         num(lw.kd, 3), num(th.regime.relative_depth, 3), th.regime.depth_regime,
         num(th.regime.ursell, 3), th.regime.recommended_theory, th.paddle.valid ? "yes" : "NO",
         num(2.0 * th.paddle.second_amp, 3),
         th.stroke <= th.max_stroke + 1e-12 ? "yes" : "NO (" + num(th.max_stroke, 3) + ")"});
    js[w.wave->name]["theory"] = {{"height", th.height},
                                  {"stroke", th.stroke},
                                  {"wavelength", lw.wavelength},
                                  {"kd", lw.kd},
                                  {"ursell", th.regime.ursell},
                                  {"regime", th.regime.depth_regime},
                                  {"recommended_theory", th.regime.recommended_theory},
                                  {"madsen_valid", th.paddle.valid}};
    if (th.stream)
      js[w.wave->name]["theory"]["stream_function"] = {{"wavelength", th.stream->wavelength},
                                                       {"crest", th.stream->crest},
                                                       {"trough", th.stream->trough}};
  }
  if (t.rows.empty()) {  // only irregular and solitary waves
    section_other_wave_table(ctx);
    return;
  }
  ctx.report.add_section("Wave table (theory)", "From the campaign's paddle settings in d = " +
                                                    num(ctx.campaign->flume.depth) +
                                                    " m of water.");
  ctx.report.add_table(t);
  std::vector<std::string> warn;
  for (const auto& w : ctx.waves) {
    if (!w.theory) continue;
    for (const auto& s : w.theory->regime.warnings)
      warn.push_back("wave " + w.wave->name + ": " + s);
    if (w.theory->stream)
      warn.push_back("wave " + w.wave->name +
                     ": the free surface and the orbital velocities show the stream function "
                     "(Fenton 1988, no mass transport) beside Stokes 2nd order, which the study "
                     "uses; the metrics are given for both");
    else if (!w.theory->stream_error.empty())
      warn.push_back("wave " + w.wave->name + ": the recommended stream function failed (" +
                     w.theory->stream_error + "): Stokes 2nd order only");
  }
  if (!warn.empty()) ctx.report.add_list(warn);
  section_other_wave_table(ctx);
}

}  // namespace wavetank::pipeline
