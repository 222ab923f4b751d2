// Stability limit of the mooring sub-step (derivation in stability.hpp).
#include "wavetank/solver/mooring/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vec3.hpp"

namespace wavetank::solver::mooring {

using namespace detail;

double symplectic_euler_limit(double omega, double zeta) {
  if (!(omega > 0.0)) return std::numeric_limits<double>::infinity();
  // 2 (sqrt(1 + z^2) - z) written as 2 / (sqrt(1 + z^2) + z) to stay accurate for large z.
  return 2.0 / ((std::sqrt(1.0 + zeta * zeta) + zeta) * omega);
}

bool line_may_touch_seabed(const LineConfig& line, double seabed_z, double dzdx, double dzdy) {
  Vec3 n{-dzdx, -dzdy, 1.0};
  n = (1.0 / norm(n)) * n;
  const Vec3 span = line.fairlead - line.anchor;
  const double c = 0.5 * norm(span);
  const double a = 0.5 * std::max(line.props.length, 2.0 * c);
  const double b = std::sqrt(std::max(0.0, a * a - c * c));
  const double un = c > 0.0 ? dot(span, n) / (2.0 * c) : 1.0;
  // Half-extent along n of the spheroid with semi-axes a (along the span) and b; the lowest
  // point's height above the plane (distance along n) against the margin.
  const double half_n = std::sqrt(a * a * un * un + b * b * (1.0 - un * un));
  const Vec3 centre = 0.5 * (line.anchor + line.fairlead);
  const double above = dot(centre - Vec3{0.0, 0.0, seabed_z}, n) - half_n;
  return above <= 0.1 * line.props.length;
}

LineStability line_stability(const LineConfig& line, const MooringEnvironment& env, double ba,
                             double seabed_z) {
  const LineProperties& p = line.props;
  LineStability s;
  const int n = p.segments;
  if (n < 2) {  // no interior node: nothing is integrated
    s.dt_axial = s.dt_contact = s.dt_limit = std::numeric_limits<double>::infinity();
    return s;
  }
  const double l = p.length / n;
  const double k = p.ea / l, c = ba / l, m = p.mass_per_length * l;
  s.omega_axial = 2.0 * std::sqrt(k / m);
  s.zeta_axial = c / std::sqrt(k * m);
  s.dt_axial = symplectic_euler_limit(s.omega_axial, s.zeta_axial);

  const double kb = env.k_bot * p.diameter * l;
  const double cb = env.c_bot * p.diameter * l + env.friction_coefficient * env.fric_damp;
  const double k_total = 4.0 * k + kb, c_total = 4.0 * c + cb;
  s.omega_contact = std::sqrt(k_total / m);
  s.zeta_contact = c_total / (2.0 * std::sqrt(k_total * m));
  s.dt_contact = symplectic_euler_limit(s.omega_contact, s.zeta_contact);
  s.may_touch_seabed = line_may_touch_seabed(line, seabed_z, env.seabed_dzdx, env.seabed_dzdy);
  s.dt_limit = s.may_touch_seabed ? std::min(s.dt_axial, s.dt_contact) : s.dt_axial;
  return s;
}

PointStability point_stability(double mass, const std::vector<PointAttachment>& ends) {
  PointStability s;
  s.mass = mass;
  for (const PointAttachment& e : ends) {
    s.mass += e.m;
    s.stiffness += e.other_free ? 2.0 * e.k : e.k;
    s.damping += e.other_free ? 2.0 * e.c : e.c;
  }
  if (!(s.stiffness > 0.0) || !(s.mass > 0.0)) {
    s.dt_limit = std::numeric_limits<double>::infinity();
    return s;
  }
  s.omega = std::sqrt(s.stiffness / s.mass);
  s.zeta = s.damping / (2.0 * std::sqrt(s.stiffness * s.mass));
  s.dt_limit = symplectic_euler_limit(s.omega, s.zeta);
  return s;
}

}  // namespace wavetank::solver::mooring
