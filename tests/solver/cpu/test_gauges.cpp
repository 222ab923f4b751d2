// The gauges honour the thresholds a case gives them (<masslimit> of a swl gauge, <distlimit>
// of a maxz gauge; DualSPHysics's JGaugeSwl / JGaugeMaxZ), with DualSPHysics's defaults
// otherwise: checked on the initial state of a water column (no step), where the interpolated
// mass falls monotonically through the free surface and the column's edge is a known distance
// from the gauge.
#include <gtest/gtest.h>

#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/gauges.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;

namespace {

Case column() {
  TankSpec t;
  t.dp = 0.02;
  t.tank = {1.0, 0.0, 0.6};
  t.fluid = {0.5, 0.0, 0.3};  // x from 0 to 0.5 m, z from 0 to 0.3 m
  return make_tank_case(t);
}

}  // namespace

TEST(Gauges, SwlHonoursItsMassLimit) {
  const Case c = column();
  const Simulation sim(c, SimulationOptions{1});
  Gauge g;
  g.type = Gauge::Type::swl;
  g.point0 = {0.25, 0.0, 0.1};
  g.point2 = {0.25, 0.0, 0.5};
  g.dp_search = 0.002;
  const double m = c.constants.massfluid;
  const double z_default = measure_swl(sim, g)[2];
  EXPECT_NEAR(swl_mass_limit(c, g), 0.4 * m, 1e-15);  // 2D default
  g.mass_limit = 0.4 * m;                             // the default, given explicitly
  EXPECT_NEAR(measure_swl(sim, g)[2], z_default, 1e-12);
  g.mass_limit = 0.8 * m;  // more mass needed: the surface is found lower
  const double z_high = measure_swl(sim, g)[2];
  EXPECT_LT(z_high, z_default - 0.1 * c.dp);
  g.mass_limit = 0.1 * m;
  EXPECT_GT(measure_swl(sim, g)[2], z_default + 0.1 * c.dp);
  // The column's top lattice row is at 0.29 m; the threshold moves the surface around it.
  EXPECT_NEAR(z_default, 0.3, c.dp);
}

TEST(Gauges, MaxzHonoursItsDistanceLimit) {
  const Case c = column();
  const Simulation sim(c, SimulationOptions{1});
  Gauge g;
  g.type = Gauge::Type::maxz;
  g.point0 = {0.545, 0.0, 0.0};  // 0.055 m from the column's last fluid node (x = 0.49 m)
  g.point2 = {0.545, 0.0, 0.6};
  ASSERT_GT(2.0 * c.constants.h, 0.056);  // the default radius reaches the column
  EXPECT_NEAR(measure_maxz(sim, g), 0.29, 1e-9);
  g.dist_limit = 0.02;  // does not reach it: no fluid, point0's z
  EXPECT_NEAR(measure_maxz(sim, g), 0.0, 1e-12);
  g.dist_limit = 0.06;
  EXPECT_NEAR(measure_maxz(sim, g), 0.29, 1e-9);
}
