// MinFluidStop on both backends (label gpu: the CPU instance runs everywhere, the CUDA one
// skips without a device): the run ends, as DualSPHysics's does, once fewer than MinFluidStop
// of the initial fluid particles are left; the outputs are written up to that time and the
// status says why.
#include <cmath>
#include <filesystem>
#include <string>

#include "../split_run.hpp"
#include "backend.hpp"
#include "wavetank/solver/case_builder.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;
namespace fs = std::filesystem;

namespace {

class MinFluidStop : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "cuda") WT_REQUIRE_CUDA();
  }
};

constexpr double kLift = 3.0;  ///< upward speed of the water at t = 0 [m/s]

/// Water 0.2 m deep in a 0.3 m high tank, thrown upwards at 3 m/s: it leaves the domain (the
/// particles' box at t = 0) through the top, row by row (the lowest row, 0.28 m below the
/// top, could rise 0.46 m).
Case tank_throwing_half_out(double min_fluid_stop) {
  TankSpec t;
  t.dp = 0.02;
  t.tank = {0.4, 0.0, 0.3};
  t.fluid = {0.4, 0.0, 0.2};
  Case c = make_tank_case(t);
  c.parameters.min_fluid_stop = min_fluid_stop;
  c.parameters.time_max = 0.4;
  c.parameters.time_out = 0.01;
  auto& p = c.particles;
  p.velocity.resize(p.size(), Vec3{0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::fluid) p.velocity[i][2] = kLift;
  return c;
}

RunResult run(const std::string& device, const Case& c, const fs::path& out) {
  fs::remove_all(out);
  const std::unique_ptr<TestBackend> tb = make_backend(device, c);
  RunOptions o;
  o.snapshots = false;
  o.out = out;
  return run_case(c, o, tb->backend());
}

}  // namespace

// MinFluidStop 0.75: the run ends once more than a quarter of the water has left: not before
// the first thrown particle can have crossed the domain's top (ballistic, below), and well
// before TimeMax; the same case without MinFluidStop runs to TimeMax and loses more.
TEST_P(MinFluidStop, EndsTheRunOnceTooFewFluidParticlesAreLeft) {
  const fs::path base = fs::path(::testing::TempDir()) / ("wavetank_min_fluid_" + GetParam());
  const Case c = tank_throwing_half_out(0.75);
  const RunResult r = run(GetParam(), c, base / "stop");
  const std::uint64_t initial = r.diagnostics.initial_fluid;
  const std::uint64_t minimum = std::uint64_t(0.75 * double(initial));
  EXPECT_LT(initial - r.diagnostics.excluded(), minimum);
  // The top thrown row starts at z = 0.19 m; the domain's top is the highest wall particle,
  // z = 0.29 m: crossing it takes t with 0.1 = 3 t - g t^2 / 2, about 0.035 s.
  const double g = 9.81, rise = 0.29 - 0.19;
  const double t_first = (kLift - std::sqrt(kLift * kLift - 2.0 * g * rise)) / g;
  EXPECT_GT(r.t_end, t_first);
  EXPECT_LT(r.t_end, 0.4 - 0.05);
  bool said = false;
  for (const std::string& w : r.warnings)
    said = said || w.find("MinFluidStop 0.75") != std::string::npos;
  EXPECT_TRUE(said);
  const std::string status = test::slurp(base / "stop" / "run_status.json");
  EXPECT_NE(status.find("\"completed\""), std::string::npos) << status;
  EXPECT_NE(status.find("MinFluidStop"), std::string::npos) << status;
  // The gauges' last row is at the stop's time (the outputs flushed there).
  const std::string gauges = test::slurp(base / "stop" / "gauges.csv");
  const std::size_t last = gauges.rfind('\n', gauges.size() - 2);
  EXPECT_NEAR(std::stod(gauges.substr(last + 1)), r.t_end, 1e-6);

  const RunResult all = run(GetParam(), tank_throwing_half_out(0.0), base / "all");
  EXPECT_GE(all.t_end, 0.4);
  EXPECT_GT(all.diagnostics.excluded(), initial - minimum);
}

INSTANTIATE_TEST_SUITE_P(Backends, MinFluidStop, ::testing::Values("cpu", "cuda"),
                         [](const auto& p) { return p.param; });
