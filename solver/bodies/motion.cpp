// Imposed boundary motions: DualSPHysics's movements and chains, the Madsen piston and the
// wavemaker laws, each evaluated exactly at t as a rigid motion (rotation and translation).
#include "wavetank/solver/bodies/motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "wavetank/wavetheory/madsen.hpp"
#include "wavetank/wavetheory/paddle_law.hpp"

namespace wavetank::solver {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;

using physics::Quat;
using physics::V3;

V3 v3(const Vec3& a) { return {a[0], a[1], a[2]}; }
Vec3 vec(V3 a) { return {a.x, a.y, a.z}; }

/// What a movement of a chain hands to the next (DualSPHysics's JMotionMovActive::NextMov:
/// an mvrectace or mvrotace/mvcirace without <velini>, or a sinusoid without <phase>, takes
/// its predecessor's Vel, VelAng, Phase or PhaseUni, which ConfigData sets only for the
/// movements that have one and leaves zero for the others).
struct Carry {
  Vec3 vel{};              ///< of an mvrect or mvrectace [m/s]
  double vel_ang = 0.0;    ///< of an mvrot, mvrotace, mvcir or mvcirace [rad/s]
  Vec3 phase{};            ///< of an mvrectsinu [rad]
  double phase_uni = 0.0;  ///< of an mvrotsinu or mvcirsinu [rad]
};

/// One movement tau [s] after its start, as a transform of case space: a turn R about the
/// point a, then a translation e: y = a + R (x - a) + e, with velocity
/// omega x (y - a - e) + de/dt.
struct Local {
  Quat q;
  V3 a, e, omega, e_rate;
  bool turns = false;      ///< a turn (R and omega may be other than I and 0)
  double cir_angle = 0.0;  ///< circular*: the angle its ref turned in this run [rad]
  V3 centre_moved;         ///< path_file: how far its centre moved in this run [m]
  Carry out;               ///< the hand-over state at tau
};

Local turn(const Motion& m, double angle, double rate) {
  Local l;
  const V3 k = v3(m.axis_dir);
  l.q = physics::qrotation(physics::scale(angle, k));
  l.a = v3(m.axis_point);
  l.omega = physics::scale(rate, k);
  l.turns = true;
  return l;
}

/// circular*: the translation that carries the ref round the axis (DualSPHysics
/// JMotionObj::ProcesTime, Circular*: p2 = MatrixRot(ang, axisp1, axisp2) p1, the boundary
/// moves by p2 - p1 and the ref stays at p2): from R(a0) r0 to R(a0 + angle) r0, r0 = ref -
/// axis point, a0 the angle of the movement's earlier runs (a loop).
Local circular(const Motion& m, double a0, double angle, double rate) {
  Local l;
  const V3 k = v3(m.cir_dir);
  const V3 r0 = physics::sub(v3(m.cir_ref), v3(m.cir_point));
  const V3 before = physics::qrotate(physics::qrotation(physics::scale(a0, k)), r0);
  const V3 now = physics::qrotate(physics::qrotation(physics::scale(a0 + angle, k)), r0);
  l.e = physics::sub(now, before);
  l.e_rate = physics::scale(rate, physics::cross(k, now));
  l.cir_angle = angle;
  return l;
}

/// The value [any unit] and rate [unit/s] at t of the rows `v` at times `tt`, linear between
/// them and held outside (DualSPHysics's JMotionMovActive::DfGetNewPos / DfGetNewAngXYZ).
void interpolate_rows(const std::vector<double>& tt, const std::vector<Vec3>& v, double t,
                      Vec3& value, Vec3& rate) {
  rate = {0.0, 0.0, 0.0};
  if (t <= tt.front()) {
    value = v.front();
    return;
  }
  if (t >= tt.back()) {
    value = v.back();
    return;
  }
  const std::size_t k = std::size_t(std::upper_bound(tt.begin(), tt.end(), t) - tt.begin());
  const double a = (t - tt[k - 1]) / (tt[k] - tt[k - 1]);
  for (int c = 0; c < 3; ++c) {
    value[c] = v[k - 1][c] + a * (v[k][c] - v[k - 1][c]);
    rate[c] = (v[k][c] - v[k - 1][c]) / (tt[k] - tt[k - 1]);
  }
}

/// M(a) of rot_adv_file / path_file (JMatrix4::MatrixRotate with DualSPHysics's
/// RotateXYZ, which applies it with intrinsic negated): R_e0(a1) R_e1(a2) R_e2(a3) for
/// <intrinsic> false, R_e2(a3) R_e1(a2) R_e0(a1) for true; and its angular velocity (case
/// axes) for the angle rates: sum over the factors F_k of F_1 ... F_k-1 (rate_k e_k).
Quat euler_rotation(const Motion& m, const Vec3& a, const Vec3& rate, V3* omega) {
  auto axis = [&](int k) {
    const char ch = m.euler_axes[std::size_t(k)];
    return ch == 'X' ? V3{1.0, 0.0, 0.0} : ch == 'Y' ? V3{0.0, 1.0, 0.0} : V3{0.0, 0.0, 1.0};
  };
  Quat q;
  V3 w{};
  for (int f = 0; f < 3; ++f) {
    const int k = m.euler_intrinsic ? 2 - f : f;
    const V3 e = axis(k);
    w = physics::add(w, physics::qrotate(q, physics::scale(rate[k], e)));
    q = physics::qmul(q, physics::qrotation(physics::scale(a[k], e)));
  }
  if (omega) *omega = w;
  return q;
}

/// rot_adv_file / path_file at file time tt[0] + tau (JMotionObj::ProcesTime, RotAdvFile and
/// RotTransFile: each step turns by M(a_new) M(a_last)^-1 about the centre, which a path
/// carries by its translation, so that from the rest pose x = c + M(a) M(a_0)^-1 (p - c) +
/// (pos - pos_0)).
Local euler_file(const Motion& m, double tau, V3 centre_shift) {
  const auto& tt = m.file_time;
  if (tt.size() < 2 || tt.size() != m.file_angles3.size() ||
      (m.type == Motion::Type::path_file && tt.size() != m.file_displacement.size()))
    throw std::invalid_argument("motion of mkbound " + std::to_string(m.mkbound) +
                                ": the motion file '" + m.file + "' gave no rows");
  const double tf = tt.front() + tau;
  Vec3 a, rate;
  interpolate_rows(tt, m.file_angles3, tf, a, rate);
  Local l;
  l.turns = true;
  l.a = physics::add(v3(m.axis_point), centre_shift);
  const Quat q0 = euler_rotation(m, m.file_angles3.front(), {}, nullptr);
  l.q =
      physics::qnormalised(physics::qmul(euler_rotation(m, a, rate, &l.omega), physics::qconj(q0)));
  if (m.type == Motion::Type::path_file) {
    Vec3 pos, vel;
    interpolate_rows(tt, m.file_displacement, tf, pos, vel);
    l.e = physics::sub(v3(pos), v3(m.file_displacement.front()));
    l.e_rate = v3(vel);
    l.centre_moved = l.e;
  }
  return l;
}

/// What a movement of a chain keeps from its earlier runs (a loop): an mvcir's ref and an
/// mvpathfile's centre stay where the last run left them (JMotionObj::ProcesTime moves
/// mv->Ref->P1 and mv->Center themselves).
struct Kept {
  double cir_angle = 0.0;  ///< [rad]
  V3 centre_shift;         ///< [m]
};

/// The movement m `tau` [s] after its start, from the hand-over state `in` and what it kept
/// from its earlier runs.
Local local_sample(const Motion& m, double tau, const Carry& in = {}, const Kept& kept = {}) {
  const double a0 = kept.cir_angle;
  Local l;
  switch (m.type) {
    case Motion::Type::chain:
      throw std::invalid_argument("motion of mkbound " + std::to_string(m.mkbound) +
                                  ": a chain inside a chain");
    case Motion::Type::circular:
      l = circular(m, a0, m.omega_rot * tau, m.omega_rot);
      l.out.vel_ang = m.omega_rot;
      break;
    case Motion::Type::circular_ace: {
      const double w0 = m.initial_given ? m.omega_rot : in.vel_ang;
      l = circular(m, a0, w0 * tau + 0.5 * m.rot_accel * tau * tau, w0 + m.rot_accel * tau);
      l.out.vel_ang = w0 + m.rot_accel * tau;
      break;
    }
    case Motion::Type::circular_sinusoidal: {
      const double w = kTwoPi * m.rot_frequency;
      const double ph = m.phase_given ? m.rot_phase : in.phase_uni;
      l = circular(m, a0, m.rot_amplitude * (std::sin(w * tau + ph) - std::sin(ph)),
                   m.rot_amplitude * w * std::cos(w * tau + ph));
      l.out.phase_uni = ph + w * tau;
      break;
    }
    case Motion::Type::rect:
      l.e = physics::scale(tau, v3(m.lin_velocity));
      l.e_rate = v3(m.lin_velocity);
      l.out.vel = m.lin_velocity;
      break;
    case Motion::Type::rect_ace:
      for (int c = 0; c < 3; ++c) {
        const double v0 = m.initial_given ? m.lin_velocity[c] : in.vel[c];
        l.out.vel[c] = v0 + m.lin_accel[c] * tau;
      }
      {
        const V3 v0 = m.initial_given ? v3(m.lin_velocity) : v3(in.vel);
        l.e =
            physics::add(physics::scale(tau, v0), physics::scale(0.5 * tau * tau, v3(m.lin_accel)));
        l.e_rate = v3(l.out.vel);
      }
      break;
    case Motion::Type::rot_ace: {
      const double w0 = m.initial_given ? m.omega_rot : in.vel_ang;
      l = turn(m, w0 * tau + 0.5 * m.rot_accel * tau * tau, w0 + m.rot_accel * tau);
      l.out.vel_ang = w0 + m.rot_accel * tau;
      break;
    }
    case Motion::Type::rot_file: {
      const auto& tt = m.file_time;
      const auto& aa = m.file_angle;
      if (tt.size() < 2 || tt.size() != aa.size())
        throw std::invalid_argument("motion of mkbound " + std::to_string(m.mkbound) +
                                    ": the rotation file '" + m.file +
                                    "' gave no (time, angle) rows");
      const double tf = m.file_from_first_row ? tt.front() + tau : tau;
      double angle = 0.0, rate = 0.0;
      if (tf <= tt.front()) {
        angle = aa.front();
      } else if (tf >= tt.back()) {
        angle = aa.back();
      } else {
        const std::size_t k = std::size_t(std::upper_bound(tt.begin(), tt.end(), tf) - tt.begin());
        const double a = (tf - tt[k - 1]) / (tt[k] - tt[k - 1]);
        angle = aa[k - 1] + a * (aa[k] - aa[k - 1]);
        rate = (aa[k] - aa[k - 1]) / (tt[k] - tt[k - 1]);
      }
      if (m.file_from_first_row) angle -= aa.front();
      l = turn(m, angle, rate);
      break;
    }
    case Motion::Type::rot_adv_file:
    case Motion::Type::path_file:
      l = euler_file(m, tau, kept.centre_shift);
      break;
    case Motion::Type::none:
      break;
    case Motion::Type::rect_sinusoidal: {
      // x(tau) = A sin(2 pi f tau + phase) - A sin(phase): DualSPHysics mvrectsinu starts at
      // the rest position; its phase advances only where the amplitude is not zero.
      Vec3 e{}, rate{};
      for (int c = 0; c < 3; ++c) {
        const double w = kTwoPi * m.frequency[c];
        const double ph = m.phase_given ? m.phase[c] : in.phase[c];
        e[c] = m.amplitude[c] * (std::sin(w * tau + ph) - std::sin(ph));
        rate[c] = m.amplitude[c] * w * std::cos(w * tau + ph);
        l.out.phase[c] = m.amplitude[c] != 0.0 ? ph + w * tau : ph;
      }
      l.e = v3(e);
      l.e_rate = v3(rate);
      break;
    }
    case Motion::Type::file: {
      const auto& tt = m.file_time;
      if (tt.empty() || tt.size() != m.file_displacement.size())
        throw std::invalid_argument("motion of mkbound " + std::to_string(m.mkbound) +
                                    ": the motion file '" + m.file +
                                    "' gave no (time, displacement) rows");
      Vec3 e{}, rate{};
      interpolate_rows(tt, m.file_displacement, m.file_from_first_row ? tt.front() + tau : tau, e,
                       rate);
      l.e = v3(e);
      if (m.file_from_first_row) l.e = physics::sub(l.e, v3(m.file_displacement.front()));
      l.e_rate = v3(rate);
      break;
    }
    case Motion::Type::piston_wave: {
      const auto p = wavetheory::madsen_from_height(m.wave_height, m.wave_period, m.depth,
                                                    m.wave_phase, m.ramp, m.wave_order >= 2);
      const double e = wavetheory::madsen_displacement(p, tau);
      const double v = wavetheory::madsen_velocity(p, tau);
      const double norm = std::sqrt(physics::dot(v3(m.piston_dir), v3(m.piston_dir)));
      if (!(norm > 0.0))
        throw std::invalid_argument("wavepaddles piston of mkbound " + std::to_string(m.mkbound) +
                                    ": pistondir is the zero vector");
      l.e = physics::scale(e / norm, v3(m.piston_dir));
      l.e_rate = physics::scale(v / norm, v3(m.piston_dir));
      break;
    }
    case Motion::Type::rotation:
      l = turn(m, m.omega_rot * tau, m.omega_rot);
      l.out.vel_ang = m.omega_rot;
      break;
    case Motion::Type::rot_sinusoidal: {
      const double w = kTwoPi * m.rot_frequency;
      const double ph = m.phase_given ? m.rot_phase : in.phase_uni;
      l = turn(m, m.rot_amplitude * (std::sin(w * tau + ph) - std::sin(ph)),
               m.rot_amplitude * w * std::cos(w * tau + ph));
      l.out.phase_uni = ph + w * tau;
      break;
    }
    case Motion::Type::paddle_law: {
      if (!m.law)
        throw std::invalid_argument("motion of mkbound " + std::to_string(m.mkbound) + " (" +
                                    m.paddle + ") has no wave law");
      const double x = m.law->position(tau), v = m.law->velocity(tau);
      if (m.turns) {
        // The still-water point of the flap, l above the hinge, moves by X horizontally.
        const double hl = m.hinge_depth;
        l = turn(m, std::atan2(x, hl), v * hl / (hl * hl + x * x));
        break;
      }
      const double norm = std::sqrt(physics::dot(v3(m.piston_dir), v3(m.piston_dir)));
      l.e = physics::scale(x / norm, v3(m.piston_dir));
      l.e_rate = physics::scale(v / norm, v3(m.piston_dir));
      break;
    }
  }
  return l;
}

/// The movement l applied after the pose s (about the centre c): with r = c + d - a,
/// d' = R_l r - (c - a) + e, R' = R_l R, omega' = omega_l, v' = omega_l x R_l r + de/dt.
/// A translation (R_l = I) adds e to d exactly whatever a is.
MotionSample compose(const Local& l, const MotionSample& s, V3 c) {
  if (!l.turns) {
    MotionSample out = s;
    out.displacement = vec(physics::add(v3(s.displacement), l.e));
    out.angular_velocity = {0.0, 0.0, 0.0};
    out.velocity = vec(l.e_rate);
    return out;
  }
  const V3 r = physics::sub(physics::add(c, v3(s.displacement)), l.a);
  const V3 rr = physics::qrotate(l.q, r);
  MotionSample out;
  out.displacement = vec(physics::add(physics::sub(rr, physics::sub(c, l.a)), l.e));
  out.rotation = physics::qnormalised(physics::qmul(l.q, s.rotation));
  out.angular_velocity = vec(l.omega);
  out.velocity = vec(physics::add(physics::cross(l.omega, rr), l.e_rate));
  return out;
}

MotionSample at_rest(MotionSample s) {
  s.velocity = {0.0, 0.0, 0.0};
  s.angular_velocity = {0.0, 0.0, 0.0};
  return s;
}

/// A chain of movements (DualSPHysics's JMotionObj::ProcesTime: each movement continues from
/// where the last left the boundary, for its duration, then hands over to its next): walked
/// from the first. A chain that loops (next pointing back) runs until the end of the run.
MotionSample chain_sample(const Motion& m, double tau) {
  const V3 c = v3(m.axis_point);
  MotionSample acc;  // the pose at the current movement's start
  Carry in;
  std::vector<Kept> kept(m.segments.size());
  double t0 = 0.0;
  int k = m.segments.empty() ? -1 : 0;
  // A bound on the walk: a loop of movements of zero duration would never end.
  for (std::size_t guard = 0; k >= 0 && guard < 100000000; ++guard) {
    const std::size_t ks = std::size_t(k);
    const Motion& seg = m.segments[ks];
    const bool forever = !(seg.duration > 0.0);
    if (forever || tau < t0 + seg.duration)
      return compose(local_sample(seg, tau - t0, in, kept[ks]), acc, c);
    const Local end = local_sample(seg, seg.duration, in, kept[ks]);
    acc = compose(end, acc, c);
    kept[ks].cir_angle += end.cir_angle;
    kept[ks].centre_shift = physics::add(kept[ks].centre_shift, end.centre_moved);
    in = end.out;
    t0 += seg.duration;
    k = m.next[ks];
  }
  return at_rest(acc);  // the chain ended: the boundary stays where the last movement left it
}

MotionSample local_motion(const Motion& m, double tau) {
  if (m.type == Motion::Type::chain) return chain_sample(m, tau);
  return compose(local_sample(m, tau), MotionSample{}, v3(m.axis_point));
}

/// The motion at t [s] without <begin finish>: zero before the start, held after a bounded
/// duration.
MotionSample unclamped(const Motion& m, double t) {
  if (t <= m.start) return {};
  const bool bounded = m.duration > 0.0;
  if (bounded && t >= m.start + m.duration) return at_rest(local_motion(m, m.duration));
  return local_motion(m, t - m.start);
}

}  // namespace

MotionSample sample_motion(const Motion& m, double t) {
  if (m.finish && t >= *m.finish) return at_rest(unclamped(m, *m.finish));
  return unclamped(m, t);
}

double turn_angle(const MotionSample& s, const Vec3& k) {
  Quat q = s.rotation;
  if (q.w < 0.0) q = {-q.w, -q.x, -q.y, -q.z};
  return 2.0 * std::atan2(q.x * k[0] + q.y * k[1] + q.z * k[2], q.w);
}

physics::RigidMotion rigid_motion(const MotionSample& s, const Vec3& c) {
  physics::RigidMotion r;
  r.c = v3(c);
  r.q = s.rotation;
  r.d = v3(s.displacement);
  r.omega = v3(s.angular_velocity);
  r.v = v3(s.velocity);
  return r;
}

double MotionCorrection::displacement(double t) const {
  if (t <= t0) return x0 + u0 * (t - t0);
  const double s = std::min(t - t0, span), after = t - t0 - s;
  return x0 + u0 * s + 0.5 * a * s * s + (u0 + a * span) * after;
}

double MotionCorrection::velocity(double t) const {
  if (t <= t0) return u0;
  return u0 + a * std::min(t - t0, span);
}

MotionSample sample_motion(const Motion& m, double t, const MotionCorrection& c) {
  MotionSample s = sample_motion(m, t);
  if (c.x0 == 0.0 && c.u0 == 0.0 && c.a == 0.0) return s;
  const Vec3& d = m.piston_dir;
  const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double x = c.displacement(t), v = c.velocity(t);
  for (int k = 0; k < 3; ++k) {
    s.displacement[k] += x * d[k] / norm;
    s.velocity[k] += v * d[k] / norm;
  }
  return s;
}

}  // namespace wavetank::solver
