// The reduced heave decay test (data/decay/README.md): the buoy of the seed (a
// sphere of R = 3.08 cm, 60.78 g) released 2 cm above its equilibrium in a 0.32 m tank of
// 0.1 m of water (data/decay/decay_ci.xml, dp = 0.0105 m, 5.9 particles across), 0.8 s on the
// CPU backend, its heave analysed as `wavetank decay` does, against the floating-sphere heave
// theory (Hulme 1982 added mass and radiation damping, wavetheory/sphere.hpp).
//
// The bound on the damped period is set a priori by the resolution, not by a run: the SPH
// waterline of a body made of particles is known to about half a particle spacing, so the
// waterplane radius r_wl carries an error of dp/2, the hydrostatic stiffness C = rho g pi r_wl^2
// one of dp / r_wl, and the period (T ~ C^-1/2) one of dp / (2 r_wl): 17 % here. The recorded
// runs at 8 and 15 particles across (data/decay/README.md) are the accuracy checks; this one
// guards the coupling (a wrong sign, a missing weight or a lost moment fails it by far: the
// buoy then sinks, flies or does not oscillate) in a CI-sized run.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <string>

#include "wavetank/analysis/decay.hpp"
#include "wavetank/analysis/readers.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/run.hpp"
#include "wavetank/wavetheory/sphere.hpp"

namespace {

namespace fs = std::filesystem;
namespace sv = wavetank::solver;
namespace an = wavetank::analysis;

constexpr double kRadius = 0.030795;  // buoy radius R [m] (REFERENCE.md)
constexpr double kMass = 0.06078;     // buoy mass [kg]
constexpr double kLift = 0.02;        // released this far above equilibrium [m] (seed sec. 6.3)

TEST(Decay, ReducedTankHeaveAgainstSphereTheory) {
  const sv::Case c = sv::read_case(std::string(WAVETANK_SOURCE_DIR) + "/data/decay/decay_ci.xml");
  ASSERT_EQ(c.floatings.size(), 1u);
  const fs::path out = fs::temp_directory_path() / ("wavetank-decay-" + std::to_string(::getpid()));
  fs::remove_all(out);
  sv::RunOptions o;
  o.out = out;
  o.t_max = 0.8;  // four extrema: enough for a damped-sine fit
  o.snapshots = false;
  o.threads = 2;
  const sv::RunResult r = sv::run_case(c, o);
  EXPECT_EQ(r.diagnostics.excluded(), 0u);

  const an::TimeSeries ts = an::read_csv((out / "bodies.csv").string());
  const an::Channel& z = ts.channel("z(mk50) [m]");
  const an::Signal heave{ts.time, z.values};
  const an::DecayResult d = an::analyse_decay(heave);
  const auto th = wavetank::wavetheory::floating_sphere_heave(kRadius, kMass, c.constants.rho0);

  const double r_wl = std::sqrt(th.waterplane_area / std::acos(-1.0));  // waterplane radius [m]
  const double bound = c.dp / (2.0 * r_wl) * th.damped_period;
  std::printf(
      "[decay] dp %.4g m, %.1f across: T_d %.4f s (theory %.4f s, bound +-%.4f s), "
      "zeta %.3f (theory %.3f), rest %.4f m (expected %.4f m)\n",
      c.dp, 2.0 * kRadius / c.dp, d.damped_period, th.damped_period, bound, d.damping_ratio,
      th.damping_ratio, d.equilibrium, c.floatings[0].centre[2] - kLift);
  EXPECT_NEAR(d.damped_period, th.damped_period, bound);
  // Under-damped and damped: radiation and viscosity take energy, not more than critical.
  EXPECT_GT(d.damping_ratio, 0.0);
  EXPECT_LT(d.damping_ratio, 0.5);
  // The rest level: the released centre minus the lift, to within the lattice's dp.
  EXPECT_NEAR(d.equilibrium, c.floatings[0].centre[2] - kLift, c.dp);
  fs::remove_all(out);
}

}  // namespace
