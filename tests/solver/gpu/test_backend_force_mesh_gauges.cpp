// The force and mesh gauges (DualSPHysics's <force> and <mesh>, gauges.hpp, gauge_mesh.hpp)
// on both backends (label gpu: the CPU instance runs everywhere, the CUDA one skips without a
// device), on the initial state of a 2D tank of still water (hydrostatic densities in the
// water and in the walls, no step):
//  - force: the floor carries the water's weight, rho g H L per metre of width, and a side
//    wall the hydrostatic thrust rho g H^2 / 2, within the kernel's reach at the corners
//    (below); the force on all the walls is the water's reaction (Newton's third law against
//    the solver's own pass), 2D and 3D; a fixed block in the water has Archimedes' force;
//  - mesh: a uniform current is interpolated exactly where the kernel correction applies
//    (2D and 3D), the density is the hydrostatic one, and the free surface of each column is
//    the still-water level within dp (the swl gauge's rule and tolerance, test_gauges.cpp);
//  - a run writes the gauges' files with DualSPHysics's names and columns, and a resumed run
//    the same files as the run at once.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../split_run.hpp"
#include "backend.hpp"
#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/gauge_mesh.hpp"
#include "wavetank/solver/physics/eos.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;
namespace fs = std::filesystem;

namespace {

class ForceMeshGauges : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "cuda") WT_REQUIRE_CUDA();
  }
};

constexpr double kL = 0.6, kH = 0.3;     ///< the water's length and depth [m]
constexpr std::uint32_t kRightWall = 1;  ///< mkbound given to the wall at x > L

/// Still water kL long and kH deep in a tank 0.45 m high (dp 0.01 m, 3 boundary layers): the
/// floor and left wall mkbound 0, the right wall (the boundary particles at x > L, its corner
/// under the floor's level included) mkbound 1.
Case still_tank() {
  TankSpec t;
  t.dp = 0.01;
  t.tank = {kL, 0.0, 0.45};
  t.fluid = {kL, 0.0, kH};
  Case c = make_tank_case(t);
  auto& p = c.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != ParticleKind::fluid && p.position[i][0] > kL)
      p.mk[i] = c.mk_bound_first + kRightWall;
  return c;
}

}  // namespace

// The pressure force of the water on its walls (JGaugeForce) against hydrostatics. Across
// the plane between a wall's particles and the water's, the gauge's double sum is the
// kernel-smoothed wall pressure (the boundary's densities continue the hydrostatic profile),
// so the floor takes p(0) L = rho g H L and the wall int_0^H p dz = rho g H^2 / 2. The sum
// departs from that where a corner or the free surface cuts the kernel's support: the water
// within 2h of each of the floor's two ends (2 x 2h / L = 11 % of the floor here) sees the
// side wall's particles, not water, over part of its support (a quarter of it on average:
// 2.5 % of the weight), the wall's foot likewise (2h / H of the wall, where p is largest, a
// quarter of it: 2 % of the thrust); and at t = 0 the water is not yet in the discrete
// equilibrium (the particles at its free surface accelerate), which shifts the total by
// what the test above measures.
TEST_P(ForceMeshGauges, ForceOnFloorAndWallIsHydrostatic) {
  const Case c = still_tank();
  const std::unique_ptr<TestBackend> tb = make_backend(GetParam(), c);
  const std::vector<Vec3> f = tb->backend().boundary_forces({0, kRightWall});
  ASSERT_EQ(f.size(), 2u);
  const double rho = c.constants.rho0, g = 9.81;
  // mkbound 0: the floor (weight, downwards) and the left wall (thrust towards -x).
  const double weight = rho * g * kH * kL, thrust = rho * g * kH * kH / 2.0;
  EXPECT_NEAR(f[0][2], -weight, 0.025 * weight) << "floor";
  EXPECT_NEAR(f[0][0], -thrust, 0.02 * thrust) << "left wall";
  EXPECT_NEAR(f[1][0], thrust, 0.02 * thrust) << "right wall";
  // The two walls mirror each other.
  EXPECT_NEAR(f[0][0], -f[1][0], 1e-6 * thrust);
  EXPECT_NEAR(f[0][1], 0.0, 1e-9);
  // The right wall carries no weight but through its corner block, under the water's end
  // within 2h: a share of the corner's strip, 2h / L of the weight at most.
  EXPECT_LT(std::abs(f[1][2]), 2.0 * c.constants.h / kL * weight);
  // The same mkbound twice: the same force.
  const std::vector<Vec3> twice = tb->backend().boundary_forces({kRightWall, kRightWall});
  EXPECT_NEAR(twice[0][0], twice[1][0], 1e-9 * thrust);
  EXPECT_NEAR(twice[0][0], f[1][0], 1e-9 * thrust);
}

// Archimedes: a fixed block of boundary particles held in still water (the water's lattice
// nodes of a 0.1 m x 0.1 m square, 0.1 to 0.2 m above the floor, turned into a fixed
// boundary with their hydrostatic densities) is pushed up by rho g V per metre of width and
// not sideways. The pressure is linear in z, so the sums over a face are the same at every
// dp for this h/dp: the result does not converge to rho g V but keeps the lattice sums' own
// error at h/dp = 1.2 sqrt(2) (the lattice's first moment of grad W is 0.994 of the
// integral's, its sum of W V 1.003), about 1 %: within 2 % at dp 0.01 m, and the same at
// dp 0.005 m within 0.1 %.
TEST_P(ForceMeshGauges, FixedBlockInStillWaterHasArchimedesForce) {
  constexpr std::uint32_t kBlock = 2;
  double up[2] = {0.0, 0.0};
  int k = 0;
  for (const double dp : {0.01, 0.005}) {
    TankSpec t;
    t.dp = dp;
    t.tank = {kL, 0.0, 0.45};
    t.fluid = {kL, 0.0, kH};
    Case c = make_tank_case(t);
    auto& p = c.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.position[i];
      if (p.kind[i] == ParticleKind::fluid && x[0] > 0.25 && x[0] < 0.35 && x[2] > 0.1 &&
          x[2] < 0.2) {
        p.kind[i] = ParticleKind::fixed;
        p.mk[i] = c.mk_bound_first + kBlock;
      }
    }
    const std::unique_ptr<TestBackend> tb = make_backend(GetParam(), c);
    const Vec3 f = tb->backend().boundary_forces({kBlock})[0];
    const double buoyancy = c.constants.rho0 * 9.81 * 0.1 * 0.1;
    EXPECT_NEAR(f[2], buoyancy, 0.02 * buoyancy) << dp;
    EXPECT_NEAR(f[0], 0.0, 1e-6 * buoyancy) << dp;
    up[k++] = f[2];
  }
  EXPECT_NEAR(up[1], up[0], 1e-3 * up[0]);
}

// Newton's third law: the momentum equation gives each water particle the pair term
// -m_b (p_i + p_b) / (rho_i rho_b) grad_i W from each wall neighbour b, the gauge the same term
// with the opposite sign to the wall; the water's own pairs cancel in its sum, so the force
// of the water on all the walls is -sum_i m (a_i - g) over the water (a_i from the solver's
// first pass), to the rounding of the float sums, in 2D and 3D. (The gauge leaves the
// viscosity out, as DualSPHysics's does: at rest it is zero, hence still water.)
TEST_P(ForceMeshGauges, ForceOnTheWallsIsTheWatersReaction) {
  for (const bool two_d : {true, false}) {
    SCOPED_TRACE(two_d ? "2D" : "3D");
    TankSpec t;
    t.two_d = two_d;
    t.dp = two_d ? 0.01 : 0.02;
    t.tank = {0.3, 0.2, 0.3};
    t.fluid = {0.3, 0.2, 0.15};
    const Case c = make_tank_case(t);
    const std::unique_ptr<TestBackend> tb = make_backend(GetParam(), c);
    tb->interact();
    const ParticleState s = tb->state();
    const double m = c.constants.massfluid;
    double react[3] = {0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != ParticleKind::fluid) continue;
      react[0] -= m * (s.ax[i] - c.constants.gravity[0]);
      react[1] -= m * (s.ay[i] - (two_d ? 0.0 : c.constants.gravity[1]));
      react[2] -= m * (s.az[i] - c.constants.gravity[2]);
    }
    const Vec3 f = tb->backend().boundary_forces({0})[0];
    const double scale = std::abs(react[2]);
    ASSERT_GT(scale, 0.0);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(f[a], react[a], 1e-4 * scale) << a;
  }
}

// A uniform current (every water particle at u0): where sum W V >= kclimit the corrected
// interpolation sum W V u / sum W V is u0 exactly; above the water (no particle within 2h)
// kcdummy; with kclimit NONE, the raw sums, u0 sum W V.
TEST_P(ForceMeshGauges, MeshVelocityOfUniformCurrent) {
  Case c = still_tank();
  const Vec3 u0{0.3, 0.0, -0.1};
  auto& p = c.particles;
  p.velocity.resize(p.size(), Vec3{0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::fluid) p.velocity[i] = u0;
  const std::unique_ptr<TestBackend> tb = make_backend(GetParam(), c);
  MeshGauge m;
  m.name = "current";
  m.point = {0.1, 0.0, 0.05};
  m.n = {5, 1, 4};
  m.step[0] = {0.1, 0.0, 0.0};
  m.step[2] = {0.0, 0.0, 0.12};  // z = 0.05, 0.17, 0.29 in the water, 0.41 above it
  m.vel = m.veldir = true;
  const double s = std::sqrt(0.5);
  m.dirdat = {s, 0.0, s};
  m.kc_dummy = -7.0;
  const std::vector<PointSums> sums = tb->backend().point_sums(mesh_points(m));
  const MeshReading r = mesh_reading(m, sums, c.constants.massfluid);
  ASSERT_EQ(r.vel.size(), 20u);
  for (unsigned k = 0; k < 20; ++k) {
    SCOPED_TRACE(k);
    if (k < 15) {
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.vel[k][a], u0[a], 1e-6);
      EXPECT_NEAR(r.veldir[k], (u0[0] + u0[2]) * s, 1e-6);
    } else {
      EXPECT_NEAR(sums[k].w_vol, 0.0, 1e-12);
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.vel[k][a], -7.0, 1e-12);
    }
  }
  m.kc_limit = -1.0;  // NONE: the raw sums
  const MeshReading raw = mesh_reading(m, sums, c.constants.massfluid);
  // 1e-7: the CUDA backend holds velocities in float (0.3 becomes 0.3 + 1.2e-8).
  for (unsigned k = 0; k < 20; ++k) EXPECT_NEAR(raw.vel[k][0], u0[0] * sums[k].w_vol, 1e-7);
  // Inside the water, away from its surface, sum W V is the kernel's partition of unity.
  EXPECT_NEAR(sums[5].w_vol, 1.0, 0.02);
}

// 3D: a uniform current with all three components, interpolated exactly inside the water;
// the free surface of each column at the still-water level within dp.
TEST_P(ForceMeshGauges, MeshIn3D) {
  TankSpec t;
  t.two_d = false;
  t.dp = 0.02;
  t.tank = {0.2, 0.2, 0.3};
  t.fluid = {0.2, 0.2, 0.15};
  Case c = make_tank_case(t);
  const Vec3 u0{0.2, -0.1, 0.05};
  auto& p = c.particles;
  p.velocity.resize(p.size(), Vec3{0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::fluid) p.velocity[i] = u0;
  const std::unique_ptr<TestBackend> tb = make_backend(GetParam(), c);
  MeshGauge m;
  m.name = "grid3d";
  m.point = {0.06, 0.06, 0.0};
  m.n = {3, 3, 61};
  m.step[0] = {0.04, 0.0, 0.0};
  m.step[1] = {0.0, 0.04, 0.0};
  m.step[2] = {0.0, 0.0, 0.005};  // z from 0 to 0.3 m
  m.vel = m.zsurf = true;
  m.mass_limit = 0.5 * c.constants.massfluid;  // DualSPHysics's 3D default
  const MeshReading r =
      mesh_reading(m, tb->backend().point_sums(mesh_points(m)), c.constants.massfluid);
  ASSERT_EQ(r.zsurf.size(), 9u);
  for (double z : r.zsurf) EXPECT_NEAR(z, 0.15, c.dp);
  for (unsigned k3 = 10; k3 <= 20; k3 += 10)  // z = 0.05 and 0.1 m
    for (unsigned k = 0; k < 9; ++k)
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.vel[k + 9 * k3][a], u0[a], 1e-6);
}

// Still water: the density at points inside it is the hydrostatic one: the points lie midway
// between lattice nodes, so the corrected interpolation of the (all but linear) hydrostatic
// density is exact to its curvature, h^2 rho'' ~ 1e-6 kg/m^3, and the float densities of the
// GPU, 1e-4 kg/m^3 (the tolerance, 1e-3 kg/m^3); the free surface
// of each column is the still-water level H within dp (test_gauges.cpp's swl tolerance).
TEST_P(ForceMeshGauges, MeshDensityAndFreeSurfaceOfStillWater) {
  const Case c = still_tank();
  const std::unique_ptr<TestBackend> tb = make_backend(GetParam(), c);
  MeshGauge m;
  m.name = "still";
  m.point = {0.05, 0.0, 0.0};
  m.n = {6, 1, 81};
  m.step[0] = {0.1, 0.0, 0.0};
  m.step[2] = {0.0, 0.0, 0.005};  // z from 0 to 0.4 m
  m.rhop = m.zsurf = true;
  m.mass_limit = 0.4 * c.constants.massfluid;  // DualSPHysics's 2D default
  const MeshReading r =
      mesh_reading(m, tb->backend().point_sums(mesh_points(m)), c.constants.massfluid);
  ASSERT_EQ(r.zsurf.size(), 6u);
  for (double z : r.zsurf) EXPECT_NEAR(z, kH, c.dp);
  const physics::TaitEos<double> eos(c.constants.rho0, c.constants.c0, c.constants.gamma,
                                     c.constants.b);
  const double tol = 1e-3;                      // [kg/m^3]
  for (unsigned k3 = 10; k3 <= 40; k3 += 10) {  // z = 0.05 ... 0.2 m: full support
    const double z = 0.005 * k3;
    const double expect = eos.density(c.constants.rho0 * 9.81 * (kH - z));
    for (unsigned k1 = 1; k1 < 5; ++k1) EXPECT_NEAR(r.rhop[k1 + 6 * k3], expect, tol) << z;
  }
}

/// The lines of a text file.
std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

/// The first field (the time) of each row after the header [s].
std::vector<double> times_of(const std::vector<std::string>& rows) {
  std::vector<double> t;
  for (std::size_t k = 1; k < rows.size(); ++k) t.push_back(std::stod(rows[k]));
  return t;
}

// A run writes GaugesForce_<name>.csv and GaugesMesh_<name>_<Data>.csv (DualSPHysics's
// names) with a header of names and units, a row each time a gauge measures: by default
// every TimeOut; with computedt at the first step at or after each of its multiples; with
// computedt 0 after every step; within computetime.
TEST_P(ForceMeshGauges, RunWritesTheirFiles) {
  Case c = still_tank();
  c.parameters.time_max = 0.002;
  c.parameters.time_out = 0.001;
  ForceGauge f;
  f.name = "wall";
  f.mkbound = kRightWall;
  c.force_gauges.push_back(f);
  f.name = "fast";  // computedt 0.0004 s from 0.0005 s on
  f.timing = {0.0004, 0.0005, -1.0};
  c.force_gauges.push_back(f);
  f.name = "steps";  // every step until 0.001 s
  f.timing = {0.0, 0.0, 0.001};
  c.force_gauges.push_back(f);
  f.name = "window";  // every 0.0005 s from 0.0005 to 0.001 s: the step at or after 0.001 s
  f.timing = {0.0005, 0.0005, 0.001};  // passes the end (no row), and the run goes on
  c.force_gauges.push_back(f);
  MeshGauge m;
  m.name = "grid";
  m.point = {0.3, 0.0, 0.1};
  m.n = {2, 1, 3};
  m.step[0] = {0.1, 0.0, 0.0};
  m.step[2] = {0.0, 0.0, 0.1};
  m.vel = m.zsurf = true;
  m.mass_limit = 0.4 * c.constants.massfluid;
  c.mesh_gauges.push_back(m);
  const fs::path out = fs::path(::testing::TempDir()) / ("force_mesh_run_" + GetParam());
  fs::remove_all(out);
  const std::unique_ptr<TestBackend> tb = make_backend(GetParam(), c);
  RunOptions o;
  o.snapshots = false;
  o.out = out;
  const RunResult res = run_case(c, o, tb->backend());
  const auto force = lines_of(out / "GaugesForce_wall.csv");
  ASSERT_EQ(force.size(), 1 + res.outputs);  // TimeOut: the output rows' times
  EXPECT_EQ(force[0], "t [s],force [N/m],forcex [N/m],forcey [N/m],forcez [N/m]");
  const auto vel = lines_of(out / "GaugesMesh_grid_Vel.csv");
  ASSERT_EQ(vel.size(), 1 + res.outputs);
  EXPECT_EQ(vel[0].rfind("t [s],v(0:0:0).x [m/s],v(0:0:0).y [m/s],v(0:0:0).z [m/s],v(1:0:0).x", 0),
            0u);
  const auto zs = lines_of(out / "GaugesMesh_grid_Zsurf.csv");
  ASSERT_EQ(zs.size(), 1 + res.outputs);
  EXPECT_EQ(zs[0], "t [s],v(0:0) [m],v(1:0) [m]");
  EXPECT_EQ(times_of(zs), times_of(force));
  // computedt 0.0004 from 0.0005 s: 0.0008, 0.0012, 0.0016, 0.002 s, each at the first step
  // at or after the multiple (the steps after the first are shorter than 0.0001 s here).
  const std::vector<double> fast = times_of(lines_of(out / "GaugesForce_fast.csv"));
  ASSERT_EQ(fast.size(), 4u);
  for (std::size_t k = 0; k < fast.size(); ++k) {
    EXPECT_GE(fast[k], 0.0004 * double(k + 2) - 1e-12);
    EXPECT_LT(fast[k], 0.0004 * double(k + 2) + 1e-4);
  }
  // computedt 0 until 0.001 s: after every step from t = 0, the last before 0.001 s.
  const std::vector<double> steps = times_of(lines_of(out / "GaugesForce_steps.csv"));
  ASSERT_GT(steps.size(), 5u);
  ASSERT_LT(c.constants.h / c.constants.c0, 0.001);
  EXPECT_NEAR(steps.front(), 0.0, 1e-15);
  EXPECT_LE(steps.back(), 0.001 + 1e-12);
  EXPECT_GT(steps.back(), 0.001 - 1e-4);
  for (std::size_t k = 1; k < steps.size(); ++k) {
    EXPECT_GT(steps[k], steps[k - 1]);
    // One step each: none longer than the first, DtIni = h / c0.
    EXPECT_LE(steps[k] - steps[k - 1], c.constants.h / c.constants.c0 + 1e-12);
  }
  const std::vector<double> window = times_of(lines_of(out / "GaugesForce_window.csv"));
  ASSERT_GE(window.size(), 1u);
  ASSERT_LE(window.size(), 2u);
  for (double tw : window) {
    EXPECT_GE(tw, 0.0005 - 1e-12);
    EXPECT_LE(tw, 0.001 + 1e-12);
  }
  EXPECT_NEAR(res.t_end, 0.002, 1e-4);
  // The first row (t = 0): the wall's thrust and the still-water level (the tests above).
  const double thrust = c.constants.rho0 * 9.81 * kH * kH / 2.0;
  double t = 0, mag = 0, fx = 0;
  ASSERT_EQ(std::sscanf(force[1].c_str(), "%lf,%lf,%lf", &t, &mag, &fx), 3);
  EXPECT_NEAR(fx, thrust, 0.02 * thrust);
  EXPECT_NEAR(mag, std::abs(fx), 0.01 * thrust);  // |F|: the thrust and the corner's share
  double z0 = 0, z1 = 0;
  ASSERT_EQ(std::sscanf(zs[1].c_str(), "%lf,%lf,%lf", &t, &z0, &z1), 3);
  EXPECT_NEAR(z0, kH, c.dp);
  EXPECT_NEAR(z1, kH, c.dp);
  EXPECT_EQ(lines_of(out / "GaugesMesh_grid_points.csv").size(), 7u);
}

// --resume continues the gauges' files: a run stopped at t1 and resumed to t2 writes the
// same files as the run to t2 at once (the CPU resumes bitwise), the rows written after the
// checkpoint dropped and written again once.
TEST(ForceMeshGaugesResume, ResumedRunWritesTheSameFiles) {
  Case c = still_tank();
  c.parameters.time_out = 0.001;
  ForceGauge f;
  f.name = "floor";
  f.mkbound = 0;
  c.force_gauges.push_back(f);
  f.name = "fast";  // measured between the output times, across the checkpoint
  f.timing = {0.0003, 0.0, -1.0};
  c.force_gauges.push_back(f);
  MeshGauge m;
  m.name = "grid";
  m.point = {0.3, 0.0, 0.1};
  m.n = {2, 1, 3};
  m.step[0] = {0.1, 0.0, 0.0};
  m.step[2] = {0.0, 0.0, 0.1};
  m.veldir = m.rhop = m.zsurf = true;
  m.mass_limit = 0.4 * c.constants.massfluid;
  c.mesh_gauges.push_back(m);
  const fs::path base = fs::path(::testing::TempDir()) / "force_mesh_resume";
  const RunResult whole = wavetank::solver::test::run_split_and_whole(c, base, 0.002, 0.004);
  ASSERT_GE(whole.outputs, 4u);
  for (const char* name :
       {"GaugesForce_floor.csv", "GaugesMesh_grid_VelDir.csv", "GaugesMesh_grid_Rhop.csv",
        "GaugesMesh_grid_Zsurf.csv", "GaugesMesh_grid_points.csv"}) {
    SCOPED_TRACE(name);
    const std::string a = wavetank::solver::test::slurp(base / "split" / name);
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, wavetank::solver::test::slurp(base / "whole" / name));
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, ForceMeshGauges, ::testing::Values("cpu", "cuda"),
                         [](const auto& p) { return p.param; });
