// `wavetank wave`: the wave a paddle makes. Linear dispersion, Biesel transfer, Madsen (1971)
// second-order piston motion, the surface and kinematics of the chosen theory (Airy, Stokes 2nd
// order or Fenton's stream function), regime checks; a time series of all of them with --series.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#include "wavetank/wavetheory/airy.hpp"
#include "wavetank/wavetheory/biesel.hpp"
#include "wavetank/wavetheory/dispersion.hpp"
#include "wavetank/wavetheory/madsen.hpp"
#include "wavetank/wavetheory/regime.hpp"
#include "wavetank/wavetheory/stokes2.hpp"
#include "wavetank/wavetheory/stream_function.hpp"

namespace wavetank::cli {

namespace wt = wavetank::wavetheory;

namespace {
struct WaveOptions {
  double depth = 0.0;
  double period = 0.0;
  std::optional<double> height;
  std::optional<double> stroke;
  std::optional<double> max_stroke;
  std::string paddle = "piston";
  std::optional<int> order;
  std::string at;
  std::string series;
  std::optional<double> duration;
  std::optional<double> dt;
  double ramp = 0.0;
  std::string theory = "stokes2";
  bool json = false;
};

// The theory that gives eta, u and w at a point: the one the user chose (or the regime's).
struct Theory {
  std::string name;  ///< airy | stokes2 | stream
  std::optional<wt::Airy> airy;
  std::optional<wt::Stokes2> stokes2;
  std::optional<wt::StreamFunctionWave> stream;
  double period = 0.0;  ///< [s]

  double eta(double x, double t) const {
    return airy ? airy->eta(x, t) : stokes2 ? stokes2->eta(x, t) : stream->eta(x, t);
  }
  double u(double x, double z, double t) const {
    return airy ? airy->u(x, z, t) : stokes2 ? stokes2->u(x, z, t) : stream->u(x, z, t);
  }
  double w(double x, double z, double t) const {
    return airy ? airy->w(x, z, t) : stokes2 ? stokes2->w(x, z, t) : stream->w(x, z, t);
  }
  double crest() const {
    return airy ? 0.5 * airy->height : stokes2 ? stokes2->crest() : stream->crest;
  }
  double trough() const {
    return airy ? -0.5 * airy->height : stokes2 ? stokes2->trough() : stream->trough;
  }
};

// --theory auto: the regime's recommendation where we have it; the stream function for every
// nonlinear one beyond Stokes 2 (Stokes 3-5 and cnoidal included: Fenton 1990, "Nonlinear wave
// theories", recommends the Fourier method over both, valid up to near the highest wave).
std::string theory_for_regime(const std::string& recommended) {
  if (recommended == "linear") return "airy";
  if (recommended == "stokes2") return "stokes2";
  return "stream";
}

Theory make_theory(const std::string& name, double height, double period, double depth) {
  Theory th;
  th.name = name;
  th.period = period;
  if (name == "airy") {
    th.airy = wt::make_airy(height, period, depth);
  } else if (name == "stokes2") {
    th.stokes2 = wt::make_stokes2(height, period, depth);
  } else {
    // A closed flume carries no net mass flux: Stokes's second definition of the celerity with
    // a zero depth-mean mass-transport velocity (Fenton 1988, sec. 2), not a zero Eulerian
    // current (that holds only where a return flow is allowed to leave the flume).
    wt::StreamFunctionOptions so;
    so.criterion = wt::CurrentCriterion::mass_transport;
    so.current = 0.0;
    try {
      th.stream = wt::solve_stream_function(height, period, depth, so);
    } catch (const std::domain_error& e) {
      throw UsageError(std::string("--theory stream: ") + e.what());
    }
  }
  return th;
}

struct Extremes {
  double u_max, u_min, w_max;
};

// u and w are sums of cos/sin of theta and 2 theta: sample one period densely, then refine
// each extreme by golden-section on the bracketing interval.
Extremes kinematic_extremes(const Theory& s, double x, double z) {
  const int n = 3600;
  const double T = s.period;
  auto refine = [&](auto f, double t0) {
    double a = t0 - T / n, b = t0 + T / n;
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int i = 0; i < 60; ++i) {
      const double c = b - r * (b - a), d = a + r * (b - a);
      if (f(c) > f(d))
        b = d;
      else
        a = c;
    }
    return f(0.5 * (a + b));
  };
  auto argmax = [&](auto f) {
    double best = -1e300, tb = 0.0;
    for (int i = 0; i < n; ++i) {
      const double t = T * i / n;
      if (f(t) > best) best = f(t), tb = t;
    }
    return refine(f, tb);
  };
  Extremes e{};
  e.u_max = argmax([&](double t) { return s.u(x, z, t); });
  e.u_min = -argmax([&](double t) { return -s.u(x, z, t); });
  e.w_max = argmax([&](double t) { return s.w(x, z, t); });
  return e;
}

void check_inputs(const WaveOptions& o) {
  if (!(o.depth > 0.0)) throw UsageError(fmt::format("--depth must be > 0 m, got {}", o.depth));
  if (!(o.period > 0.0)) throw UsageError(fmt::format("--period must be > 0 s, got {}", o.period));
  if (!o.height && !o.stroke) throw UsageError("wave: give --height H or --stroke S0 (in m)");
  if (o.height && !(*o.height > 0.0))
    throw UsageError(fmt::format("--height must be > 0 m, got {}", *o.height));
  if (o.stroke && !(*o.stroke > 0.0))
    throw UsageError(fmt::format("--stroke must be > 0 m, got {}", *o.stroke));
  if (o.max_stroke && !(*o.max_stroke > 0.0))
    throw UsageError(fmt::format("--max-stroke must be > 0 m, got {}", *o.max_stroke));
  if (o.order && *o.order == 2 && o.paddle == "flap")
    throw UsageError(
        "--order 2 is Madsen's (1971) piston theory: use --paddle piston or --order 1");
  if (!(o.ramp >= 0.0))
    throw UsageError(fmt::format("--ramp must be >= 0 periods, got {}", o.ramp));
  if (!o.series.empty()) {
    if (o.at.empty()) throw UsageError("--series needs --at X,Z (where eta, u and w are sampled)");
    if (!o.duration || !(*o.duration > 0.0))
      throw UsageError("--series needs --duration S > 0 (in s)");
    if (!o.dt || !(*o.dt > 0.0)) throw UsageError("--series needs --dt S > 0 (in s)");
    if (*o.duration / *o.dt > 1e8)
      throw UsageError("--duration / --dt asks for more than 1e8 samples");
  }
}

// The paddle's ramp reaches a point x [m] from the paddle as the envelope of a slowly
// modulated wave train travels, at the group velocity c_g (Mei 1989, "The applied dynamics of
// ocean surface waves", ch. 2): eta, u and w at x carry the paddle's ramp factor delayed by
// x / c_g, so the surface there is still until the front arrives and full after the ramp.
void write_series(const WaveOptions& o, const Theory& th, const wt::MadsenPiston& m,
                  double group_celerity, double x, double z) {
  auto out = open_csv(o.series);
  out << "t [s],paddle [m],eta [m],u [m/s],w [m/s]\n";
  const auto n = static_cast<long>(std::floor(*o.duration / *o.dt + 1e-9));
  const double delay = std::max(x, 0.0) / group_celerity;
  for (long i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) * *o.dt;
    const double r = o.ramp > 0.0 ? wt::madsen_ramp(m, t - delay) : 1.0;
    // + 0.0: a still surface is written 0, not -0.
    out << t << ',' << wt::madsen_displacement(m, t) << ',' << r * th.eta(x, t) + 0.0 << ','
        << r * th.u(x, z, t) + 0.0 << ',' << r * th.w(x, z, t) + 0.0 << '\n';
  }
  if (!out.flush()) throw std::runtime_error("write failed: " + o.series);
}

void run_wave(const WaveOptions& o) {
  check_inputs(o);
  const int order = o.order.value_or(o.paddle == "flap" ? 1 : 2);
  const wt::LinearWave lw = wt::linear_wave(o.period, o.depth);
  const wt::Paddle paddle = o.paddle == "flap" ? wt::Paddle::flap : wt::Paddle::piston;
  const double ratio = wt::biesel_ratio(paddle, lw.kd);
  const double height = o.height ? *o.height : *o.stroke * ratio;
  const double stroke = o.stroke ? *o.stroke : height / ratio;
  if (o.max_stroke && stroke > *o.max_stroke)
    throw UsageError(
        fmt::format("the stroke {:.4f} m exceeds the machine limit --max-stroke {:.4f} m", stroke,
                    *o.max_stroke));
  const wt::Regime regime = wt::classify_regime(height, o.period, o.depth);
  if (regime.breaking)
    throw UsageError(
        fmt::format("H = {:.4f} m is beyond breaking: the limit at d = {} m, T = {} s is {:.4f} m "
                    "(McCowan 0.78 d = {:.4f} m, Miche 0.142 L tanh kd = {:.4f} m)",
                    height, o.depth, o.period, regime.breaking_limit_height,
                    regime.mccowan_limit_height, regime.miche_limit_height));
  const wt::Stokes2 s2 = wt::make_stokes2(height, o.period, o.depth);
  const Theory th =
      make_theory(o.theory == "auto" ? theory_for_regime(regime.recommended_theory) : o.theory,
                  height, o.period, o.depth);
  const wt::MadsenPiston m =
      wt::madsen_from_height(height, o.period, o.depth, 0.0, o.ramp, order == 2);

  std::vector<std::string> warnings = regime.warnings;
  if (paddle == wt::Paddle::piston && !m.valid)
    warnings.push_back(fmt::format(
        "Madsen (1971) second-order paddle theory is out of range: H L^2/d^3 = {:.2f} >= 8 pi^2/3 "
        "= {:.2f}",
        m.validity, wt::kMadsenLimit));

  nlohmann::json doc = {{"period", o.period},
                        {"depth", o.depth},
                        {"paddle", o.paddle},
                        {"order", order},
                        {"k", lw.k},
                        {"wavelength", lw.wavelength},
                        {"kd", lw.kd},
                        {"celerity", lw.celerity},
                        {"group_celerity", lw.group_celerity},
                        {"height", height},
                        {"stroke", stroke},
                        {"biesel_ratio", ratio},
                        {"ursell", regime.ursell},
                        {"relative_depth", regime.relative_depth},
                        {"depth_regime", regime.depth_regime},
                        {"recommended_theory", regime.recommended_theory},
                        {"miche_limit_height", regime.miche_limit_height},
                        {"mccowan_limit_height", regime.mccowan_limit_height},
                        {"stokes2_crest", s2.crest()},
                        {"stokes2_trough", s2.trough()},
                        {"stokes2_second_harmonic", s2.second_amp},
                        {"stokes_drift_surface", s2.stokes_drift(0.0)},
                        {"return_current", s2.return_current()},
                        {"theory", th.name},
                        {"theory_option", o.theory},
                        {"crest", th.crest()},
                        {"trough", th.trough()}};
  if (th.stream) {
    const auto& sf = *th.stream;
    doc["stream_function"] = {{"criterion", "mass_transport"},
                              {"mass_transport_velocity", sf.mass_transport_velocity},
                              {"eulerian_current", sf.eulerian_current},
                              {"wavelength", sf.wavelength},
                              {"celerity", sf.celerity},
                              {"modes", sf.modes},
                              {"residual", sf.residual}};
    warnings.insert(warnings.end(), sf.warnings.begin(), sf.warnings.end());
  }
  if (paddle == wt::Paddle::piston) {
    doc["madsen_second_order_amplitude"] = order == 2 ? m.second_amp : 0.0;
    doc["madsen_parameter"] = m.validity;
    doc["madsen_valid"] = m.valid;
  } else {
    doc["madsen_second_order_amplitude"] = nullptr;  // Madsen's theory is for a piston
    doc["madsen_parameter"] = m.validity;
    doc["madsen_valid"] = nullptr;
  }
  std::optional<Extremes> ext;
  double x = 0.0, z = 0.0;
  if (!o.at.empty()) {
    const auto xz = parse_numbers(o.at, 2, "--at");
    x = xz[0];
    z = xz[1];
    if (z < -o.depth)
      throw UsageError(fmt::format("--at: z = {} m is below the bed (z = -{} m)", z, o.depth));
    if (z > th.trough())
      warnings.push_back(fmt::format(
          "--at: z = {} m is above the {} trough ({:.4f} m): the point is dry for part of the "
          "period and the kinematics there are extrapolated",
          z, th.name, th.trough()));
    ext = kinematic_extremes(th, x, z);
    doc["at"] = {{"x", x}, {"z", z}};
    doc["u_max"] = ext->u_max;
    doc["u_min"] = ext->u_min;
    doc["w_max"] = ext->w_max;
  }
  doc["warnings"] = warnings;
  if (!o.series.empty()) write_series(o, th, m, lw.group_celerity, x, z);

  if (o.json) {
    print_json(doc, {{"period", "s"},
                     {"depth", "m"},
                     {"order", "1"},
                     {"k", "rad/m"},
                     {"wavelength", "m"},
                     {"kd", "1"},
                     {"celerity", "m/s"},
                     {"group_celerity", "m/s"},
                     {"height", "m"},
                     {"stroke", "m"},
                     {"biesel_ratio", "1"},
                     {"ursell", "1"},
                     {"relative_depth", "1"},
                     {"miche_limit_height", "m"},
                     {"mccowan_limit_height", "m"},
                     {"stokes2_crest", "m"},
                     {"stokes2_trough", "m"},
                     {"stokes2_second_harmonic", "m"},
                     {"stokes_drift_surface", "m/s"},
                     {"return_current", "m/s"},
                     {"crest", "m"},
                     {"trough", "m"},
                     {"mass_transport_velocity", "m/s"},
                     {"eulerian_current", "m/s"},
                     {"modes", "1"},
                     {"residual", "1"},
                     {"madsen_second_order_amplitude", "m"},
                     {"madsen_parameter", "1"},
                     {"x", "m"},
                     {"z", "m"},
                     {"u_max", "m/s"},
                     {"u_min", "m/s"},
                     {"w_max", "m/s"}});
    return;
  }
  for (const auto& w : warnings) warn(w);
  fmt::print("Wave: T = {} s in d = {} m, {} paddle, order {}\n", o.period, o.depth, o.paddle,
             order);
  fmt::print("  height H              {:10.5f} m\n", height);
  fmt::print("  stroke S0             {:10.5f} m   (Biesel H/S0 = {:.4f})\n", stroke, ratio);
  fmt::print("  wavelength L          {:10.5f} m   (k = {:.4f} rad/m, kd = {:.4f})\n",
             lw.wavelength, lw.k, lw.kd);
  fmt::print("  celerity c, c_g       {:10.5f} {:.5f} m/s\n", lw.celerity, lw.group_celerity);
  fmt::print("  depth regime          {:>10}   (d/L = {:.4f})\n", regime.depth_regime,
             regime.relative_depth);
  fmt::print("  Ursell number         {:10.3f}\n", regime.ursell);
  fmt::print("  recommended theory    {:>10}   (Le Mehaute 1976)\n", regime.recommended_theory);
  fmt::print("  breaking limit H      {:10.5f} m   (McCowan {:.5f}, Miche {:.5f})\n",
             regime.breaking_limit_height, regime.mccowan_limit_height, regime.miche_limit_height);
  fmt::print("  Stokes 2 crest/trough {:10.5f} {:.5f} m\n", s2.crest(), s2.trough());
  if (paddle == wt::Paddle::piston)
    fmt::print("  Madsen 2nd harmonic   {:10.6f} m   (H L^2/d^3 = {:.2f}, valid below {:.2f})\n",
               order == 2 ? m.second_amp : 0.0, m.validity, wt::kMadsenLimit);
  fmt::print("  Stokes drift (surface){:10.5f} m/s, return current {:.5f} m/s\n",
             s2.stokes_drift(0.0), s2.return_current());
  fmt::print("  theory (eta, u, w)    {:>10}   (crest {:.5f} m, trough {:.5f} m{})\n", th.name,
             th.crest(), th.trough(), o.theory == "auto" ? ", --theory auto" : "");
  if (ext)
    fmt::print("  at x = {} m, z = {} m: u in [{:.5f}, {:.5f}] m/s, w_max {:.5f} m/s\n", x, z,
               ext->u_min, ext->u_max, ext->w_max);
  if (!o.series.empty()) fmt::print("  series written to {}\n", o.series);
}
}  // namespace

void add_wave(CLI::App& app) {
  auto opts = std::make_shared<WaveOptions>();
  CLI::App* sub = app.add_subcommand(
      "wave",
      "Wave theory for a paddle-generated wave: L, H or S0, regime, Airy / Stokes 2 / stream "
      "function, Madsen");
  sub->add_option("--depth", opts->depth, "Still-water depth d [m]")->required();
  sub->add_option("--period", opts->period, "Wave period T [s]")->required();
  auto* h = sub->add_option("--height", opts->height, "Wave height H [m]");
  auto* s = sub->add_option("--stroke", opts->stroke, "Full paddle stroke S0 [m]");
  h->excludes(s);
  s->excludes(h);
  sub->add_option("--paddle", opts->paddle, "Paddle type (Biesel transfer function)")
      ->check(CLI::IsMember({"piston", "flap"}));
  sub->add_option("--order", opts->order,
                  "Paddle motion: 1 first order, 2 Madsen second order (default 2 for a piston)")
      ->check(CLI::IsMember({1, 2}));
  sub->add_option("--max-stroke", opts->max_stroke,
                  "The machine's stroke limit [m]: refuse beyond");
  sub->add_option("--ramp", opts->ramp,
                  "Linear ramp of the --series over N periods [periods]: the paddle from t = 0, "
                  "eta, u, w at X from the arrival of the front, t = X / c_g");
  sub->add_option("--theory", opts->theory,
                  "Theory of eta, u, w in --at and --series: airy, stokes2 (default), stream "
                  "(Fenton's stream function, zero mass transport: a closed flume) or auto (the "
                  "regime's recommended theory)")
      ->check(CLI::IsMember({"airy", "stokes2", "stream", "auto"}));
  sub->add_option("--at", opts->at,
                  "X,Z: point for u_max, u_min, w_max (z up from still water) [m]");
  sub->add_option("--series", opts->series, "Write a CSV time series to this file");
  sub->add_option("--duration", opts->duration, "Length of the --series [s]");
  sub->add_option("--dt", opts->dt, "Sampling step of the --series [s]");
  sub->add_flag("--json", opts->json, "Print one JSON object (SI units)");
  sub->footer(
      "Examples:\n"
      "  wavetank wave --depth 0.13 --period 0.9 --stroke 0.03        # nanoCIEM wave C\n"
      "  wavetank wave --depth 0.13 --period 0.7 --stroke 0.035 --json --at 1.035,-0.05\n"
      "  wavetank wave --depth 0.13 --period 0.9 --height 0.0267 --at 1.035,-0.05 \\\n"
      "      --series waveC.csv --duration 12 --dt 0.01 --ramp 1\n"
      "  wavetank wave --depth 0.13 --period 0.7 --height 0.0422 --at 1.035,-0.05 --theory auto "
      "--json\n");
  sub->callback([opts] { run_wave(*opts); });
}

}  // namespace wavetank::cli
