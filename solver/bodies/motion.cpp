// Imposed boundary motions: sinusoidal, tabulated and the Madsen piston.
#include "wavetank/solver/bodies/motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "wavetank/wavetheory/madsen.hpp"
#include "wavetank/wavetheory/paddle_law.hpp"

namespace wavetank::solver {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;

MotionSample chain_sample(const Motion& m, double tau);

/// circular*: the translation that turns cir_ref by `angle` [rad] (at `rate` [rad/s]) about
/// the axis (DualSPHysics JMotionObj, Circular*: the boundary moves by ref's displacement):
/// with r0 = ref - axis point and k the axis, d = R_k(angle) r0 - r0 (Rodrigues) and
/// v = rate k x R_k(angle) r0.
MotionSample circular_sample(const Motion& m, double angle, double rate) {
  const Vec3& k = m.cir_dir;
  const Vec3 r0{m.cir_ref[0] - m.cir_point[0], m.cir_ref[1] - m.cir_point[1],
                m.cir_ref[2] - m.cir_point[2]};
  const Vec3 kxr{k[1] * r0[2] - k[2] * r0[1], k[2] * r0[0] - k[0] * r0[2],
                 k[0] * r0[1] - k[1] * r0[0]};
  const double kr = k[0] * r0[0] + k[1] * r0[1] + k[2] * r0[2];
  const double c = std::cos(angle), sn = std::sin(angle);
  MotionSample s;
  Vec3 r{};
  for (int a = 0; a < 3; ++a) r[a] = r0[a] * c + kxr[a] * sn + k[a] * kr * (1.0 - c);
  const Vec3 kxrt{k[1] * r[2] - k[2] * r[1], k[2] * r[0] - k[0] * r[2], k[0] * r[1] - k[1] * r[0]};
  for (int a = 0; a < 3; ++a) {
    s.displacement[a] = r[a] - r0[a];
    s.velocity[a] = rate * kxrt[a];
  }
  return s;
}

/// The motion `tau` [s] after its start. v_in [m/s], w_in [rad/s]: the velocity the previous
/// movement of a chain ended with (rect_ace and rot_ace without <velini> start from it).
MotionSample local_sample(const Motion& m, double tau, const Vec3& v_in = {}, double w_in = 0.0) {
  MotionSample s;
  switch (m.type) {
    case Motion::Type::chain:
      return chain_sample(m, tau);
    case Motion::Type::circular:
      return circular_sample(m, m.omega_rot * tau, m.omega_rot);
    case Motion::Type::circular_ace:
      return circular_sample(m, m.omega_rot * tau + 0.5 * m.rot_accel * tau * tau,
                             m.omega_rot + m.rot_accel * tau);
    case Motion::Type::circular_sinusoidal: {
      const double w = kTwoPi * m.rot_frequency;
      return circular_sample(
          m, m.rot_amplitude * (std::sin(w * tau + m.rot_phase) - std::sin(m.rot_phase)),
          m.rot_amplitude * w * std::cos(w * tau + m.rot_phase));
    }
    case Motion::Type::rect:
      for (int c = 0; c < 3; ++c) {
        s.displacement[c] = m.lin_velocity[c] * tau;
        s.velocity[c] = m.lin_velocity[c];
      }
      break;
    case Motion::Type::rect_ace:
      for (int c = 0; c < 3; ++c) {
        const double v0 = m.initial_given ? m.lin_velocity[c] : v_in[c];
        s.displacement[c] = v0 * tau + 0.5 * m.lin_accel[c] * tau * tau;
        s.velocity[c] = v0 + m.lin_accel[c] * tau;
      }
      break;
    case Motion::Type::rot_ace: {
      const double w0 = m.initial_given ? m.omega_rot : w_in;
      s.angle = w0 * tau + 0.5 * m.rot_accel * tau * tau;
      s.angular_velocity = w0 + m.rot_accel * tau;
      break;
    }
    case Motion::Type::rot_file: {
      const auto& tt = m.file_time;
      const auto& aa = m.file_angle;
      if (tt.size() < 2 || tt.size() != aa.size())
        throw std::invalid_argument("motion of mkbound " + std::to_string(m.mkbound) +
                                    ": the rotation file '" + m.file +
                                    "' gave no (time, angle) rows");
      if (tau <= tt.front()) {
        s.angle = aa.front();
      } else if (tau >= tt.back()) {
        s.angle = aa.back();
      } else {
        const std::size_t k = std::size_t(std::upper_bound(tt.begin(), tt.end(), tau) - tt.begin());
        const double a = (tau - tt[k - 1]) / (tt[k] - tt[k - 1]);
        s.angle = aa[k - 1] + a * (aa[k] - aa[k - 1]);
        s.angular_velocity = (aa[k] - aa[k - 1]) / (tt[k] - tt[k - 1]);
      }
      break;
    }
    case Motion::Type::none:
      break;
    case Motion::Type::rect_sinusoidal:
      // x(tau) = A sin(2 pi f tau + phase) - A sin(phase): DualSPHysics mvrectsinu starts at
      // the rest position.
      for (int c = 0; c < 3; ++c) {
        const double w = kTwoPi * m.frequency[c];
        s.displacement[c] =
            m.amplitude[c] * (std::sin(w * tau + m.phase[c]) - std::sin(m.phase[c]));
        s.velocity[c] = m.amplitude[c] * w * std::cos(w * tau + m.phase[c]);
      }
      break;
    case Motion::Type::file: {
      const auto& tt = m.file_time;
      if (tt.empty() || tt.size() != m.file_displacement.size())
        throw std::invalid_argument("motion of mkbound " + std::to_string(m.mkbound) +
                                    ": the motion file '" + m.file +
                                    "' gave no (time, displacement) rows");
      if (tau <= tt.front()) {
        s.displacement = m.file_displacement.front();
        break;
      }
      if (tau >= tt.back()) {
        s.displacement = m.file_displacement.back();
        break;
      }
      const auto it = std::upper_bound(tt.begin(), tt.end(), tau);
      const std::size_t k = std::size_t(it - tt.begin());
      const double t0 = tt[k - 1], t1 = tt[k];
      const double a = (tau - t0) / (t1 - t0);
      for (int c = 0; c < 3; ++c) {
        const double d0 = m.file_displacement[k - 1][c], d1 = m.file_displacement[k][c];
        s.displacement[c] = d0 + a * (d1 - d0);
        s.velocity[c] = (d1 - d0) / (t1 - t0);
      }
      break;
    }
    case Motion::Type::piston_wave: {
      const auto p = wavetheory::madsen_from_height(m.wave_height, m.wave_period, m.depth,
                                                    m.wave_phase, m.ramp, m.wave_order >= 2);
      const double e = wavetheory::madsen_displacement(p, tau);
      const double v = wavetheory::madsen_velocity(p, tau);
      const double norm =
          std::sqrt(m.piston_dir[0] * m.piston_dir[0] + m.piston_dir[1] * m.piston_dir[1] +
                    m.piston_dir[2] * m.piston_dir[2]);
      if (!(norm > 0.0))
        throw std::invalid_argument("wavepaddles piston of mkbound " + std::to_string(m.mkbound) +
                                    ": pistondir is the zero vector");
      for (int c = 0; c < 3; ++c) {
        s.displacement[c] = e * m.piston_dir[c] / norm;
        s.velocity[c] = v * m.piston_dir[c] / norm;
      }
      break;
    }
    case Motion::Type::rotation:
      s.angle = m.omega_rot * tau;
      s.angular_velocity = m.omega_rot;
      break;
    case Motion::Type::rot_sinusoidal: {
      const double w = kTwoPi * m.rot_frequency;
      s.angle = m.rot_amplitude * (std::sin(w * tau + m.rot_phase) - std::sin(m.rot_phase));
      s.angular_velocity = m.rot_amplitude * w * std::cos(w * tau + m.rot_phase);
      break;
    }
    case Motion::Type::paddle_law: {
      if (!m.law)
        throw std::invalid_argument("motion of mkbound " + std::to_string(m.mkbound) + " (" +
                                    m.paddle + ") has no wave law");
      const double x = m.law->position(tau), v = m.law->velocity(tau);
      if (m.turns) {
        // The still-water point of the flap, l above the hinge, moves by X horizontally.
        const double l = m.hinge_depth;
        s.angle = std::atan2(x, l);
        s.angular_velocity = v * l / (l * l + x * x);
        break;
      }
      const double norm =
          std::sqrt(m.piston_dir[0] * m.piston_dir[0] + m.piston_dir[1] * m.piston_dir[1] +
                    m.piston_dir[2] * m.piston_dir[2]);
      for (int c = 0; c < 3; ++c) {
        s.displacement[c] = x * m.piston_dir[c] / norm;
        s.velocity[c] = v * m.piston_dir[c] / norm;
      }
      break;
    }
  }
  return s;
}
/// A chain of movements (DualSPHysics's JMotion: each movement continues from where the last
/// left the boundary, for its duration, then hands over to its next): walked from the first.
/// A chain that loops (next pointing back) runs until the end of the run.
MotionSample chain_sample(const Motion& m, double tau) {
  MotionSample acc;  // displacement and angle at the current movement's start
  Vec3 v_in{};
  double w_in = 0.0, t0 = 0.0;
  int k = m.segments.empty() ? -1 : 0;
  // A bound on the walk: a loop of movements of zero duration would never end.
  for (std::size_t guard = 0; k >= 0 && guard < 100000000; ++guard) {
    const Motion& seg = m.segments[std::size_t(k)];
    const bool forever = !(seg.duration > 0.0);
    if (forever || tau < t0 + seg.duration) {
      MotionSample s = local_sample(seg, tau - t0, v_in, w_in);
      for (int c = 0; c < 3; ++c) s.displacement[c] += acc.displacement[c];
      s.angle += acc.angle;
      return s;
    }
    const MotionSample end = local_sample(seg, seg.duration, v_in, w_in);
    for (int c = 0; c < 3; ++c) acc.displacement[c] += end.displacement[c];
    acc.angle += end.angle;
    v_in = end.velocity;
    w_in = end.angular_velocity;
    t0 += seg.duration;
    k = m.next[std::size_t(k)];
  }
  return acc;  // the chain ended: the boundary stays where the last movement left it
}

/// The motion at t [s] without <begin finish>: zero before the start, held after a bounded
/// duration.
MotionSample unclamped(const Motion& m, double t) {
  if (t <= m.start) return {};
  const bool bounded = m.duration > 0.0;
  if (bounded && t >= m.start + m.duration) {
    MotionSample end = local_sample(m, m.duration);
    end.velocity = {0.0, 0.0, 0.0};
    end.angular_velocity = 0.0;
    return end;
  }
  return local_sample(m, t - m.start);
}

}  // namespace

MotionSample sample_motion(const Motion& m, double t) {
  if (m.finish && t >= *m.finish) {
    MotionSample end = unclamped(m, *m.finish);
    end.velocity = {0.0, 0.0, 0.0};
    end.angular_velocity = 0.0;
    return end;
  }
  return unclamped(m, t);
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
