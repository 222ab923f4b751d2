// Gauges: free-surface line search, Shepard velocity probe, highest fluid particle.
#include "wavetank/solver/gauges.hpp"

#include <algorithm>
#include <cmath>

#include "wavetank/solver/physics/eos.hpp"
#include "wavetank/solver/physics/gauge_force.hpp"
#include "wavetank/solver/physics/kernels.hpp"
#include "wavetank/solver/physics/swl.hpp"

namespace wavetank::solver {

namespace {
/// fn(j, dx, dy, dz, r2) for each fluid particle j within 2h of p (dx = p - x_j [m], y to the
/// image of the row, r2 = |dx|^2 [m^2]): the one neighbour walk of the gauges.
template <typename Fn>
void for_each_fluid_within(const Simulation& sim, const Vec3& p, Fn&& fn) {
  const ParticleState& s = sim.state();
  const double h = sim.case_def().constants.h;
  const bool two_d = sim.case_def().two_d;
  const double sup2 = 4.0 * h * h;
  sim.cells().for_each_range(p[0], p[1], p[2], [&](std::uint32_t b, std::uint32_t e, double sy) {
    for (std::uint32_t j = b; j < e; ++j) {
      if (s.kind[j] != ParticleKind::fluid) continue;
      const double dx = p[0] - s.x[j], dz = p[2] - s.z[j];
      const double dy = two_d ? 0.0 : p[1] - (s.y[j] + sy);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < sup2) fn(j, dx, dy, dz, r2);
    }
  });
}

/// sum_j W V_j and sum_j W V_j u_j over fluid within 2h of p.
template <class Kernel>
void shepard_sums(const Simulation& sim, const Kernel& k, const Vec3& p, double& sw, Vec3* su) {
  const ParticleState& s = sim.state();
  const double m = sim.case_def().constants.massfluid;
  sw = 0.0;
  if (su) *su = {0.0, 0.0, 0.0};
  for_each_fluid_within(sim, p, [&](std::uint32_t j, double, double, double, double r2) {
    const double wv = double(k.w(std::sqrt(r2))) * m / s.rho[j];
    sw += wv;
    if (su) {
      (*su)[0] += wv * s.vx[j];
      (*su)[1] += wv * s.vy[j];
      (*su)[2] += wv * s.vz[j];
    }
  });
}

template <typename F>
auto with_kernel(const Simulation& sim, F&& f) {
  const double h = sim.case_def().constants.h;
  const bool wend = sim.case_def().parameters.kernel == KernelType::wendland;
  if (sim.case_def().two_d) {
    if (wend) return f(physics::WendlandC2<2, double>(h));
    return f(physics::CubicSpline<2, double>(h));
  }
  if (wend) return f(physics::WendlandC2<3, double>(h));
  return f(physics::CubicSpline<3, double>(h));
}
}  // namespace

std::vector<PointSums> measure_point_sums(const Simulation& sim, const std::vector<Vec3>& points) {
  const ParticleState& s = sim.state();
  const double m = sim.case_def().constants.massfluid;
  std::vector<PointSums> out(points.size());
  with_kernel(sim, [&](const auto& k) {
    for (std::size_t q = 0; q < points.size(); ++q) {
      PointSums& o = out[q];
      for_each_fluid_within(sim, points[q],
                            [&](std::uint32_t j, double, double, double, double r2) {
                              const double w = double(k.w(std::sqrt(r2)));
                              const double wv = w * m / s.rho[j];
                              o.w_vol += wv;
                              o.w_vol_vel[0] += wv * s.vx[j];
                              o.w_vol_vel[1] += wv * s.vy[j];
                              o.w_vol_vel[2] += wv * s.vz[j];
                              o.w_mass += w * m;
                            });
    }
    return 0;
  });
  return out;
}

Vec3 measure_boundary_force(const Simulation& sim, std::uint32_t mkbound) {
  const Case& c = sim.case_def();
  const ParticleState& s = sim.state();
  const std::uint32_t mk = mkbound + c.mk_bound_first;
  const double m = c.constants.massfluid;
  const physics::TaitEos<double> eos(c.constants.rho0, c.constants.c0, c.constants.gamma,
                                     c.constants.b);
  return with_kernel(sim, [&](const auto& k) {
    Vec3 acc{0.0, 0.0, 0.0};  // sum over the boundary's particles of their acceleration
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.mk[i] != mk || s.kind[i] == ParticleKind::fluid) continue;
      const double pa = eos.pressure(s.rho[i]), rhoa = s.rho[i];
      for_each_fluid_within(sim, {s.x[i], s.y[i], s.z[i]},
                            [&](std::uint32_t j, double dx, double dy, double dz, double r2) {
                              if (r2 < 1e-18) return;
                              const double f = physics::gauge_force_pair(
                                  pa, rhoa, eos.pressure(s.rho[j]), s.rho[j], m,
                                  double(k.f(std::sqrt(r2))));
                              acc[0] += f * dx;
                              acc[1] += f * dy;
                              acc[2] += f * dz;
                            });
    }
    const double mb = c.constants.massbound;
    return Vec3{acc[0] * mb, acc[1] * mb, acc[2] * mb};
  });
}

double swl_mass_limit(const Case& c, const Gauge& g) {
  return g.mass_limit > 0.0 ? g.mass_limit : (c.two_d ? 0.4 : 0.5) * c.constants.massfluid;
}

SwlLine swl_line(const Case& c, const Gauge& g) {
  const double dist = std::sqrt((g.point2[0] - g.point0[0]) * (g.point2[0] - g.point0[0]) +
                                (g.point2[1] - g.point0[1]) * (g.point2[1] - g.point0[1]) +
                                (g.point2[2] - g.point0[2]) * (g.point2[2] - g.point0[2]));
  const double step0 = g.dp_search > 0.0 ? g.dp_search : 0.5 * c.dp;
  // JGaugeSwl::SetPoints: intervals of equal length close to dp_search.
  SwlLine l;
  l.intervals = unsigned(dist / step0);
  if (dist - step0 * l.intervals >= step0 * 0.1) ++l.intervals;
  if (l.intervals < 1) l.intervals = 1;
  for (int a = 0; a < 3; ++a) l.step[a] = (g.point2[a] - g.point0[a]) / double(l.intervals);
  return l;
}

double maxz_radius(const Case& c, const Gauge& g) {
  return g.dist_limit > 0.0 ? g.dist_limit : 2.0 * c.constants.h;
}

Vec3 measure_swl(const Simulation& sim, const Gauge& g) {
  const double m = sim.case_def().constants.massfluid;
  const double limit = swl_mass_limit(sim.case_def(), g);
  const SwlLine line = swl_line(sim.case_def(), g);
  const unsigned np = line.intervals;
  const Vec3& dir = line.step;
  return with_kernel(sim, [&](const auto& k) {
    double mpre = 0.0;
    Vec3 pt = g.point0;
    for (unsigned cp = 0; cp <= np; ++cp) {
      double sw = 0.0;
      shepard_sums(sim, k, pt, sw, nullptr);
      const double mass = sw * m;
      if (mass > limit) mpre = mass;
      if (mass < limit && mpre > 0.0) {
        const double f = physics::swl_crossing(limit, mpre, mass);
        return Vec3{pt[0] + dir[0] * f, pt[1] + dir[1] * f, pt[2] + dir[2] * f};
      }
      for (int c = 0; c < 3; ++c) pt[c] += dir[c];
    }
    return mpre > 0.0 ? g.point2 : g.point0;
  });
}

Vec3 measure_velocity(const Simulation& sim, const Vec3& point) {
  return with_kernel(sim, [&](const auto& k) {
    double sw = 0.0;
    Vec3 su{};
    shepard_sums(sim, k, point, sw, &su);
    if (!(sw > 0.0)) return Vec3{0.0, 0.0, 0.0};
    return Vec3{su[0] / sw, su[1] / sw, su[2] / sw};
  });
}

double measure_maxz(const Simulation& sim, const Gauge& g) {
  const ParticleState& s = sim.state();
  const double r = maxz_radius(sim.case_def(), g), r2 = r * r;
  const bool two_d = sim.case_def().two_d;
  const double period = sim.cells().grid.period_y;
  double zmax = g.point0[2];
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (s.kind[j] != ParticleKind::fluid) continue;
    const double dx = s.x[j] - g.point0[0];
    double dy = two_d ? 0.0 : s.y[j] - g.point0[1];
    if (period > 0.0) dy -= period * std::round(dy / period);  // nearest image
    if (dx * dx + dy * dy <= r2) zmax = std::max(zmax, s.z[j]);
  }
  return zmax;
}

Gauge vertical_gauge(const Case& c, const Vec3& p) {
  Gauge g;
  g.type = Gauge::Type::swl;
  double zlo = c.parameters.domain_min[2], zhi = c.parameters.domain_max[2];
  if (zlo == zhi) {
    zlo = c.point_min[2];
    zhi = c.point_max[2];
  }
  if (zlo == zhi) {
    zlo = 1e300;
    zhi = -1e300;
    for (const auto& q : c.particles.position) {
      zlo = std::min(zlo, q[2]);
      zhi = std::max(zhi, q[2]);
    }
  }
  g.point0 = {p[0], c.two_d ? 0.0 : p[1], zlo};
  g.point2 = {p[0], c.two_d ? 0.0 : p[1], zhi};
  g.dp_search = 0.5 * c.dp;
  return g;
}

}  // namespace wavetank::solver
