// Numerical faults of a CPU run: the bodies and their expectations are
// fault_cases.hpp's, shared with the GPU tests (tests/solver/gpu/test_gpu_faults.cpp).
#include <fstream>

#include "fault_cases.hpp"
#include "wavetank/solver/run.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::test::faults;

namespace {

FaultBackend cpu() {
  FaultBackend b;
  b.name = "cpu";
  b.run = [](const Case& c, const RunOptions& o) { return run_case(c, o); };
  b.checkpoint = [](const Case& c, const fs::path& out, std::uint64_t& steps, std::size_t& live) {
    Simulation s(c);
    std::ifstream f(out / "checkpoint.bin", std::ios::binary);
    s.load(f);
    steps = s.diagnostics().steps;
    live = s.state().size();
  };
  b.checkpoint_after_nan = true;  // the step's start, restored
  return b;
}

}  // namespace

TEST(NumericalFaults, ExcludedParticlesAreRecordedAndTheRunGoesOn) {
  excluded_particles_are_recorded(cpu());
}

TEST(NumericalFaults, PartsOutMaxStopsNamingTheLastParticleAndSavesEverything) {
  parts_out_max_stops(cpu());
}

TEST(NumericalFaults, AnEstimateBelowDtMinForLongerThanTheSoundCrossingStops) {
  dt_streak_stops(cpu());
}

TEST(NumericalFaults, AnEstimateBelowTheStabilityBoundStopsAtOnce) { dt_unstable_stops(cpu()); }

TEST(NumericalFaults, ABriefTouchOfDtMinIsClampedAndTheRunGoesOn) { brief_dt_min_goes_on(cpu()); }

TEST(NumericalFaults, ANaNStopsNamingTheParticleAndSavesEverything) { nan_stops(cpu()); }

TEST(NumericalFaults, ExcludedCsvOfAResumedRunEqualsTheUninterruptedOne) {
  excluded_csv_resumes(cpu());
}
