// Rigid-body kinematics and dynamics of a floating body, one definition for the CPU and the
// CUDA backends (STYLE.md item 1). Orientation as a unit quaternion q = (w, x, y, z) mapping
// body axes to case axes; angular velocity omega in case axes [rad/s].
//   particle:    x_i = c + R(q) r_i,   v_i = V + omega x (x_i - c)
//   Euler:       I_w = R I_b R^T,      domega/dt = I_w^-1 (M - omega x I_w omega)
//   rotation:    q(t + dt) = exp(dt omega / 2) q(t) for omega constant over dt, with
//                exp(theta n / 2) = (cos(theta/2), sin(theta/2) n)
// Sources: Goldstein, Classical Mechanics (3rd ed.), sec. 4.6 and 5.5 (Euler's equations);
// Shoemake (1985), "Animating rotation with quaternion curves", SIGGRAPH (quaternion algebra).
#pragma once

#include <cmath>

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver::physics {

struct V3 {
  double x = 0, y = 0, z = 0;
};
struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
/// 3x3 matrix by rows.
struct M3 {
  V3 r0, r1, r2;
};

WAVETANK_HD inline V3 add(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
WAVETANK_HD inline V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
WAVETANK_HD inline V3 scale(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
WAVETANK_HD inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
WAVETANK_HD inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
WAVETANK_HD inline V3 mul(const M3& m, V3 v) { return {dot(m.r0, v), dot(m.r1, v), dot(m.r2, v)}; }

/// Hamilton product a b (apply b, then a).
WAVETANK_HD inline Quat qmul(Quat a, Quat b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

WAVETANK_HD inline Quat qnormalised(Quat q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

/// The rotation by the vector theta [rad] (axis theta/|theta|, angle |theta|).
WAVETANK_HD inline Quat qrotation(V3 theta) {
  const double a = std::sqrt(dot(theta, theta));
  if (a < 1e-300) return {};
  const double s = std::sin(0.5 * a) / a;
  return {std::cos(0.5 * a), s * theta.x, s * theta.y, s * theta.z};
}

/// R(q): body axes -> case axes.
WAVETANK_HD inline M3 rotation_matrix(Quat q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
}

/// Position [m] and velocity [m/s] of a point of the body with body-frame offset r [m].
struct RigidPoint {
  V3 x, v;
};
WAVETANK_HD inline RigidPoint rigid_point(V3 centre, V3 velocity, V3 omega, const M3& R, V3 r) {
  const V3 d = mul(R, r);
  return {add(centre, d), add(velocity, cross(omega, d))};
}

/// R A R^T.
WAVETANK_HD inline M3 rotate_tensor(const M3& R, const M3& A) {
  // (R A R^T)_ij = sum_kl R_ik A_kl R_jl
  const V3 Rc[3] = {R.r0, R.r1, R.r2};
  const V3 Ar[3] = {A.r0, A.r1, A.r2};
  double out[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double ri[3] = {Rc[i].x, Rc[i].y, Rc[i].z};
      const double rj[3] = {Rc[j].x, Rc[j].y, Rc[j].z};
      double s = 0;
      for (int k = 0; k < 3; ++k) {
        const double ak[3] = {Ar[k].x, Ar[k].y, Ar[k].z};
        for (int l = 0; l < 3; ++l) s += ri[k] * ak[l] * rj[l];
      }
      out[i][j] = s;
    }
  return {{out[0][0], out[0][1], out[0][2]},
          {out[1][0], out[1][1], out[1][2]},
          {out[2][0], out[2][1], out[2][2]}};
}

/// Solves A x = b for a symmetric positive 3x3 A by Cramer's rule; a zero row/column (a
/// locked or degenerate axis) gives 0 in that component.
WAVETANK_HD inline V3 solve3(const M3& A, V3 b) {
  const double det = dot(A.r0, cross(A.r1, A.r2));
  const double scale_ = dot(A.r0, A.r0) + dot(A.r1, A.r1) + dot(A.r2, A.r2);
  if (!(std::fabs(det) > 1e-30 * scale_ * std::sqrt(scale_))) return {};
  // x = (b . (r1 x r2), r0 . (b x r2), r0 . (r1 x b)) / det
  return {dot(b, cross(A.r1, A.r2)) / det, dot(A.r0, cross(b, A.r2)) / det,
          dot(A.r0, cross(A.r1, b)) / det};
}

WAVETANK_HD inline double component(V3 a, int i) { return i == 0 ? a.x : (i == 1 ? a.y : a.z); }
WAVETANK_HD inline V3 with_component(V3 a, int i, double v) {
  if (i == 0) a.x = v;
  if (i == 1) a.y = v;
  if (i == 2) a.z = v;
  return a;
}

/// Degrees of freedom of a body: free[i] for translation along / rotation about case axis i.
struct Dof {
  bool translation[3];
  bool rotation[3];
};

/// Zero in the locked components.
WAVETANK_HD inline V3 lock(V3 a, const bool free[3]) {
  for (int i = 0; i < 3; ++i)
    if (!free[i]) a = with_component(a, i, 0.0);
  return a;
}

/// Angular acceleration [rad/s^2] from Euler's equations in case axes, restricted to the free
/// rotation axes: I_w alpha = M - omega x I_w omega, with the locked axes' rows and columns
/// replaced by the identity and a zero right-hand side (their constraint moments take what
/// the free axes need). M [N m] about the centre, I_w [kg m^2], omega [rad/s].
WAVETANK_HD inline V3 angular_acceleration(const M3& I_w, V3 omega, V3 moment, const bool free[3]) {
  V3 b = sub(moment, cross(omega, mul(I_w, omega)));
  double A[3][3] = {{I_w.r0.x, I_w.r0.y, I_w.r0.z},
                    {I_w.r1.x, I_w.r1.y, I_w.r1.z},
                    {I_w.r2.x, I_w.r2.y, I_w.r2.z}};
  for (int i = 0; i < 3; ++i) {
    if (free[i]) continue;
    for (int j = 0; j < 3; ++j) A[i][j] = A[j][i] = (i == j ? 1.0 : 0.0);
    b = with_component(b, i, 0.0);
  }
  const M3 Ar{
      {A[0][0], A[0][1], A[0][2]}, {A[1][0], A[1][1], A[1][2]}, {A[2][0], A[2][1], A[2][2]}};
  return lock(solve3(Ar, b), free);
}

/// The kinematic state of a rigid body.
struct RigidState {
  V3 centre;    ///< centre of mass [m]
  V3 velocity;  ///< [m/s]
  V3 omega;     ///< angular velocity, case axes [rad/s]
  Quat q;       ///< orientation from t = 0
};

/// Linear and angular accelerations [m/s^2], [rad/s^2] of a body of mass m [kg] and body-frame
/// inertia I_b [kg m^2] in state s under force F [N] and moment M [N m] about its centre.
WAVETANK_HD inline void rigid_accelerations(double mass, const M3& I_b, const Dof& dof,
                                            const RigidState& s, V3 force, V3 moment, V3& a,
                                            V3& alpha) {
  a = lock(scale(1.0 / mass, force), dof.translation);
  const M3 I_w = rotate_tensor(rotation_matrix(s.q), I_b);
  alpha = angular_acceleration(I_w, s.omega, moment, dof.rotation);
}

/// Symplectic predictor of a rigid body (the fluid's scheme, DualSPHysics User Guide v5
/// eqs. 3.16-3.19): from the step-start state s0 with its accelerations, to t + dt/2.
WAVETANK_HD inline RigidState rigid_predictor(const RigidState& s0, V3 a, V3 alpha, double dt) {
  RigidState s;
  s.velocity = add(s0.velocity, scale(0.5 * dt, a));
  s.centre = add(s0.centre, scale(0.5 * dt, s0.velocity));
  s.omega = add(s0.omega, scale(0.5 * dt, alpha));
  s.q = qnormalised(qmul(qrotation(scale(0.5 * dt, s0.omega)), s0.q));
  return s;
}

/// Symplectic corrector: from s0 with the half-step accelerations, to t + dt; the rotation is
/// by the mean angular velocity over the step.
WAVETANK_HD inline RigidState rigid_corrector(const RigidState& s0, V3 a_half, V3 alpha_half,
                                              double dt) {
  RigidState s;
  s.velocity = add(s0.velocity, scale(dt, a_half));
  s.centre = add(s0.centre, scale(0.5 * dt, add(s0.velocity, s.velocity)));
  s.omega = add(s0.omega, scale(dt, alpha_half));
  s.q = qnormalised(qmul(qrotation(scale(0.5 * dt, add(s0.omega, s.omega))), s0.q));
  return s;
}

}  // namespace wavetank::solver::physics
