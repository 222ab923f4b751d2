// Where an imposed rigid motion puts a boundary particle, once for the CPU and the CUDA
// backends (STYLE.md item 1): a rotation R about a centre c and a translation d, from the
// particle's rest position p, with the velocity of the rigid motion there, and the same
// rotation of a vector (the particle's mDBC normal):
//   x = c + R (p - c) + d,      u = omega x (x - c - d) + v,      n = R n0
// with omega the angular velocity [rad/s] and v = dd/dt the velocity of the point that is at
// c + d [m/s]. R is held as a unit quaternion q = (w, x, y, z) (physics/rigid_body.hpp).
// Sources: Goldstein, Classical Mechanics (3rd ed.), sec. 4.6 (rigid-body velocity field);
// Shoemake (1985), "Animating rotation with quaternion curves", SIGGRAPH (quaternions);
// Sola, Deray and Atchuthan (2018), "A micro Lie theory for state estimation in robotics",
// arXiv:1812.01537, eq. (145)-(146) (the left Jacobian of SO(3) and its inverse).
#pragma once

#include <cmath>

#include "wavetank/solver/physics/hostdevice.hpp"
#include "wavetank/solver/physics/rigid_body.hpp"

namespace wavetank::solver::physics {

/// The pose and velocity of an imposed rigid motion at one time.
struct RigidMotion {
  V3 c;      ///< centre of the rotation, fixed in time [m]
  Quat q;    ///< rotation from the rest pose (unit) [-]
  V3 d;      ///< displacement of the centre [m]
  V3 omega;  ///< angular velocity, case axes [rad/s]
  V3 v;      ///< velocity of the point at c + d, dd/dt [m/s]
};

/// q v q*: the vector v (any unit) turned by the unit quaternion q.
WAVETANK_HD inline V3 qrotate(Quat q, V3 v) {
  const V3 u{q.x, q.y, q.z};
  const V3 t = scale(2.0, cross(u, v));
  return add(add(v, scale(q.w, t)), cross(u, t));
}

WAVETANK_HD inline Quat qconj(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }

/// The rotation vector [rad] of the unit quaternion q (the inverse of qrotation): its angle
/// in [0, pi] (q and -q are the same rotation).
WAVETANK_HD inline V3 rotation_vector(Quat q) {
  if (q.w < 0.0) q = {-q.w, -q.x, -q.y, -q.z};
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  // angle = 2 atan2(s, w); the factor angle / s tends to 2 / w as s -> 0.
  const double f = s < 1e-12 ? 2.0 / q.w : 2.0 * std::atan2(s, q.w) / s;
  return {f * q.x, f * q.y, f * q.z};
}

/// J_l^-1(phi) w: the rate of the rotation vector phi [rad] of exp(phi) whose angular velocity
/// (case axes) is w [rad/s] (Sola et al. 2018, eq. 146: J_l^-1 = I - [phi]x / 2 +
/// (1 / a^2 - (1 + cos a) / (2 a sin a)) [phi]x^2, a = |phi|; series below 1e-4 rad).
WAVETANK_HD inline V3 rotation_vector_rate(V3 phi, V3 w) {
  const double a2 = dot(phi, phi), a = std::sqrt(a2);
  const double k =
      a < 1e-4 ? 1.0 / 12.0 + a2 / 720.0 : 1.0 / a2 - (1.0 + std::cos(a)) / (2.0 * a * std::sin(a));
  const V3 pw = cross(phi, w);
  return add(sub(w, scale(0.5, pw)), scale(k, cross(phi, pw)));
}

/// The particle at rest position p [m] under the motion m: its position x [m] and velocity
/// u [m/s].
WAVETANK_HD inline void place_rigid(const RigidMotion& m, const double p[3], double x[3],
                                    double u[3]) {
  const V3 r = qrotate(m.q, V3{p[0] - m.c.x, p[1] - m.c.y, p[2] - m.c.z});
  const V3 w = add(cross(m.omega, r), m.v);
  x[0] = m.c.x + r.x + m.d.x;
  x[1] = m.c.y + r.y + m.d.y;
  x[2] = m.c.z + r.z + m.d.z;
  u[0] = w.x;
  u[1] = w.y;
  u[2] = w.z;
}

/// R n0: a vector of the boundary (its mDBC normal [m]) turned with it.
WAVETANK_HD inline void turn_normal(const RigidMotion& m, const double n0[3], double n[3]) {
  const V3 r = qrotate(m.q, V3{n0[0], n0[1], n0[2]});
  n[0] = r.x;
  n[1] = r.y;
  n[2] = r.z;
}

/// A motion table node (the CUDA backend's tables, sampled on the host): d [m], v [m/s], the
/// quaternion q (w, x, y, z) and omega [rad/s], at these offsets.
constexpr int kNodeD = 0, kNodeV = 3, kNodeQ = 6, kNodeOmega = 10, kNodeSize = 13;

WAVETANK_HD inline void write_node(const RigidMotion& m, double* node) {
  const double vals[kNodeSize] = {m.d.x, m.d.y, m.d.z, m.v.x,     m.v.y,     m.v.z,    m.q.w,
                                  m.q.x, m.q.y, m.q.z, m.omega.x, m.omega.y, m.omega.z};
  for (int k = 0; k < kNodeSize; ++k) node[k] = vals[k];
}

/// The motion a fraction s in [0, 1] of the way from node n0 to node n1, h [s] apart, about
/// the centre c [m]. The displacement is the cubic Hermite of (d, v) at both nodes; the
/// rotation is exp(phi(s)) R0, phi the cubic Hermite of the rotation vector from R0 with
/// phi(0) = 0, phi(1) = log(R1 R0^T), phi'(0) = h omega0 and phi'(1) = h J_l^-1(phi(1)) omega1
/// (the exact end rates, so a turn about a fixed axis is the Hermite of its angle, as a
/// scalar table would give); v and omega are linear between the nodes. Error bound: a cubic
/// Hermite's, max |f''''| h^4 / 384 for the displacement [m] and for the rotation vector
/// phi(t) of R(t) R0^T [rad] (zero for a constant rate about a fixed axis), hence at most
/// |p - c| times the latter in a particle's position; the linear rates err by max |f''| h^2 / 8.
WAVETANK_HD inline RigidMotion interpolate_nodes(const double* n0, const double* n1, double s,
                                                 double h, V3 c) {
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2.0 * s3 - 3.0 * s2 + 1.0, h10 = s3 - 2.0 * s2 + s;
  const double h01 = -2.0 * s3 + 3.0 * s2, h11 = s3 - s2;
  RigidMotion m;
  m.c = c;
  double d[3], v[3], w[3];
  for (int a = 0; a < 3; ++a) {
    d[a] = h00 * n0[kNodeD + a] + h10 * h * n0[kNodeV + a] + h01 * n1[kNodeD + a] +
           h11 * h * n1[kNodeV + a];
    v[a] = n0[kNodeV + a] + s * (n1[kNodeV + a] - n0[kNodeV + a]);
    w[a] = n0[kNodeOmega + a] + s * (n1[kNodeOmega + a] - n0[kNodeOmega + a]);
  }
  m.d = {d[0], d[1], d[2]};
  m.v = {v[0], v[1], v[2]};
  m.omega = {w[0], w[1], w[2]};
  const Quat q0{n0[kNodeQ], n0[kNodeQ + 1], n0[kNodeQ + 2], n0[kNodeQ + 3]};
  const Quat q1{n1[kNodeQ], n1[kNodeQ + 1], n1[kNodeQ + 2], n1[kNodeQ + 3]};
  const V3 w0{n0[kNodeOmega], n0[kNodeOmega + 1], n0[kNodeOmega + 2]};
  const V3 w1{n1[kNodeOmega], n1[kNodeOmega + 1], n1[kNodeOmega + 2]};
  const V3 phi1 = rotation_vector(qmul(q1, qconj(q0)));
  const V3 rate1 = rotation_vector_rate(phi1, w1);
  const V3 phi = add(scale(h01, phi1), add(scale(h10 * h, w0), scale(h11 * h, rate1)));
  m.q = qnormalised(qmul(qrotation(phi), q0));
  return m;
}

}  // namespace wavetank::solver::physics
