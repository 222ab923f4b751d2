// The moored floating box of the GPU mooring tests (test_gpu_moorings.cpp, and the host-node
// test test_moorings_host.cpp): the 2D floating box of tests/solver/bodies/floating_box.hpp,
// released with a heave velocity and a pitch rate, held by one taut line from the tank floor
// to its lower face, off its centre (so that the line also pitches it): EA = 500 N, 4 segments
// of l_s = 0.0275 m, stretched 9 % (T ~ 45 N, a quarter of the box's weight).
#pragma once

#include <memory>

#include "../bodies/floating_box.hpp"
#include "wavetank/solver/mooring/mooring_config.hpp"

namespace wavetank::solver::testing {

inline constexpr double kHeave = -0.05;  // [m/s]
inline constexpr double kPitch = 0.5;    // [rad/s]
inline constexpr double kEA = 500.0;     // [N]
inline constexpr double kLength = 0.11;  // unstretched [m] (span 0.12 m)
inline constexpr int kSegments = 4;
inline constexpr double kArm = 0.05;  // fairlead x offset from the centre [m]
inline constexpr double kSegmentStiffness = kEA / (kLength / kSegments);  // [N/m]

inline Case moored_box() {
  Case c = floating_box_case(kHeave, kPitch);
  // The same float inputs on both backends (the GPU stores velocity and density in float).
  for (auto& r : c.particles.density) r = double(float(r));
  const FloatingDef& f = c.floatings[0];
  const double bottom = f.centre[2] - 0.5 * kBoxNz * kBoxDp;  // the box's lower face [m]
  auto m = std::make_shared<mooring::MooringConfig>();
  m->source = "moored box (test)";
  m->env.gravity = 9.81;
  m->env.rho_w = 1000.0;
  m->env.water_depth = kBoxDepth;  // seabed at z = 0, the tank floor
  m->env.free_surface = kBoxDepth;
  m->env.dt_m = 1e-4;
  m->env.dt_m_auto = true;
  m->bodies.push_back({f.mkbound, f.centre, -1.0});
  mooring::LineConfig l;
  l.name = "line 0";
  l.props.ea = kEA;
  l.props.diameter = 0.002;
  l.props.mass_per_length = 0.005;
  l.props.length = kLength;
  l.props.segments = kSegments;
  l.anchor = {f.centre[0] + kArm, 0.0, 0.0};
  l.fairlead = {f.centre[0] + kArm, 0.0, bottom};
  l.body_ref = f.mkbound;
  m->lines.push_back(l);
  c.moorings = m;
  return c;
}

}  // namespace wavetank::solver::testing
