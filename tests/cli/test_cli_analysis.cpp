// `wavetank reflection|decay|compare|spectrum` as a user runs them: the JSON keys the issue
// names, values on files with known answers written by the test, exit codes of usage and
// input errors. The methods themselves are tested in tests/analysis.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "run_cli.hpp"

using wavetank::test::run_cli;
namespace fs = std::filesystem;

namespace {
constexpr double kPi = std::numbers::pi;

fs::path dir() {
  static const fs::path d = [] {
    const fs::path p =
        fs::temp_directory_path() / ("wavetank_cli_analysis_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

/// Three gauges of a regular wave T = 0.9 s, d = 0.13 m, a_I = 0.0133 m, K_R = 0.3 (k from
/// the dispersion relation solved here by Newton's method, independently of wavetheory).
std::string write_gauges() {
  const double d = 0.13, T = 0.9, g = 9.81, w = 2 * kPi / T;
  double k = w * w / g;
  for (int i = 0; i < 50; ++i)
    k -= (g * k * std::tanh(k * d) - w * w) /
         (g * std::tanh(k * d) + g * k * d / std::pow(std::cosh(k * d), 2));
  const double L = 2 * kPi / k;
  const double xs[3] = {1.0, 1.0 + 0.1 * L, 1.0 + 0.25 * L};
  const fs::path p = dir() / "gauges.csv";
  std::ofstream f(p);
  f.precision(10);
  f << "t [s],wg1 [m],wg2 [m],wg3 [m]\n";
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.01;
    f << t;
    for (double x : xs)
      f << ',' << 0.0133 * std::cos(w * t - k * x) + 0.3 * 0.0133 * std::cos(w * t + k * x + 1.0);
    f << '\n';
  }
  return p.string() + " --gauges " + std::to_string(xs[0]) + "," + std::to_string(xs[1]) + "," +
         std::to_string(xs[2]);
}

/// Damped sine: T_d = 0.334 s, zeta = 0.05.
std::string write_decay() {
  const double td = 0.334, z = 0.05, wn = 2 * kPi / (td * std::sqrt(1 - z * z));
  const fs::path p = dir() / "heave.csv";
  std::ofstream f(p);
  f.precision(10);
  f << "time,heave\ns,m\n";
  for (int i = 0; i < 900; ++i) {
    const double t = i / 300.0;
    f << t << ',' << 0.02 * std::exp(-z * wn * t) * std::cos(2 * kPi * t / td) << '\n';
  }
  return p.string();
}

nlohmann::json json_of(const std::string& args) {
  const auto r = run_cli(args + " --json");
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}
}  // namespace

TEST(CliReflection, JsonKeysAndKnownKr) {
  const std::string g = write_gauges();
  for (const char* method : {"mansard-funke", "zelt", "healy", "auto"}) {
    SCOPED_TRACE(method);
    const auto j = json_of("reflection " + g + " --depth 0.13 --period 0.9 --method " + method);
    for (const char* key :
         {"kr", "incident_height", "reflected_height", "method", "warnings", "validity"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_NEAR(j.value("kr", 0.0), 0.3, 0.01);
    EXPECT_NEAR(j.value("incident_height", 0.0), 0.0266, 0.0266 * 0.02);
  }
  // Goda-Suzuki on wg1 and wg3 (dl = L/4): the positions of those two only.
  std::string two = g.substr(0, g.find(" --gauges"));
  const std::string xs = g.substr(g.find(" --gauges") + 10);
  two += " --gauges " + xs.substr(0, xs.find(',')) + "," + xs.substr(xs.rfind(',') + 1);
  const auto goda =
      json_of("reflection " + two + " --columns wg1,wg3 --depth 0.13 --period 0.9 --method goda");
  EXPECT_NEAR(goda.value("kr", 0.0), 0.3, 0.01);
  EXPECT_EQ(goda.value("method", ""), "goda-suzuki");
}

TEST(CliReflection, UsageErrors) {
  const std::string g = write_gauges();
  EXPECT_EQ(run_cli("reflection " + g + " --depth 0").exit_code, 2);
  EXPECT_EQ(run_cli("reflection " + g + " --columns wg1,wg2 --depth 0.13").exit_code,
            2);  // 3 x for 2
  const auto r = run_cli("reflection /nonexistent.csv --gauges 1,2 --depth 0.13");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent.csv"), std::string::npos) << r.err;
}

TEST(CliDecay, JsonKeysAndSphereTheory) {
  const std::string f = write_decay();
  const auto j = json_of("decay " + f);
  for (const char* key :
       {"damped_period", "damping_ratio", "natural_period", "log_decrement", "methods", "fit"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j.value("damped_period", 0.0), 0.334, 0.334 * 0.002);
  EXPECT_NEAR(j.value("damping_ratio", 0.0), 0.05, 0.05 * 0.05);
  for (const char* m : {"peak_to_peak", "zero_crossings", "fit"})
    EXPECT_NEAR(j["methods"].value(m, 0.0), 0.334, 0.334 * 0.01) << m;
  const auto s = json_of("decay " + f + " --sphere-radius 0.030795 --mass 0.06078");
  ASSERT_TRUE(s.contains("theory"));
  EXPECT_GT(s["theory"].value("natural_period", 0.0), 0.3);
  // Critical damping with the theory's added mass: 2 (m + m_a) w_n.
  const double ma = s["theory"].value("added_mass", 0.0);
  EXPECT_NEAR(s.value("critical_damping", 0.0),
              2 * (0.06078 + ma) * 2 * kPi / s.value("natural_period", 1.0), 1e-6);
  EXPECT_NE(run_cli("decay " + f + " --sphere-radius 0.03").exit_code, 0);  // needs --mass
}

TEST(CliCompare, JsonKeysPerPair) {
  const fs::path a = dir() / "a.csv", b = dir() / "b.csv";
  {
    std::ofstream fa(a), fb(b);
    fa << "t [s],eta [m]\n";
    fb << "t [s],eta [m]\n";
    for (int i = 0; i < 1500; ++i) {
      const double t = i * 0.01;
      fa << t << ',' << 0.01 * std::cos(2 * kPi * t / 0.9) << '\n';
      fb << t << ',' << 0.008 * std::cos(2 * kPi * (t - 0.045) / 0.9) << '\n';
    }
  }
  const auto j =
      json_of("compare " + a.string() + ":eta " + b.string() + ":eta --period 0.9 --window 1,14");
  ASSERT_TRUE(j.contains("pairs"));
  ASSERT_EQ(j["pairs"].size(), 1u);
  const auto& p = j["pairs"][0];
  for (const char* key :
       {"lag", "amplitude_ratio", "phase_error_deg", "rmse", "nrmse", "correlation", "skill"})
    EXPECT_TRUE(p.contains(key)) << key;
  EXPECT_NEAR(p.value("lag", 0.0), 0.045, 0.002);
  EXPECT_NEAR(p.value("amplitude_ratio", 0.0), 0.8, 0.005);
  EXPECT_NEAR(p.value("phase_error_deg", 0.0), 18.0, 0.5);
  EXPECT_NE(run_cli("compare " + a.string() + ":eta").exit_code, 0);  // one series only
}

TEST(CliSpectrum, JsonKeysOfASine) {
  const fs::path p = dir() / "sine.csv";
  {
    std::ofstream f(p);
    f << "t [s],eta [m]\n";
    for (int i = 0; i < 4000; ++i)
      f << i * 0.02 << ',' << 0.01 * std::cos(2 * kPi * 0.8 * i * 0.02) << '\n';
  }
  const auto j = json_of("spectrum " + p.string() + " --column eta --method periodogram");
  for (const char* key : {"hm0", "tp", "tm01", "tm02"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j.value("hm0", 0.0), 4 * std::sqrt(0.5e-4), 1e-6);  // Hm0 = 4 sqrt(a^2/2)
  EXPECT_NEAR(j.value("tp", 0.0), 1.25, 1e-4);
  const auto r = run_cli("spectrum " + p.string() + " --column nope");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("eta"), std::string::npos) << r.err;  // lists what is there
}

TEST(CliAnalysis, ReadTheTrackersOwnOutput) {
  // `wavetank track`'s CSV layout: text status and method columns, a '#' comment line; the
  // heave a damped sine T_d = 0.334 s, zeta = 0.05 (as write_decay), the surge a sine.
  const double td = 0.334, z = 0.05, wn = 2 * kPi / (td * std::sqrt(1 - z * z));
  const fs::path p = dir() / "track.csv";
  {
    std::ofstream f(p);
    f.precision(10);
    f << "# tracked by wavetank track (test layout)\n"
      << "t [s],x [m],surge [m],heave [m],status,method\n";
    for (int i = 0; i < 900; ++i) {
      const double t = i / 300.0;
      f << t << ",0.9," << 0.005 * std::sin(2 * kPi * t / 0.9) << ','
        << 0.02 * std::exp(-z * wn * t) * std::cos(2 * kPi * t / td) << ','
        << (i % 7 ? "ok" : "suspect") << ",outline\n";
    }
  }
  const auto d = json_of("decay " + p.string() + " --column heave");
  EXPECT_NEAR(d.value("damped_period", 0.0), td, td * 0.002);
  const auto s = json_of("spectrum " + p.string() + " --column surge --method periodogram");
  EXPECT_NEAR(s.value("tp", 0.0), 0.9, 0.05);
  const auto c = json_of("compare " + p.string() + ":surge " + p.string() + ":surge --period 0.9");
  EXPECT_NEAR(c["pairs"][0].value("amplitude_ratio", 0.0), 1.0, 1e-9);
  // The status column is text: asking for it is an error that says so.
  const auto r = run_cli("spectrum " + p.string() + " --column status");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("column 'status' holds text"), std::string::npos) << r.err;
}

TEST(CliAnalysis, DecimalCommaSpreadsheet) {
  const fs::path p = dir() / "es.csv";
  {
    std::ofstream f(p);
    f << "tiempo [s];eta [m]\n";
    for (int i = 0; i < 4000; ++i) {
      char row[64];
      std::snprintf(row, sizeof row, "%.2f;%.6f\n", i * 0.02,
                    0.01 * std::cos(2 * kPi * 0.8 * i * 0.02));
      std::string r(row);
      for (char& ch : r)
        if (ch == '.') ch = ',';
      f << r;
    }
  }
  const auto j = json_of("spectrum " + p.string() + " --column eta --method periodogram " +
                         "--decimal-comma --time-column tiempo");
  EXPECT_NEAR(j.value("hm0", 0.0), 4 * std::sqrt(0.5e-4), 1e-5);
  const auto r = run_cli("spectrum " + p.string() + " --column eta --time-column tiempo");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--decimal-comma"), std::string::npos) << r.err;
}
