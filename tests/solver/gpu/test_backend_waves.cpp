// The wave paddles in the SPH flume, on both backends: the flumes of data/waves (the 2D
// nanoCIEM flume, d = 0.13 m, water's viscosity) with a piston, a flap, a solitary wave, a
// focused group and a JONSWAP sea. The GPU instances run at the resolution, dp = 5 mm,
// with its tolerances; the CPU instances (CI, no GPU) at dp = 20 mm, 6.5 particles over the
// depth, with the tolerances data/waves/README.md gives for that resolution, so that a
// regression of the shared physics shows on every machine.
// Every expectation comes from wavetheory/ (Biesel's transfer functions, Stokes's second
// order, the solitary and NewWave profiles, the target spectrum) with the case's parameters,
// written here again, never from the solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "backend.hpp"
#include "wavetank/analysis/readers.hpp"
#include "wavetank/analysis/reflection.hpp"
#include "wavetank/analysis/spectrum.hpp"
#include "wavetank/analysis/waves.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/wavetheory/dispersion.hpp"
#include "wavetank/wavetheory/paddle_law.hpp"
#include "wavetank/wavetheory/spectrum.hpp"
#include "wavetank/wavetheory/stokes2.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;
namespace an = wavetank::analysis;
namespace wt = wavetank::wavetheory;

namespace {

constexpr double kDepth = 0.13;      // [m] (data/waves/make_cases.py)
constexpr double kHeightC = 0.0267;  // [m] wave C (seed Table 6.2)
constexpr double kPeriodC = 0.9;     // [s]
constexpr double kPi = std::numbers::pi;
constexpr double kRegularEnd = 5.4;  // [s] the regular waves' runs and windows end here

/// The run's resolution and tolerances: the on the GPU, the coarse CI flume's on the CPU
/// (data/waves/README.md: at dp = 20 mm the beach reflects about 10 % and the gauges' heights
/// swing by as much along the flume, so the CPU judges the incident wave of the gauge array).
struct Setting {
  std::string dp;              ///< the case file's dp
  double gauge_tol;            ///< regular waves: |H / H_Biesel - 1| at x = 0.5 and 1.035 m
  double incident_tol;         ///< the same for the incident height of the array 0.5-1.035 m
  double free_second;          ///< free second harmonic over Stokes's bound one
  double solitary_tol;         ///< crest height and celerity
  double jonswap_tol;          ///< Hm0
  double jonswap_correlation;  ///< least correlation with the linear superposition
  double jonswap_tmax;         ///< [s] run length of the irregular sea
};

Setting setting(const std::string& backend) {
  if (backend == "cuda") return {"0.005", 0.03, 0.03, 0.25, 0.05, 0.05, 0.85, 112.0};
  return {"0.02", 0.25, 0.15, 0.60, 0.10, 0.15, 0.6, 20.0};
}

class WavePaddleTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "cuda") WT_REQUIRE_CUDA();
  }
};

/// The free surface at each gauge x [m], relative to its reading at t = 0 (the still water:
/// the mass-threshold surface stands a fraction of dp above the top particles).
struct Gauges {
  std::vector<double> t;
  std::map<double, std::vector<double>> eta;
  const std::vector<double>& at(double x) const {
    for (const auto& [gx, v] : eta)
      if (std::abs(gx - x) < 1e-6) return v;
    throw std::invalid_argument("no gauge at x = " + std::to_string(x));
  }
  an::Signal window(double x, double t0, double t1) const { return an::window(t, at(x), t0, t1); }
};

/// Runs data/waves/waves_KIND_dpDP.xml to t_max on the backend; reads its swl gauges.
Gauges run_flume(const std::string& backend, const std::string& kind, double t_max) {
  const Setting s = setting(backend);
  const auto file = std::filesystem::path(WAVETANK_SOURCE_DIR) / "data/waves" /
                    ("waves_" + kind + "_dp" + s.dp + ".xml");
  const Case c = read_case(file);
  RunOptions o;
  o.out = std::filesystem::path(::testing::TempDir()) / ("waves_" + kind + "_" + backend);
  std::filesystem::remove_all(o.out);
  o.snapshots = false;
  o.t_max = t_max;
  auto b = make_backend(backend, c);
  const RunResult res = run_case(c, o, b->backend());
  EXPECT_EQ(res.diagnostics.excluded(), 0u) << kind;
  const an::TimeSeries ts = an::read_csv((o.out / "gauges.csv").string());
  Gauges g;
  g.t = ts.time;
  for (const auto& ch : ts.channels) {
    const auto p = ch.name.find("eta(x=");
    if (p != 0) continue;  // eta_peak columns
    const double x = std::stod(ch.name.substr(6));
    std::vector<double> v = ch.values;
    const double zero = v.front();
    for (double& e : v) e -= zero;
    g.eta[x] = std::move(v);
  }
  return g;
}

/// Prints a measured figure (bench/RESULTS.md records the GPU's).
void measured(const std::string& what, double value) {
  std::printf("  measured: %s = %.4f\n", what.c_str(), value);
}

/// Complex amplitude of harmonic n of the regular wave at one gauge over [t0, t1].
std::complex<double> harmonic(const Gauges& g, double x, int n, double t0, double t1) {
  const an::HarmonicFit f = an::harmonic_fit(g.window(x, t0, t1), 1.0 / kPeriodC, 3);
  return f.harmonics.at(n - 1).complex_amplitude();
}

/// The part of a uniformly sampled record between f_lo and f_hi [Hz], by its Fourier series.
std::vector<double> band_pass(const an::Signal& s, double f_lo, double f_hi) {
  const std::vector<std::complex<double>> c = an::fourier_coefficients(s.x);
  const double dt = (s.t.back() - s.t.front()) / static_cast<double>(s.t.size() - 1);
  const double df = 1.0 / (dt * static_cast<double>(s.t.size()));
  std::vector<double> out(s.t.size(), 0.0);
  for (std::size_t k = 1; k < c.size(); ++k) {
    const double f = df * static_cast<double>(k);
    if (f < f_lo || f > f_hi) continue;
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] += std::real(c[k] * std::polar(1.0, 2.0 * kPi * f * dt * static_cast<double>(i)));
  }
  return out;
}

double mean_of(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x / static_cast<double>(v.size());
  return m;
}

double variance(const std::vector<double>& v) {
  const double m = mean_of(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m) / static_cast<double>(v.size());
  return s;
}

/// Pearson's correlation of two series of the same length [-].
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = mean_of(a), mb = mean_of(b);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

/// The incident wave height [m] of the gauge array x = 0.5 ... 1.035 m over [t0, t1] (Zelt &
/// Skjelbreia 1992, regular wave C).
double incident_height(const Gauges& g, double t0, double t1) {
  std::vector<an::Gauge> arr;
  for (double x : {0.5, 0.6, 0.7, 0.8, 0.9, 1.035}) arr.push_back({x, g.window(x, t0, t1)});
  an::ReflectionOptions o;
  o.depth = kDepth;
  o.period = kPeriodC;
  return an::zelt_skjelbreia(arr, o).incident_height;
}

/// Wave C's height (twice the first harmonic over 2.7 s ... t_end) at x = 0.5 and 1.035 m, and
/// the array's incident height, against Biesel's: within gauge_tol and incident_tol.
void expect_wave_c_heights(const Gauges& g, const std::string& paddle, double t_end,
                           double gauge_tol, double incident_tol) {
  for (double x : {0.5, 1.035}) {
    const double h = 2.0 * std::abs(harmonic(g, x, 1, 2.7, t_end));
    measured(paddle + " H/H_Biesel at x = " + std::to_string(x), h / kHeightC);
    EXPECT_NEAR(h / kHeightC, 1.0, gauge_tol) << paddle << ": H at x = " << x << ": " << h << " m";
  }
  const double hi = incident_height(g, 2.7, t_end);
  measured(paddle + " incident H / H_Biesel (Zelt, 0.5-1.035 m)", hi / kHeightC);
  EXPECT_NEAR(hi / kHeightC, 1.0, incident_tol) << paddle << ": incident H " << hi << " m";
}

/// The time [s] and height [m] of a series' largest value, refined by a parabola through the
/// three samples around it.
std::pair<double, double> peak(const std::vector<double>& t, const std::vector<double>& v) {
  const auto i = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
  if (i == 0 || i + 1 >= v.size()) return {t[i], v[i]};
  const double a = v[i - 1], b = v[i], c = v[i + 1], h = t[i + 1] - t[i];
  const double den = a - 2.0 * b + c;
  const double d = den < 0.0 ? 0.5 * (a - c) / den : 0.0;
  return {t[i] + d * h, b - 0.25 * (a - c) * d};
}

}  // namespace

// Wave C from the piston (Madsen's second-order law): the first harmonic at x = 0.5 and the
// gauge's 1.035 m gives H within the tolerance of Biesel's far-field height, which the paddle
// law is built to make; the second harmonic over x = 0.2 ... 1.035 m, split by least squares
// into a bound part (wave number 2k, Stokes) and a free part (the wave number of 2 omega by the
// dispersion relation), has a free part below the tolerance times Stokes's bound amplitude.
// Window 2.7-5.4 s: three periods after the ramp and the front have passed 1.035 m, before the
// reflection of the upper beach is back at the gauges (later, the gauges' heights spread by
// twice as much along the flume: bench/RESULTS.md, "The wave paddles at dp 0.005").
TEST_P(WavePaddleTest, PistonMakesBieselsHeightAndLittleFreeSecondHarmonic) {
  const Setting s = setting(GetParam());
  const Gauges g = run_flume(GetParam(), "piston", kRegularEnd);
  expect_wave_c_heights(g, "piston", kRegularEnd, s.gauge_tol, s.incident_tol);
  const wt::LinearWave w1 = wt::linear_wave(kPeriodC, kDepth);
  const double k_free = wt::wavenumber(kPeriodC / 2.0, kDepth);
  const double bound_theory = wt::make_stokes2(kHeightC, kPeriodC, kDepth).second_amp;
  // z(x) = B e^{-i 2k x} + F e^{-i k2 x}: two complex unknowns, normal equations.
  std::complex<double> a11 = 0, a12 = 0, a22 = 0, r1 = 0, r2 = 0;
  for (const auto& gauge : g.eta) {
    const double x = gauge.first;
    if (x < 0.19) continue;  // the paddle's evanescent modes die within about 1.5 d
    const std::complex<double> z = harmonic(g, x, 2, 2.7, kRegularEnd);
    const std::complex<double> eb = std::polar(1.0, -2.0 * w1.k * x),
                               ef = std::polar(1.0, -k_free * x);
    a11 += std::norm(eb);
    a12 += std::conj(eb) * ef;
    a22 += std::norm(ef);
    r1 += std::conj(eb) * z;
    r2 += std::conj(ef) * z;
  }
  const std::complex<double> det = a11 * a22 - a12 * std::conj(a12);
  const std::complex<double> bound = (r1 * a22 - a12 * r2) / det;
  const std::complex<double> free = (a11 * r2 - std::conj(a12) * r1) / det;
  measured("bound second harmonic / Stokes", std::abs(bound) / bound_theory);
  measured("free second harmonic / Stokes's bound", std::abs(free) / bound_theory);
  EXPECT_NEAR(std::abs(bound) / bound_theory, 1.0, 0.5)
      << "bound second harmonic " << std::abs(bound) << " m, Stokes " << bound_theory << " m";
  EXPECT_LT(std::abs(free), s.free_second * bound_theory)
      << "free second harmonic " << std::abs(free) << " m, Stokes's bound one " << bound_theory;
}

// Wave C from a flap hinged at the bed (Biesel's flap transfer function, first order): the
// heights within 5 % (the bound for a flap; the CPU's coarse bounds where larger).
constexpr double kFlapTol = 0.05;
TEST_P(WavePaddleTest, FlapMakesBieselsHeight) {
  const Setting s = setting(GetParam());
  const Gauges g = run_flume(GetParam(), "flap", kRegularEnd);
  expect_wave_c_heights(g, "flap", kRegularEnd, std::max(s.gauge_tol, kFlapTol),
                        std::max(s.incident_tol, kFlapTol));
}

// A 2 cm Boussinesq solitary wave: the crest height at x = 0.3 ... 1.035 m (2.3 to 8 depths,
// 0.65 m = 5 d among them) and the celerity from the crest's arrival times (a straight line
// through them) against H and c = sqrt(g (d + H)) of the theory.
TEST_P(WavePaddleTest, SolitaryWaveKeepsItsCrestAndCelerity) {
  const Setting s = setting(GetParam());
  const Gauges g = run_flume(GetParam(), "solitary", 2.6);
  wt::SolitaryPaddleOptions o;
  o.paddle.depth = kDepth;
  o.pulses = {{0.02, 0.0}};
  const auto law = wt::make_solitary_paddle(o);
  const wt::SolitaryWave& wave = law->waves().at(0);
  double sx = 0, st = 0, sxx = 0, sxt = 0;
  int n = 0;
  for (const auto& [x, v] : g.eta) {
    if (x < 0.29) continue;
    const auto [tc, crest] = peak(g.t, v);
    measured("solitary crest / H at x = " + std::to_string(x), crest / wave.height);
    EXPECT_NEAR(crest / wave.height, 1.0, s.solitary_tol) << "crest at x = " << x << ": " << crest;
    sx += x;
    st += tc;
    sxx += x * x;
    sxt += x * tc;
    ++n;
  }
  ASSERT_GE(n, 7);
  const double slope = (n * sxt - sx * st) / (n * sxx - sx * sx);  // dt/dx [s/m]
  measured("solitary celerity / theory", 1.0 / slope / wave.celerity);
  EXPECT_NEAR(1.0 / slope / wave.celerity, 1.0, s.solitary_tol)
      << "celerity " << 1.0 / slope << " m/s, theory " << wave.celerity;
}

// A NewWave group focused at x_f = 0.8 m, t_f = 6 s.
//  - When: the largest crest at x_f comes within a quarter peak period of t_f, and the surface
//    there over t_f - 2 Tp ... t_f + 1.5 Tp (the run's end) follows the linear group
//    (correlation 0.9).
//  - Where: in 0.13 m of water the group disperses little (kp d = 0.9), so the crest is nearly
//    as high a metre before the focus as at it, and the highest gauge reading says little. The
//    focus is found instead as the shift (dx, dt) of the linear group, eta_lin(x - dx, t - dt),
//    that best fits every gauge's record over the group's passage (least squares over a grid),
//    which uses the relative phases of all the components; dx must be within a quarter of the
//    peak wavelength and dt within a quarter peak period. The group's nonlinearity moves the
//    focus downstream and later (Baldock, Swan & Taylor 1996, "A laboratory study of nonlinear
//    surface waves on water", Phil. Trans. R. Soc. A 354: by about 0.1 L_p and 0.1 T_p for
//    their steepest groups); a quarter of the period or wavelength is where the crest would
//    have turned into a trough.
TEST_P(WavePaddleTest, FocusedGroupFocusesWhereAndWhenAsked) {
  const Gauges g = run_flume(GetParam(), "focused", 7.5);
  wt::FocusedPaddleOptions o;
  o.paddle.depth = kDepth;
  o.spectrum = wt::make_jonswap(0.03, 1.0, 3.3);
  o.waves = 60;
  o.focus_x = 0.8;
  o.focus_time = 6.0;
  o.amplitude = 0.015;
  const auto law = wt::make_focused_paddle(o);
  const double tp = 1.0, lp = wt::linear_wave(tp, kDepth).wavelength;
  const auto at_focus = g.window(0.8, 4.0, 7.5);
  const auto [t_crest, crest] = peak(at_focus.t, at_focus.x);
  measured("focused: largest crest at x_f, time [s]", t_crest);
  measured("focused: that crest / A", crest / law->amplitude());
  EXPECT_NEAR(t_crest, 6.0, tp / 4.0) << "largest crest at x_f at t = " << t_crest;
  EXPECT_GT(crest, 0.9 * law->amplitude()) << "crest " << crest << " m";
  const auto near_focus = g.window(0.8, 6.0 - 2.0 * tp, 6.0 + 1.5 * tp);
  std::vector<double> lin(near_focus.t.size());
  for (std::size_t i = 0; i < lin.size(); ++i) lin[i] = law->eta(0.8, near_focus.t[i]);
  const double r = correlation(near_focus.x, lin);
  measured("focused: correlation with the linear group", r);
  EXPECT_GT(r, 0.9) << "the group at x_f is not the linear group";
  // The shifted linear group against every gauge from 0.2 m, over the group's passage there
  // (1.5 Tp either side of its linear crest time, inside the run).
  struct Piece {
    double x;
    an::Signal s;
  };
  std::vector<Piece> pieces;
  const double cg = wt::linear_wave(tp, kDepth).group_celerity;
  for (const auto& gauge : g.eta) {
    const double x = gauge.first;
    if (x < 0.19) continue;
    const double tc = 6.0 + (x - 0.8) / cg;
    pieces.push_back({x, g.window(x, tc - 1.5 * tp, std::min(tc + 1.5 * tp, 7.5))});
  }
  auto misfit = [&](double dx, double dt) {
    double e = 0.0;
    for (const auto& p : pieces)
      for (std::size_t i = 0; i < p.s.t.size(); ++i) {
        const double d = p.s.x[i] - law->eta(p.x - dx, p.s.t[i] - dt);
        e += d * d;
      }
    return e;
  };
  double best = 1e300, bx = 0.0, bt = 0.0;
  for (double step : {0.05, 0.005}) {
    const double cx = bx, ct = bt;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        const double dx = cx + i * step, dt = ct + j * step, e = misfit(dx, dt);
        if (e < best) best = e, bx = dx, bt = dt;
      }
  }
  measured("focused: fitted focus place - x_f [m]", bx);
  measured("focused: fitted focus time - t_f [s]", bt);
  EXPECT_NEAR(bx, 0.0, lp / 4.0) << "the group focused at x = " << 0.8 + bx;
  EXPECT_NEAR(bt, 0.0, tp / 4.0) << "the group focused at t = " << 6.0 + bt;
}

// A JONSWAP sea (Hm0 2 cm, Tp 1 s, gamma 3.3, 100 components, seed 3) from the piston, at
// x = 0.5 and 1.035 m, over the run after 10 s (the ramp and the slowest components' front
// gone):
//  - the records follow the linear superposition of the paddle's components (the theory's
//    surface at x, wavetheory's SpectrumPaddle::eta): correlated with it at every gauge of
//    0.5-1.035 m, and their Hm0 = 4 std over the window, averaged over those gauges (half a
//    peak wavelength: the beach's partial standing wave averages out), within the tolerance of
//    the theory's;
//  - its Welch spectrum's peak lies within one frequency bin of 1 / Tp;
//  - over 100 peak periods (the GPU), Hm0 is within the tolerance of the target's over the
//    paddle's band [0.5, 4] fp, the test of the sea state.
TEST_P(WavePaddleTest, JonswapSeaHasItsTargetHm0AndTp) {
  const Setting s = setting(GetParam());
  const Gauges g = run_flume(GetParam(), "jonswap", s.jonswap_tmax);
  wt::SpectrumPaddleOptions o;
  o.paddle.depth = kDepth;
  o.spectrum = wt::make_jonswap(0.02, 1.0, 3.3);
  o.waves = 100;
  o.discretization = wt::Discretization::stretched;
  o.seed = 3;
  o.ramp_time = 2.0;
  const auto law = wt::make_spectrum_paddle(o);
  const double hm0_band = 4.0 * std::sqrt(wt::spectral_moment(o.spectrum, 0, 0.5, 4.0));
  const bool hundred_periods = s.jonswap_tmax - 10.0 >= 99.0;
  double mean_ratio = 0.0;
  const std::vector<double> xs{0.5, 0.6, 0.7, 0.8, 0.9, 1.035};
  for (double x : xs) {
    const an::Signal w = g.window(x, 10.0, s.jonswap_tmax);
    an::Signal lin{w.t, std::vector<double>(w.t.size())};
    for (std::size_t i = 0; i < w.t.size(); ++i) lin.x[i] = law->eta(x, w.t[i]);
    // Both in the paddle's band: the record's long waves (bound to the groups, Longuet-Higgins
    // & Stewart 1962, and the paddle's spurious free ones) are not in the linear target.
    const std::vector<double> a = band_pass(w, 0.5, 4.0), b = band_pass(lin, 0.5, 4.0);
    const double ratio = std::sqrt(variance(a) / variance(b)), r = correlation(a, b);
    mean_ratio += ratio / static_cast<double>(xs.size());
    measured("jonswap Hm0 / linear theory's in the band at x = " + std::to_string(x), ratio);
    measured("jonswap correlation with the linear theory at x = " + std::to_string(x), r);
    EXPECT_GT(r, s.jonswap_correlation) << "x = " << x;
    if (x != 0.5 && x != 1.035) continue;
    // Welch segments of a quarter of the record (25 s on the GPU), at least 5 s.
    const an::Spectrum sp = an::welch(w, std::max(w.t.size() / 4, std::size_t{251}));
    const an::SpectralParameters p = an::spectral_parameters(sp, 0.5, 4.0);
    measured("jonswap fp [Hz] at x = " + std::to_string(x) + ", bin " + std::to_string(sp.df),
             p.fp);
    EXPECT_NEAR(p.fp, 1.0, sp.df) << "x = " << x << ": fp " << p.fp << " Hz, bin " << sp.df;
    if (hundred_periods) {
      measured("jonswap Hm0 / target at x = " + std::to_string(x), p.hm0 / hm0_band);
      EXPECT_NEAR(p.hm0 / hm0_band, 1.0, s.jonswap_tol)
          << "x = " << x << ": Hm0 " << p.hm0 << " m, target " << hm0_band;
    }
  }
  measured("jonswap Hm0 / linear theory's, mean over 0.5-1.035 m", mean_ratio);
  EXPECT_NEAR(mean_ratio, 1.0, s.jonswap_tol);
}

INSTANTIATE_TEST_SUITE_P(Backends, WavePaddleTest, ::testing::Values("cpu", "cuda"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });
