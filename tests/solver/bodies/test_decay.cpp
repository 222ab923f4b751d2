// The heave decay test of the nanoCIEM buoy, reduced for CI (data/decay/decay_ci.xml: a 0.33 m
// tank, 0.1 m of water, 6 particles across the buoy; the seed's full tank is the recorded run
// of data/decay/README.md). The buoy, released 2 cm above its equilibrium, oscillates with the
// damped period of a floating sphere: Hulme (1982) added mass and radiation damping give
// T_d = 0.3425 s for R = 0.0308 m, 60.78 g (wavetheory/sphere, `wavetank sphere`), and the
// experiment 0.334 s (seed sec. 6.3).
// Bound, 8 %: at 6 particles across, the drawn sphere's waterplane radius is known to about
// dp/2 (its hydrostatic stiffness rho g pi r^2 to 2 dp / R = 2 x 0.0103 / 0.0308, but averaged
// over the heave amplitude of 2 cm, about +-3 % in T ~ 1/sqrt(k)), and the 0.33 m tank's walls,
// 2.7 buoy diameters away, reflect part of the radiated wave back within the first periods
// (a few % on the added mass). The seed's own SPH run was 4.8 % above the experiment at finer
// resolution.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "wavetank/analysis/decay.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank;

TEST(DecayTest, ReducedTankDampedPeriodNearTheory) {
  const solver::Case c =
      solver::read_case(std::string(WAVETANK_SOURCE_DIR) + "/data/decay/decay_ci.xml");
  ASSERT_EQ(c.floatings.size(), 1u);
  solver::Simulation sim(c, solver::SimulationOptions{2});
  analysis::Signal heave;
  double next = 0.0;
  while (sim.time() < 1.0) {
    sim.step();
    if (sim.time() >= next) {
      heave.t.push_back(sim.time());
      heave.x.push_back(sim.bodies().state(0).centre.z);
      next += 0.002;
    }
  }
  const double z0 = c.floatings[0].centre[2];
  // It fell from its release height and came back up: a real oscillation, not a drift.
  double zmin = z0;
  for (double z : heave.x) zmin = std::min(zmin, z);
  EXPECT_LT(zmin, z0 - 0.025);
  const analysis::DecayResult r = analysis::analyse_decay(heave);
  const double theory = 0.3425, experiment = 0.334;
  EXPECT_NEAR(r.damped_period, theory, 0.08 * theory) << "damped period " << r.damped_period;
  EXPECT_NEAR(r.damped_period, experiment, 0.08 * experiment);
  EXPECT_GT(r.damping_ratio, 0.0);
  EXPECT_LT(r.damping_ratio, 0.5);
  // The rest level: the sphere's equilibrium, 2 cm below the release, within 2 mm (dp / 5).
  EXPECT_NEAR(r.equilibrium, z0 - 0.02, 0.002);
  EXPECT_EQ(sim.diagnostics().excluded(), 0u);
}
