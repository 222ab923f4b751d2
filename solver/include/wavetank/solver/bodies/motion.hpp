// Imposed motions of boundary particles (DualSPHysics <motion> and <wavepaddles>): the rigid
// motion from the rest pose (rotation and translation) and its velocity at time t, evaluated
// exactly (not integrated), so that a paddle follows its law without drift.
#pragma once

#include "wavetank/solver/case/case.hpp"
#include "wavetank/solver/physics/imposed_motion.hpp"

namespace wavetank::solver {

/// A rigid motion at one time, about the motion's centre c = Motion::axis_point (fixed): the
/// particle at rest position p goes to x = c + R (p - c) + displacement, with velocity
/// u = angular_velocity x (x - c - displacement) + velocity (physics/imposed_motion.hpp's
/// place_rigid). A translation has R = I; a turn about a fixed axis through c (a flap,
/// mvrot) has displacement 0; a chain of both (DualSPHysics's <motion>) the composition.
struct MotionSample {
  Vec3 displacement{};       ///< d: of the centre c, from the rest position [m]
  Vec3 velocity{};           ///< v = dd/dt, of the point at c + d [m/s]
  physics::Quat rotation{};  ///< R from the rest pose, unit quaternion (w, x, y, z) [-]
  Vec3 angular_velocity{};   ///< omega, case axes [rad/s]
};

/// The angle [rad] of s's rotation about the unit axis k, in (-pi, pi], for a rotation
/// about k (a turn about another axis has a part this does not show).
double turn_angle(const MotionSample& s, const Vec3& k);

/// s as the host+device form of physics/imposed_motion.hpp, about the centre c [m].
physics::RigidMotion rigid_motion(const MotionSample& s, const Vec3& c);

/// The motion at time t [s]: zero before `start`; held at its last displacement with zero
/// velocity after `start + duration` (duration < 0 or 0: until the end) and after `finish`.
/// chain: its movements one after the other, each from where the last left the boundary
/// (DualSPHysics's JMotionObj::ProcesTime): each movement's transform, about its axis as
/// written (case axes, not moved by the earlier movements), applies after those before it,
/// T(t) = S_k(t - t_k) ... S_1 S_0; an mvcir* translates the boundary by the travel of its
/// own <ref> round its axis, a ref that stays where the movement's last run left it.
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

/// sample_motion(m, t) plus the correction c (a translation along m.piston_dir).
MotionSample sample_motion(const Motion& m, double t, const MotionCorrection& c);

}  // namespace wavetank::solver
