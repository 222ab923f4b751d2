// Static equilibrium of one line: damped Newton on the convex potential energy (see
// static_solve.hpp for the formulation and its sources).
#include "wavetank/solver/mooring/static_solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "vec3.hpp"

namespace wavetank::solver::mooring {

using namespace detail;

namespace {

// The unknowns of a system: the free points' positions first, then every line's interior
// nodes. dof(i, k) is the first of node k of line i's three, or -1 for a fixed end.
struct Dofs {
  std::vector<Eigen::Index> offset;  // per line, its first interior node's
  Eigen::Index size = 0;
  const StaticSystem* sys = nullptr;
  explicit Dofs(const StaticSystem& s) : sys(&s) {
    size = Eigen::Index(3 * s.point_pos.size());
    for (const Line* l : s.lines) {
      offset.push_back(size);
      size += 3 * std::max(l->segments() - 1, 0);
    }
  }
  Eigen::Index dof(std::size_t i, int k) const {
    const int n = sys->lines[i]->segments();
    if (k == 0 || k == n) {
      const int p = sys->ends[i][k == 0 ? 0 : 1];
      return p >= 0 ? Eigen::Index(3 * p) : -1;
    }
    return offset[i] + 3 * (k - 1);
  }
};

// Every line's nodes at rest, those with unknowns taken from x.
void place(StaticSystem& s, const Dofs& d, const Eigen::VectorXd& x) {
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    std::vector<Vec3> r = s.lines[i]->positions();
    for (int k = 0; k <= s.lines[i]->segments(); ++k)
      if (const Eigen::Index j = d.dof(i, k); j >= 0)
        for (int c = 0; c < 3; ++c) r[std::size_t(k)][c] = x[j + c];
    s.lines[i]->set_state(r, std::vector<Vec3>(r.size(), Vec3{}));
  }
}

// The net force on every unknown node at rest (minus the energy gradient): the line forces
// on its nodes, the attached end nodes' forces and the point's own weight on a free point.
// Returns the largest norm over the nodes and points.
double residual(StaticSystem& s, const Dofs& d, Eigen::VectorXd& f) {
  f.setZero(d.size);
  std::vector<Vec3> accel;
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    s.lines[i]->evaluate(accel);
    const auto& nf = s.lines[i]->node_force();
    for (int k = 0; k <= s.lines[i]->segments(); ++k)
      if (const Eigen::Index j = d.dof(i, k); j >= 0)
        for (int c = 0; c < 3; ++c) f[j + c] += nf[std::size_t(k)][c];
  }
  for (std::size_t p = 0; p < s.point_weight.size(); ++p)
    f[Eigen::Index(3 * p + 2)] -= s.point_weight[p];
  double worst = 0.0;
  for (Eigen::Index j = 0; j < d.size; j += 3) worst = std::max(worst, f.segment<3>(j).norm());
  return worst;
}

double energy(const StaticSystem& s, const Dofs& d, const Eigen::VectorXd& x) {
  double e = 0.0;
  for (const Line* l : s.lines) e += l->potential_energy();
  for (std::size_t p = 0; p < s.point_weight.size(); ++p)
    e += s.point_weight[p] * x[Eigen::Index(3 * p + 2)];
  (void)d;
  return e;
}

// The energy Hessian (tangent stiffness) at the current positions, plus lambda I.
Eigen::SparseMatrix<double> hessian(const StaticSystem& s, const Dofs& d, double lambda) {
  std::vector<Eigen::Triplet<double>> t;
  auto add_block = [&](Eigen::Index a, Eigen::Index b, const Eigen::Matrix3d& k, double sign) {
    if (a < 0 || b < 0) return;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t.emplace_back(a + i, b + j, sign * k(i, j));
  };
  for (std::size_t li = 0; li < s.lines.size(); ++li) {
    const Line& line = *s.lines[li];
    const auto& r = line.positions();
    const int n = line.segments();
    const double l = line.segment_length(), ea = line.config().props.ea;
    for (int sg = 0; sg < n; ++sg) {
      const Vec3 dr = r[std::size_t(sg) + 1] - r[std::size_t(sg)];
      const double ls = norm(dr);
      if (!(ls > l)) continue;  // slack: no stiffness (regularised by lambda)
      const Eigen::Vector3d u(dr[0] / ls, dr[1] / ls, dr[2] / ls);
      const Eigen::Matrix3d uu = u * u.transpose();
      const Eigen::Matrix3d k = ea / l * (uu + (1.0 - l / ls) * (Eigen::Matrix3d::Identity() - uu));
      const Eigen::Index a = d.dof(li, sg), b = d.dof(li, sg + 1);
      add_block(a, a, k, 1.0);
      add_block(b, b, k, 1.0);
      add_block(a, b, k, -1.0);
      add_block(b, a, k, -1.0);
    }
    // A node below the bed: kBot d len n n^T (n the bed's normal; e_z e_z^T on a flat bed).
    const double kb = line.environment().k_bot * line.config().props.diameter * l;
    const Vec3& bn = line.seabed_normal();
    const Eigen::Vector3d nb(bn[0], bn[1], bn[2]);
    const Eigen::Matrix3d nn = nb * nb.transpose();
    for (int k = 0; k <= n; ++k) {
      const Eigen::Index j = d.dof(li, k);
      if (j >= 0 && line.seabed_penetration(r[std::size_t(k)]) > 0.0)
        add_block(j, j, ((k == 0 || k == n) ? 0.5 * kb : kb) * nn, 1.0);
    }
  }
  for (Eigen::Index j = 0; j < d.size; ++j) t.emplace_back(j, j, lambda);
  Eigen::SparseMatrix<double> h(d.size, d.size);
  h.setFromTriplets(t.begin(), t.end());
  return h;
}

// Points spaced evenly by arc length along the polyline `path`, n + 1 of them.
std::vector<Vec3> along(const std::vector<Vec3>& path, int n) {
  std::vector<double> s{0.0};
  for (std::size_t k = 1; k < path.size(); ++k) s.push_back(s.back() + norm(path[k] - path[k - 1]));
  std::vector<Vec3> r;
  std::size_t k = 1;
  for (int i = 0; i <= n; ++i) {
    const double target = s.back() * i / n;
    while (k + 1 < path.size() && s[k] < target) ++k;
    const double span = s[k] - s[k - 1];
    const double a = span > 0.0 ? std::clamp((target - s[k - 1]) / span, 0.0, 1.0) : 0.0;
    r.push_back(path[k - 1] + a * (path[k] - path[k - 1]));
  }
  return r;
}

}  // namespace

std::vector<Vec3> initial_guess(const Line& line) {
  const auto& r0 = line.positions();
  const Vec3 a = r0.front(), b = r0.back();
  const double len = line.config().props.length;
  const double chord = norm(b - a);
  const int n = line.segments();
  if (chord >= len) return along({a, b}, n);
  const bool heavy = line.wet_weight_per_length() > 0.0;
  // Heavy line with its lower end on the bed: along the bed towards the other end (the unit
  // vector e in the bed plane, horizontally towards it), then straight to it; the bed length
  // L_B makes the path L long: L_B + |D - L_B e| = L  =>  L_B = (L^2 - |D|^2) / (2 (L - D.e)),
  // D from the lower end to the other ((L^2 - X^2 - Z^2) / (2 (L - X)) on a flat bed).
  const Vec3& lo = a[2] <= b[2] ? a : b;
  const Vec3& hi = a[2] <= b[2] ? b : a;
  const double x = std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  if (heavy && -line.seabed_penetration(lo) <= 1e-3 * len && x > 0.0) {
    const double ex = (hi[0] - lo[0]) / x, ey = (hi[1] - lo[1]) / x;
    const Vec3& bn = line.seabed_normal();
    const double rise = -(bn[0] * ex + bn[1] * ey) / bn[2];  // the bed's slope along (ex, ey)
    const Vec3 e = (1.0 / std::sqrt(1.0 + rise * rise)) * Vec3{ex, ey, rise};
    const Vec3 dv = hi - lo;
    const double lb = (len * len - dot(dv, dv)) / (2.0 * (len - dot(dv, e)));
    const Vec3 touch = lo + lb * e;
    if (lb > 0.0 && lb < dot(dv, e) && touch[2] < hi[2]) {
      std::vector<Vec3> r = along({lo, touch, hi}, n);
      if (&lo != &a) std::reverse(r.begin(), r.end());
      return r;
    }
  }
  // Otherwise a V of two straight legs, each L/2, its apex displaced from the chord's middle
  // across the chord, down for a heavy line and up for a buoyant one (sideways for a vertical
  // chord), not below the bed.
  const Vec3 u = (1.0 / chord) * (b - a);
  Vec3 side{0.0, 0.0, heavy ? -1.0 : 1.0};
  side = side - dot(side, u) * u;
  if (norm(side) < 1e-9) side = Vec3{1.0, 0.0, 0.0} - u[0] * u;
  side = (1.0 / norm(side)) * side;
  const double depth = std::sqrt(std::max(0.25 * len * len - 0.25 * chord * chord, 0.0));
  Vec3 apex = 0.5 * (a + b) + depth * side;
  apex[2] = std::max(apex[2], line.seabed_height(apex[0], apex[1]));
  return along({a, apex, b}, n);
}

StaticResult solve_static_system(StaticSystem& s, const StaticOptions& o) {
  StaticResult res;
  if (s.ends.size() != s.lines.size() || s.point_weight.size() != s.point_pos.size())
    throw std::invalid_argument("solve_static_system: ends/point sizes do not match");
  // The ends on free points where the points are, then each line's start between its ends.
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    Line& line = *s.lines[i];
    if (s.ends[i][0] >= 0) line.set_anchor(s.point_pos[std::size_t(s.ends[i][0])], Vec3{});
    if (s.ends[i][1] >= 0) line.set_fairlead(s.point_pos[std::size_t(s.ends[i][1])], Vec3{});
    if (!o.from_current)
      line.set_state(initial_guess(line), std::vector<Vec3>(line.positions().size(), Vec3{}));
  }
  const Dofs d(s);
  double stiffness = 0.0, weight = 0.0, extent = 0.0, length = 0.0;
  for (const Line* l : s.lines) {
    stiffness = std::max(stiffness, l->config().props.ea / l->segment_length());
    weight += std::abs(l->wet_weight_per_length()) * l->config().props.length;
    length = std::max(length, l->config().props.length);
    for (const Vec3& r : l->positions()) extent = std::max(extent, norm(r));
  }
  for (double w : s.point_weight) weight += std::abs(w);
  // Round-off floor of the residual: a position known to eps |r| gives a segment force known
  // to about eps |r| EA/l.
  const double floor =
      64.0 * std::numeric_limits<double>::epsilon() * stiffness * std::max(extent, length);
  auto scale_now = [&] {
    double t = 0.0;
    for (const Line* l : s.lines)
      for (double f : l->segment_force()) t = std::max(t, std::abs(f));
    return std::max({weight, t, 1e-300});
  };
  Eigen::VectorXd x(d.size), f(d.size);
  for (std::size_t p = 0; p < s.point_pos.size(); ++p)
    for (int c = 0; c < 3; ++c) x[Eigen::Index(3 * p) + c] = s.point_pos[p][c];
  for (std::size_t i = 0; i < s.lines.size(); ++i)
    for (int k = 1; k < s.lines[i]->segments(); ++k)
      for (int c = 0; c < 3; ++c) x[d.dof(i, k) + c] = s.lines[i]->positions()[std::size_t(k)][c];
  auto finish = [&] {
    for (std::size_t p = 0; p < s.point_pos.size(); ++p)
      for (int c = 0; c < 3; ++c) s.point_pos[p][c] = x[Eigen::Index(3 * p) + c];
    res.scale = scale_now();
    return res;
  };
  place(s, d, x);
  res.residual = residual(s, d, f);
  res.scale = scale_now();
  if (d.size == 0) {
    res.converged = true;
    return finish();
  }
  if (o.max_iterations <= 0) return finish();  // asked not to solve: the start is not checked
  double mu = 1e-8;                            // Levenberg-Marquardt factor: lambda = mu * EA / l
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  for (res.iterations = 0; res.iterations < o.max_iterations; ++res.iterations) {
    res.scale = scale_now();
    if (res.residual <= std::max(o.tolerance * res.scale, floor)) {
      res.converged = true;
      break;
    }
    const double e0 = energy(s, d, x);
    ldlt.compute(hessian(s, d, mu * stiffness));
    if (ldlt.info() != Eigen::Success) {
      mu *= 10.0;
      continue;
    }
    const Eigen::VectorXd step = ldlt.solve(f);  // (H + lambda I) step = -grad E = f
    const double slope = f.dot(step);            // > 0: the step descends E
    double alpha = 1.0;
    bool accepted = false;
    Eigen::VectorXd f_try(f.size());
    for (int k = 0; k < 60; ++k, alpha *= 0.5) {
      const Eigen::VectorXd x_try = x + alpha * step;
      place(s, d, x_try);
      const double r_try = residual(s, d, f_try);
      const double e = energy(s, d, x_try);
      // Armijo on E; a step that lowers the residual is also taken, for the partly wetted
      // segments whose energy the Hessian does not see exactly.
      if (std::isfinite(e) && (e <= e0 - 1e-4 * alpha * slope || r_try < 0.5 * res.residual)) {
        x = x_try;
        f = f_try;
        res.residual = r_try;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      place(s, d, x);
      res.residual = residual(s, d, f);
      mu *= 1e3;
      if (mu > 1e8) break;
      continue;
    }
    mu = alpha == 1.0 ? std::max(mu / 3.0, 1e-14) : std::min(mu * 2.0, 1e8);
  }
  return finish();
}

StaticResult solve_static(Line& line, const StaticOptions& o) {
  StaticSystem s;
  s.lines = {&line};
  s.ends = {{-1, -1}};
  return solve_static_system(s, o);
}

}  // namespace wavetank::solver::mooring
