// The buoy sections' table of SPH records and its convergence row: the moored and the free
// buoy at several "resolutions", each record written here from analytic motions with known
// answers,
//  - surge A_s sin(wt) (+ v t for the free buoy, v chosen so that its extremes fall on
//    samples), heave A_h sin(wt + 0.4), pitch P sin(wt + 1.1) about y (the quaternion
//    (cos p/2, 0, sin p/2, 0)): the table's min .. max, amplitudes and drift exactly;
//  - the line: a triangular snap of height S and half-width 10 ms once a period, 7 ms after a
//    sample (every 0.02 s) on a 0.01 N base: the true peak 0.01 + S between two samples (the
//    interval peak), the samples' peak 0.01 + 0.3 S, by hand;
//  - gauges of an incident wave and its reflection K_R from x = 2.5 m (linear dispersion
//    solved here): Healy's K_R;
// and the change between the two finest dp against the hand-computed relative changes (an
// absolute one for a value near zero), a record without dp left out of it; then the campaign's
// refusals of sph_run mistakes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign_text.hpp"
#include "wavetank/analysis/report.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/records.hpp"

namespace pl = wavetank::pipeline;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kT = 0.8, kW = 2.0 * kPi / kT, kD = 0.13;  // [s], [rad/s], [m]
constexpr double kDt = 0.02, kEnd = 12.0;                   // samples [s], 15 periods [s]
constexpr int kRows = 600;                                  // kEnd / kDt
constexpr double kBase = 0.01;                              // the line's slack tension [N]
const double kGauges[] = {0.5, 0.6, 0.7, 0.8, 0.9, 1.035};
// The free buoy's surge A sin(wt) + v t has its extremes where cos(wt) = -v / (A w); with
// v = -cos(99 deg) A w they are at phases 99 and 261 deg, the 11th and 29th of the 40 samples
// of a period.
constexpr double kPhiMax = 99.0 * kPi / 180.0;

/// One synthetic SPH record of the buoy: its amplitudes, the snap's height, its reflection.
struct Rec {
  double surge = 0.0;  ///< A_s [m]
  double heave = 0.0;  ///< A_h [m]
  double pitch = 0.0;  ///< P [rad]
  double snap = 0.0;   ///< S [N]
  double kr = 0.0;     ///< K_R [-]
  double drift_speed(bool free) const { return free ? -std::cos(kPhiMax) * surge * kW : 0.0; }
};

/// k of linear dispersion w^2 = g k tanh(k d) by Newton's method, g = 9.81 m/s^2 [1/m].
double wavenumber() {
  double k = kW / std::sqrt(9.81 * kD);
  for (int i = 0; i < 50; ++i) {
    const double f = 9.81 * k * std::tanh(k * kD) - kW * kW;
    const double df = 9.81 * (std::tanh(k * kD) + k * kD / std::pow(std::cosh(k * kD), 2));
    k -= f / df;
  }
  return k;
}

/// The snap: a triangle of height s and half-width 10 ms centred 7 ms after the samples at
/// 0.3 s + n T, on the base [N].
double snap(double t, double s) {
  const double since = std::fmod(t - 0.307 + 100.0 * kT, kT);
  const double d = std::min(since, kT - since);
  return kBase + s * std::max(0.0, 1.0 - d / 0.01);
}

void write_record(const fs::path& dir, const Rec& r, bool free, bool gauges) {
  fs::create_directories(dir);
  std::ofstream b(dir / "bodies.csv");
  b.precision(15);
  b << "t [s],x(mk15) [m],y(mk15) [m],z(mk15) [m],qw(mk15) [-],qx(mk15) [-],qy(mk15) [-],"
       "qz(mk15) [-]\n";
  const double v = r.drift_speed(free);
  for (int i = 0; i <= kRows; ++i) {
    const double t = i * kDt;
    const double p = r.pitch * std::sin(kW * t + 1.1);
    b << t << ',' << 0.925 + r.surge * std::sin(kW * t) + v * t << ",0.0002,"
      << -0.002 + r.heave * std::sin(kW * t + 0.4) << ',' << std::cos(p / 2) << ",0,"
      << std::sin(p / 2) << ",0\n";
  }
  if (!free) {
    // The peak of each output interval (t - dt, t] of the triangle: its top where the centre
    // falls inside, else the larger end.
    std::ofstream m(dir / "mooring.csv");
    m.precision(15);
    m << "t [s],line0_fairlead_tension [N],line0_anchor_tension [N],line0_fairlead_peak [N],"
         "line0_anchor_peak [N]\n";
    for (int i = 0; i <= kRows; ++i) {
      const double t = i * kDt, now = snap(t, r.snap);
      double peak = now;
      if (i > 0) {
        const double since = std::fmod(t - 0.307 + 100.0 * kT, kT);
        peak = since < kDt ? kBase + r.snap : std::max(now, snap(t - kDt, r.snap));
      }
      m << t << ',' << now << ',' << 0.5 * now << ',' << peak << ',' << 0.5 * peak << '\n';
    }
  }
  if (gauges) {
    const double k = wavenumber(), a = 0.01;
    std::ofstream g(dir / "gauges.csv");
    g.precision(15);
    g << "t [s]";
    for (double x : kGauges) g << ",eta(x=" << x << " y=0.06) [m]";
    g << '\n';
    for (int i = 0; i <= kRows; ++i) {
      const double t = i * kDt;
      g << t;
      for (double x : kGauges)
        g << ',' << a * (std::cos(k * x - kW * t) + r.kr * std::cos(k * (5.0 - x) - kW * t));
      g << '\n';
    }
  }
}

// Four records of each buoy: the first (dp 0.0065), a finer one (dp 0.004), a coarser one
// (dp 0.01: not one of the two finest) and one without dp (another boundary).
const Rec kCoarse{0.010, 0.0120, 0.10, 1.20, 0.050};
const Rec kFine{0.011, 0.0125, 0.09, 1.00, 0.060};
const Rec kCoarsest{0.013, 0.0100, 0.12, 2.00, 0.100};
const Rec kOther{0.009, 0.0110, 0.08, 0.50, 0.0};
// The free buoy's pitch is near zero at the finest (below the 0.5 deg of the change's rule).
const Rec kFreeCoarse{0.010, 0.0120, 0.2 * kPi / 180, 0.0, 0.0};
const Rec kFreeFine{0.011, 0.0125, 0.3 * kPi / 180, 0.0, 0.0};

/// A further record of the moored buoy in DIR: bodies, line and, with `gauges`, gauges.
std::string moored_run(const std::string& label, const std::string& dp, const std::string& dir,
                       bool gauges) {
  std::string t = "  [[wave.moored_buoy.sph_run]]\n  label = \"" + label + "\"\n";
  if (!dp.empty()) t += "  dp = " + dp + "\n";
  t += "  sph_bodies = \"" + dir + "/bodies.csv\"\n  mk = 15\n";
  t += "  sph_mooring = \"" + dir + "/mooring.csv\"\n";
  if (gauges) t += "  sph_gauges = \"" + dir + "/gauges.csv\"\n";
  return t;
}

const std::string kCampaign = std::string(R"(title = "SPH records of the buoy"
[flume]
depth = 0.13
gauge_x = 1.035
probe_z = -0.05
reflection_gauges = [0.5, 0.6, 0.7, 0.8, 0.9, 1.035]
[buoy]
radius = 0.030795
mass = 0.06078
x = 0.925
[[wave]]
name = "C"
period = 0.8
height = 0.02
  [wave.moored_buoy]
  sph_bodies = "m65/bodies.csv"
  mk = 15
  sph_mooring = "m65/mooring.csv"
  sph_gauges = "m65/gauges.csv"
  sph_dp = 0.0065
  sph_label = "mDBC, dp 0.0065"
)") + moored_run("mDBC, dp 0.004", "0.004", "m40", true) +
                              "  sph_about = \"the finer run\"\n" +
                              moored_run("mDBC, dp 0.01", "0.01", "m100", false) +
                              moored_run("DBC, dp 0.0065", "", "mdbc", false) +
                              R"(  [wave.free_buoy]
  sph_bodies = "f65/bodies.csv"
  mk = 15
  sph_dp = 0.0065
  [[wave.free_buoy.sph_run]]
  label = "dp 0.004"
  dp = 0.004
  sph_bodies = "f40/bodies.csv"
  mk = 15
)";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The surge range of A sin(wt) + v t over [0, kEnd] (kEnd = 15 T): at rest at t = 0, the
/// first trough (phase 261 deg) and the last crest (phase 99 deg of the last period) or the
/// end, whichever is further [m].
std::pair<double, double> surge_range(const Rec& r, bool free) {
  const double v = r.drift_speed(free);
  if (!free) return {-r.surge, r.surge};
  const double t_lo = (2 * kPi - kPhiMax) / kW, t_hi = kPhiMax / kW + 14 * kT;
  const double lo = std::min(0.0, r.surge * std::sin(kW * t_lo) + v * t_lo);
  const double hi = std::max(v * kEnd, r.surge * std::sin(kW * t_hi) + v * t_hi);
  return {lo, hi};
}

}  // namespace

TEST(PipelineBuoyRecords, TableAndChangeBetweenTheTwoFinest) {
  if (wavetank::analysis::default_gnuplot().empty()) GTEST_SKIP() << "no gnuplot";
  const fs::path d = fs::temp_directory_path() / ("wt_buoy_records_" + std::to_string(::getpid()));
  fs::remove_all(d);
  write_record(d / "m65", kCoarse, false, true);
  write_record(d / "m40", kFine, false, true);
  write_record(d / "m100", kCoarsest, false, false);
  write_record(d / "mdbc", kOther, false, false);
  write_record(d / "f65", kFreeCoarse, true, false);
  write_record(d / "f40", kFreeFine, true, false);
  const auto js = pl::test::run_campaign(d, kCampaign);

  // The moored buoy: one row per record, in the campaign's order.
  const auto& mb = js["waves"]["C"]["moored_buoy"];
  ASSERT_EQ(mb["sph_runs"].size(), 4u) << mb.dump(1);
  const Rec* recs[] = {&kCoarse, &kFine, &kCoarsest, &kOther};
  const char* labels[] = {"mDBC, dp 0.0065", "mDBC, dp 0.004", "mDBC, dp 0.01", "DBC, dp 0.0065"};
  for (int i = 0; i < 4; ++i) {
    const auto& j = mb["sph_runs"][i];
    const Rec& e = *recs[i];
    SCOPED_TRACE(labels[i]);
    EXPECT_EQ(j["label"].get<std::string>(), labels[i]);
    // The extremes fall on samples (a quarter period is 10 of them): exact.
    EXPECT_NEAR(j["surge_min"].get<double>(), -e.surge, 1e-9);
    EXPECT_NEAR(j["surge_max"].get<double>(), e.surge, 1e-9);
    // A sinusoid at 1/T is a first harmonic of any window: exact.
    EXPECT_NEAR(j["heave_amplitude"].get<double>(), e.heave, 1e-9);
    EXPECT_NEAR(j["pitch_amplitude_deg"].get<double>(), e.pitch * 180 / kPi, 1e-7);
    // A rotation about y alone: the tilt is |p|, whose largest sample is within 1.1e-7 of P
    // (the nearest sample to a crest is 0.06 ms off it: 1 - cos(w 6e-5) < 1.1e-7).
    EXPECT_NEAR(j["tilt_max_deg"].get<double>(), e.pitch * 180 / kPi, 2e-7 * e.pitch * 180 / kPi);
    EXPECT_NEAR(j["tension_peak"].get<double>(), kBase + e.snap, 1e-9);
    EXPECT_NEAR(j["tension_peak_sampled"].get<double>(), kBase + 0.3 * e.snap, 1e-9);
    if (i < 2)
      EXPECT_NEAR(j["kr"].get<double>(), e.kr, 1e-6);
    else
      EXPECT_TRUE(j["kr"].is_null());
    EXPECT_FALSE(j.contains("drift"));
  }
  EXPECT_NEAR(mb["sph_runs"][0]["dp"].get<double>(), 0.0065, 1e-15);
  EXPECT_TRUE(mb["sph_runs"][3]["dp"].is_null());
  // The change between dp 0.0065 and 0.004 (not 0.01, not the record without dp): finer less
  // coarser, relative to the finer's value.
  const auto& cv = mb["convergence"];
  EXPECT_EQ(cv["finer"].get<std::string>(), "mDBC, dp 0.004");
  EXPECT_EQ(cv["coarser"].get<std::string>(), "mDBC, dp 0.0065");
  auto rel = [&](const char* key, double fine, double coarse) {
    SCOPED_TRACE(key);
    EXPECT_NEAR(cv[key]["change"].get<double>(), fine - coarse, 1e-9);
    EXPECT_NEAR(cv[key]["relative_change"].get<double>(), (fine - coarse) / std::abs(fine), 1e-7);
  };
  rel("surge_max", 0.011, 0.010);         // +9.09 %
  rel("surge_min", -0.011, -0.010);       // -0.001 / 0.011: -9.09 %
  rel("heave_amplitude", 0.0125, 0.012);  // +4 %
  rel("pitch_amplitude_deg", 0.09 * 180 / kPi, 0.10 * 180 / kPi);
  rel("tension_peak", 1.01, 1.21);
  rel("tension_peak_sampled", 0.01 + 0.3, 0.01 + 0.36);
  rel("kr", 0.06, 0.05);
  const std::string html = slurp(d / "out" / "index.html");
  EXPECT_NE(html.find("change, dp 0.0065 to 0.004 m"), std::string::npos);
  EXPECT_NE(html.find("+4 %"), std::string::npos);                 // the heave amplitude's change
  EXPECT_NE(html.find("SPH, DBC, dp 0.0065"), std::string::npos);  // in the figures' legends

  // The free buoy: its drift v kEnd, no tension; its pitch of 0.3 deg at the finest is near
  // zero: the change is the difference, +0.1 deg, with no relative change.
  const auto& fb = js["waves"]["C"]["free_buoy"];
  ASSERT_EQ(fb["sph_runs"].size(), 2u);
  const Rec* frecs[] = {&kFreeCoarse, &kFreeFine};
  for (int i = 0; i < 2; ++i) {
    const auto& j = fb["sph_runs"][i];
    const Rec& e = *frecs[i];
    const auto [lo, hi] = surge_range(e, true);
    EXPECT_NEAR(j["surge_min"].get<double>(), lo, 1e-9);
    EXPECT_NEAR(j["surge_max"].get<double>(), hi, 1e-9);
    EXPECT_NEAR(j["drift"].get<double>(), e.drift_speed(true) * kEnd, 1e-9);
    EXPECT_NEAR(j["heave_amplitude"].get<double>(), e.heave, 1e-9);
    EXPECT_NEAR(j["pitch_amplitude_deg"].get<double>(), e.pitch * 180 / kPi, 1e-7);
    EXPECT_FALSE(j.contains("tension_peak"));
    EXPECT_FALSE(j.contains("kr"));
  }
  EXPECT_EQ(fb["sph_runs"][0]["label"].get<std::string>(), "SPH");
  const auto& fc = fb["convergence"];
  EXPECT_NEAR(fc["pitch_amplitude_deg"]["change"].get<double>(), 0.1, 1e-7);
  EXPECT_TRUE(fc["pitch_amplitude_deg"]["relative_change"].is_null());
  EXPECT_NE(html.find("+0.1 deg"), std::string::npos);
  const double drift_f = kFreeFine.drift_speed(true) * kEnd,
               drift_c = kFreeCoarse.drift_speed(true) * kEnd;
  EXPECT_NEAR(fc["drift"]["relative_change"].get<double>(), (drift_f - drift_c) / drift_f, 1e-7);
  EXPECT_EQ(js["units"]["pitch_amplitude_deg"].get<std::string>(), "deg");
  EXPECT_EQ(js["units"]["tension_peak_sampled"].get<std::string>(), "N");
  if (!HasFailure()) fs::remove_all(d);
}

// The tilt against rotations built here: yaw psi then pitch theta (q = q_z(psi) q_y(theta),
// multiplied out by hand: (c1 c2, -s1 s2, c1 s2, s1 c2) with c1 = cos psi/2, s2 = sin theta/2,
// ...) tilts the z axis by theta whatever psi; a roll phi about x tilts it by phi while its
// z-y-x pitch is 0.
TEST(PipelineBuoyRecords, TiltIsTheZAxisAngleWhateverTheTurnsAxis) {
  const double psi = 83.0 * kPi / 180.0, theta = 40.0 * kPi / 180.0, phi = 25.0 * kPi / 180.0;
  const double c1 = std::cos(psi / 2), s1 = std::sin(psi / 2), c2 = std::cos(theta / 2),
               s2 = std::sin(theta / 2);
  EXPECT_NEAR(pl::tilt_from_quaternion(c1 * c2, -s1 * s2, c1 * s2, s1 * c2), theta, 1e-12);
  EXPECT_NEAR(pl::pitch_from_quaternion(c1 * c2, -s1 * s2, c1 * s2, s1 * c2), theta, 1e-12);
  const double cr = std::cos(phi / 2), sr = std::sin(phi / 2);
  EXPECT_NEAR(pl::tilt_from_quaternion(cr, sr, 0.0, 0.0), phi, 1e-12);
  EXPECT_NEAR(pl::pitch_from_quaternion(cr, sr, 0.0, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(pl::tilt_from_quaternion(1.0, 0.0, 0.0, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(pl::tilt_from_quaternion(0.0, 1.0, 0.0, 0.0), kPi, 1e-12);  // upside down
}

TEST(PipelineBuoyRecords, SphRunMistakesAreNamed) {
  const std::string bodies =
      (fs::path(WAVETANK_SOURCE_DIR) / "data/buoy3d/recorded/moored_waveC_dp0.0065_dbc_gpu")
          .string();
  const std::string head = std::string(pl::test::kMinimalCampaign) +
                           "  [wave.moored_buoy]\n  sph_bodies = \"" + bodies +
                           "/bodies.csv\"\n  mk = 15\n";
  const std::string run = "  [[wave.moored_buoy.sph_run]]\n";
  const std::string ok_bodies = "  sph_bodies = \"" + bodies + "/bodies.csv\"\n  mk = 15\n";
  auto error_of = [](const std::string& t) { return pl::test::campaign_error(t); };
  // The minimal further record reads.
  EXPECT_EQ(error_of(head + run + "  label = \"DBC\"\n" + ok_bodies), "");
  // No label: the table's index and the key.
  std::string e = error_of(head + run + ok_bodies);
  EXPECT_NE(e.find("c.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("wave[0].moored_buoy.sph_run[0].label"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
  // No bodies.
  e = error_of(head + run + "  label = \"DBC\"\n  mk = 15\n");
  EXPECT_NE(e.find("wave[0].moored_buoy.sph_run[0].sph_bodies"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
  // A dp that is no spacing, and one that is no number: the line, the key, the range.
  e = error_of(head + run + "  label = \"DBC\"\n  dp = -0.004\n" + ok_bodies);
  EXPECT_NE(e.find("c.toml:15:"), std::string::npos) << e;
  EXPECT_NE(e.find("sph_run[0].dp"), std::string::npos) << e;
  EXPECT_NE(e.find("got -0.004"), std::string::npos) << e;
  e = error_of(head + run + "  label = \"DBC\"\n  dp = \"fine\"\n" + ok_bodies);
  EXPECT_NE(e.find("sph_run[0].dp"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  e = error_of(head + "  sph_dp = 0\n");
  EXPECT_NE(e.find("moored_buoy.sph_dp"), std::string::npos) << e;
  // Two records at one dp: no resolution change between them.
  e = error_of(head + "  sph_dp = 0.0065\n" + run + "  label = \"DBC\"\n  dp = 0.0065\n" +
               ok_bodies);
  EXPECT_NE(e.find("sph_run[0].dp"), std::string::npos) << e;
  EXPECT_NE(e.find("one record per resolution"), std::string::npos) << e;
  // Two records of one label.
  e = error_of(head + run + "  label = \"SPH\"\n" + ok_bodies);
  EXPECT_NE(e.find("sph_run[0].label"), std::string::npos) << e;
  EXPECT_NE(e.find("duplicate label 'SPH'"), std::string::npos) << e;
  // A key the further record does not have, and a line on a free buoy.
  e = error_of(head + run + "  label = \"DBC\"\n  published_peak = 1.0\n" + ok_bodies);
  EXPECT_NE(e.find("sph_run[0].published_peak"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  std::string free = head;
  free.replace(free.find("moored_buoy"), 11, "free_buoy");
  e = error_of(free + "  [[wave.free_buoy.sph_run]]\n  label = \"DBC\"\n  sph_mooring = \"" +
               bodies + "/mooring.csv\"\n" + ok_bodies);
  EXPECT_NE(e.find("free_buoy.sph_run[0].sph_mooring"), std::string::npos) << e;
  EXPECT_NE(e.find("has no line"), std::string::npos) << e;
  // A first record's description without the first record; gauges without their positions.
  std::string none = head;
  none.erase(none.find("  sph_bodies"));
  e = error_of(none + "  experiment_synthetic = true\n  sph_dp = 0.0065\n");
  EXPECT_NE(e.find("moored_buoy.sph_dp"), std::string::npos) << e;
  EXPECT_NE(e.find("needs sph_bodies"), std::string::npos) << e;
  e = error_of(none + run + "  label = \"DBC\"\n" + ok_bodies);
  EXPECT_NE(e.find("moored_buoy.sph_run"), std::string::npos) << e;
  EXPECT_NE(e.find("beside the first"), std::string::npos) << e;
  e = error_of(head + "  sph_gauges = \"" + bodies + "/bodies.csv\"\n");
  EXPECT_NE(e.find("moored_buoy.sph_gauges"), std::string::npos) << e;
  EXPECT_NE(e.find("flume.reflection_gauges"), std::string::npos) << e;
}
