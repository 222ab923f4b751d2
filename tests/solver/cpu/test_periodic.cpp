// Periodic y (DualSPHysics's YPeriodicInc*; the seed's 3D flume): a 3D channel of still water
// with walls in x and a floor but none in y. Water that flows out through one y end comes back
// through the other: with a uniform current v_y across the period no particle is excluded, the
// fluid particle count and mass are conserved, every particle stays in the period, and the
// water stays level (the swl gauge at the period's ends reads the same depth as in the middle,
// within dp/2), as a wall-less direction must.
#include <gtest/gtest.h>

#include <cmath>

#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/gauges.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;

namespace {
Case periodic_channel(double v_y) {
  TankSpec t;
  t.two_d = false;
  t.dp = 0.02;
  t.coefh = 1.0;
  t.tank = {0.3, 0.3, 0.2};
  t.fluid = {0.3, 0.3, 0.1};
  Case c = make_tank_case(t);
  // Drop the walls at the y ends: keep boundary particles inside the period.
  InitialParticles out;
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    const Vec3& p = c.particles.position[i];
    if (c.particles.kind[i] != ParticleKind::fluid && (p[1] < 0.0 || p[1] > t.tank[1])) continue;
    out.position.push_back(p);
    out.velocity.push_back(c.particles.kind[i] == ParticleKind::fluid ? Vec3{0.0, v_y, 0.0}
                                                                      : Vec3{0.0, 0.0, 0.0});
    out.density.push_back(c.particles.density[i]);
    out.kind.push_back(c.particles.kind[i]);
    out.mk.push_back(c.particles.mk[i]);
    out.normal.push_back(c.particles.normal[i]);
  }
  c.particles = out;
  c.parameters.periodic[1] = true;
  c.parameters.domain_min = c.parameters.domain_max = {0, 0, 0};  // the particles' box
  return c;
}
}  // namespace

TEST(PeriodicY, CurrentThroughThePeriodLosesNothing) {
  const Case c = periodic_channel(0.5);
  Simulation sim(c, SimulationOptions{2});
  const std::size_t n0 = sim.state().fluid_count();
  while (sim.time() < 0.15) sim.step();  // 0.075 m of travel across the period's end
  EXPECT_EQ(sim.diagnostics().excluded(), 0u);
  EXPECT_EQ(sim.state().fluid_count(), n0);
  const ParticleState& s = sim.state();
  double vy = 0.0;
  std::size_t nf = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != ParticleKind::fluid) continue;
    EXPECT_GE(s.y[i], 0.0 - 1e-12);
    EXPECT_LT(s.y[i], 0.3 + 1e-12);
    vy += s.vy[i];
    ++nf;
  }
  // The current keeps going (only the floor's and walls' viscosity slows it).
  EXPECT_GT(vy / double(nf), 0.25);
  // Level water: the surface at y = 0.01 (next to the period's end) as at y = 0.15.
  Gauge end, mid;
  end.point0 = {0.15, 0.01, 0.0};
  end.point2 = {0.15, 0.01, 0.2};
  end.dp_search = 0.005;
  mid = end;
  mid.point0[1] = mid.point2[1] = 0.15;
  EXPECT_NEAR(measure_swl(sim, end)[2], measure_swl(sim, mid)[2], 0.5 * c.dp);
}

TEST(PeriodicY, UnsupportedAxesAndShiftsAreRefused) {
  Case c = periodic_channel(0.0);
  c.parameters.periodic_increment[1][2] = 0.01;
  EXPECT_THROW(Simulation{c}, std::invalid_argument);
  Case x = periodic_channel(0.0);
  x.parameters.periodic[0] = true;
  EXPECT_THROW(Simulation{x}, std::invalid_argument);
}
