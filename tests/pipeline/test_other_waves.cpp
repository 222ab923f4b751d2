// The report's irregular and solitary waves: a campaign with an irregular sea state and a
// solitary wave whose SPH outputs and experiment .dat are written here with known answers,
//  - the sea: a sum of 36 sinusoids on the record's own Fourier bins, peaked at 1 Hz, whose
//    Hm0 = 4 sqrt(sum a^2 / 2) is known exactly; the experiment the same sea 1.1 times higher on
//    a clock 3 s ahead (the statistics need no common clock);
//  - the solitary wave: a sech^2 pulse 19 mm high travelling at 1.15 m/s (not the theory's
//    1.213 m/s, so that the report must measure the record's celerity, not quote the theory's);
// and the campaign file's refusals of keys that do not belong to a wave's kind.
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
#include "wavetank/pipeline/pipeline.hpp"

namespace pl = wavetank::pipeline;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRecord = 120.0;  // [s] the sea's record length
const double kGauges[] = {0.3, 0.5, 0.7, 0.9, 1.035};

/// Component i of the synthetic sea: f = (40 + 4 i) / 120 Hz (0.33 ... 1.5 Hz, on the Fourier bins
/// of a 120 s record), amplitude peaked at f = 1 Hz [m], phase [rad].
double sea_f(int i) { return (40.0 + 4.0 * i) / kRecord; }
double sea_a(int i) {
  const double f = sea_f(i);
  return 0.004 * std::exp(-std::pow((f - 1.0) / 0.18, 2));
}
double sea_p(int i) { return std::fmod(2.39996 * i * i, 2.0 * kPi); }  // a fixed scramble

double sea(double t, double scale) {
  double e = 0.0;
  for (int i = 0; i < 36; ++i) e += sea_a(i) * std::cos(2.0 * kPi * sea_f(i) * t + sea_p(i));
  // Switched on over the first 2 s: the record starts from still water, as an SPH gauge does.
  return scale * (t < 2.0 ? 0.5 * (1.0 - std::cos(kPi * t / 2.0)) : 1.0) * e;
}

double sea_hm0_in_band(double f_lo, double f_hi) {
  double m0 = 0.0;
  for (int i = 0; i < 36; ++i)
    if (sea_f(i) >= f_lo && sea_f(i) <= f_hi) m0 += 0.5 * sea_a(i) * sea_a(i);
  return 4.0 * std::sqrt(m0);
}

constexpr double kSolH = 0.019, kSolC = 1.15, kSolK = 2.5;  // [m], [m/s], [1/m]
double solitary(double x, double t) {
  const double s = 1.0 / std::cosh(kSolK * (x - 0.2 - kSolC * (t - 1.0)));
  return kSolH * s * s;
}

void write_gauges(const fs::path& dir, double t_end, double (*eta)(double, double)) {
  fs::create_directories(dir);
  std::ofstream g(dir / "gauges.csv");
  g.precision(10);
  g << "t [s]";
  for (double x : kGauges) g << ",eta(x=" << x << ") [m],eta_peak(x=" << x << ") [m]";
  g << '\n';
  for (int i = 0; i * 0.02 <= t_end + 1e-9; ++i) {
    const double t = i * 0.02;
    g << t;
    for (double x : kGauges) g << ',' << 0.004 + eta(x, t) << ',' << 0.004 + eta(x, t);
    g << '\n';
  }
}

const char* kCampaign = R"(title = "irregular and solitary"
[flume]
depth = 0.13
gauge_x = 1.035
probe_z = -0.05
[[wave]]
name = "S"
kind = "irregular"
spectrum = "jonswap"
hm0 = 0.02
tp = 1.0
gamma = 3.3
  [wave.sph]
  outputs = "sea"
  [wave.experiment]
  synthetic = true
  dat = "sea.dat"
  dat_columns = "time=0,paddle=1:m,eta=2:m"
[[wave]]
name = "sol"
kind = "solitary"
height = 0.02
  [wave.sph]
  outputs = "sol"
)";

fs::path fresh() {
  const fs::path d = fs::temp_directory_path() / ("wt_pipe_other_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string error_of(const std::string& text) { return pl::test::campaign_error(text); }

}  // namespace

TEST(PipelineOtherWaves, SeaStateAndSolitaryWaveSections) {
  if (wavetank::analysis::default_gnuplot().empty()) GTEST_SKIP() << "no gnuplot";
  const fs::path d = fresh();
  write_gauges(d / "sea", kRecord, [](double, double t) { return sea(t, 1.0); });
  write_gauges(d / "sol", 3.0, solitary);
  {
    std::ofstream o(d / "sea.dat");
    o.precision(9);
    o << "synthetic acquisition\n";
    for (int i = 0; i * 0.01 <= kRecord + 3.0; ++i) {
      const double td = i * 0.01;
      o << td << " 0 " << sea(td - 3.0 < 0 ? 0.0 : td - 3.0, 1.1) << '\n';
    }
  }
  const auto js = pl::test::run_campaign(d, kCampaign);

  // The sea: Hm0 over the paddle's band 0.5-4 fp, the peak, H1/3 (about 0.95 Hm0 for a
  // narrow spectrum, Goda 2000; +-15 %), on both records.
  const auto& ss = js["waves"]["S"]["sea_state"];
  const double hm0 = sea_hm0_in_band(0.5, 4.0);
  ASSERT_TRUE(ss.contains("sph")) << ss.dump();
  EXPECT_NEAR(ss["sph"]["hm0"].get<double>() / hm0, 1.0, 0.03) << ss.dump();
  EXPECT_NEAR(ss["sph"]["tp"].get<double>(), 1.0, ss["sph"]["df"].get<double>());
  EXPECT_NEAR(ss["sph"]["h13"].get<double>() / hm0, 0.95, 0.15);
  ASSERT_TRUE(ss.contains("experiment")) << ss.dump();
  EXPECT_NEAR(ss["experiment"]["hm0"].get<double>() / (1.1 * hm0), 1.0, 0.03);
  EXPECT_TRUE(ss["experiment"]["synthetic"].get<bool>());
  // The target's Hm0 over the band, from the JONSWAP spectrum: a little under 2 cm.
  const double target = ss["target"]["hm0_band"].get<double>();
  EXPECT_GT(target, 0.019);
  EXPECT_LT(target, 0.02);
  // The window starts after the slowest component of the band has reached the gauge.
  EXPECT_GT(ss["sph"]["window"][0].get<double>(), 5.0);

  // The solitary wave: every gauge's crest, the celerity of the record (1.15 m/s), the theory
  // (Boussinesq, H = 2 cm: c = sqrt(g (d + H)) = 1.213 m/s) beside it.
  const auto& sj = js["waves"]["sol"]["solitary"];
  ASSERT_TRUE(sj.contains("sph")) << sj.dump();
  ASSERT_EQ(sj["sph"]["gauges"].size(), 5u);
  for (const auto& g : sj["sph"]["gauges"]) {
    EXPECT_NEAR(g["crest"].get<double>(), kSolH, 0.02 * kSolH) << g.dump();
    const double x = g["x"].get<double>();
    EXPECT_NEAR(g["crest_time"].get<double>(), 1.0 + (x - 0.2) / kSolC, 0.005) << g.dump();
  }
  EXPECT_NEAR(sj["sph"]["celerity"].get<double>(), kSolC, 0.01 * kSolC);
  EXPECT_NEAR(js["waves"]["sol"]["theory"]["celerity"].get<double>(), std::sqrt(9.81 * 0.15),
              0.002);
  // The report shows both, with their figures.
  std::ifstream h(d / "out" / "index.html");
  std::stringstream html;
  html << h.rdbuf();
  EXPECT_NE(html.str().find("Sea state at the gauge, wave S"), std::string::npos);
  EXPECT_NE(html.str().find("Solitary wave, wave sol"), std::string::npos);
  EXPECT_NE(html.str().find("Irregular and solitary waves (theory)"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "out" / "figures" / "spectrum_waveS.svg") ||
              fs::exists(d / "out" / "spectrum_waveS.svg"));
  if (!HasFailure()) fs::remove_all(d);
}

TEST(PipelineOtherWaves, KeysOfAnotherKindAreRefusedWithTheirLine) {
  const std::string head =
      "title = \"t\"\n[flume]\ndepth = 0.13\ngauge_x = 1.0\nprobe_z = -0.05\n"
      "[[wave]]\nname = \"S\"\n";
  std::string e = error_of(head + "kind = \"irregular\"\nhm0 = 0.02\ntp = 1.0\nperiod = 1.0\n");
  EXPECT_NE(e.find("c.toml:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("wave[0].period"), std::string::npos) << e;
  EXPECT_NE(e.find("irregular wave has no period"), std::string::npos) << e;
  e = error_of(head + "kind = \"irregular\"\nhm0 = 0.02\n");
  EXPECT_NE(e.find("wave[0].tp"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
  e = error_of(head +
               "kind = \"irregular\"\nspectrum = \"pierson-moskowitz\"\nhm0 = 0.02\n"
               "tp = 1.0\ngamma = 2.0\n");
  EXPECT_NE(e.find("wave[0].gamma"), std::string::npos) << e;
  EXPECT_NE(e.find("JONSWAP"), std::string::npos) << e;
  e = error_of(head + "kind = \"irregular\"\nspectrum = \"bretschneider\"\nhm0 = 0.02\ntp = 1\n");
  EXPECT_NE(e.find("wave[0].spectrum"), std::string::npos) << e;
  e = error_of(head + "kind = \"solitary\"\nheight = 0.02\ntheory = \"cnoidal\"\n");
  EXPECT_NE(e.find("wave[0].theory"), std::string::npos) << e;
  e = error_of(head + "kind = \"solitary\"\nheight = 0.02\n[wave.free_buoy]\nmk = 1\n");
  EXPECT_NE(e.find("wave[0].free_buoy"), std::string::npos) << e;
  e = error_of(head +
               "kind = \"solitary\"\nheight = 0.02\n[wave.experiment]\n"
               "trajectory = \"x.csv\"\n");
  EXPECT_FALSE(e.empty());
  e = error_of(head + "kind = \"cnoidal\"\nperiod = 1\nstroke = 0.01\n");
  EXPECT_NE(e.find("wave[0].kind"), std::string::npos) << e;
  EXPECT_NE(e.find("\"regular\", \"irregular\" or \"solitary\""), std::string::npos) << e;
  e = error_of(head + "period = 1\nstroke = 0.01\nhm0 = 0.02\n");
  EXPECT_NE(e.find("regular wave has no hm0"), std::string::npos) << e;
  // The same campaign keys read back.
  const auto c =
      pl::read_campaign_text(head + "kind = \"solitary\"\nheight = 0.02\ntheory = \"kdv\"\n",
                             "c.toml", fs::temp_directory_path());
  EXPECT_EQ(c.waves[0].kind, pl::WaveKind::solitary);
  EXPECT_EQ(c.waves[0].solitary_theory, "kdv");
}
