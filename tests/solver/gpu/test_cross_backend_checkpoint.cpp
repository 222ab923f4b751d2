// One checkpoint format for both backends (io/checkpoint.hpp): a state saved by the CPU and
// loaded by the CUDA backend (and the reverse) is the same state, by particle id (positions
// exactly, velocities and densities to the GPU's float rounding), at the same time and step;
// the run then goes on as the writer's would, within the CPU-vs-GPU one-step agreement of
// test_cpu_vs_gpu.cpp compounded over a few steps; and `run_case` resumes a folder written
// by the other backend. Label gpu: skipped without a device.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "../split_run.hpp"
#include "backend.hpp"
#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/io/run_files.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;
namespace fs = std::filesystem;

namespace {

Case small_flume(BoundaryMethod bnd) {
  FlumeSpec f;
  f.dp = 0.02;
  f.boundary = bnd;
  return make_flume_case(f);
}

/// RMS over the particles (matched by id) of |x_a - x_b| [m], and the largest relative
/// difference of velocity magnitude and density.
struct StateDiff {
  double x_rms = 0.0, v_rel = 0.0, rho_rel = 0.0;
};
StateDiff diff(const ParticleState& a, const ParticleState& b) {
  std::unordered_map<std::uint32_t, std::size_t> at;
  for (std::size_t j = 0; j < b.size(); ++j) at[b.id[j]] = j;
  StateDiff d;
  double sx = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = at.at(a.id[i]);
    const double dx = a.x[i] - b.x[j], dy = a.y[i] - b.y[j], dz = a.z[i] - b.z[j];
    sx += dx * dx + dy * dy + dz * dz;
    const double va = std::hypot(a.vx[i], a.vy[i], a.vz[i]);
    const double dv = std::hypot(a.vx[i] - b.vx[j], a.vy[i] - b.vy[j], a.vz[i] - b.vz[j]);
    d.v_rel = std::max(d.v_rel, dv / std::max(va, 1e-3));
    d.rho_rel = std::max(d.rho_rel, std::abs(a.rho[i] - b.rho[j]) / a.rho[i]);
  }
  d.x_rms = std::sqrt(sx / double(std::max<std::size_t>(1, a.size())));
  return d;
}

/// Saves `from` after 30 steps, loads it into `to`, checks the state came across, then runs
/// both 5 more steps and checks they stay together.
void expect_carried_over(Backend& from, Backend& to, const Case& c) {
  from.advance(30, 1e300);
  std::stringstream ck;
  from.save(ck);
  to.load(ck);
  EXPECT_EQ(to.diagnostics().steps, 30u);
  EXPECT_NEAR(to.time(), from.time(), 0.0);  // the time is written as it is
  EXPECT_NEAR(to.next_dt(), from.next_dt(), 0.0);
  const ParticleState a = from.state();
  const ParticleState b = to.state();
  ASSERT_EQ(a.size(), b.size());
  const StateDiff d0 = diff(a, b);
  EXPECT_NEAR(d0.x_rms, 0.0, 0.0);  // positions are double on both backends
  EXPECT_LT(d0.v_rel, 1e-6);        // float rounding of the GPU's velocities
  EXPECT_LT(d0.rho_rel, 1e-7);      // and densities
  const double dt = from.next_dt();
  from.advance(5, 1e300);
  to.advance(5, 1e300);
  EXPECT_EQ(to.diagnostics().steps, from.diagnostics().steps);
  // Each step's dt comes from the backend's own extrema of forces and speeds (the GPU's in
  // float): five steps' times agree to the float rounding of five dt, not to double's.
  EXPECT_NEAR(to.time(), from.time(), 5.0 * 1e-6 * dt);
  const StateDiff d5 = diff(from.state(), to.state());
  EXPECT_LT(d5.x_rms, 1e-5 * c.dp);
  EXPECT_LT(d5.rho_rel, 1e-5);
}

}  // namespace

TEST(CrossBackendCheckpoint, CpuStateResumesOnTheGpu) {
  WT_REQUIRE_CUDA();
  for (BoundaryMethod bnd : {BoundaryMethod::dbc, BoundaryMethod::mdbc}) {
    const Case c = small_flume(bnd);
    Simulation cpu(c, SimulationOptions{2});
    CudaSimulation gpu(c);
    expect_carried_over(cpu, gpu, c);
  }
}

TEST(CrossBackendCheckpoint, GpuStateResumesOnTheCpu) {
  WT_REQUIRE_CUDA();
  for (BoundaryMethod bnd : {BoundaryMethod::dbc, BoundaryMethod::mdbc}) {
    const Case c = small_flume(bnd);
    CudaSimulation gpu(c);
    Simulation cpu(c, SimulationOptions{2});
    expect_carried_over(gpu, cpu, c);
  }
}

// Verlet (StepAlgorithm 1, VerletSteps 7): q^{n-1} and the step counter cross with the state,
// both ways (a counter or q^{n-1} lost would change the velocities by dt |a| at once).
TEST(CrossBackendCheckpoint, VerletStateResumesOnTheOtherBackend) {
  WT_REQUIRE_CUDA();
  Case c = small_flume(BoundaryMethod::dbc);
  c.parameters.step = StepAlgorithm::verlet;
  c.parameters.verlet_steps = 7;
  {
    Simulation cpu(c, SimulationOptions{2});
    CudaSimulation gpu(c);
    expect_carried_over(cpu, gpu, c);
  }
  {
    CudaSimulation gpu(c);
    Simulation cpu(c, SimulationOptions{2});
    expect_carried_over(gpu, cpu, c);
  }
}

// A run folder written on the GPU to t1 resumes on the CPU to t2: the CSV rows continue
// without a gap or a repeat, run_status.json says completed, and the gauge at t2 agrees with
// an uninterrupted CPU run's to a small fraction of dp.
TEST(CrossBackendCheckpoint, RunFolderOfTheGpuResumesOnTheCpu) {
  WT_REQUIRE_CUDA();
  const Case c = small_flume(BoundaryMethod::dbc);
  const fs::path base = fs::path(::testing::TempDir()) / "wavetank_cross_backend";
  fs::remove_all(base);
  RunOptions o;
  o.snapshots = false;
  o.out = base / "split";
  o.t_max = 0.2;
  o.extra_gauges = {{0.5, 0.0, 0.0}};
  o.device = BackendOptions::Device::cuda;
  run_case(c, o);
  o.resume = true;
  o.t_max = 0.4;
  o.device = BackendOptions::Device::cpu;
  const RunResult r = run_case(c, o);
  EXPECT_NEAR(r.t_end, 0.4, 1e-3);
  RunOptions u = o;
  u.resume = false;
  u.out = base / "whole";
  run_case(c, u);
  auto rows = [](const fs::path& f) {
    std::ifstream in(f);
    std::string line;
    std::vector<std::pair<double, double>> v;  // t, first gauge
    std::getline(in, line);
    while (std::getline(in, line)) {
      const double t = std::stod(line);
      const double eta = std::stod(line.substr(line.find(',') + 1));
      v.emplace_back(t, eta);
    }
    return v;
  };
  const auto split = rows(base / "split" / "gauges.csv"),
             whole = rows(base / "whole" / "gauges.csv");
  ASSERT_EQ(split.size(), whole.size());
  for (std::size_t k = 0; k < split.size(); ++k) {
    EXPECT_NEAR(split[k].first, whole[k].first, 1e-6) << "row " << k;
    EXPECT_NEAR(split[k].second, whole[k].second, 0.05 * c.dp) << "row " << k;
  }
  EXPECT_NE(wavetank::solver::test::slurp(base / "split" / "run_status.json").find("completed"),
            std::string::npos);
}
