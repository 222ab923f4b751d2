// Builders of small mooring systems for the tests (no physics here).
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "wavetank/solver/mooring/mooring_config.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"

namespace mooring_test {

namespace mr = wavetank::solver::mooring;
using wavetank::solver::Vec3;

/// |a| [same unit as a].
inline double mag(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

/// Deep water (seabed far below), free surface far above: every node wet, no contact.
inline mr::MooringEnvironment deep_env() {
  mr::MooringEnvironment env;
  env.gravity = 9.81;
  env.rho_w = 1000.0;
  env.free_surface = 100.0;
  env.water_depth = 200.0;  // seabed at z = -100 m
  env.dt_m_auto = true;
  env.dt_m = 1.0;
  env.tmax_ic = 0.0;
  return env;
}

/// A line of diameter d whose mass per length makes it neutrally buoyant (no wet weight).
inline mr::LineProperties neutral_line(double ea, double length, int segments, double d = 0.004) {
  mr::LineProperties p;
  p.ea = ea;
  p.diameter = d;
  p.mass_per_length = 1000.0 * std::numbers::pi / 4.0 * d * d;
  p.length = length;
  p.segments = segments;
  p.ba = 0.0;
  p.can = 1.0;
  p.cat = 0.0;
  p.cdn = 0.0;
  p.cdt = 0.0;
  return p;
}

/// One body (ref 1, centre at the fairlead) and one line from anchor to fairlead.
inline mr::MooringConfig single_line(const mr::MooringEnvironment& env, const mr::LineProperties& p,
                                     const Vec3& anchor, const Vec3& fairlead) {
  mr::MooringConfig c;
  c.source = "test";
  c.env = env;
  c.bodies.push_back(mr::MooringBody{1, fairlead, -1.0});
  mr::LineConfig l;
  l.name = "line 0";
  l.props = p;
  l.anchor = anchor;
  l.fairlead = fairlead;
  l.body_ref = 1;
  c.lines.push_back(l);
  return c;
}

/// The grounded chain of the MoorDyn-C reference case (b) (data/grounded_chain_moordyn.txt):
/// 60 m of chain (d = 0.1 m, 100 kg/m, EA = 5e8 N, BA = -0.8) in 20 m of water, anchor on the
/// bed at (-55, 0, -20), fairlead at (0, 0, -5); seabed kBot = 3e6 Pa/m, cBot = 3e5 Pa s/m,
/// friction mu = 0.5 (fricDamp 200, statDynFricScale 1); dtM = 1e-4 s.
inline mr::MooringConfig reference_chain(int segments = 20) {
  mr::MooringEnvironment env;
  env.gravity = 9.81;
  env.rho_w = 1025.0;
  env.water_depth = 20.0;
  env.free_surface = 0.0;
  env.k_bot = 3.0e6;
  env.c_bot = 3.0e5;
  env.friction_coefficient = 0.5;
  env.fric_damp = 200.0;
  env.stat_dyn_fric_scale = 1.0;
  env.dt_m = 1e-4;
  env.dt_m_auto = false;
  env.tmax_ic = 0.0;
  mr::LineProperties p;
  p.ea = 5.0e8;
  p.diameter = 0.1;
  p.mass_per_length = 100.0;
  p.length = 60.0;
  p.segments = segments;
  p.ba = -0.8;
  p.cdn = 2.4;
  p.can = 1.0;
  p.cdt = 1.15;
  p.cat = 0.5;
  return single_line(env, p, {-55.0, 0.0, -20.0}, {0.0, 0.0, -5.0});
}

/// The body at rest at its initial centre.
inline std::vector<mr::BodyPose> rest_pose(const mr::MooringConfig& c) {
  std::vector<mr::BodyPose> p(c.bodies.size());
  for (std::size_t b = 0; b < p.size(); ++b) p[b].position = c.bodies[b].centre;
  return p;
}

}  // namespace mooring_test
