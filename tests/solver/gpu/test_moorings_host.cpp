// The host node of the GPU's mooring lines (solver/cuda/moorings_host.hpp), run on the host
// (label unit: plain C++, no device): fed, step after step, with the records the device writes
// (t, dt, the step-start and the half-step body state), it must advance the lines and give
// the loads exactly as FloatingBodies::predictor/corrector do with the same body states (the
// CPU's coupling, bodies/floating.cpp, is the reference): the same line code on the same
// numbers, so the expectation is bitwise equality. The body of the moored box
// (moored_box.hpp) is advanced by FloatingBodies alone (no fluid: it falls under its weight
// and the line, and pitches), so that the lines see a moving fairlead. Also: a step the device
// does not run leaves everything as it is; a failure of the lines sets the stop flag, keeps
// the step-start load and is rethrown with its own type; a checkpoint restores exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "cuda/moorings_host.hpp"
#include "moored_box.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::cuda;
using namespace wavetank::solver::testing;

namespace {

std::size_t differ(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return std::max(a.size(), b.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i] ? 1 : 0;
  return n;
}

std::size_t differ(const physics::V3& a, const physics::V3& b) {
  return (a.x != b.x ? 1u : 0u) + (a.y != b.y ? 1u : 0u) + (a.z != b.z ? 1u : 0u);
}

/// The exchange records of one body, as moorings.cu lays them out in pinned memory.
struct Records {
  MooringStepIn in{};
  physics::RigidState states[2]{};
  MooringLoad load{};
  int stop = 0;
};

}  // namespace

TEST(MooringHost, StepsTheLinesAsTheCpuCorrector) {
  const Case c = moored_box();
  FloatingBodies cpu(c);       // the reference: the CPU's bodies and lines
  FloatingBodies mirror(cpu);  // the GPU's host mirror, a copy as CudaSimulation makes it
  Records r;
  MooringHost host;
  host.bind(mirror, &r.in, r.states, &r.load, &r.stop);
  ASSERT_TRUE(host.bound());
  const double dt = 7e-4;  // about the box case's SPH step [s]
  double t = 0.0;
  std::size_t bad = 0;
  for (int k = 0; k < 40; ++k) {
    const BodyState s0 = cpu.state(0);
    cpu.predictor(t, dt);
    // The predictor used the lines' load at the step's start: the host's slot 0.
    bad += differ(cpu.loads(0).mooring_force, r.load.force[0]);
    bad += differ(cpu.loads(0).mooring_moment, r.load.moment[0]);
    r.in = MooringStepIn{t, dt, 1, 0};
    r.states[0] = s0;
    r.states[1] = cpu.state(0);
    MooringHost::node(&host);
    // Simulation::step's call: the corrector's time t + dt/2, less dt/2.
    cpu.corrector((t + 0.5 * dt) - 0.5 * dt, dt);
    bad += differ(cpu.loads(0).mooring_force, r.load.force[1]);
    bad += differ(cpu.loads(0).mooring_moment, r.load.moment[1]);
    bad += differ(cpu.moorings()->state(), mirror.moorings()->state());
    t += dt;
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(r.stop, 0);
  EXPECT_NO_THROW(host.rethrow_failure());
  // The fairlead moved: the tension is not the initial one (the comparison is not trivial).
  const double t_now = cpu.moorings()->tensions()[0].fairlead;
  const double t_init = FloatingBodies(c).moorings()->tensions()[0].fairlead;
  EXPECT_GT(std::abs(t_now - t_init), 0.01 * t_init);
  EXPECT_GT(t_now, 0.0);
}

TEST(MooringHost, AStepThatDoesNotRunChangesNothing) {
  const Case c = moored_box();
  FloatingBodies mirror(c);
  Records r;
  MooringHost host;
  host.bind(mirror, &r.in, r.states, &r.load, &r.stop);
  const std::vector<double> before = host.checkpoint();
  r.in = MooringStepIn{0.0, 7e-4, 0, 0};  // Control::active = 0
  r.states[0] = r.states[1] = mirror.state(0);
  MooringHost::node(&host);
  EXPECT_EQ(differ(host.checkpoint(), before), 0u);
  EXPECT_EQ(r.stop, 0);
}

TEST(MooringHost, AFailureOfTheLinesStopsAndIsRethrown) {
  const Case c = moored_box();
  FloatingBodies mirror(c);
  Records r;
  MooringHost host;
  host.bind(mirror, &r.in, r.states, &r.load, &r.stop);
  const std::vector<double> lines = mirror.moorings()->state();
  r.in = MooringStepIn{0.0, -1.0, 1, 0};  // a step MooringSystem::step refuses (dt <= 0)
  r.states[0] = r.states[1] = mirror.state(0);
  MooringHost::node(&host);
  EXPECT_EQ(r.stop, 1);
  // The step completes with the step-start load; the lines did not move.
  EXPECT_EQ(differ(r.load.force[1], r.load.force[0]), 0u);
  EXPECT_EQ(differ(mirror.moorings()->state(), lines), 0u);
  EXPECT_THROW(host.rethrow_failure(), std::invalid_argument);
  // A restored checkpoint clears the failure.
  Records r2;
  FloatingBodies other(c);
  MooringHost fresh;
  fresh.bind(other, &r2.in, r2.states, &r2.load, &r2.stop);
  host.restore(fresh.checkpoint());
  EXPECT_EQ(r.stop, 0);
  EXPECT_NO_THROW(host.rethrow_failure());
}

TEST(MooringHost, CheckpointRestoresLinesAndLoadsExactly) {
  const Case c = moored_box();
  FloatingBodies a(c), b(c);
  Records ra, rb;
  MooringHost ha, hb;
  ha.bind(a, &ra.in, ra.states, &ra.load, &ra.stop);
  hb.bind(b, &rb.in, rb.states, &rb.load, &rb.stop);
  // Move a's lines: the fairlead sinking at 0.05 m/s for 10 steps.
  BodyState s = a.state(0);
  s.velocity = {0.0, 0.0, -0.05};
  for (int k = 0; k < 10; ++k) {
    ra.in = MooringStepIn{k * 7e-4, 7e-4, 1, 0};
    ra.states[0] = ra.states[1] = s;
    MooringHost::node(&ha);
    s.centre.z -= 0.05 * 7e-4;
  }
  const std::vector<double> ck = ha.checkpoint();
  ASSERT_GT(differ(ck, hb.checkpoint()), 0u);  // a moved, b did not
  hb.restore(ck);
  EXPECT_EQ(differ(hb.checkpoint(), ck), 0u);
  EXPECT_EQ(differ(b.moorings()->state(), a.moorings()->state()), 0u);
  // Another configuration's checkpoint is refused.
  Case plain = c;
  plain.moorings.reset();
  FloatingBodies none(plain);
  Records rn;
  MooringHost hn;
  hn.bind(none, &rn.in, rn.states, &rn.load, &rn.stop);
  EXPECT_FALSE(hn.bound());
  EXPECT_THROW(hn.restore(ck), std::runtime_error);
  EXPECT_THROW(ha.restore({}), std::runtime_error);
}
