// Imposed motions of boundary particles (DualSPHysics <motion> and <wavepaddles><piston>):
// the displacement from the rest position and the velocity at time t, evaluated exactly
// (not integrated), so that a piston follows its law without drift.
#pragma once

#include "wavetank/solver/case/case.hpp"

namespace wavetank::solver {

struct MotionSample {
  Vec3 displacement{};  ///< from the rest position [m]
  Vec3 velocity{};      ///< [m/s]
  /// A turning paddle (a flap): the angle about the motion's axis from the rest position
  /// [rad], right-handed about Motion::axis_dir, and its rate [rad/s]; the particle at
  /// rest position p goes to c + R(angle) (p - c) + displacement, with velocity
  /// angular_velocity axis x (x - c) + velocity (c = Motion::axis_point).
  double angle = 0.0;
  double angular_velocity = 0.0;
};

/// The motion at time t [s]: zero before `start`; held at its last displacement with zero
/// velocity after `start + duration` (duration < 0 or 0: until the end) and after `finish`.
/// chain: its movements one after the other, each from where the last left the boundary.
/// piston_wave: Madsen (1971) second-order (or Biesel first-order) piston stroke from
/// wavetheory's madsen_from_height, along piston_dir, with DualSPHysics's linear ramp.
/// paddle_law: the law's X(t) along piston_dir (piston) or as a flap's angle
/// atan(X / hinge_depth) with rate V hinge_depth / (hinge_depth^2 + X^2) (flap).
/// Throws std::invalid_argument for a motion type without data.
MotionSample sample_motion(const Motion& m, double t);

/// A correction the run driver adds to a piston's law (active absorption, awas.hpp): for
/// t > t0 a displacement along the motion's piston_dir of x0 + u0 s + a s^2 / 2 with
/// s = min(t - t0, span), continued at the velocity reached (u0 + a span) after t0 + span.
/// The default adds nothing.
struct MotionCorrection {
  double t0 = 0.0;    ///< [s]
  double x0 = 0.0;    ///< displacement at t0 [m]
  double u0 = 0.0;    ///< velocity at t0 [m/s]
  double a = 0.0;     ///< acceleration over [t0, t0 + span] [m/s^2]
  double span = 0.0;  ///< [s]
  /// Displacement [m] and velocity [m/s] along piston_dir at t [s].
  double displacement(double t) const;
  double velocity(double t) const;
};

/// sample_motion(m, t) plus the correction c (along m.piston_dir; a turning motion takes none).
MotionSample sample_motion(const Motion& m, double t, const MotionCorrection& c);

}  // namespace wavetank::solver
