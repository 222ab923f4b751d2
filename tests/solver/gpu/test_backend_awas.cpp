// Active wave absorption (awas.hpp) through the run driver, on both backends: the bundled
// closed flume data/awas/closed_flume_awas_dp0.02.xml, whose piston makes three periods of a
// regular wave (T = 1.2 s) and stops while the far wall sends them back.
// Expectation (independent of the code): over 4.4-6.8 s the wave the wall sent back passes the
// two gauges towards the paddle, and what travels away from the paddle is only the paddle's
// re-reflection of it. Separated by Goda & Suzuki (analysis/reflection.hpp, tested on its
// own), the paddle's reflection coefficient K_R = a(away) / a(towards) is that of a wall
// (about 1) without absorption; with AWAS it must be at least 3 times smaller, with the water
// level in front of the paddle not drifting (within 2 mm of its still-water zero) and the
// paddle's correction bounded.
// Also: a resumed run continues the controller exactly (CPU, bitwise), and a <swl> that does
// not match the still water is refused at the start, naming <awas_zsurf>.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../csv_rows.hpp"
#include "../split_run.hpp"
#include "backend.hpp"
#include "wavetank/analysis/reflection.hpp"
#include "wavetank/solver/case/read_case.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;

namespace {

const std::filesystem::path kCase =
    std::filesystem::path(WAVETANK_SOURCE_DIR) / "data/awas/closed_flume_awas_dp0.02.xml";

using wavetank::solver::test::csv_rows;

class AwasTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "cuda") WT_REQUIRE_CUDA();
  }
};

/// The paddle's reflection coefficient over [t0, t1] from the two gauges of gauges.csv (t,
/// eta(0.75), peak, eta(0.30), peak): the wave away from the paddle over the wave towards it.
double paddle_kr(const std::vector<std::vector<double>>& g, double t0, double t1) {
  namespace an = wavetank::analysis;
  std::vector<an::Gauge> gauges(2);
  gauges[0].x = 0.30;
  gauges[1].x = 0.75;
  for (const auto& v : g)
    if (v[0] >= t0 && v[0] <= t1) {
      gauges[0].eta.t.push_back(v[0]);
      gauges[0].eta.x.push_back(v[3]);
      gauges[1].eta.t.push_back(v[0]);
      gauges[1].eta.x.push_back(v[1]);
    }
  an::ReflectionOptions o;
  o.depth = 0.2;
  o.period = 1.2;
  const an::ReflectionResult r = an::goda_suzuki(gauges, o);
  // The analysis's incident wave travels +x (away from the paddle).
  return r.incident_height / r.reflected_height;
}

/// Runs the flume (AWAS on or off) to 7 s on the test's backend; returns its output folder.
std::filesystem::path run_flume(const std::string& backend, bool awas) {
  Case c = read_case(kCase);
  if (!awas) c.motions[0].awas.reset();
  RunOptions o;
  o.out = std::filesystem::path(::testing::TempDir()) /
          ("awas_flume_" + backend + (awas ? "_on" : "_off"));
  std::filesystem::remove_all(o.out);
  o.snapshots = false;
  o.t_max = 7.0;
  auto b = make_backend(backend, c);
  const RunResult res = run_case(c, o, b->backend());
  EXPECT_EQ(res.diagnostics.excluded(), 0u);
  return o.out;
}

}  // namespace

TEST_P(AwasTest, PistonAbsorbsWhatTheFarWallSendsBack) {
  const auto on = run_flume(GetParam(), true), off = run_flume(GetParam(), false);
  const auto g_on = csv_rows(on / "gauges.csv"), g_off = csv_rows(off / "gauges.csv");
  const double kr_on = paddle_kr(g_on, 4.4, 6.8), kr_off = paddle_kr(g_off, 4.4, 6.8);
  EXPECT_GT(kr_off, 0.7) << "without absorption the paddle is a wall";
  EXPECT_LT(kr_on, kr_off / 3.0) << "AWAS on: K_R " << kr_on << ", off: " << kr_off;
  // The water level in front of the paddle: its mean over the window against its zero at t = 0.
  double mean = 0.0;
  int n = 0;
  for (const auto& v : g_on)
    if (v[0] >= 4.4 && v[0] <= 6.8) {
      mean += v[3];
      ++n;
    }
  mean /= n;
  EXPECT_NEAR(mean, g_on.front()[3], 0.002) << "the water level in front of the paddle drifted";
  // The controller's record: t, x_gauge, eta, eta_target, correction, ...
  const auto a = csv_rows(on / "awas.csv");
  ASSERT_GT(a.size(), 550u);  // every 12 ms for 7 s
  double worst = 0.0;
  for (const auto& v : a) worst = std::max(worst, std::abs(v[4]));
  EXPECT_LT(worst, 0.05) << "the paddle's correction wandered [m]";
  EXPECT_GT(worst, 0.002) << "the paddle never corrected";
  // run_status.json names the device the run used.
  const std::string status = wavetank::solver::test::slurp(on / "run_status.json");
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
  EXPECT_GT(csv_rows(base / "whole/awas.csv").size(), 60u);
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
