// Active wave absorption (awas.hpp) through the run driver, on both backends: the bundled
// closed flume data/awas/closed_flume_awas_dp0.02.xml, whose piston makes three periods of a
// regular wave and stops while the far wall sends them back.
// Expectation (independent of the code): a closed basin keeps its wave energy but for
// viscous losses, so without absorption the flume keeps sloshing at about the height it was
// given; a paddle that absorbs what comes back must empty it within two round trips. The
// test asks the RMS elevation at each gauge over the last 1.5 s to be a third or less of its
// RMS while the piston made waves, and the paddle's correction to stay bounded (no drift
// away, no runaway).
// Also: a resumed run continues the controller exactly (CPU, bitwise), and a <swl> that does
// not match the still water is refused at the start, naming <awas_zsurf>.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../split_run.hpp"
#include "backend.hpp"
#include "wavetank/solver/case/read_case.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;

namespace {

const std::filesystem::path kCase =
    std::filesystem::path(WAVETANK_SOURCE_DIR) / "data/awas/closed_flume_awas_dp0.02.xml";

/// The numeric rows of a CSV with one header line.
std::vector<std::vector<double>> rows(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  std::vector<std::vector<double>> r;
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    r.push_back(v);
  }
  return r;
}

/// RMS about the mean of column `col` over t in [t0, t1).
double rms(const std::vector<std::vector<double>>& r, std::size_t col, double t0, double t1) {
  double s = 0, s2 = 0;
  int n = 0;
  for (const auto& v : r)
    if (v[0] >= t0 && v[0] < t1) {
      s += v[col];
      s2 += v[col] * v[col];
      ++n;
    }
  if (n == 0) return std::nan("");
  const double m = s / n;
  return std::sqrt(std::max(0.0, s2 / n - m * m));
}

class AwasTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "cuda") WT_REQUIRE_CUDA();
  }
};

}  // namespace

TEST_P(AwasTest, AbsorbingPistonEmptiesAClosedFlume) {
  const Case c = read_case(kCase);
  ASSERT_EQ(c.motions.size(), 1u);
  ASSERT_TRUE(c.motions[0].awas.has_value());
  RunOptions o;
  o.out = std::filesystem::path(::testing::TempDir()) / ("awas_flume_" + GetParam());
  std::filesystem::remove_all(o.out);
  o.snapshots = false;
  auto b = make_backend(GetParam(), c);
  const RunResult res = run_case(c, o, b->backend());
  EXPECT_EQ(res.diagnostics.excluded(), 0u);
  const auto g = rows(o.out / "gauges.csv");  // t, eta(0.75), peak, eta(0.30), peak
  // The energy in the flume while the piston works (the wave and its reflection from the
  // wall, which the piston absorbs rather than sends back), at each gauge.
  const double during_mid = rms(g, 1, 1.2, 3.6), during_near = rms(g, 3, 1.2, 3.6);
  EXPECT_GT(during_mid, 0.02 / (4.0 * std::sqrt(2.0))) << "no wave was made";
  const double late_mid = rms(g, 1, 7.5, 9.0), late_near = rms(g, 3, 7.5, 9.0);
  EXPECT_LT(late_mid, during_mid / 3.0) << "middle gauge";
  EXPECT_LT(late_near, during_near / 3.0) << "gauge near the paddle";
  // The controller's record: t, x_gauge, eta, eta_target, correction, ...
  const auto a = rows(o.out / "awas.csv");
  ASSERT_GT(a.size(), 700u);  // every 12 ms for 9 s
  double worst = 0.0;
  for (const auto& v : a) worst = std::max(worst, std::abs(v[4]));
  EXPECT_LT(worst, 0.05) << "the paddle's correction wandered [m]";
  EXPECT_GT(worst, 0.002) << "the paddle never corrected";
  // run_status.json names the device the run used.
  const std::string status = wavetank::solver::test::slurp(o.out / "run_status.json");
  EXPECT_NE(status.find(GetParam() == "cuda" ? "(CUDA device 0)\"" : "\"CPU (2 threads)\""),
            std::string::npos)
      << status;
}

INSTANTIATE_TEST_SUITE_P(Backends, AwasTest, ::testing::Values("cpu", "cuda"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// The controller's state (the correction in force, the gauge's zero, the next control time)
// is in the checkpoint: a run stopped and resumed writes the same gauges and AWAS series as
// one that was not (CPU: bitwise).
TEST(AwasResume, ContinuesTheCorrectionExactly) {
  Case c = read_case(kCase);
  c.motions[0].ramp = 0.0;  // start the absorption early, for a short test
  c.motions[0].awas->start = 0.2;
  const auto base = std::filesystem::path(::testing::TempDir()) / "awas_resume";
  wavetank::solver::test::run_split_and_whole(c, base, 0.5, 0.8);
  using wavetank::solver::test::slurp;
  EXPECT_EQ(slurp(base / "split/awas.csv"), slurp(base / "whole/awas.csv"));
  EXPECT_EQ(slurp(base / "split/gauges.csv"), slurp(base / "whole/gauges.csv"));
  EXPECT_GT(rows(base / "whole/awas.csv").size(), 60u);
}

TEST(AwasInput, SwlAwayFromTheStillWaterIsRefusedAtTheStart) {
  Case c = read_case(kCase);
  c.motions[0].awas->swl = 0.08;
  RunOptions o;
  o.out = std::filesystem::path(::testing::TempDir()) / "awas_bad_swl";
  std::filesystem::remove_all(o.out);
  o.snapshots = false;
  o.t_max = 0.1;
  try {
    run_case(c, o);
    ADD_FAILURE() << "the run started";
  } catch (const std::invalid_argument& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("<awas_zsurf>"), std::string::npos) << w;
    EXPECT_NE(w.find("closed_flume_awas_dp0.02.xml:"), std::string::npos) << w;
    EXPECT_NE(w.find("swl 0.08"), std::string::npos) << w;
  }
}
