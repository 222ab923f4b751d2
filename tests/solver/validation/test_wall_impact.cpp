// A blob of water thrown onto a dry floor (6 x 6 x 6 particles in 3D, 6 x 6 in 2D, dp = 6.5 mm
// as the coarse 3D buoy cases, coefh 1.5, five boundary layers, 1.5 m/s downwards from 2 cm
// above the floor): a solid wall is impermeable, so no fluid particle may cross the wall's
// surface, the plane half a dp above the top layer of boundary particles (z = 0 here), during
// the impact and the spreading that follows (0.1 s).
//
// mDBC with the boundary velocity 0 (DualSPHysics's SlipMode 1, the seed's) fails this in 3D:
// the same blob reaches z = -0.85 dp (DBC: +0.81 dp; mDBC in 2D: +0.28 dp), into the windows
// between four top-layer particles: the mechanism of the coarse 3D flume's floor leak
// (docs/solver.md, "Known problems"). It is not tested here as if it passed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;

namespace {

/// The lowest fluid particle's z over the run, in units of dp (the wall surface is z = 0).
double lowest_fluid_z(BoundaryMethod boundary, bool two_d) {
  TankSpec t;
  t.two_d = two_d;
  t.dp = 0.0065;
  t.coefh = 1.5;
  t.layers = 5;
  t.tank = {0.13, two_d ? 0.0 : 0.13, 0.12};
  t.fluid = {6 * t.dp, two_d ? 0.0 : 6 * t.dp, 6 * t.dp};
  t.boundary = boundary;
  t.hydrostatic_init = false;
  Case c = make_tank_case(t);
  c.constants.hswl = 0.13;  // the speed of sound of the flume's depth
  resolve_constants(c);
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    if (c.particles.kind[i] != ParticleKind::fluid) continue;
    Vec3& p = c.particles.position[i];
    p[0] += 0.045;
    if (!two_d) p[1] += 0.045;
    p[2] += 0.02;
    c.particles.velocity[i] = {0.0, 0.0, -1.5};
    c.particles.density[i] = c.constants.rho0;
  }
  Simulation sim(c, SimulationOptions{2});
  double zmin = std::numeric_limits<double>::infinity();
  while (sim.time() < 0.1) {
    sim.step();
    const ParticleState& s = sim.state();
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == ParticleKind::fluid) zmin = std::min(zmin, s.z[i]);
  }
  EXPECT_EQ(sim.diagnostics().excluded(), 0u);
  return zmin / t.dp;
}

}  // namespace

TEST(WallImpact, DbcFloorStopsABlobIn3D) {
  EXPECT_GT(lowest_fluid_z(BoundaryMethod::dbc, false), 0.0);
}

TEST(WallImpact, DbcFloorStopsABlobIn2D) {
  EXPECT_GT(lowest_fluid_z(BoundaryMethod::dbc, true), 0.0);
}

TEST(WallImpact, MdbcFloorStopsABlobIn2D) {
  EXPECT_GT(lowest_fluid_z(BoundaryMethod::mdbc, true), 0.0);
}
