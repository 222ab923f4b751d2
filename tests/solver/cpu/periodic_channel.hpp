// A 3D channel of still water, periodic in y (DualSPHysics's YPeriodicInc*): walls in x and a
// floor, none at the y ends; every fluid particle starts with the current v_y [m/s]. Shared by
// the CPU test (test_periodic.cpp) and the GPU one (gpu/test_gpu_periodic.cpp), with the test
// body both backends run: water that flows out through one y end comes back through the
// other, so with a uniform current no particle is excluded, the fluid count is conserved,
// every particle stays in the period, and the water stays level (the swl gauge next to the
// period's end reads the depth of the middle within dp/2), as a wall-less direction must.
#pragma once

#include <gtest/gtest.h>

#include "../gpu/backend.hpp"
#include "wavetank/solver/case_builder.hpp"

namespace wavetank::solver::testing {

inline Case periodic_channel(double v_y) {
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

/// Runs c (periodic_channel(0.5)) to t = 0.15 s: 0.075 m of travel across the period's end.
inline void expect_current_through_the_period(TestBackend& b, const Case& c) {
  const std::size_t n0 = b.state().fluid_count();
  while (b.time() < 0.15) b.step();
  EXPECT_EQ(b.diagnostics().excluded(), 0u);
  const ParticleState s = b.state();
  EXPECT_EQ(s.fluid_count(), n0);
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
  EXPECT_NEAR(b.swl(end), b.swl(mid), 0.5 * c.dp);
}

}  // namespace wavetank::solver::testing
