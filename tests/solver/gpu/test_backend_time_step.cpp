// The variable time step's speed term on both backends (label gpu: the CPU instance runs
// everywhere, the CUDA one skips without a device): DtAllParticles 1 takes the largest speed
// over every particle, walls included; 0 (DualSPHysics's default) over the fluid and
// floating particles only (JSphCpu::PreInteraction_Forces).
#include <cmath>
#include <string>

#include "backend.hpp"
#include "wavetank/solver/case_builder.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;

namespace {

class DtAllParticles : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "cuda") WT_REQUIRE_CUDA();
  }
};

/// Still water (hydrostatic densities, at rest) in a tank whose side-wall particle above the
/// water, beyond the support of every fluid particle, is given a speed of 3 c0 / 10: no pair
/// sees it, so only the speed term of the time step can.
Case tank_with_a_fast_wall(bool all) {
  TankSpec t;
  t.dp = 0.01;
  t.tank = {0.3, 0.0, 0.3};
  t.fluid = {0.3, 0.0, 0.1};
  Case c = make_tank_case(t);
  c.parameters.dt_all_particles = all;
  auto& p = c.particles;
  p.velocity.resize(p.size(), Vec3{0.0, 0.0, 0.0});
  std::size_t top = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != ParticleKind::fluid && p.position[i][2] > p.position[top][2]) top = i;
  EXPECT_GT(p.position[top][2], 0.1 + 2.0 * c.constants.h);
  p.velocity[top] = {0.3 * c.constants.c0, 0.0, 0.0};
  return c;
}

}  // namespace

// dt = CFL h / (max(c0, 10 max|v|) + h max(visc)) while the acceleration term is far larger
// (DualSPHysics User Guide eq. 3.20). After one step the water moves at g dt ~ 3e-3 m/s, so
// the viscous term is h visc ~ 3e-3 m/s against c0 ~ 20 m/s: the expected dt within 1e-3.
TEST_P(DtAllParticles, CountsTheWallsSpeedsOnlyWhenAsked) {
  for (bool all : {false, true}) {
    SCOPED_TRACE(all ? "DtAllParticles 1" : "DtAllParticles 0");
    const Case c = tank_with_a_fast_wall(all);
    const std::unique_ptr<TestBackend> tb = make_backend(GetParam(), c);
    tb->step();
    const double h = c.constants.h, c0 = c.constants.c0, cfl = c.constants.cflnumber;
    const double expected = all ? cfl * h / (10.0 * 0.3 * c0) : cfl * h / c0;
    EXPECT_NEAR(tb->backend().next_dt(), expected, 1e-3 * expected);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, DtAllParticles, ::testing::Values("cpu", "cuda"),
                         [](const auto& p) { return p.param; });
