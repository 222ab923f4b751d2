// A floating box in still water (2D, mDBC, the seed's formulation), placed at its analytic
// equilibrium draft (density 500 kg/m^3: half submerged). Archimedes: held still, the fluid's
// vertical force on it balances its weight within 1 %, and there is no net horizontal force or
// moment (symmetry); released, it stays at rest (heave within a tenth of its draft).
#include <gtest/gtest.h>

#include <cmath>

#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;

namespace {

constexpr double kDp = 0.01;
constexpr double kDepth = 0.2;     // still water [m]
constexpr int kNx = 21, kNz = 16;  // body particles across and up

/// The tank of make_tank_case with a floating box of density 500 cut out of the water: its
/// particles on the fluid lattice, its lower half (4 rows) below the still-water surface.
Case floating_box_case() {
  TankSpec t;
  t.dp = kDp;
  t.tank = {0.6, 0.0, 0.4};
  t.fluid = {0.6, 0.0, kDepth};
  t.boundary = BoundaryMethod::mdbc;
  t.coefh = 1.5;
  Case c = make_tank_case(t);
  const double x0 = 0.3 - 0.5 * (kNx - 1) * kDp;     // body particle columns, lattice (i+1/2) dp
  const double z0 = kDepth - (kNz / 2 - 0.5) * kDp;  // lowest body row
  const double lo_x = x0 - 0.5 * kDp, hi_x = x0 + (kNx - 0.5) * kDp;  // the body's surface
  const double lo_z = z0 - 0.5 * kDp, hi_z = z0 + (kNz - 0.5) * kDp;
  InitialParticles out;
  auto keep = [&](std::size_t i) {
    out.position.push_back(c.particles.position[i]);
    out.velocity.push_back(c.particles.velocity[i]);
    out.density.push_back(c.particles.density[i]);
    out.kind.push_back(c.particles.kind[i]);
    out.mk.push_back(c.particles.mk[i]);
    out.normal.push_back(c.particles.normal[i]);
  };
  for (std::size_t i = 0; i < c.particles.size(); ++i)
    if (c.particles.kind[i] != ParticleKind::fluid) keep(i);
  FloatingDef f;
  f.mkbound = 50;
  f.first = out.size();
  for (int ix = 0; ix < kNx; ++ix)
    for (int iz = 0; iz < kNz; ++iz) {
      const Vec3 p{x0 + ix * kDp, 0.0, z0 + iz * kDp};
      // mDBC normal: to the nearest face of the body's surface (the ghost node beyond it).
      const double d[4] = {p[0] - lo_x, hi_x - p[0], p[2] - lo_z, hi_z - p[2]};
      int k = 0;
      for (int q = 1; q < 4; ++q)
        if (d[q] < d[k]) k = q;
      const Vec3 n = k == 0   ? Vec3{-d[0], 0, 0}
                     : k == 1 ? Vec3{d[1], 0, 0}
                     : k == 2 ? Vec3{0, 0, -d[2]}
                              : Vec3{0, 0, d[3]};
      out.position.push_back(p);
      out.velocity.push_back({0, 0, 0});
      out.density.push_back(c.constants.rho0);
      out.kind.push_back(ParticleKind::floating);
      out.mk.push_back(c.mk_bound_first + f.mkbound);
      out.normal.push_back(n);
    }
  f.count = out.size() - f.first;
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    if (c.particles.kind[i] != ParticleKind::fluid) continue;
    const Vec3& p = c.particles.position[i];
    if (p[0] > lo_x && p[0] < hi_x && p[2] > lo_z) continue;  // inside the body
    keep(i);
  }
  c.particles = out;
  // Density 500 kg/m^3 over the body's area (kNx dp x kNz dp per metre of width).
  const double area = kNx * kDp * kNz * kDp;
  f.mass = 500.0 * area;
  f.particle_mass = c.constants.massbound;
  f.centre = {0.3, 0.0, 0.5 * (lo_z + hi_z)};
  const double w = kNx * kDp, hgt = kNz * kDp;
  f.inertia = {Vec3{f.mass * hgt * hgt / 12, 0, 0}, Vec3{0, f.mass * (w * w + hgt * hgt) / 12, 0},
               Vec3{0, 0, f.mass * w * w / 12}};
  f.translation_free = {true, false, true};
  f.rotation_free = {false, true, false};
  c.floatings.push_back(f);
  c.parameters.time_max = 1.0;
  return c;
}

}  // namespace

TEST(Buoyancy, FloatingBoxAtItsDraftBalancesItsWeightAndStaysAtRest) {
  Case c = floating_box_case();
  c.parameters.ft_pause = 0.4;  // held still while the fluid settles
  Simulation sim(c, SimulationOptions{2});
  const double weight = c.floatings[0].mass * 9.81;
  double fz = 0.0, fx = 0.0, my = 0.0;
  int n = 0;
  while (sim.time() < 0.4) {
    sim.step();
    if (sim.time() > 0.25) {
      const BodyLoads& l = sim.bodies().loads(0);
      fz += l.fluid_force.z;
      fx += l.fluid_force.x;
      my += l.fluid_moment.y;
      ++n;
    }
  }
  ASSERT_GT(n, 100);
  fz /= n;
  fx /= n;
  my /= n;
  EXPECT_NEAR(fz, weight, 0.01 * weight) << "buoyancy " << fz << " N/m, weight " << weight;
  EXPECT_NEAR(fx, 0.0, 0.01 * weight);
  EXPECT_NEAR(my, 0.0, 0.01 * weight * kNx * kDp);
  const double z_rest = sim.bodies().state(0).centre.z;
  double z_dev = 0.0;
  while (sim.time() < 0.7) {
    sim.step();
    z_dev = std::max(z_dev, std::abs(sim.bodies().state(0).centre.z - z_rest));
  }
  const double draft = 0.5 * kNz * kDp;
  EXPECT_LT(z_dev, 0.1 * draft) << "heave away from the rest position";
  EXPECT_EQ(sim.diagnostics().excluded(), 0u);
}
