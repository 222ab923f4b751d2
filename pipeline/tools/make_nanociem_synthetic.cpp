// Writes the SYNTHETIC experiment and stand-in SPH records of data/nanociem/synthetic/ from our
// own wave theory (Stokes 2nd order surface, Madsen paddle), with Gaussian noise and known
// clock offsets, so that the bundled campaign runs end to end on a fresh machine. Nothing here
// is a measurement or an SPH result. The .dat and trajectory files say so in their first line;
// bodies.csv and mooring.csv keep the solver's exact layout (no comment lines: the analysis CSV
// reader takes the first line as the header), so they are labelled by their folder, its
// README.md and the campaign's `synthetic = true`.
//
//   wavetank_make_nanociem_synthetic OUTDIR     (data/nanociem/README.md lists what it writes)
//
// The wave field: eta(x, t) = r(t - t_f(x)) [Stokes-2 surface of height H], plus a reflected
// wave of K_R = 0.08 from the absorber at x = 2.0 m, r the raised-cosine ramp over one period
// of the bundled video (data/tracking/README.md). Its front t_f(x) travels with the crests so
// that the surface at the free buoy (x = L of wave C) starts exactly as the bundled clip's heave
// does; the clip's true clock offset follows (printed, and written in README.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "wavetank/wavetheory/constants.hpp"
#include "wavetank/wavetheory/madsen.hpp"
#include "wavetank/wavetheory/sphere.hpp"
#include "wavetank/wavetheory/stokes2.hpp"

namespace wt = wavetank::wavetheory;

namespace {

constexpr double kDepth = 0.13, kFlume = 2.0, kKr = 0.08, kDatOffset = 2.0;
constexpr double kVideoStill = 1.0;  // the bundled clip: 1 s still, then the raised-cosine ramp
const std::vector<double> kGauges{0.5, 0.6, 0.7, 0.8, 0.9, 1.035};

double ramp(double tau, double T) {
  if (tau <= 0.0) return 0.0;
  if (tau >= T) return 1.0;
  return 0.5 * (1.0 - std::cos(wt::kPi * tau / T));
}

struct WaveField {
  wt::MadsenPiston paddle;
  wt::Stokes2 s;
  double t_b = 0.0, x_b = 0.0;  ///< front time at the buoy [s] and the buoy's x [m]
  double front(double x) const { return t_b + (x - x_b) / s.wave.celerity; }
  double eta(double x, double t) const {
    const double T = s.wave.period, inc = ramp(t - front(x), T) * s.eta(x, t);
    // The reflected wave: from x = kFlume back towards the paddle (phase k(2 Lf - x) - w t).
    const double xr = 2.0 * kFlume - x;
    const double refl =
        kKr * ramp(t - front(xr), T) * 0.5 * s.height * std::cos(s.wave.k * xr - s.wave.omega * t);
    return inc + refl;
  }
  /// Linear horizontal excursion at the surface (and drift), as the buoy surges.
  double surge(double x, double t) const {
    const double T = s.wave.period, r = ramp(t - front(x), T);
    const double drift = s.stokes_drift(0.0) + s.return_current();
    return -r * 0.5 * s.height / std::tanh(s.wave.kd) * std::sin(s.wave.k * x - s.wave.omega * t) +
           drift * std::max(0.0, t - front(x) - 0.5 * T);
  }
};

/// The front time at x_b: the first time after the group-velocity arrival at which the
/// first-order surface at x_b is at a zero up-crossing of sin, as the clip's heave starts.
WaveField make_field(double stroke, double T, double x_b) {
  WaveField f;
  f.paddle = wt::madsen_from_stroke(stroke, T, kDepth, 0.0, 1.0);
  f.s = wt::make_stokes2(f.paddle.height, T, kDepth);
  f.x_b = x_b;
  // cos(k x_b - w t) = sin(w t - k x_b + pi/2): zero up-crossing where w t - k x_b + pi/2 = 2 pi n.
  const double t_arrive = x_b / f.s.wave.group_celerity;
  const double w = f.s.wave.omega;
  double n = std::ceil((w * t_arrive - f.s.wave.k * x_b + 0.5 * wt::kPi) / (2 * wt::kPi));
  f.t_b = (2 * wt::kPi * n + f.s.wave.k * x_b - 0.5 * wt::kPi) / w;
  return f;
}

std::ofstream open(const std::filesystem::path& p) {
  std::ofstream o(p);
  if (!o) throw std::runtime_error("cannot write " + p.string());
  o.precision(7);
  return o;
}

const char* kSyn =
    "SYNTHETIC: made by wavetank_make_nanociem_synthetic (pipeline/tools/) from our wave theory; "
    "not a measurement, not an SPH run";

void bodies_header(std::ofstream& o, int mk) {
  o << "t [s]";
  const std::string m = "(mk" + std::to_string(mk) + ")";
  for (const char* q : {"x", "y", "z"}) o << ',' << q << m << " [m]";
  for (const char* q : {"vx", "vy", "vz"}) o << ',' << q << m << " [m/s]";
  for (const char* q : {"wx", "wy", "wz"}) o << ',' << q << m << " [rad/s]";
  for (const char* q : {"qw", "qx", "qy", "qz"}) o << ',' << q << m << " [-]";
  for (const char* q : {"fx", "fy", "fz"}) o << ',' << q << m << " [N]";
  for (const char* q : {"mx", "my", "mz"}) o << ',' << q << m << " [N m]";
  o << '\n';
}

/// One bodies.csv row from position and velocity; force from M (a + g) with a by the caller.
void bodies_row(std::ofstream& o, double t, double x, double z, double vx, double vz, double fx,
                double fz) {
  o << t << ',' << x << ",0," << z << ',' << vx << ",0," << vz << ",0,0,0,1,0,0,0," << fx << ",0,"
    << fz << ",0,0,0\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: wavetank_make_nanociem_synthetic OUTDIR\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  std::mt19937_64 rng(20261213);
  std::normal_distribution<double> g(0.0, 1.0);
  const double R = 0.030795, M = 0.06078, x_b = 0.9065;
  struct W {
    const char* name;
    double stroke, T, tension;
  };
  const W waves[] = {{"A", 0.035, 0.7, 1.0}, {"B", 0.035, 0.9, 0.35}, {"C", 0.030, 0.9, 0.18}};

  for (const auto& wv : waves) {
    const WaveField f = make_field(wv.stroke, wv.T, x_b);
    const std::string n = wv.name;
    // Wavemaker acquisition: 100 Hz, 16 s, the paddle starting at t = kDatOffset.
    auto dat = open(out / ("wave" + n + "_wavemaker.dat"));
    dat << "# " << kSyn << "\n# nanoCIEM wave " << n << ": S0 = " << wv.stroke << " m, T = " << wv.T
        << " s, H = " << f.paddle.height << " m; paddle starts at t = " << kDatOffset
        << " s of this clock (the known offset)\n# noise sd: paddle 0.05 mm, gauges 0.3 mm; "
           "reflected wave K_R = "
        << kKr << " from x = " << kFlume << " m\n"
        << "# time [s]  paddle [cm]  eta at x = 0.5 0.6 0.7 0.8 0.9 1.035 m [cm]\n";
    for (int i = 0; i <= 1600; ++i) {
      const double td = i * 0.01, t = td - kDatOffset;
      dat << td << ' ' << 100.0 * (wt::madsen_displacement(f.paddle, t) + 5e-5 * g(rng));
      for (double x : kGauges) dat << ' ' << 100.0 * (f.eta(x, t) + 3e-4 * g(rng));
      dat << '\n';
    }
    std::printf("wave %s: H = %.5f m, .dat offset %.4f s, front at the buoy %.4f s\n", wv.name,
                f.paddle.height, kDatOffset, f.t_b);
    if (n == "C") {
      std::printf("wave C: true video offset (t_SPH = t_video - offset) = %.4f s\n",
                  kVideoStill - f.t_b);
      // Free-buoy stand-in for SPH bodies.csv (mk 61), 50 Hz, 8 s.
      auto b = open(out / "freebuoy_waveC_bodies.csv");
      bodies_header(b, 61);
      for (int i = 0; i <= 400; ++i) {
        const double t = i * 0.02, h = 1e-3;
        const double s = 0.95 * f.surge(x_b, t) + 2e-4 * g(rng),
                     z = 0.97 * f.eta(x_b, t) + 2e-4 * g(rng);
        const double vx = 0.95 * (f.surge(x_b, t + h) - f.surge(x_b, t - h)) / (2 * h);
        const double vz = 0.97 * (f.eta(x_b, t + h) - f.eta(x_b, t - h)) / (2 * h);
        bodies_row(b, t, x_b + s, 0.0155 + z, vx, vz, 0.0, M * wt::kGravity);
      }
    }
    // Moored buoy (anchor 0.925 m from the paddle): the line holds the surge back and snaps
    // taut once a period; tension shaped to the seed's published peaks (REFERENCE.md).
    const double xm = 0.925;
    auto mb = open(out / ("moored_wave" + n + "_bodies.csv"));
    auto me = open(out / ("moored_wave" + n + "_experiment.csv"));
    auto mt = open(out / ("moored_wave" + n + "_mooring.csv"));
    bodies_header(mb, 61);
    me << "# " << kSyn << " (a tracked trajectory, master clock)\nt [s],surge [m],heave [m]\n";
    mt << "t [s],line0_fairlead_tension [N],line0_anchor_tension [N],"
          "line0_fairlead_peak [N],line0_anchor_peak [N]\n";
    const double drift = f.s.stokes_drift(0.0) + f.s.return_current();
    auto msurge = [&](double t) {
      return 0.6 * (f.surge(xm, t) - drift * std::max(0.0, t - f.front(xm) - 0.5 * wv.T));
    };
    for (int i = 0; i <= 400; ++i) {
      const double t = i * 0.02, h = 1e-3;
      const double s = msurge(t) + 2e-4 * g(rng), z = 0.9 * f.eta(xm, t) + 2e-4 * g(rng);
      const double vx = (msurge(t + h) - msurge(t - h)) / (2 * h);
      const double vz = 0.9 * (f.eta(xm, t + h) - f.eta(xm, t - h)) / (2 * h);
      bodies_row(mb, t, xm + s, 0.0155 + z, vx, vz, 0.0, M * wt::kGravity);
      const double ph = f.s.wave.omega * t - f.s.wave.k * xm;
      const double r = ramp(t - f.front(xm), wv.T);
      const double taut = r * std::pow(std::max(0.0, std::sin(ph)), 8.0);
      const double ten = 0.02 + wv.tension * taut;
      mt << t << ',' << ten << ',' << ten + 0.0006 << ',' << ten * 1.05 << ','
         << ten * 1.05 + 0.0006 << '\n';
    }
    for (int i = 0; i <= 240; ++i) {
      const double t = i / 30.0;
      me << t << ',' << 0.9 * msurge(t) + 3e-4 * g(rng) << ','
         << 0.88 * f.eta(xm, t) + 3e-4 * g(rng) << '\n';
    }
  }

  // Decay test (seed sec. 6.3): released 2 cm above equilibrium. SPH stand-in at the seed's
  // SPH damped period 0.350 s, the experiment at its 0.334 s; damping ratios our choice.
  auto decay = [&](const std::filesystem::path& p, double Td, double zeta, double dt,
                   double release, double noise, bool bodies) {
    auto o = open(p);
    if (!bodies)
      o << "# " << kSyn << ": heave decay, T_d = " << Td << " s, zeta = " << zeta << "\n";
    if (bodies)
      bodies_header(o, 61);
    else
      o << "t [s],surge [m],heave [m]\n";
    const double wd = 2 * wt::kPi / Td, wn = wd / std::sqrt(1 - zeta * zeta), s = zeta * wn;
    for (int i = 0; i * dt <= release + 3.0; ++i) {
      const double t = i * dt, tau = t - release;
      const double z =
          tau < 0 ? 0.02
                  : 0.02 * std::exp(-s * tau) * (std::cos(wd * tau) + s / wd * std::sin(wd * tau));
      if (bodies)
        bodies_row(o, t, 0.32, 0.0155 + z + noise * g(rng), 0.0, 0.0, 0.0, M * wt::kGravity);
      else
        o << t << ",0," << z + noise * g(rng) << '\n';
    }
  };
  decay(out / "decay_bodies.csv", 0.350, 0.06, 0.005, 0.0, 2e-5, true);
  decay(out / "decay_experiment.csv", 0.334, 0.08, 1.0 / 30.0, 0.5, 2e-4, false);
  const auto sph = wt::floating_sphere_heave(R, M);
  std::printf("decay: theory T_d = %.4f s (Hulme), synthetic SPH 0.350 s, experiment 0.334 s\n",
              sph.damped_period);
  return 0;
}
