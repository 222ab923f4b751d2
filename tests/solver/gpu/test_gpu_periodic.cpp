// Periodic y on the GPU (the corrector stage of solver/cuda/integrate.cu, the wrapped rows of
// grid.cuh and range_trim.hpp): the CPU's test body on the device (a current through the period
// loses nothing and keeps the water level), and the device against the CPU on the same channel:
// after 20 steps, before any particle has crossed the seam (only the search across it
// differs from a closed channel), and at t = 0.05 s, once the first rows have crossed and
// wrapped. Positions compare by their nearest image across the period.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "../cpu/periodic_channel.hpp"
#include "backend.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;

namespace {

/// RMS over the fluid particles of the distance between the two states' positions, y taken
/// to the nearest image across the period [m].
double rms_position_diff(const ParticleState& a, const ParticleState& b, double period) {
  std::map<std::uint32_t, std::size_t> ib;
  for (std::size_t i = 0; i < b.size(); ++i) ib[b.id[i]] = i;
  double d2 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.kind[i] != ParticleKind::fluid) continue;
    const auto it = ib.find(a.id[i]);
    EXPECT_NE(it, ib.end());
    if (it == ib.end()) continue;
    const std::size_t j = it->second;
    double dy = a.y[i] - b.y[j];
    dy -= period * std::round(dy / period);
    const double dx = a.x[i] - b.x[j], dz = a.z[i] - b.z[j];
    d2 += dx * dx + dy * dy + dz * dz;
    ++n;
  }
  return std::sqrt(d2 / double(n));
}

}  // namespace

TEST(GpuPeriodic, CurrentThroughThePeriodLosesNothing) {
  WT_REQUIRE_CUDA();
  const Case c = periodic_channel(0.5);
  CudaBackend gpu(c);
  expect_current_through_the_period(gpu, c);
}

// Exact pair loop (no fast-math): one step differs from the CPU by about 1e-8 dp in the
// positions (CpuVsGpu.OneStepOfARandomBlock); over 20 steps of a smooth current that stays
// far below 1e-5 dp, and over the ~500 steps to t = 0.05 s below 1e-3 dp (the flume's gauge
// series stays within 1.5e-6 m over 3 s, CpuVsGpu.FlumeGaugeSeries). A row that wrapped on
// one backend and not on the other would differ by the period (0.3 m = 15 dp).
TEST(GpuPeriodic, ChannelAsTheCpuAcrossTheSeam) {
  WT_REQUIRE_CUDA();
  const Case c = periodic_channel(0.5);
  CudaOptions o;
  o.fast_math = false;
  CpuBackend cpu(c);
  CudaBackend gpu(c, o);
  for (int k = 0; k < 20; ++k) {
    const double dc = cpu.step(), dg = gpu.step();
    ASSERT_NEAR(dg, dc, 1e-6 * dc) << "step " << k;
  }
  const double d20 = rms_position_diff(cpu.state(), gpu.state(), 0.3);
  std::printf("[gpu-periodic] 20 steps: RMS position diff %.3g dp\n", d20 / c.dp);
  EXPECT_LT(d20, 1e-5 * c.dp);
  // The same number of steps (dt is variable: a time-based loop can end one step apart when
  // the two sums of dt differ in their last bits).
  int steps = 0;
  for (; cpu.time() < 0.05; ++steps) cpu.step();
  for (int k = 0; k < steps; ++k) gpu.step();
  EXPECT_NEAR(gpu.time(), cpu.time(), 1e-6 * cpu.time());
  const ParticleState sc = cpu.state(), sg = gpu.state();
  // Some rows have crossed: fluid particles within the first 2.5 cm of the period that started
  // at its end (the lattice's last row is at y = 0.29 m; 0.5 m/s for 0.05 s is 0.025 m).
  std::size_t wrapped = 0;
  for (std::size_t i = 0; i < sg.size(); ++i)
    if (sg.kind[i] == ParticleKind::fluid && sg.y[i] < 0.015) ++wrapped;
  EXPECT_GT(wrapped, 0u);
  const double d = rms_position_diff(sc, sg, 0.3);
  std::printf(
      "[gpu-periodic] t = %.4f s: RMS position diff %.3g dp, %zu fluid particles below "
      "y = 0.015 m\n",
      gpu.time(), d / c.dp, wrapped);
  EXPECT_LT(d, 1e-3 * c.dp);
  EXPECT_EQ(gpu.diagnostics().excluded(), 0u);
}
