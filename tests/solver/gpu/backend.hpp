// One test body, every backend (STYLE.md item 5): a small test adapter over the solver's
// Backend (backend.hpp), with the one operation the interface does not offer (the first
// interaction pass alone), the skip rule of the gpu label (no device: GTEST_SKIP with the
// reason) and the run of a case on the CUDA backend with given options.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "wavetank/solver/backend.hpp"
#include "wavetank/solver/cuda_backend.hpp"
#include "wavetank/solver/run.hpp"
#include "wavetank/solver/simulation.hpp"

namespace wavetank::solver::testing {

/// Empty when a CUDA device is usable, else the reason to skip.
inline std::string cuda_skip_reason() {
  std::string why;
  return cuda_device_count(&why) > 0 ? std::string() : why;
}

#define WT_REQUIRE_CUDA()                                                     \
  do {                                                                        \
    const std::string why_ = ::wavetank::solver::testing::cuda_skip_reason(); \
    if (!why_.empty()) GTEST_SKIP() << "no CUDA device: " << why_;            \
  } while (0)

/// A backend under test: the solver's interface, and the first pass of a step.
class TestBackend {
 public:
  virtual ~TestBackend() = default;
  virtual Backend& backend() = 0;
  /// The start of a step at the current time: boundaries, sort, mDBC, the first pass; the
  /// rates land in state().ax..ar.
  virtual void interact() = 0;
  double step() { return backend().step(); }
  double time() { return backend().time(); }
  ParticleState state() { return backend().state(); }
  Diagnostics diagnostics() { return backend().diagnostics(); }
  /// Free-surface z of a swl gauge [m] at the current state, through the backend's gauges.
  double swl(const Gauge& g) {
    backend().set_gauges({g});
    backend().measure_gauges();
    return backend().readings().at(0).value[2];
  }
};

class CpuBackend : public TestBackend {
 public:
  explicit CpuBackend(const Case& c) : sim_(c, SimulationOptions{2}) {}
  Backend& backend() override { return sim_; }
  void interact() override {
    const StepContext ctx{sim_.time(), sim_.next_dt(), Stage::predictor};
    sim_.move_boundaries(ctx);
    sim_.sort_into_cells();
    sim_.boundary_state(ctx);
    sim_.interact(ctx);
  }
  Simulation& sim() { return sim_; }

 private:
  Simulation sim_;
};

class CudaBackend : public TestBackend {
 public:
  explicit CudaBackend(const Case& c, CudaOptions o = {}) : sim_(c, o) {}
  Backend& backend() override { return sim_; }
  void interact() override { sim_.interact(); }
  CudaSimulation& sim() { return sim_; }

 private:
  CudaSimulation sim_;
};

inline std::unique_ptr<TestBackend> make_backend(const std::string& name, const Case& c) {
  if (name == "cuda") return std::make_unique<CudaBackend>(c);
  return std::make_unique<CpuBackend>(c);
}

/// run_case on the CUDA backend with options `co`.
/// Steps case c on the CPU (2 threads) and the CUDA backend (options o) side by side:
/// compare(cpu, gpu, steps, tol) after one step (tol 1e-4) and after 20 (tol 1e-3); the first
/// dt and the time after 20 steps agree within 1e-6 relative (dt from float reductions).
template <class Compare>
void one_and_twenty_steps(const Case& c, const CudaOptions& o, Compare&& compare) {
  Simulation cpu(c, SimulationOptions{2});
  CudaSimulation gpu(c, o);
  const double dtc = cpu.step(), dtg = gpu.step();
  EXPECT_NEAR(dtg, dtc, 1e-6 * dtc);
  compare(cpu, gpu, 1, 1e-4);
  for (int k = 1; k < 20; ++k) {
    cpu.step();
    gpu.step();
  }
  EXPECT_NEAR(gpu.time(), cpu.time(), 1e-6 * cpu.time());
  compare(cpu, gpu, 20, 1e-3);
}

inline RunResult run_cuda(const Case& c, const RunOptions& o, const CudaOptions& co) {
  CudaSimulation sim(c, co);
  return run_case(c, o, sim);
}

}  // namespace wavetank::solver::testing
