// End to end: a trimmed campaign (one wave, SPH outputs that exist, a wavemaker .dat, a tracked
// buoy, a decay test, a moored buoy) on inputs written here with known answers: the clock
// offsets, the SPH amplitude (0.9 of theory) and reflection (K_R = 0.2), the decay period and
// damping, the line's peak tension. Checks the report's figures and the metrics in
// summary.json, a failing stage that leaves the rest, and the page in headless Chromium.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../analysis/png_decode.hpp"
#include "wavetank/analysis/report.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/pipeline.hpp"
#include "wavetank/wavetheory/airy.hpp"
#include "wavetank/wavetheory/biesel.hpp"
#include "wavetank/wavetheory/dispersion.hpp"

namespace pl = wavetank::pipeline;
namespace wt = wavetank::wavetheory;
namespace fs = std::filesystem;

namespace {

constexpr double kD = 0.13, kT = 0.9, kH = 0.0267, kXg = 1.035, kZp = -0.05, kXb = 0.9;
constexpr double kDatOffset = 1.5, kVideoOffset = 0.8, kKr = 0.2, kLnum = 3.0;
constexpr double kTd = 0.35, kZeta = 0.05, kTension = 0.7, kXbSph = 1.0;
constexpr double kTd2 = 0.363, kZeta2 = 0.09;  // the second decay record's period [s], damping
// The 3D flume's gauges (sph3d_gauges): the full wave, K_R = kKr3 from x = kL3, over 12 s.
constexpr double kKr3 = 0.08, kL3 = 2.5, kT3end = 12.0;
const double kGauges[] = {0.5, 0.6, 0.7, 0.8, 0.9, 1.035};

fs::path fresh(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("wt_pipe_e2e_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Wave {
  wt::LinearWave lw = wt::linear_wave(kT, kD);
  double a = 0.5 * kH;
  /// Experiment: a linear ramp over one period behind a front moving with the crests.
  double eta_exp(double x, double t) const {
    const double tau = t - x / lw.celerity;
    const double r = tau <= 0 ? 0.0 : std::min(1.0, tau / kT);
    return r * a * std::cos(lw.k * x - lw.omega * t);
  }
};

void write_bodies_header(std::ofstream& o, int mk) {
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

void write_body_row(std::ofstream& o, double t, double x, double z) {
  o << t << ',' << x << ",0," << z << ",0,0,0,0,0,0,1,0,0,0,0,0,0.596,0,0,0\n";
}

/// Writes every input of the trimmed campaign into `d` and returns the campaign text.
std::string write_inputs(const fs::path& d, bool broken_sph) {
  const Wave w;
  const auto& lw = w.lw;
  fs::create_directories(d / "sph");
  {  // SPH gauges: 0.9 of the wave plus a reflected one of K_R = 0.2 from x = kLnum; a datum.
    std::ofstream g(d / "sph" / "gauges.csv");
    g.precision(10);
    g << "t [s]";
    for (double x : kGauges) g << ",eta(x=" << x << ") [m],eta_peak(x=" << x << ") [m]";
    g << '\n';
    for (int i = 0; i <= 500; ++i) {
      const double t = i * 0.02;
      g << t;
      for (double x : kGauges) {
        const double e = 0.9 * w.a *
                         (std::cos(lw.k * x - lw.omega * t) +
                          kKr * std::cos(lw.k * (2 * kLnum - x) - lw.omega * t));
        g << ',' << (t == 0 ? 0.005 : 0.005 + e) << ',' << 0.005 + e;
      }
      g << '\n';
      if (broken_sph && i == 10) g << "1,2\n";
    }
    std::ofstream p(d / "sph" / "probes.csv");
    p.precision(10);
    p << "t [s],u(x=1.035,z=-0.05) [m/s],w(x=1.035,z=-0.05) [m/s],speed_peak(x=1.035,z=-0.05) "
         "[m/s]\n";
    const wt::Airy airy = wt::make_airy(kH, kT, kD);
    for (int i = 0; i <= 500; ++i) {
      const double t = i * 0.02, u = 0.9 * airy.u(kXg, kZp, t), ww = 0.9 * airy.w(kXg, kZp, t);
      p << t << ',' << u << ',' << ww << ',' << std::hypot(u, ww) << '\n';
    }
  }
  {  // The 3D run's gauges (3D names, beside the buoy's line), longer than the 2D record.
    std::ofstream g(d / "sph3d_gauges.csv");
    g.precision(10);
    g << "t [s]";
    for (double x : kGauges) g << ",eta(x=" << x << " y=0.06) [m]";
    g << '\n';
    for (int i = 0; i <= int(kT3end / 0.02 + 0.5); ++i) {
      const double t = i * 0.02;
      g << t;
      for (double x : kGauges)
        g << ','
          << -0.002 + (t == 0 ? 0.0
                              : w.a * (std::cos(lw.k * x - lw.omega * t) +
                                       kKr3 * std::cos(lw.k * (2 * kL3 - x) - lw.omega * t)));
      g << '\n';
    }
  }
  {  // The wavemaker .dat on a clock kDatOffset ahead: paddle (first order) and the gauges.
    const double s0 = kH / wt::biesel_piston(lw.kd);
    std::ofstream o(d / "run.dat");
    o.precision(8);
    o << "synthetic test acquisition\n";
    for (int i = 0; i <= 1600; ++i) {
      const double td = i * 0.01, t = td - kDatOffset;
      const double r = t <= 0 ? 0.0 : std::min(1.0, t / kT);
      o << td << ' ' << r * 0.5 * s0 * std::sin(lw.omega * t);
      for (double x : kGauges) o << ' ' << w.eta_exp(x, t);
      o << '\n';
    }
  }
  {  // The buoy tracked at 30 fps on a clock kVideoOffset ahead: it follows the surface.
    std::ofstream o(d / "buoy.csv");
    o.precision(8);
    o << "t [s],x [m],surge [m],heave [m],status,method\n";
    for (int i = 0; i <= 300; ++i) {
      const double tv = i / 30.0, t = tv - kVideoOffset;
      const double tau = t - kXb / lw.celerity, r = tau <= 0 ? 0.0 : std::min(1.0, tau / kT);
      const double surge = -r * w.a / std::tanh(lw.kd) * std::sin(lw.k * kXb - lw.omega * t);
      o << tv << ",0," << surge << ',' << w.eta_exp(kXb, t) << ",ok,outline\n";
    }
  }
  {  // The free buoy's SPH run: it starts at kXbSph, not at the campaign's kXb, and follows the
     // surface there (a phase of 2 pi (kXbSph - kXb) / L = 40 degrees from the campaign's x).
    std::ofstream o(d / "free_bodies.csv");
    o.precision(10);
    write_bodies_header(o, 62);
    for (int i = 0; i <= 500; ++i) {
      const double t = i * 0.02;
      write_body_row(o, t, kXbSph, 0.015 + w.eta_exp(kXbSph, t));
    }
  }
  // Decay: released at t = 0.2 s from 2 cm, T_d = kTd, zeta = kZeta (bodies.csv, mk 61); a
  // second SPH record ([[decay.sph_run]], mk 50) with T_d = kTd2, zeta = kZeta2, released at 0.3 s.
  const auto write_decay = [](const fs::path& file, int mk, double td, double zeta, double t_rel) {
    std::ofstream o(file);
    o.precision(10);
    write_bodies_header(o, mk);
    const double wd = 2 * M_PI / td, s = zeta * wd / std::sqrt(1 - zeta * zeta);
    for (int i = 0; i <= 600; ++i) {
      const double t = i * 0.005, tau = t - t_rel;
      const double z = tau < 0 ? 0.02 : 0.02 * std::exp(-s * tau) * std::cos(wd * tau);
      write_body_row(o, t, 0.32, 0.015 + z);
    }
  };
  write_decay(d / "decay_bodies.csv", 61, kTd, kZeta, 0.2);
  write_decay(d / "decay_flume_bodies.csv", 50, kTd2, kZeta2, 0.3);
  {  // Moored buoy and its line: a peak of kTension once a period in the samples, and the
     // peaks over each output interval half as high again (a snap between two samples).
    std::ofstream b(d / "moored_bodies.csv"), m(d / "mooring.csv");
    write_bodies_header(b, 61);
    m << "t [s],line0_fairlead_tension [N],line0_anchor_tension [N],line0_fairlead_peak [N],"
         "line0_anchor_peak [N]\n";
    for (int i = 0; i <= 400; ++i) {
      const double t = i * 0.02;
      write_body_row(b, t, 0.925 + 0.3 * w.eta_exp(0.925, t), 0.015 + 0.9 * w.eta_exp(0.925, t));
      const double ten = 0.02 + kTension * std::pow(std::max(0.0, std::sin(lw.omega * t)), 8);
      m << t << ',' << ten << ',' << ten << ',' << 1.5 * ten << ',' << 1.5 * ten << '\n';
    }
  }
  return R"(title = "Trimmed test campaign"
[flume]
depth = 0.13
gauge_x = 1.035
probe_z = -0.05
reflection_gauges = [0.5, 0.6, 0.7, 0.8, 0.9, 1.035]
length = 2.0
[buoy]
radius = 0.030795
mass = 0.06078
x = 0.9
[[wave]]
name = "C"
period = 0.9
height = 0.0267
sph3d_gauges = "sph3d_gauges.csv"
sph3d_about = "a synthetic 3D record"
  [wave.sph]
  outputs = "sph"
  [wave.experiment]
  synthetic = true
  dat = "run.dat"
  dat_columns = "time=0,paddle=1:m,g050=2:m,g060=3:m,g070=4:m,g080=5:m,g090=6:m,eta=7:m"
  reflection_columns = ["g050", "g060", "g070", "g080", "g090", "eta"]
  trajectory = "buoy.csv"
  [wave.free_buoy]
  sph_bodies = "free_bodies.csv"
  mk = 62
  [wave.moored_buoy]
  synthetic = true
  sph_bodies = "moored_bodies.csv"
  mk = 61
  sph_mooring = "mooring.csv"
  sph_gauges = "sph3d_gauges.csv"
  published_peak = 1.08
  agreement_factor = 1.2
  published_excursion = 0.01
[decay]
synthetic = true
sph_bodies = "decay_bodies.csv"
mk = 61
experiment_period = 0.334
[[decay.sph_run]]
label = "flume geometry"
bodies = "decay_flume_bodies.csv"
mk = 50
about = "the second record"
)";
}

pl::PipelineResult run(const fs::path& d, bool broken_sph) {
  std::ofstream(d / "campaign.toml") << write_inputs(d, broken_sph);
  pl::PipelineOptions o;
  o.out = d / "out";
  o.tool_version = "test";
  o.gnuplot = wavetank::analysis::default_gnuplot();
  return pl::run_pipeline(pl::read_campaign(d / "campaign.toml"), o);
}

const pl::StageResult* stage(const pl::PipelineResult& r, const std::string& name) {
  for (const auto& s : r.stages)
    if (s.name == name) return &s;
  return nullptr;
}

std::string chromium() {
  if (const char* c = std::getenv("WAVETANK_CHROMIUM")) return c;
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(c)) return c;
  return "";
}

}  // namespace

TEST(PipelineEndToEnd, TrimmedCampaignReportAndMetrics) {
  if (wavetank::analysis::default_gnuplot().empty()) GTEST_SKIP() << "no gnuplot";
  const fs::path d = fresh("ok");
  const auto r = run(d, false);
  for (const auto& s : r.stages)
    EXPECT_NE(s.state, pl::StageState::failed) << s.name << ": " << s.message;
  ASSERT_TRUE(fs::exists(d / "out" / "index.html"));
  const std::string html = slurp(d / "out" / "index.html");
  for (const char* h :
       {"Synthetic data", "Wave table (theory)", "Time alignment",
        "Free surface at the gauge, wave C", "Orbital velocities, wave C", "Reflection, wave C",
        "Decay test", "Free buoy, wave C", "Moored buoy, wave C", "Provenance", "SYNTHETIC"})
    EXPECT_NE(html.find(h), std::string::npos) << h;
  for (const char* f :
       {"eta_waveC", "u_waveC", "w_waveC", "reflection_waveC", "decay", "free_surge_waveC",
        "free_heave_waveC", "moored_heave_waveC", "tension_waveC"})
    for (const char* ext : {".svg", ".png", ".csv", ".gp"})
      EXPECT_TRUE(fs::exists(d / "out" / "figures" / (std::string(f) + ext))) << f << ext;
  std::size_t svgs = 0;
  for (auto p = html.find("<svg"); p != std::string::npos; p = html.find("<svg", p + 1)) ++svgs;
  EXPECT_GE(svgs, 10u);

  const auto js = nlohmann::json::parse(slurp(r.summary));
  // Clock offsets within three standard uncertainties (and a few ms).
  const auto& off = js["offsets"];
  const double ud = off["wave_c_wavemaker_dat"]["uncertainty"];
  EXPECT_NEAR(off["wave_c_wavemaker_dat"]["offset"].get<double>(), kDatOffset,
              std::max(3 * ud, 0.005));
  const double uv = off["wave_c_video"]["uncertainty"];
  EXPECT_NEAR(off["wave_c_video"]["offset"].get<double>(), kVideoOffset, std::max(3 * uv, 0.01));
  // SPH against theory: 0.9 of the incident wave plus the reflected one at the gauge.
  const wt::LinearWave lw = wt::linear_wave(kT, kD);
  const std::complex<double> local =
      0.9 * (1.0 + kKr * std::exp(std::complex<double>(0, 2 * lw.k * (kLnum - kXg))));
  const auto& fsm = js["waves"]["C"]["free_surface"]["metrics"];
  EXPECT_NEAR(fsm["theory_vs_sph"]["amplitude_ratio"].get<double>(), std::abs(local), 0.01);
  EXPECT_NEAR(fsm["theory_vs_experiment"]["amplitude_ratio"].get<double>(), 1.0, 0.02);
  EXPECT_GT(fsm["theory_vs_experiment"]["skill"].get<double>(), 0.98);
  // Orbital velocities: 0.9 of linear theory (= Stokes 2's first harmonic).
  EXPECT_NEAR(js["waves"]["C"]["orbital"]["u"]["theory_vs_sph"]["amplitude_ratio"].get<double>(),
              0.9, 0.01);
  EXPECT_NEAR(js["waves"]["C"]["orbital"]["w"]["theory_vs_sph"]["amplitude_ratio"].get<double>(),
              0.9, 0.01);
  // Reflection: the numerical flume's K_R = 0.2 and H_i = 0.9 H; the physical flume none.
  const auto& refl = js["waves"]["C"]["reflection"];
  EXPECT_NEAR(refl["numerical_sph"]["kr"].get<double>(), kKr, 0.02);
  EXPECT_NEAR(refl["numerical_sph"]["incident_height"].get<double>(), 0.9 * kH, 0.001);
  EXPECT_LT(refl["physical_experiment"]["kr"].get<double>(), 0.03);
  // The 3D flume's record: its own K_R and height, over its own length (12 s, not the 2D's 10).
  EXPECT_NEAR(refl["numerical_sph3d"]["kr"].get<double>(), kKr3, 0.02);
  EXPECT_NEAR(refl["numerical_sph3d"]["incident_height"].get<double>(), kH, 0.001);
  EXPECT_NEAR(refl["numerical_sph3d"]["window"][1].get<double>(), kT3end, 1e-9);
  EXPECT_NE(html.find("numerical 3D (SPH): a synthetic 3D record"), std::string::npos);
  // Decay: the period and damping written into bodies.csv.
  EXPECT_NEAR(js["decay"]["sph"]["damped_period"].get<double>(), kTd, 0.002);
  EXPECT_NEAR(js["decay"]["sph"]["damping_ratio"].get<double>(), kZeta, 0.005);
  // One datum and one clock in the decay figure: each record from its release (0.2 s in the
  // file) about its equilibrium.
  EXPECT_NEAR(js["decay"]["sph"]["release_time"].get<double>(), 0.2, 0.006);
  // heave is z - z(t = 0): the release 2 cm above the equilibrium puts it at -0.02 m.
  EXPECT_NEAR(js["decay"]["sph"]["equilibrium"].get<double>(), -0.02, 0.001);
  // The second SPH record under its own key, from its own release.
  const auto& flume = js["decay"]["sph_flume_geometry"];
  EXPECT_EQ(flume["label"].get<std::string>(), "SPH, flume geometry (synthetic)");
  EXPECT_NEAR(flume["damped_period"].get<double>(), kTd2, 0.002);
  EXPECT_NEAR(flume["damping_ratio"].get<double>(), kZeta2, 0.005);
  EXPECT_NEAR(flume["release_time"].get<double>(), 0.3, 0.006);
  {
    std::ifstream dc(d / "out" / "figures" / "decay.csv");
    std::string line;
    std::getline(dc, line);
    std::getline(dc, line);  // the first row: t = 0 at the release, z = the 2 cm release
    double t0 = 0, z0 = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &t0, &z0), 2) << line;
    EXPECT_NEAR(t0, 0.0, 1e-9);
    EXPECT_NEAR(z0, 0.02, 0.001);
  }
  // Free buoy: the tracked heave against theory on the SPH clock; the theory evaluated where
  // the SPH buoy starts (kXbSph), not at the campaign's x: the SPH heave then follows it.
  const auto& fb = js["waves"]["C"]["free_buoy"];
  EXPECT_GT(fb["heave"]["theory_campaign_x_vs_tracked"]["skill"].get<double>(), 0.9);
  EXPECT_NEAR(fb["theory_x"].get<double>(), kXbSph, 1e-6);
  // The synthetic SPH buoy stays at kXbSph while the theory drifts from there (about 5 cm by
  // 10 s under wave C: up to 20 degrees of phase, cos 20 = 0.94), so 0.9; the theory at the
  // campaign's x, 40 degrees away and drifting too, would correlate about 0.6.
  EXPECT_GT(fb["heave"]["theory_vs_sph"]["correlation"].get<double>(), 0.9);
  // The tracked buoy at kXb against the theory at kXbSph and at kXb: the theory drifts (with
  // the Stokes drift less the return current) from either start alike, so the two phase
  // errors differ by the starts' 2 pi (kXbSph - kXb) / L = 40 degrees.
  const double pe_sph_x =
      std::abs(fb["heave"]["theory_vs_tracked"]["phase_error_deg"].get<double>());
  const double pe_campaign_x =
      std::abs(fb["heave"]["theory_campaign_x_vs_tracked"]["phase_error_deg"].get<double>());
  EXPECT_NEAR(pe_sph_x - pe_campaign_x, 360.0 * (kXbSph - kXb) / lw.wavelength, 5.0);
  // Moored: the line's peak, and its peaks per period (one snap of 1.5 (0.02 + kTension) in
  // every period).
  const auto& ten = js["waves"]["C"]["moored_buoy"]["tension"]["line0_fairlead"];
  EXPECT_NEAR(ten["max"].get<double>(), 0.02 + kTension, 0.01);
  EXPECT_NEAR(ten["peak"].get<double>(), 1.5 * (0.02 + kTension), 0.015);
  EXPECT_NEAR(ten["peak_per_period"]["mean"].get<double>(), 1.5 * (0.02 + kTension), 0.03);
  // Against the published 1.08 N = 1.5 (0.02 + kTension) within a factor 1.2: the interval
  // peaks agree (ratio 1), the samples (ratio 1 / 1.5) do not.
  EXPECT_TRUE(ten["peak_per_period"]["agrees_with_published"].get<bool>());
  EXPECT_FALSE(ten["peak_per_period"]["samples_agree_with_published"].get<bool>());
  // The buoy follows 0.3 eta in surge and 0.9 eta in heave (eta of amplitude H / 2 = 1.335 cm):
  // hypot(0.3, 0.9) H / 2 = 1.267 cm from its start at a crest, and at least cos(pi 0.02 s / T)
  // of that in samples every 0.02 s (1.264 cm): beyond the published 1 cm.
  const auto& mb = js["waves"]["C"]["moored_buoy"];
  EXPECT_GT(mb["max_excursion"]["sph"].get<double>(), 0.0126);
  EXPECT_LT(mb["max_excursion"]["sph"].get<double>(), 0.0128);
  EXPECT_FALSE(mb["excursion_within_published"]["sph"].get<bool>());
  EXPECT_NEAR(mb["published_excursion"].get<double>(), 0.01, 1e-12);
  // The table of SPH records, its one row: surge within 0.3 H / 2 (sampled every 0.02 s, within
  // (1 - cos(pi 0.02 s / T)) of it), the heave's first harmonic 0.9 H / 2 once the ramp has
  // passed, no pitch (the orientation stays (1, 0, 0, 0)), the line's peaks per period as its
  // tension table has them, the 3D gauges' K_R as the reflection section has it.
  ASSERT_EQ(mb["sph_runs"].size(), 1u);
  const auto& row = mb["sph_runs"][0];
  EXPECT_EQ(row["label"].get<std::string>(), "SPH (synthetic)");
  EXPECT_TRUE(row["synthetic"].get<bool>());
  EXPECT_TRUE(row["dp"].is_null());
  EXPECT_NEAR(row["surge_max"].get<double>(), 0.3 * 0.5 * kH, 2e-5);
  EXPECT_NEAR(row["surge_min"].get<double>(), -0.3 * 0.5 * kH, 2e-5);
  EXPECT_NEAR(row["heave_amplitude"].get<double>(), 0.9 * 0.5 * kH, 1e-6);
  EXPECT_NEAR(row["pitch_amplitude_deg"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(row["tension_peak"].get<double>(), 1.5 * (0.02 + kTension), 0.03);
  EXPECT_NEAR(row["tension_peak"].get<double>(), ten["peak_per_period"]["mean"].get<double>(),
              1e-12);
  EXPECT_NEAR(row["tension_peak_sampled"].get<double>(),
              ten["peak_per_period"]["mean_of_samples"].get<double>(), 1e-12);
  EXPECT_NEAR(row["kr"].get<double>(), kKr3, 0.02);
  EXPECT_NEAR(row["kr"].get<double>(), refl["numerical_sph3d"]["kr"].get<double>(), 1e-12);
  EXPECT_FALSE(mb.contains("convergence"));
  const std::string page = slurp(d / "out" / "index.html");
  EXPECT_NE(page.find("Moored buoy, wave C: its SPH records"), std::string::npos);
  // One record without dp: no change between resolutions, and no line asking for one.
  EXPECT_EQ(page.find("between resolutions"), std::string::npos);
  EXPECT_NE(page.find("beyond the study's 1 cm"), std::string::npos);
  EXPECT_NE(page.find("does not agree within a factor 1.2"), std::string::npos);
  // The interval peaks are drawn beside the samples, only where they stand above them.
  const std::string tcsv = slurp(d / "out" / "figures" / "tension_waveC.csv");
  EXPECT_NE(tcsv.find("line0 fairlead, interval peaks"), std::string::npos);

  // Every synthetic record says so: in summary.json (each comparison with a synthetic side
  // carries "synthetic": true and its label ends in "(synthetic)"), and in the figures' data.
  // This campaign's experiment and its tracked trajectory are synthetic; the SPH records of the
  // free surface are not.
  EXPECT_TRUE(fsm["theory_vs_experiment"]["synthetic"].get<bool>());
  EXPECT_FALSE(fsm["theory_vs_sph"]["synthetic"].get<bool>());
  EXPECT_TRUE(refl["physical_experiment"]["synthetic"].get<bool>());
  EXPECT_TRUE(fb["heave"]["theory_campaign_x_vs_tracked"]["synthetic"].get<bool>());
  std::function<void(const nlohmann::json&, const std::string&)> walk = [&](const nlohmann::json& j,
                                                                            const std::string& at) {
    if (!j.is_object()) return;
    for (const char* side : {"reference", "model", "label"})
      if (j.contains(side)) {
        const std::string l = j[side];
        const bool says = l.find("(synthetic)") != std::string::npos ||
                          l.find(", synthetic)") != std::string::npos;
        if (says) {
          EXPECT_TRUE(j["synthetic"].get<bool>()) << at << ": " << l;
        }
        if (l.find("experiment") != std::string::npos || l.find("tracked") != std::string::npos) {
          EXPECT_TRUE(says) << at << ": " << l << " is synthetic in this campaign";
        }
      }
    for (const auto& [k, v] : j.items()) walk(v, at + "/" + k);
  };
  walk(js["waves"], "waves");
  walk(js["decay"], "decay");
  EXPECT_NE(slurp(d / "out" / "figures" / "eta_waveC.csv").find("experiment (synthetic)"),
            std::string::npos);
  EXPECT_EQ(js["schema_version"].get<int>(), 2);
  EXPECT_EQ(js["units"]["kr"].get<std::string>(), "-");

  // One colour per role in every figure (docs/pipeline.md, "Figures"): from each gnuplot
  // script, the colour of every curve by its legend's role.
  const std::map<std::string, std::string> palette = {{"theory", "#000000"},
                                                      {"SPH", "#0072B2"},
                                                      {"experiment", "#D55E00"},
                                                      {"tracked video", "#009E73"}};
  std::size_t styled_curves = 0;
  for (const auto& e : fs::directory_iterator(d / "out" / "figures")) {
    if (e.path().extension() != ".gp") continue;
    std::istringstream gp(slurp(e.path()));
    for (std::string line; std::getline(gp, line);) {
      const auto at = line.find(" title '");
      if (at == std::string::npos || line.find(" using ") == std::string::npos) continue;
      const std::string title = line.substr(at + 8, line.rfind('\'') - at - 8);
      const auto lc = line.find("lc rgb '");
      const std::string colour = lc == std::string::npos ? "" : line.substr(lc + 8, 7);
      for (const auto& [role, c] : palette)
        if (title.rfind(role, 0) == 0 && title.find("theory (stream") != 0) {
          EXPECT_EQ(colour, c) << e.path().filename() << ": '" << title << "'";
          ++styled_curves;
        }
    }
  }
  EXPECT_GE(styled_curves, 15u);

  // Headless Chromium: the page's figures render (coloured curves), the page with the same
  // figures hidden does not.
  if (chromium().empty()) GTEST_SKIP() << "chromium not installed";
  auto shot = [&](const fs::path& page, const std::string& tag) {
    const fs::path png = d / ("shot_" + tag + ".png");
    const std::string cmd = "timeout 120 " + chromium() +
                            " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                            " --disable-background-networking --disable-component-update"
                            " --disable-sync --user-data-dir=" +
                            (d / ("prof_" + tag)).string() + " --screenshot=" + png.string() +
                            " --window-size=1000,5000 file://" + fs::absolute(page).string() +
                            " > " + (d / "chromium.log").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(d / "chromium.log");
    return wavetank::test::coloured_pixels(wavetank::test::read_png(png.string()));
  };
  std::string hidden = html;
  for (auto p = hidden.find("<svg"); p != std::string::npos; p = hidden.find("<svg", p + 20))
    hidden.replace(p, 4, "<svg style=\"display:none\"");
  std::ofstream(d / "out" / "hidden.html") << hidden;
  const std::size_t with = shot(d / "out" / "index.html", "with");
  const std::size_t without = shot(d / "out" / "hidden.html", "without");
  // The control keeps the text (its blue links are coloured too): the figures add the rest.
  EXPECT_GT(with, without + 20000u)
      << "the figures did not render (" << with << " vs " << without << ")";

  // The layout at 1400 px wide, measured by the browser itself: a script appended to a copy of
  // the page lists every table wider than its box (cut, or scrolled) and every figure narrower
  // than 90 % of the text column, and the DOM after it ran is dumped.
  std::string probe = html;
  probe.insert(probe.rfind("</body>"), R"(<script>
var bad = [];
var col = document.body.clientWidth;
document.querySelectorAll('table').forEach(function (t, i) {
  var w = t.scrollWidth;
  if (w > col - 32 + 1) bad.push('table ' + i + ' ' + w + ' > ' + (col - 32));
});
document.querySelectorAll('figure svg').forEach(function (s, i) {
  var w = s.getBoundingClientRect().width;
  if (w < 0.9 * (col - 32)) bad.push('figure ' + i + ' ' + Math.round(w) + ' of ' + col);
});
var p = document.createElement('pre'); p.id = 'layout';
p.textContent = 'LAYOUT[' + bad.join(';') + ']';
document.body.appendChild(p);
</script>
)");
  std::ofstream(d / "out" / "probe.html") << probe;
  const fs::path dom = d / "dom.html";
  const std::string cmd = "timeout 120 " + chromium() +
                          " --headless --no-sandbox --disable-gpu --no-first-run"
                          " --disable-background-networking --disable-component-update"
                          " --disable-sync --user-data-dir=" +
                          (d / "prof_dom").string() +
                          " --window-size=1400,3000 --dump-dom file://" +
                          fs::absolute(d / "out" / "probe.html").string() + " > " + dom.string() +
                          " 2> " + (d / "chromium_dom.log").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(d / "chromium_dom.log");
  const std::string after = slurp(dom);
  const auto lb = after.find("<pre id=\"layout\">LAYOUT[") + 17;
  ASSERT_NE(lb, std::string::npos + 17) << "the layout probe did not run";
  EXPECT_EQ(after.substr(lb, after.find(']', lb) - lb + 1), "LAYOUT[]")
      << "tables cut or figures narrow at 1400 px";
  if (!HasFailure()) fs::remove_all(d);
}

TEST(PipelineEndToEnd, FailingStageLeavesTheRestAndSaysWhy) {
  if (wavetank::analysis::default_gnuplot().empty()) GTEST_SKIP() << "no gnuplot";
  const fs::path d = fresh("fail");
  const auto r = run(d, true);
  EXPECT_FALSE(r.ok());
  const auto* sph = stage(r, "sph C");
  ASSERT_NE(sph, nullptr);
  EXPECT_EQ(sph->state, pl::StageState::failed);
  EXPECT_NE(sph->message.find("gauges.csv:13"), std::string::npos) << sph->message;
  for (const char* ok : {"experiment C", "tracking C", "decay test", "moored buoy C", "report"}) {
    const auto* s = stage(r, ok);
    ASSERT_NE(s, nullptr) << ok;
    EXPECT_NE(s->state, pl::StageState::failed) << ok << ": " << s->message;
  }
  const std::string html = slurp(d / "out" / "index.html");
  EXPECT_NE(html.find("FAILED"), std::string::npos);
  EXPECT_NE(html.find("gauges.csv:13"), std::string::npos);
  EXPECT_NE(html.find("Decay test"), std::string::npos);
  if (!HasFailure()) fs::remove_all(d);
}
