// Numerical faults of a GPU run (label gpu; skipped without a CUDA device): the CPU's fault
// tests (faults/fault_cases.hpp: the same cases, the same expectations, the same messages)
// on run_case over the CUDA backend, and the exclusion record buffer of the device overflowing
// without a record lost.
#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "../faults/fault_cases.hpp"
#include "backend.hpp"
#include "wavetank/solver/cuda_backend.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::test::faults;
using wavetank::solver::testing::run_cuda;

namespace {

FaultBackend cuda(CudaOptions co = {}, const std::string& name = "cuda") {
  FaultBackend b;
  b.name = name;
  b.run = [co](const Case& c, const RunOptions& o) { return run_cuda(c, o, co); };
  b.checkpoint = [co](const Case& c, const fs::path& out, std::uint64_t& steps, std::size_t& live) {
    CudaSimulation s(c, co);
    std::ifstream f(out / "checkpoint.bin", std::ios::binary);
    s.load(f);
    steps = s.diagnostics().steps;
    live = s.state().size();
  };
  // A non-finite step leaves the device state past the last good step: no checkpoint of it.
  b.checkpoint_after_nan = false;
  return b;
}

}  // namespace

TEST(GpuNumericalFaults, ExcludedParticlesAreRecordedAndTheRunGoesOn) {
  WT_REQUIRE_CUDA();
  excluded_particles_are_recorded(cuda());
}

TEST(GpuNumericalFaults, PartsOutMaxStopsNamingTheLastParticleAndSavesEverything) {
  WT_REQUIRE_CUDA();
  parts_out_max_stops(cuda());
}

TEST(GpuNumericalFaults, AnEstimateBelowDtMinForLongerThanTheSoundCrossingStops) {
  WT_REQUIRE_CUDA();
  dt_streak_stops(cuda());
}

TEST(GpuNumericalFaults, AnEstimateBelowTheStabilityBoundStopsAtOnce) {
  WT_REQUIRE_CUDA();
  dt_unstable_stops(cuda());
}

TEST(GpuNumericalFaults, ABriefTouchOfDtMinIsClampedAndTheRunGoesOn) {
  WT_REQUIRE_CUDA();
  brief_dt_min_goes_on(cuda());
}

TEST(GpuNumericalFaults, ANaNStopsNamingTheParticleAndWritesTheOutputs) {
  WT_REQUIRE_CUDA();
  nan_stops(cuda());
}

TEST(GpuNumericalFaults, ExcludedCsvOfAResumedRunEqualsTheUninterruptedOne) {
  WT_REQUIRE_CUDA();
  excluded_csv_resumes(cuda());
}

// A record buffer of one: step 1 excludes particles 10 and 12 (density 1200 kg/m^3 above
// RhopOutMax = 1100), one more than it holds, so the batch ends there and the host finds the
// other in the particle arrays; the three leavers follow one per step. excluded.csv holds all
// five with their step, time and reason, as with the default buffer.
TEST(GpuNumericalFaults, AFullRecordBufferLosesNoRecord) {
  WT_REQUIRE_CUDA();
  Case c = three_leavers();
  c.parameters.rho_out_max = 1100.0;
  c.particles.density[10] = c.particles.density[12] = 1200.0;
  CudaOptions one;
  one.excluded_capacity = 1;
  const FaultBackend small = cuda(one, "cuda_capacity1"), normal = cuda();
  const fs::path a = fresh(small, "overflow"), b = fresh(normal, "overflow");
  const RunResult r = small.run(c, options(a, 0.12));
  normal.run(c, options(b, 0.12));
  EXPECT_EQ(r.diagnostics.excluded_density, 2u);
  EXPECT_EQ(r.diagnostics.excluded_position, 3u);
  auto rows = csv_rows(a / "excluded.csv");
  ASSERT_EQ(rows.size(), 6u);
  // Step 1: 10 and 12, in either order (the device's); then 3, 1, 0 as they leave.
  std::vector<std::string> first{rows[1][2], rows[2][2]};
  std::sort(first.begin(), first.end());
  EXPECT_EQ(first, (std::vector<std::string>{"10", "12"}));
  for (int k = 1; k <= 2; ++k) {
    EXPECT_EQ(rows[std::size_t(k)][1], "1");
    EXPECT_EQ(rows[std::size_t(k)][3], "density");
    EXPECT_NEAR(std::stod(rows[std::size_t(k)][0]), kDtIni, 1e-12);
    EXPECT_NEAR(std::stod(rows[std::size_t(k)][10]), 1200.0, 1e-6);
  }
  EXPECT_EQ(rows[3][2], "3");
  EXPECT_EQ(rows[4][2], "1");
  EXPECT_EQ(rows[5][2], "0");
  for (std::size_t k = 3; k <= 5; ++k) EXPECT_EQ(rows[k][3], "position");
  // The same rows as the default buffer's run (which holds them all), up to step 1's order.
  auto sorted = [](std::vector<std::vector<std::string>> v) {
    std::sort(v.begin() + 1, v.end());
    return v;
  };
  EXPECT_EQ(sorted(rows), sorted(csv_rows(b / "excluded.csv")));
}
