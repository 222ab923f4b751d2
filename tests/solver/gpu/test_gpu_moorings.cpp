// Mooring lines on the CUDA backend (label gpu), against the CPU backend. The case
// (moored_box.hpp): the 2D floating box of the GpuBodies tests (released with a heave velocity
// and a pitch rate), held by one taut line from the tank floor to its lower face, off its
// centre (so that the line also pitches it): EA = 500 N, 4 segments of l_s = 0.0275 m,
// stretched 9 % (T ~ 45 N, a quarter of the box's weight). The lines run on the host in both
// backends (the same MooringSystem code); the GPU steps them from the device's body states in a
// host node of the captured step, so every difference comes from the body states, which differ as
// in the GpuBodies tests (float pair sums in another order):
//  - one step and 20 steps: the body state and loads within the GpuBodies tolerances (tol =
//    1e-4 after one step, 1e-3 after 20, of the weight, the initial heave velocity and pitch
//    rate; the centre within 0.1 tol dp). The fairlead tension within tol T: a fairlead
//    displaced by dx changes the tension by at most the last segment's stiffness times dx
//    (EA / l_s = 18,200 N/m; the nodes following it only lower that), and the body
//    tolerances allow dx < 0.1 tol dp (1e-3 tol m) + arm (0.094 m) x the pitch difference
//    (< 20 dt tol 0.5 rad/s = 7.6e-3 tol rad at the CPU's dt = 7.6e-4 s): dx < 1.7e-3 tol m,
//    dT < 31 tol N = 0.7 tol T; the internal damping adds BA / l_s dv < 0.2 tol N. The lines'
//    load on the body (BodyLoads::mooring_force, the corrector's mean of two tensions) within
//    the same tol T;
//  - Verlet (StepAlgorithm 1): one and 20 steps against the CPU, the same tolerances;
//  - a checkpoint with the line restores bitwise (body, tensions and their peaks, nodes);
//    a checkpoint of the format before the lines (version 2) is refused, naming the version;
//  - run_case on the CUDA backend writes mooring.csv with the CPU run's header and rows over 0.03 s
//  (times
//    within 1e-6 relative, as bodies.csv), the heave within 1e-5 m as GpuBodies' run test and
//    the tensions and their interval peaks within EA / l_s x 2e-5 m = 0.36 N (the heave's
//    1e-5 m, doubled for the pitch arm); a run stopped at 0.02 s and resumed to 0.04 s writes
//    the same mooring.csv and bodies.csv as the run to 0.04 s;
//  - the graph's host node and side stream against direct launches: bitwise;
//  - a failure of the lines (dtM too small for a step) stops the device after that step and
//    advance() rethrows it, as the CPU's step throws it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "../split_run.hpp"
#include "backend.hpp"
#include "moored_box.hpp"
#include "wavetank/solver/io/body_series.hpp"
#include "wavetank/solver/mooring/mooring_config.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;
namespace fs = std::filesystem;

namespace {

CudaOptions with_bodies() {
  CudaOptions o;
  o.floating_bodies = true;
  return o;
}

double norm(const physics::V3& a) { return std::sqrt(physics::dot(a, a)); }
double dist(const physics::V3& a, const physics::V3& b) { return norm(physics::sub(a, b)); }

mooring::EndTensions tension(const FloatingBodies& b) { return b.moorings()->tensions().at(0); }

void compare(const Simulation& cpu, const CudaSimulation& gpu, const Case& c, int steps,
             double tol) {
  const FloatingBodies& bc = cpu.bodies();
  const FloatingBodies& bg = gpu.bodies();
  const BodyState& sc = bc.state(0);
  const BodyState& sg = bg.state(0);
  const BodyLoads lc = bc.loads(0), lg = bg.loads(0);
  const double tc = tension(bc).fairlead, tg = tension(bg).fairlead;
  const double weight = c.floatings[0].mass * 9.81;
  const double dc = dist(sc.centre, sg.centre), dv = dist(sc.velocity, sg.velocity),
               dw = dist(sc.omega, sg.omega), df = dist(lc.fluid_force, lg.fluid_force),
               dmf = dist(lc.mooring_force, lg.mooring_force);
  std::printf(
      "[gpu-moorings] %d steps: |dc| %.3g dp, |dV| %.3g m/s, |domega| %.3g rad/s, |dF| %.3g of "
      "weight, fairlead T %.9g N (CPU) %.9g N (GPU), |dF_moor| %.3g N\n",
      steps, dc / c.dp, dv, dw, df / weight, tc, tg, dmf);
  // The line pulls (a quarter of the weight) and the bodies are the moored ones.
  EXPECT_GT(tc, 0.1 * weight);
  EXPECT_GT(std::abs(lc.mooring_force.z), 0.1 * weight);
  EXPECT_LT(df, tol * weight);
  EXPECT_LT(dist(lc.fluid_moment, lg.fluid_moment), tol * weight * kBoxNx * c.dp);
  EXPECT_LT(dv, tol * std::abs(kHeave));
  EXPECT_LT(dw, tol * kPitch);
  EXPECT_LT(dc, 0.1 * tol * c.dp);
  EXPECT_LT(std::abs(tg - tc), tol * tc);
  EXPECT_LT(dmf, tol * tc);
  EXPECT_LT(dist(lc.mooring_moment, lg.mooring_moment), tol * tc * kBoxNx * c.dp);
}

/// Column k of a CSV row.
double column(const std::string& row, int k) {
  std::stringstream ss(row);
  std::string cell;
  for (int i = 0; i <= k; ++i) std::getline(ss, cell, ',');
  return std::stod(cell);
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  std::string l;
  while (std::getline(in, l)) v.push_back(l);
  return v;
}

}  // namespace

TEST(GpuMoorings, OneAndTwentyStepsMatchTheCpu) {
  WT_REQUIRE_CUDA();
  const Case c = moored_box();
  {
    // Both start from the same lines (the CPU simulation's, copied at construction).
    Simulation cpu(c, SimulationOptions{2});
    CudaSimulation gpu(c, with_bodies());
    EXPECT_NEAR(tension(gpu.bodies()).fairlead, tension(cpu.bodies()).fairlead, 0.0);
  }
  one_and_twenty_steps(c, with_bodies(), [&](const auto& cpu, const auto& gpu, int n, double tol) {
    compare(cpu, gpu, c, n, tol);
  });
}

// Verlet (StepAlgorithm 1, VerletSteps 3): the lines forked after the step's one pass, from
// the step-start pose and velocity (FloatingBodies::verlet_step), against the CPU's.
TEST(GpuMoorings, VerletOneAndTwentyStepsMatchTheCpu) {
  WT_REQUIRE_CUDA();
  Case c = moored_box();
  c.parameters.step = StepAlgorithm::verlet;
  c.parameters.verlet_steps = 3;
  one_and_twenty_steps(c, with_bodies(), [&](const auto& cpu, const auto& gpu, int n, double tol) {
    compare(cpu, gpu, c, n, tol);
  });
}

TEST(GpuMoorings, RestoredRunContinuesBitwise) {
  WT_REQUIRE_CUDA();
  const Case c = moored_box();
  CudaSimulation a(c, with_bodies());
  const double t0 = tension(a.bodies()).fairlead;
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
  EXPECT_NEAR(dist(la.mooring_force, lb.mooring_force), 0.0, 0.0);
  EXPECT_NEAR(dist(la.mooring_moment, lb.mooring_moment), 0.0, 0.0);
  const mooring::EndTensions ea = tension(a.bodies()), eb = tension(b.bodies());
  EXPECT_NEAR(ea.fairlead, eb.fairlead, 0.0);
  EXPECT_NEAR(ea.anchor, eb.anchor, 0.0);
  EXPECT_NEAR(ea.fairlead_peak, eb.fairlead_peak, 0.0);
  EXPECT_NEAR(ea.anchor_peak, eb.anchor_peak, 0.0);
  EXPECT_NEAR(ea.fairlead_peak_time, eb.fairlead_peak_time, 0.0);
  const auto& na = a.bodies().moorings()->line(0).positions();
  const auto& nb = b.bodies().moorings()->line(0).positions();
  ASSERT_EQ(na.size(), nb.size());
  double dn = 0.0;
  for (std::size_t i = 0; i < na.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) dn = std::max(dn, std::abs(na[i][k] - nb[i][k]));
  EXPECT_NEAR(dn, 0.0, 0.0);
  // The state compared is not the initial one: the line's tension changed as the box moved.
  EXPECT_GT(std::abs(ea.fairlead - t0), 1e-6 * t0);
}

TEST(GpuMoorings, CheckpointOfAnotherFormatVersionIsRefused) {
  WT_REQUIRE_CUDA();
  const Case c = moored_box();
  CudaSimulation a(c, with_bodies());
  a.advance(2);
  std::stringstream ck;
  a.save(ck);
  std::string bytes = ck.str();
  const std::uint32_t old = 2;  // a version this build does not write (after the magic)
  std::memcpy(bytes.data() + 8, &old, sizeof old);
  CudaSimulation b(c, with_bodies());
  std::stringstream in(bytes);
  try {
    b.load(in);
    FAIL() << "a version-2 checkpoint was loaded";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("version 2"), std::string::npos) << m;
    EXPECT_NE(m.find("this build reads version"), std::string::npos) << m;
  }
}

TEST(GpuMoorings, RunWritesTheCpuRunsMooringCsv) {
  WT_REQUIRE_CUDA();
  Case c = moored_box();
  c.parameters.time_out = 0.01;
  const fs::path base = fs::temp_directory_path() / "wt_gpu_moorings_run";
  fs::remove_all(base);
  auto run_on = [&](bool gpu) {
    RunOptions o;
    o.out = base / (gpu ? "gpu" : "cpu");
    o.t_max = 0.03;
    o.snapshots = false;
    if (gpu)
      run_cuda(c, o, with_bodies());
    else
      run_case(c, o);
    return o.out;
  };
  const fs::path dc = run_on(false), dg = run_on(true);
  const auto mc = lines_of(dc / "mooring.csv"), mg = lines_of(dg / "mooring.csv");
  const auto bc = lines_of(dc / "bodies.csv"), bg = lines_of(dg / "bodies.csv");
  ASSERT_GE(mc.size(), 4u);  // header, t = 0, 0.01, 0.02, 0.03
  ASSERT_EQ(mg.size(), mc.size()) << mc.back() << " / " << mg.back();
  ASSERT_EQ(bg.size(), bc.size());
  EXPECT_EQ(mg[0], mc[0]);
  EXPECT_EQ(bg[0], bc[0]);
  const double tol_t = kSegmentStiffness * 2e-5;  // [N]
  for (std::size_t r = 1; r < mc.size(); ++r) {
    EXPECT_NEAR(column(mg[r], 0), column(mc[r], 0), 1e-6 * column(mc[r], 0));
    EXPECT_NEAR(column(bg[r], 3), column(bc[r], 3), 1e-5) << "heave, row " << r;
    for (int k = 1; k <= 4; ++k)  // fairlead, anchor, their peaks
      EXPECT_NEAR(column(mg[r], k), column(mc[r], k), tol_t) << "row " << r << " column " << k;
  }
  std::printf("[gpu-moorings] run: last row CPU %s\n[gpu-moorings] run: last row GPU %s\n",
              mc.back().c_str(), mg.back().c_str());
  // The line's tension changed over the run (the rows compared are not all the initial one).
  EXPECT_GT(std::abs(column(mc.back(), 1) - column(mc[1], 1)), 10.0 * tol_t);
  fs::remove_all(base);
}

TEST(GpuMoorings, ResumedRunWritesTheSameMooringCsv) {
  WT_REQUIRE_CUDA();
  Case c = moored_box();
  c.parameters.time_out = 0.01;
  const fs::path base = fs::temp_directory_path() / "wt_gpu_moorings_resume";
  fs::remove_all(base);
  RunOptions o;
  o.snapshots = false;
  o.out = base / "split";
  o.t_max = 0.02;
  run_cuda(c, o, with_bodies());
  o.resume = true;
  o.t_max = 0.04;
  run_cuda(c, o, with_bodies());
  RunOptions u;
  u.snapshots = false;
  u.out = base / "whole";
  u.t_max = 0.04;
  run_cuda(c, u, with_bodies());
  const std::string whole = test::slurp(u.out / "mooring.csv");
  EXPECT_GE(std::count(whole.begin(), whole.end(), '\n'), 5);  // header, 0 .. 0.04
  EXPECT_EQ(test::slurp(o.out / "mooring.csv"), whole);
  EXPECT_EQ(test::slurp(o.out / "bodies.csv"), test::slurp(u.out / "bodies.csv"));
  fs::remove_all(base);
}

TEST(GpuMoorings, GraphAndDirectLaunchesAgreeBitwise) {
  // The host node and the side stream captured in the step's graph against the same
  // sequence launched directly (real events, the host function called by the runtime).
  WT_REQUIRE_CUDA();
  const Case c = moored_box();
  CudaOptions direct = with_bodies();
  direct.use_graph = false;
  CudaSimulation a(c, with_bodies()), b(c, direct);
  a.advance(20);
  b.advance(20);
  EXPECT_EQ(a.diagnostics().steps, 20u);
  EXPECT_EQ(b.diagnostics().steps, 20u);
  const BodyState sa = a.bodies().state(0), sb = b.bodies().state(0);
  EXPECT_NEAR(dist(sa.centre, sb.centre), 0.0, 0.0);
  EXPECT_NEAR(dist(sa.velocity, sb.velocity), 0.0, 0.0);
  EXPECT_NEAR(dist(a.bodies().loads(0).mooring_force, b.bodies().loads(0).mooring_force), 0.0, 0.0);
  EXPECT_NEAR(tension(a.bodies()).fairlead, tension(b.bodies()).fairlead, 0.0);
  EXPECT_GT(std::abs(a.bodies().loads(0).mooring_force.z), 0.0);  // the lines pulled
}

TEST(GpuMoorings, AFailureOfTheLinesStopsTheRunAfterThatStep) {
  // dtM = 1e-13 s: MooringSystem::step refuses the first step (more than 1e9 sub-steps), on
  // the CPU from Simulation::step, on the GPU from the host node: the device completes that
  // step (with the step-start load), starts no other, and advance() rethrows the lines' own
  // exception.
  WT_REQUIRE_CUDA();
  Case c = moored_box();
  auto m = std::make_shared<mooring::MooringConfig>(*c.moorings);
  m->env.dt_m = 1e-13;
  m->env.dt_m_auto = false;
  c.moorings = m;
  Simulation cpu(c, SimulationOptions{1});
  EXPECT_THROW(cpu.step(), std::invalid_argument);
  CudaSimulation gpu(c, with_bodies());
  try {
    gpu.advance(10);
    FAIL() << "the lines' failure was not reported";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sub-steps"), std::string::npos) << e.what();
  }
  EXPECT_EQ(gpu.diagnostics().steps, 1u);
}
