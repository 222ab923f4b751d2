// Checkpoints of the CUDA backend (label gpu): a run saved after 30 steps and restored into a
// new CudaSimulation continues bitwise as the uninterrupted run (the same device, build and
// step sequence: the expectation is equality, no tolerance); a damaged or foreign file is
// refused with an error, never loaded.
#include <sstream>
#include <string>

#include "backend.hpp"
#include "wavetank/solver/case_builder.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;

namespace {

Case small_flume() {
  FlumeSpec f;
  f.dp = 0.02;
  return make_flume_case(f);
}

}  // namespace

TEST(GpuCheckpoint, RestoredRunContinuesBitwise) {
  WT_REQUIRE_CUDA();
  const Case c = small_flume();
  CudaSimulation a(c);
  a.advance(30);
  std::stringstream ck;
  a.save(ck);
  a.advance(40);
  CudaSimulation b(c);
  b.load(ck);
  EXPECT_EQ(b.diagnostics().steps, 30u);
  b.advance(40);
  EXPECT_EQ(a.diagnostics().steps, b.diagnostics().steps);
  EXPECT_NEAR(a.time(), b.time(), 0.0);  // bitwise continuation is the claim
  const ParticleState sa = a.state(), sb = b.state();
  ASSERT_EQ(sa.size(), sb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < sa.size(); ++i)
    if (sa.id[i] != sb.id[i] || sa.x[i] != sb.x[i] || sa.z[i] != sb.z[i] || sa.vx[i] != sb.vx[i] ||
        sa.vz[i] != sb.vz[i] || sa.rho[i] != sb.rho[i])
      ++differ;
  EXPECT_EQ(differ, 0u);
  // Without the restore, b would be at step 40 (the step counts above), and the state
  // compared is the one 40 steps after the checkpoint, not the checkpoint itself.
  EXPECT_GT(a.time(), 0.0);
}

// Verlet (StepAlgorithm 1; VerletSteps 7, so that the checkpoint falls inside a cycle): the
// previous step's velocities and densities (by id) and the step counter come back with the
// state, so the restored run is again the uninterrupted one, bitwise.
TEST(GpuCheckpoint, RestoredVerletRunContinuesBitwise) {
  WT_REQUIRE_CUDA();
  Case c = small_flume();
  c.parameters.step = StepAlgorithm::verlet;
  c.parameters.verlet_steps = 7;
  CudaSimulation a(c);
  a.advance(30);
  std::stringstream ck;
  a.save(ck);
  a.advance(40);
  CudaSimulation b(c);
  b.load(ck);
  b.advance(40);
  EXPECT_EQ(a.diagnostics().steps, b.diagnostics().steps);
  EXPECT_NEAR(a.time(), b.time(), 0.0);
  const ParticleState sa = a.state(), sb = b.state();
  ASSERT_EQ(sa.size(), sb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < sa.size(); ++i)
    if (sa.id[i] != sb.id[i] || sa.x[i] != sb.x[i] || sa.z[i] != sb.z[i] || sa.vx[i] != sb.vx[i] ||
        sa.vz[i] != sb.vz[i] || sa.rho[i] != sb.rho[i] || sa.vxm1[i] != sb.vxm1[i] ||
        sa.rhom1[i] != sb.rhom1[i])
      ++differ;
  EXPECT_EQ(differ, 0u);
}

TEST(GpuCheckpoint, DamagedOrForeignFilesAreRefused) {
  WT_REQUIRE_CUDA();
  const Case c = small_flume();
  CudaSimulation a(c);
  a.advance(5);
  std::stringstream ck;
  a.save(ck);
  const std::string good = ck.str();
  auto refused = [&](const std::string& bytes, const char* what) {
    CudaSimulation b(c);
    std::stringstream in(bytes);
    bool threw = false;
    try {
      b.load(in);
    } catch (const std::runtime_error& e) {
      threw = true;
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    EXPECT_TRUE(threw) << what;
  };
  std::string flipped = good;
  flipped[good.size() / 2] = char(flipped[good.size() / 2] ^ 0x5a);
  refused(flipped, "checksum");
  refused(good.substr(0, good.size() - 9), "truncated");
  refused("WTSIMCK1" + good.substr(8), "bad magic");  // the CPU's format before the common one
  // Another case (other dp): the header names it.
  FlumeSpec f;
  f.dp = 0.025;
  CudaSimulation other(make_flume_case(f));
  std::stringstream in(good);
  EXPECT_THROW(other.load(in), std::runtime_error);
}
