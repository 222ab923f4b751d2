// The 6-DoF integration of a floating body without fluid, against analytic solutions: free
// fall under gravity (constant acceleration: the symplectic scheme is exact), rotation under a
// constant torque about a principal axis (theta = alpha t^2 / 2), torque-free rotation of an
// asymmetric body (angular momentum L = I_w omega and kinetic energy are conserved), locked
// degrees of freedom, FtPause, and the particles following the body (x = c + R r, v = V + w x r).
#include <gtest/gtest.h>

#include <cmath>

#include "wavetank/solver/bodies/floating.hpp"

using namespace wavetank::solver;
using physics::V3;

namespace {

/// A case with one body of `mass` made of the given particles (no fluid), inertia and centre
/// computed as the reader does (mass spread evenly, centre the mean).
Case body_case(const std::vector<Vec3>& pts, double mass, Vec3 gravity = {0, 0, -9.81}) {
  Case c;
  c.constants.gravity = gravity;
  c.constants.massbound = 1.0;
  for (const Vec3& p : pts) {
    c.particles.position.push_back(p);
    c.particles.velocity.push_back({0, 0, 0});
    c.particles.density.push_back(1000.0);
    c.particles.kind.push_back(ParticleKind::floating);
    c.particles.mk.push_back(11 + 5);
    c.particles.normal.push_back({0, 0, 0});
  }
  FloatingDef d;
  d.mkbound = 5;
  d.mass = mass;
  d.particle_mass = 1.0;
  d.first = 0;
  d.count = pts.size();
  for (const Vec3& p : pts)
    for (std::size_t a = 0; a < 3; ++a) d.centre[a] += p[a] / double(pts.size());
  const double mp = mass / double(pts.size());
  for (const Vec3& p : pts) {
    Vec3 r{p[0] - d.centre[0], p[1] - d.centre[1], p[2] - d.centre[2]};
    const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b)
        d.inertia[a][b] += mp * ((a == b ? r2 : 0.0) - r[a] * r[b]);
  }
  c.floatings.push_back(d);
  return c;
}

ParticleState state_of(const Case& c) {
  ParticleState s = make_state(c);
  s.ax.assign(s.size(), 0.0);
  s.ay.assign(s.size(), 0.0);
  s.az.assign(s.size(), 0.0);
  return s;
}

/// One symplectic step of the bodies alone; `force` sets the particles' accelerations from the
/// state before each stage's reduction.
template <class F>
void step(FloatingBodies& b, ParticleState& s, double t, double dt, F&& force) {
  force(s);
  b.reduce(s);
  b.predictor(t, dt);
  b.place(s);
  force(s);
  b.reduce(s);
  b.corrector(t, dt);
  b.place(s);
}

const std::vector<Vec3> kCross = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

}  // namespace

TEST(RigidBody, FreeFallIsExact) {
  Case c = body_case(kCross, 2.0);
  c.floatings[0].velocity = {0.3, 0.0, 0.5};
  FloatingBodies b(c);
  ParticleState s = state_of(c);
  const double dt = 1e-3;
  double t = 0;
  for (int k = 0; k < 500; ++k, t += dt) step(b, s, t, dt, [](ParticleState&) {});
  const BodyState& st = b.state(0);
  EXPECT_NEAR(st.centre.x, 0.3 * t, 1e-12);
  EXPECT_NEAR(st.centre.z, 0.5 * t - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(st.velocity.z, 0.5 - 9.81 * t, 1e-12);
  // Every particle moved with the body and carries its velocity.
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3& p0 = c.particles.position[s.id[i]];
    EXPECT_NEAR(s.z[i], p0[2] + st.centre.z, 1e-12);
    EXPECT_NEAR(s.vz[i], st.velocity.z, 1e-12);
  }
}

TEST(RigidBody, ConstantTorqueAboutAPrincipalAxis) {
  // A couple of tangential accelerations in the x-y plane: M_z = sum r a_t m_p, F = 0.
  Case c = body_case(kCross, 3.0, {0, 0, 0});
  FloatingBodies b(c);
  ParticleState s = state_of(c);
  const double at = 0.7, mp = c.floatings[0].particle_mass;
  auto couple = [&](ParticleState& p) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double rx = p.x[i] - b.state(0).centre.x, ry = p.y[i] - b.state(0).centre.y;
      const double r = std::hypot(rx, ry);
      p.ax[i] = r > 1e-9 ? -at * ry / r : 0.0;
      p.ay[i] = r > 1e-9 ? at * rx / r : 0.0;
      p.az[i] = 0.0;
    }
  };
  const double Mz = 4.0 * 1.0 * at * mp;  // four particles at r = 1 in the plane
  const double Izz = 3.0 / 6.0 * 4.0;     // m_p(body) sum (x^2 + y^2)
  const double alpha = Mz / Izz;
  const double dt = 1e-3;
  double t = 0;
  for (int k = 0; k < 800; ++k, t += dt) step(b, s, t, dt, couple);
  const physics::Quat q = b.state(0).q;
  const double angle = 2.0 * std::atan2(q.z, q.w);
  EXPECT_NEAR(b.state(0).omega.z, alpha * t, 1e-9 * alpha * t);
  EXPECT_NEAR(angle, 0.5 * alpha * t * t, 1e-4 * 0.5 * alpha * t * t);
  EXPECT_NEAR(std::hypot(q.x, q.y), 0.0, 1e-12);
  EXPECT_NEAR(b.state(0).centre.x, 0.0, 1e-12);
}

TEST(RigidBody, TorqueFreeRotationConservesMomentumAndEnergy) {
  // An asymmetric body (three different principal moments) spinning about a skew axis:
  // omega precesses, L = R I R^T omega and E = omega.L / 2 stay constant (Goldstein sec. 5.6).
  const std::vector<Vec3> pts = {{1, 0, 0},  {-1, 0, 0}, {0, 2, 0},
                                 {0, -2, 0}, {0, 0, 3},  {0, 0, -3}};
  Case c = body_case(pts, 6.0, {0, 0, 0});
  c.floatings[0].omega = {1.0, 0.5, 0.3};
  FloatingBodies b(c);
  ParticleState s = state_of(c);
  auto L_E = [&](const BodyState& st) {
    const physics::M3 R = physics::rotation_matrix(st.q);
    const physics::M3 I0{{c.floatings[0].inertia[0][0], 0, 0},
                         {0, c.floatings[0].inertia[1][1], 0},
                         {0, 0, c.floatings[0].inertia[2][2]}};
    const V3 L = physics::mul(physics::rotate_tensor(R, I0), st.omega);
    return std::pair<V3, double>{L, 0.5 * physics::dot(st.omega, L)};
  };
  const auto [L0, E0] = L_E(b.state(0));
  const double dt = 2e-4;
  double t = 0;
  for (int k = 0; k < 20000; ++k, t += dt) step(b, s, t, dt, [](ParticleState&) {});
  const auto [L1, E1] = L_E(b.state(0));
  const double l0 = std::sqrt(physics::dot(L0, L0));
  EXPECT_NEAR(L1.x, L0.x, 1e-4 * l0);
  EXPECT_NEAR(L1.y, L0.y, 1e-4 * l0);
  EXPECT_NEAR(L1.z, L0.z, 1e-4 * l0);
  EXPECT_NEAR(E1, E0, 1e-4 * E0);
  // and the body did precess: omega is no longer its initial vector.
  EXPECT_GT(std::abs(b.state(0).omega.x - 1.0) + std::abs(b.state(0).omega.z - 0.3), 1e-2);
}

TEST(RigidBody, LockedDegreesOfFreedomAndFtPause) {
  Case c = body_case(kCross, 2.0);
  c.floatings[0].translation_free = {true, true, false};  // heave locked
  c.floatings[0].rotation_free = {false, false, true};
  c.floatings[0].omega = {1.0, 0.0, 0.0};  // locked axis: ignored
  c.parameters.ft_pause = 0.2;
  FloatingBodies b(c);
  ParticleState s = state_of(c);
  // A lateral push and a torque about x and z on the +x particle.
  auto push = [](ParticleState& p) {
    for (std::size_t i = 0; i < p.size(); ++i) p.ax[i] = p.ay[i] = p.az[i] = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.id[i] == 0) p.ay[i] = 1.0, p.az[i] = 1.0;
  };
  const double dt = 1e-3;
  double t = 0;
  for (int k = 0; k < 100; ++k, t += dt) step(b, s, t, dt, push);
  EXPECT_NEAR(b.state(0).centre.y, 0.0, 1e-15) << "held still during FtPause";
  EXPECT_NEAR(b.state(0).omega.x, 0.0, 1e-15);
  for (int k = 0; k < 300; ++k, t += dt) step(b, s, t, dt, push);
  const BodyState& st = b.state(0);
  EXPECT_GT(st.centre.y, 0.0);           // free sway
  EXPECT_NEAR(st.centre.z, 0.0, 1e-15);  // locked heave (despite gravity)
  EXPECT_NEAR(st.omega.x, 0.0, 1e-15);   // locked roll
  EXPECT_NEAR(st.omega.y, 0.0, 1e-15);   // locked pitch
  EXPECT_GT(std::abs(st.omega.z), 0.0);  // free yaw from the push at x = 1
}
