// Floating bodies on the CUDA backend (label gpu), against the CPU backend and Archimedes:
//  - one step and 20 steps of a 2D floating box released with a heave velocity and a pitch
//    rate (its particles weigh 1.25 massbound, so the fluid reads each neighbour's masspart):
//    body centre, velocity, angular velocity and fluid force against the CPU's. Both start
//    from the same float-rounded state and differ by the order of the float pair sums (and
//    nvcc's FMA contraction), which the body's double reduction carries into its force. After
//    one step: force and moment within 1e-4 of the weight (and weight x width), velocities
//    within 1e-4 of the initial heave velocity and pitch rate, the centre within 1e-5 dp; after
//    20 steps ten times these (the density differences of order 1e-6 rho0 grow through the
//    stiff equation of state, c0^2 drho, into the pressure on the body); the body particles'
//    first-pass accelerations within 1e-4 of their RMS;
//  - buoyancy: the box at its equilibrium draft, held still (FtPause) while the fluid settles,
//    has a mean vertical fluid force within 1 % of its weight and no net horizontal force or
//    moment; released, it stays within a tenth of its draft of its rest height (the CPU test,
//    tests/solver/bodies/test_buoyancy.cpp, on the device);
//  - a checkpoint with a body restores bitwise (body state and particles);
//  - run_case on the CUDA backend writes bodies.csv with the CPU run's header and rows (times
//  within 1e-6
//    relative: dt comes from float reductions), its heave within 1e-5 m (1e-3 dp) of the CPU
//    run's over 0.03 s;
//  - Verlet (StepAlgorithm 1): one and 20 steps against the CPU, the same tolerances;
//  - a case with <floatings> is refused when CudaOptions::floating_bodies is off. (Cases
//    with <moorings> run: test_gpu_moorings.cpp.)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../bodies/floating_box.hpp"
#include "backend.hpp"
#include "wavetank/solver/io/body_series.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;

namespace {

constexpr double kHeave = -0.05;  // [m/s]
constexpr double kPitch = 0.5;    // [rad/s]

Case moving_box() {
  Case c = floating_box_case(kHeave, kPitch);
  c.floatings[0].particle_mass = 1.25 * c.constants.massbound;
  // The same float inputs on both backends (the GPU stores velocity and density in float).
  for (auto& r : c.particles.density) r = double(float(r));
  return c;
}

CudaOptions with_bodies() {
  CudaOptions o;
  o.floating_bodies = true;
  return o;
}

double norm(const physics::V3& a) { return std::sqrt(physics::dot(a, a)); }
double dist(const physics::V3& a, const physics::V3& b) { return norm(physics::sub(a, b)); }

void compare_bodies(const Simulation& cpu, const CudaSimulation& gpu, const Case& c, int steps,
                    double tol) {
  const BodyState& sc = cpu.bodies().state(0);
  const BodyState& sg = gpu.bodies().state(0);
  const BodyLoads lc = cpu.bodies().loads(0), lg = gpu.bodies().loads(0);
  const double weight = c.floatings[0].mass * 9.81;
  const double dc = dist(sc.centre, sg.centre), dv = dist(sc.velocity, sg.velocity),
               dw = dist(sc.omega, sg.omega), df = dist(lc.fluid_force, lg.fluid_force),
               dm = dist(lc.fluid_moment, lg.fluid_moment);
  std::printf(
      "[gpu-bodies] %d steps: |dc| %.3g dp, |dV| %.3g m/s, |domega| %.3g rad/s, |dF| %.3g of "
      "weight, |dM| %.3g N m (F = %.6g N, z = %.9g m, Vz = %.6g m/s)\n",
      steps, dc / c.dp, dv, dw, df / weight, dm, lc.fluid_force.z, sc.centre.z, sc.velocity.z);
  EXPECT_GT(std::abs(lc.fluid_force.z), 0.5 * weight);  // the fluid carries the body
  EXPECT_LT(df, tol * weight);
  EXPECT_LT(dm, tol * weight * kBoxNx * c.dp);
  EXPECT_LT(dv, tol * std::abs(kHeave));
  EXPECT_LT(dw, tol * kPitch);
  EXPECT_LT(dc, 0.1 * tol * c.dp);
  // The body moved as released (heave down, pitching): not a body held still.
  EXPECT_LT(sg.centre.z, c.floatings[0].centre[2]);
  EXPECT_GT(std::abs(sg.q.y), 0.0);
}

}  // namespace

TEST(GpuBodies, FirstPassForcesOnBodyParticlesMatchTheCpu) {
  WT_REQUIRE_CUDA();
  const Case c = moving_box();
  CpuBackend cpu(c);
  CudaBackend gpu(c, with_bodies());
  cpu.interact();
  gpu.interact();
  const ParticleState sc = cpu.state(), sg = gpu.state();
  std::map<std::uint32_t, std::size_t> ig;
  for (std::size_t i = 0; i < sg.size(); ++i) ig[sg.id[i]] = i;
  double d2 = 0.0, n2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < sc.size(); ++i) {
    if (sc.kind[i] != ParticleKind::floating) continue;
    const std::size_t j = ig.at(sc.id[i]);
    ASSERT_EQ(int(sg.kind[j]), int(ParticleKind::floating));
    d2 += (sc.ax[i] - sg.ax[j]) * (sc.ax[i] - sg.ax[j]) +
          (sc.az[i] - sg.az[j]) * (sc.az[i] - sg.az[j]);
    n2 += sc.ax[i] * sc.ax[i] + sc.az[i] * sc.az[i];
    ++n;
  }
  ASSERT_EQ(n, kBoxNx * kBoxNz);
  std::printf("[gpu-bodies] first pass, body particles: RMS rel. diff of a %.3g\n",
              std::sqrt(d2 / n2));
  EXPECT_GT(n2, 0.0);
  EXPECT_LT(std::sqrt(d2), 1e-4 * std::sqrt(n2));
}

TEST(GpuBodies, OneAndTwentyStepsMatchTheCpu) {
  WT_REQUIRE_CUDA();
  const Case c = moving_box();
  one_and_twenty_steps(c, with_bodies(), [&](const auto& cpu, const auto& gpu, int n, double tol) {
    compare_bodies(cpu, gpu, c, n, tol);
  });
}

// Verlet (StepAlgorithm 1) with VerletSteps 3, so that Euler steps come among the 20: the
// device's body update from the step's one pass (bodies.cu's stage 2) against the CPU's
// FloatingBodies::verlet_step, within the symplectic test's tolerances.
TEST(GpuBodies, VerletOneAndTwentyStepsMatchTheCpu) {
  WT_REQUIRE_CUDA();
  Case c = moving_box();
  c.parameters.step = StepAlgorithm::verlet;
  c.parameters.verlet_steps = 3;
  one_and_twenty_steps(c, with_bodies(), [&](const auto& cpu, const auto& gpu, int n, double tol) {
    compare_bodies(cpu, gpu, c, n, tol);
  });
}

TEST(GpuBodies, FloatingBoxAtItsDraftBalancesItsWeightAndStaysAtRest) {
  WT_REQUIRE_CUDA();
  Case c = floating_box_case();
  c.parameters.ft_pause = 0.4;  // held still while the fluid settles
  CudaSimulation sim(c, with_bodies());
  const double weight = c.floatings[0].mass * 9.81;
  double fz = 0.0, fx = 0.0, my = 0.0;
  int n = 0;
  while (sim.time() < 0.4) {
    sim.step();
    if (sim.time() > 0.25) {
      const BodyLoads& l = sim.bodies().loads(0);
      fz += l.fluid_force.z;
      fx += l.fluid_force.x;
      my += l.fluid_moment.y;
      ++n;
    }
  }
  ASSERT_GT(n, 100);
  fz /= n;
  fx /= n;
  my /= n;
  std::printf(
      "[gpu-bodies] buoyancy: mean Fz %.6g N/m against weight %.6g (%.3g %%), Fx %.3g, "
      "My %.3g\n",
      fz, weight, 100.0 * (fz - weight) / weight, fx, my);
  EXPECT_NEAR(fz, weight, 0.01 * weight) << "buoyancy " << fz << " N/m, weight " << weight;
  EXPECT_NEAR(fx, 0.0, 0.01 * weight);
  EXPECT_NEAR(my, 0.0, 0.01 * weight * kBoxNx * kBoxDp);
  const double z_rest = sim.bodies().state(0).centre.z;
  double z_dev = 0.0;
  while (sim.time() < 0.7) {
    sim.step();
    z_dev = std::max(z_dev, std::abs(sim.bodies().state(0).centre.z - z_rest));
  }
  const double draft = 0.5 * kBoxNz * kBoxDp;
  std::printf("[gpu-bodies] released 0.4 -> 0.7 s: max heave %.3g m (%.3g of the draft)\n", z_dev,
              z_dev / draft);
  EXPECT_LT(z_dev, 0.1 * draft) << "heave away from the rest position";
  EXPECT_EQ(sim.diagnostics().excluded(), 0u);
}

TEST(GpuCheckpoint, RestoredRunWithAFloatingBodyContinuesBitwise) {
  WT_REQUIRE_CUDA();
  const Case c = moving_box();
  CudaSimulation a(c, with_bodies());
  a.advance(30);
  std::stringstream ck;
  a.save(ck);
  a.advance(40);
  CudaSimulation b(c, with_bodies());
  b.load(ck);
  EXPECT_EQ(b.diagnostics().steps, 30u);
  b.advance(40);
  EXPECT_EQ(a.diagnostics().steps, b.diagnostics().steps);
  const BodyState sa = a.bodies().state(0), sb = b.bodies().state(0);
  const BodyLoads la = a.bodies().loads(0), lb = b.bodies().loads(0);
  // Bitwise continuation is the claim: zero tolerance.
  EXPECT_NEAR(dist(sa.centre, sb.centre), 0.0, 0.0);
  EXPECT_NEAR(dist(sa.velocity, sb.velocity), 0.0, 0.0);
  EXPECT_NEAR(dist(sa.omega, sb.omega), 0.0, 0.0);
  EXPECT_NEAR(std::abs(sa.q.y - sb.q.y) + std::abs(sa.q.w - sb.q.w), 0.0, 0.0);
  EXPECT_NEAR(dist(la.fluid_force, lb.fluid_force), 0.0, 0.0);
  EXPECT_GT(std::abs(sa.q.y), 0.0);  // it turned: the state compared is not the initial one
  const ParticleState pa = a.state(), pb = b.state();
  ASSERT_EQ(pa.size(), pb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < pa.size(); ++i)
    if (pa.id[i] != pb.id[i] || pa.x[i] != pb.x[i] || pa.z[i] != pb.z[i] || pa.vx[i] != pb.vx[i] ||
        pa.vz[i] != pb.vz[i] || pa.rho[i] != pb.rho[i] || pa.nx[i] != pb.nx[i] ||
        pa.nz[i] != pb.nz[i])
      ++differ;
  EXPECT_EQ(differ, 0u);
}

TEST(GpuBodies, RunWritesTheCpuRunsBodiesCsv) {
  WT_REQUIRE_CUDA();
  Case c = moving_box();
  c.parameters.time_out = 0.01;
  const auto base = std::filesystem::temp_directory_path() / "wt_gpu_bodies_run";
  std::filesystem::remove_all(base);
  auto run_on = [&](bool gpu) {
    RunOptions o;
    o.out = base / (gpu ? "gpu" : "cpu");
    o.t_max = 0.03;
    o.snapshots = false;
    if (gpu)
      run_cuda(c, o, with_bodies());
    else
      run_case(c, o);
    std::ifstream in(o.out / "bodies.csv");
    std::vector<std::string> lines;
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
    return lines;
  };
  const auto lc = run_on(false), lg = run_on(true);
  ASSERT_GE(lc.size(), 4u);  // header, t = 0, 0.01, 0.02, 0.03
  ASSERT_EQ(lg.size(), lc.size()) << lc.back() << " / " << lg.back();
  EXPECT_EQ(lg[0], lc[0]);
  const Simulation cpu(c, SimulationOptions{1});
  EXPECT_EQ(lg[0], io::bodies_header(cpu.bodies()));
  // Columns: t, x, y, z, ...: the heave z of the last row.
  auto column = [](const std::string& row, int k) {
    std::stringstream ss(row);
    std::string cell;
    for (int i = 0; i <= k; ++i) std::getline(ss, cell, ',');
    return std::stod(cell);
  };
  for (std::size_t r = 1; r < lc.size(); ++r) {
    EXPECT_NEAR(column(lg[r], 0), column(lc[r], 0), 1e-6 * column(lc[r], 0));
    EXPECT_NEAR(column(lg[r], 3), column(lc[r], 3), 1e-5) << "row " << r;
  }
  std::filesystem::remove_all(base);
}

TEST(GpuBodies, FloatingsAreRefusedWithTheOptionOff) {
  if (!cuda_backend_built()) GTEST_SKIP() << "this build has no CUDA backend";
  Case c = floating_box_case();
  c.source = "box.xml";
  CudaOptions o;
  o.floating_bodies = false;
  try {
    CudaSimulation sim(c, o);
    FAIL() << "a case with <floatings> ran with CudaOptions::floating_bodies off";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("box.xml: <floatings>"), std::string::npos) << m;
    EXPECT_NE(m.find("CudaOptions::floating_bodies"), std::string::npos) << m;
    EXPECT_NE(m.find("CPU backend"), std::string::npos) << m;
  }
}
