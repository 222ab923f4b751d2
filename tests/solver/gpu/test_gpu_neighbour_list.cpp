// The CUDA backend's neighbour list (CudaOptions::neighbour_list, cuda/neighbours.cu) against
// the cell sweep it replaces, on the device (label gpu). The list holds every candidate within
// 2h + skin in the sweep's order and the passes still test r < 2h, so a pass over it sums the
// same pairs in the same order as the sweep: rates and runs agree to float rounding, while a
// neighbour dropped or counted twice would move the rates by 1e-3 of their size or more
// (one of ~60 neighbours in 3D). The CPU-vs-GPU comparisons of test_cpu_vs_gpu.cpp run the
// list too (lanes 1, where it is on by default). Checked here:
//  - the first pass's rates (2D and 3D, DBC and mDBC, exact and fast-math) within 1e-6 of
//    their largest, list against sweep;
//  - 40 steps of a random 3D block (particles crossing cells every step) within 1e-9 m;
//  - a periodic channel (entries across the seam carry their image) over 120 steps, the
//    first rows crossing the period's end;
//  - a list too small for any particle (capacity 32): the particles sweep the cells, the run
//    is the same, and the list grows after the first batch to hold them;
//  - a skin too thin for one step's motion: the corrector's passes sweep the cells (counted),
//    and the run is the same; with the default skin none does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "../cpu/periodic_channel.hpp"
#include "backend.hpp"
#include "wavetank/solver/case_builder.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;

namespace {

/// Water in a tank with random offsets (0.1 dp), velocities (0.5 m/s, enough to cross cells
/// within a few steps) and densities, every value representable in float.
Case moving_block(bool two_d, BoundaryMethod bnd, unsigned seed) {
  TankSpec t;
  t.two_d = two_d;
  t.dp = two_d ? 0.01 : 0.02;
  t.tank = two_d ? Vec3{0.4, 0.0, 0.3} : Vec3{0.3, 0.2, 0.3};
  t.fluid = two_d ? Vec3{0.4, 0.0, 0.2} : Vec3{0.3, 0.2, 0.2};
  t.boundary = bnd;
  Case c = make_tank_case(t);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jit(-0.1 * t.dp, 0.1 * t.dp), vel(-0.5, 0.5),
      drho(-3.0, 3.0);
  auto& p = c.particles;
  p.velocity.resize(p.size(), Vec3{0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    for (int a = 0; a < 3; ++a) {
      if (two_d && a == 1) continue;
      p.position[i][std::size_t(a)] += jit(rng);
      p.velocity[i][std::size_t(a)] = double(float(vel(rng)));
    }
    p.density[i] = double(float(p.density[i] + drho(rng)));
  }
  for (std::size_t i = 0; i < p.size(); ++i) p.density[i] = double(float(p.density[i]));
  return c;
}

CudaOptions with_list(int list, bool fast) {
  CudaOptions o;
  o.lanes = 1;
  o.neighbour_list = list;
  o.fast_math = fast;
  return o;
}

/// Largest difference of positions [m], velocities [m/s] and densities [kg/m^3] between two
/// states in the same order (the same particles sorted the same way; a particle wrapped across
/// a periodic y on one run only differs by the period).
struct StateDiff {
  double x = 0.0, v = 0.0, rho = 0.0;
};
StateDiff state_diff(const ParticleState& a, const ParticleState& b) {
  StateDiff d;
  EXPECT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    EXPECT_EQ(a.id[i], b.id[i]);
    d.x = std::max({d.x, std::abs(a.x[i] - b.x[i]), std::abs(a.y[i] - b.y[i]),
                    std::abs(a.z[i] - b.z[i])});
    d.v = std::max({d.v, std::abs(a.vx[i] - b.vx[i]), std::abs(a.vy[i] - b.vy[i]),
                    std::abs(a.vz[i] - b.vz[i])});
    d.rho = std::max(d.rho, std::abs(a.rho[i] - b.rho[i]));
  }
  return d;
}

void expect_same_runs(CudaSimulation& a, CudaSimulation& b, int steps, const char* what) {
  a.advance(std::uint64_t(steps));
  b.advance(std::uint64_t(steps));
  EXPECT_NEAR(a.time(), b.time(), 1e-12);
  const StateDiff d = state_diff(a.state(), b.state());
  std::printf("[neighbour-list] %s, %d steps: max |diff| x %.3g m, v %.3g m/s, rho %.3g kg/m3\n",
              what, steps, d.x, d.v, d.rho);
  EXPECT_LT(d.x, 1e-9);
  EXPECT_LT(d.v, 1e-6);
  EXPECT_LT(d.rho, 1e-4);
}

}  // namespace

TEST(GpuNeighbourList, FirstPassHasTheSweepsRates) {
  WT_REQUIRE_CUDA();
  unsigned seed = 40;
  for (bool two_d : {true, false})
    for (BoundaryMethod bnd : {BoundaryMethod::dbc, BoundaryMethod::mdbc})
      for (bool fast : {false, true}) {
        const Case c = moving_block(two_d, bnd, ++seed);
        CudaSimulation on(c, with_list(1, fast)), off(c, with_list(-1, fast));
        ASSERT_TRUE(on.neighbour_list_stats().on);
        ASSERT_FALSE(off.neighbour_list_stats().on);
        on.interact();
        off.interact();
        const ParticleState sa = on.state(), sb = off.state();
        ASSERT_EQ(sa.size(), sb.size());
        double dmax = 0.0, amax = 0.0;
        for (std::size_t i = 0; i < sa.size(); ++i) {
          ASSERT_EQ(sa.id[i], sb.id[i]);
          dmax = std::max({dmax, std::abs(sa.ax[i] - sb.ax[i]), std::abs(sa.ay[i] - sb.ay[i]),
                           std::abs(sa.az[i] - sb.az[i])});
          amax = std::max({amax, std::abs(sb.ax[i]), std::abs(sb.ay[i]), std::abs(sb.az[i])});
        }
        double rmax = 0.0, rnorm = 0.0;
        for (std::size_t i = 0; i < sa.size(); ++i) {
          rmax = std::max(rmax, std::abs(sa.ar[i] - sb.ar[i]));
          rnorm = std::max(rnorm, std::abs(sb.ar[i]));
        }
        const CudaListStats st = on.neighbour_list_stats();
        std::printf(
            "[neighbour-list] %s %s %s: max |diff| a %.3g of %.3g, drho/dt %.3g of %.3g; "
            "capacity %u, most neighbours %u\n",
            two_d ? "2D" : "3D", bnd == BoundaryMethod::mdbc ? "mDBC" : "DBC",
            fast ? "fast-math" : "exact", dmax, amax, rmax, rnorm, st.capacity, st.max_count);
        EXPECT_GT(amax, 0.0);
        EXPECT_LT(dmax, 1e-6 * amax);
        EXPECT_LT(rmax, 1e-6 * rnorm);
        // A lattice of dp holds about pi (2.6 h / dp)^2 or 4/3 pi (...)^3 within 2h + skin; the
        // jittered water packs a few more.
        const double r = (2.0 + 0.05) * c.constants.h / c.dp;
        const double lattice = two_d ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
        EXPECT_GT(double(st.max_count), 0.9 * lattice);
        EXPECT_LT(double(st.max_count), 1.5 * lattice);
      }
}

TEST(GpuNeighbourList, RunsAsTheSweepWhileParticlesCrossCells) {
  WT_REQUIRE_CUDA();
  const Case c = moving_block(false, BoundaryMethod::mdbc, 51);
  CudaSimulation on(c, with_list(1, true)), off(c, with_list(-1, true));
  expect_same_runs(on, off, 40, "3D mDBC block at 0.5 m/s");
  EXPECT_EQ(on.neighbour_list_stats().sweeps, 0ull);  // the default skin held every step
}

TEST(GpuNeighbourList, PeriodicImagesAcrossTheSeam) {
  WT_REQUIRE_CUDA();
  const Case c = periodic_channel(0.5);
  CudaSimulation on(c, with_list(1, false)), off(c, with_list(-1, false));
  // 120 steps: past t = 0.05 s, where the first rows have crossed the period's end.
  expect_same_runs(on, off, 120, "periodic channel at 0.5 m/s");
}

TEST(GpuNeighbourList, ParticlesBeyondItsCapacitySweepAndTheListGrows) {
  WT_REQUIRE_CUDA();
  const Case c = moving_block(false, BoundaryMethod::dbc, 52);
  CudaOptions small = with_list(1, true);
  small.list_capacity = 32;  // a fifth of a 3D particle's neighbours
  CudaSimulation on(c, small), off(c, with_list(-1, true));
  EXPECT_EQ(on.neighbour_list_stats().capacity, 32u);
  expect_same_runs(on, off, 20, "3D DBC block, list of 32 at first");
  const CudaListStats st = on.neighbour_list_stats();
  std::printf("[neighbour-list] grown %llu times: capacity %u, most neighbours %u\n", st.grown,
              st.capacity, st.max_count);
  EXPECT_GE(st.grown, 1ull);
  EXPECT_TRUE(st.on);
  EXPECT_GE(st.capacity, st.max_count);
}

TEST(GpuNeighbourList, CorrectorSweepsWhereTheSkinIsExceeded) {
  WT_REQUIRE_CUDA();
  const Case c = moving_block(true, BoundaryMethod::mdbc, 53);
  CudaOptions thin = with_list(1, false);
  thin.list_skin = 1e-6;  // 1e-6 h: any motion over half a step exceeds half of it
  CudaSimulation on(c, thin), off(c, with_list(-1, false));
  expect_same_runs(on, off, 20, "2D mDBC block, skin 1e-6 h");
  const CudaListStats st = on.neighbour_list_stats();
  std::printf("[neighbour-list] skin 1e-6 h: %llu of 20 corrector passes swept\n", st.sweeps);
  EXPECT_EQ(st.sweeps, 20ull);
}

TEST(GpuNeighbourList, RefusesWhatItCannotServe) {
  WT_REQUIRE_CUDA();
  const Case c = moving_block(true, BoundaryMethod::dbc, 54);
  CudaOptions o = with_list(1, true);
  o.lanes = 4;
  EXPECT_THROW(CudaSimulation(c, o), std::invalid_argument);
  o = with_list(2, true);
  EXPECT_THROW(CudaSimulation(c, o), std::invalid_argument);
  o = with_list(1, true);
  o.list_skin = 0.5;
  EXPECT_THROW(CudaSimulation(c, o), std::invalid_argument);
  // Automatic: off where the pass runs several threads per particle.
  CudaOptions lanes8;
  lanes8.lanes = 8;
  EXPECT_FALSE(CudaSimulation(c, lanes8).neighbour_list_stats().on);
  CudaOptions lanes1;
  lanes1.lanes = 1;
  EXPECT_TRUE(CudaSimulation(c, lanes1).neighbour_list_stats().on);
}
