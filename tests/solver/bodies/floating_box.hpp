// A 2D floating box in a tank of still water (mDBC, the seed's formulation), shared by the
// buoyancy test (test_buoyancy.cpp) and the GPU tests of floating bodies: the box of density
// 500 kg/m^3 cut out of the water at its analytic equilibrium draft (half submerged), with an
// optional initial heave velocity [m/s] and pitch rate [rad/s] so that a short run moves it.
#pragma once

#include "wavetank/solver/case_builder.hpp"

namespace wavetank::solver::testing {

constexpr double kBoxDp = 0.01;
constexpr double kBoxDepth = 0.2;        // still water [m]
constexpr int kBoxNx = 21, kBoxNz = 16;  // body particles across and up

inline Case floating_box_case(double heave_velocity = 0.0, double pitch_rate = 0.0) {
  TankSpec t;
  t.dp = kBoxDp;
  t.tank = {0.6, 0.0, 0.4};
  t.fluid = {0.6, 0.0, kBoxDepth};
  t.boundary = BoundaryMethod::mdbc;
  t.coefh = 1.5;
  Case c = make_tank_case(t);
  const double dp = kBoxDp;
  const double x0 = 0.3 - 0.5 * (kBoxNx - 1) * dp;                     // columns on the lattice
  const double z0 = kBoxDepth - (kBoxNz / 2 - 0.5) * dp;               // lowest body row
  const double lo_x = x0 - 0.5 * dp, hi_x = x0 + (kBoxNx - 0.5) * dp;  // the body's surface
  const double lo_z = z0 - 0.5 * dp, hi_z = z0 + (kBoxNz - 0.5) * dp;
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
  for (int ix = 0; ix < kBoxNx; ++ix)
    for (int iz = 0; iz < kBoxNz; ++iz) {
      const Vec3 p{x0 + ix * dp, 0.0, z0 + iz * dp};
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
  const double area = kBoxNx * dp * kBoxNz * dp;  // per metre of width [m^2]
  f.mass = 500.0 * area;
  f.particle_mass = c.constants.massbound;
  f.centre = {0.3, 0.0, 0.5 * (lo_z + hi_z)};
  const double w = kBoxNx * dp, hgt = kBoxNz * dp;
  f.inertia = {Vec3{f.mass * hgt * hgt / 12, 0, 0}, Vec3{0, f.mass * (w * w + hgt * hgt) / 12, 0},
               Vec3{0, 0, f.mass * w * w / 12}};
  f.translation_free = {true, false, true};
  f.rotation_free = {false, true, false};
  f.velocity = {0.0, 0.0, heave_velocity};
  f.omega = {0.0, pitch_rate, 0.0};
  c.floatings.push_back(f);
  c.parameters.time_max = 1.0;
  return c;
}

}  // namespace wavetank::solver::testing
