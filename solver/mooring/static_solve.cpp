// Static equilibrium of one line: damped Newton on the convex potential energy (see
// static_solve.hpp for the formulation and its sources).
#include "wavetank/solver/mooring/static_solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "vec3.hpp"

namespace wavetank::solver::mooring {

using namespace detail;

namespace {

// The line's nodes at rest, with the interior ones replaced by x (3 (N-1) values).
void place(Line& line, const std::vector<Vec3>& ends_and_rest, const Eigen::VectorXd& x) {
  std::vector<Vec3> r = ends_and_rest;
  for (std::size_t i = 1; i + 1 < r.size(); ++i)
    for (int c = 0; c < 3; ++c) r[i][c] = x[Eigen::Index(3 * (i - 1) + c)];
  line.set_state(r, std::vector<Vec3>(r.size(), Vec3{}));
}

// Interior node forces at rest (minus the energy gradient), and the largest of their norms.
double residual(Line& line, Eigen::VectorXd& f) {
  std::vector<Vec3> accel;
  line.evaluate(accel);
  const auto& nf = line.node_force();
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < nf.size(); ++i) {
    for (int c = 0; c < 3; ++c) f[Eigen::Index(3 * (i - 1) + c)] = nf[i][c];
    worst = std::max(worst, norm(nf[i]));
  }
  return worst;
}

// The energy Hessian (tangent stiffness) at the line's current positions, plus lambda I.
Eigen::SparseMatrix<double> hessian(const Line& line, double lambda) {
  const auto& r = line.positions();
  const int n = line.segments();
  const double l = line.segment_length(), ea = line.config().props.ea;
  const MooringEnvironment& env = line.environment();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(std::size_t(n) * 36 + std::size_t(3 * (n - 1)));
  auto add_block = [&](int a, int b, const Eigen::Matrix3d& k, double sign) {
    if (a < 1 || a > n - 1 || b < 1 || b > n - 1) return;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t.emplace_back(3 * (a - 1) + i, 3 * (b - 1) + j, sign * k(i, j));
  };
  for (int s = 0; s < n; ++s) {
    const Vec3 dr = r[std::size_t(s) + 1] - r[std::size_t(s)];
    const double ls = norm(dr);
    if (!(ls > l)) continue;  // slack: no stiffness (regularised by lambda)
    const Eigen::Vector3d u(dr[0] / ls, dr[1] / ls, dr[2] / ls);
    const Eigen::Matrix3d uu = u * u.transpose();
    const Eigen::Matrix3d k = ea / l * (uu + (1.0 - l / ls) * (Eigen::Matrix3d::Identity() - uu));
    add_block(s, s, k, 1.0);
    add_block(s + 1, s + 1, k, 1.0);
    add_block(s, s + 1, k, -1.0);
    add_block(s + 1, s, k, -1.0);
  }
  const double kb = env.k_bot * line.config().props.diameter * l;
  for (int i = 1; i < n; ++i) {
    if (r[std::size_t(i)][2] < line.seabed_z())
      t.emplace_back(3 * (i - 1) + 2, 3 * (i - 1) + 2, kb);
    for (int c = 0; c < 3; ++c) t.emplace_back(3 * (i - 1) + c, 3 * (i - 1) + c, lambda);
  }
  Eigen::SparseMatrix<double> h(3 * (n - 1), 3 * (n - 1));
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
  // Heavy line with its lower end on the bed: along the bed towards the other end, then
  // straight up to it; the bed length L_B makes the path L long:
  // L_B + sqrt((X - L_B)^2 + Z^2) = L  =>  L_B = (L^2 - X^2 - Z^2) / (2 (L - X)).
  const Vec3& lo = a[2] <= b[2] ? a : b;
  const Vec3& hi = a[2] <= b[2] ? b : a;
  const double x = std::hypot(hi[0] - lo[0], hi[1] - lo[1]), z = hi[2] - lo[2];
  if (heavy && lo[2] - line.seabed_z() <= 1e-3 * len && x > 0.0) {
    const double lb = (len * len - x * x - z * z) / (2.0 * (len - x));
    if (lb > 0.0 && lb < x) {
      const Vec3 dir{(hi[0] - lo[0]) / x, (hi[1] - lo[1]) / x, 0.0};
      const Vec3 touch{lo[0] + lb * dir[0], lo[1] + lb * dir[1], line.seabed_z()};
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
  apex[2] = std::max(apex[2], line.seabed_z());
  return along({a, apex, b}, n);
}

StaticResult solve_static(Line& line, const StaticOptions& o) {
  StaticResult res;
  const int n = line.segments();
  std::vector<Vec3> rest = o.from_current ? line.positions() : initial_guess(line);
  const LineProperties& p = line.config().props;
  const double stiffness = p.ea / line.segment_length();  // scale of the regularisation [N/m]
  const double weight = std::abs(line.wet_weight_per_length()) * p.length;
  // Round-off floor of the residual: a position known to eps |r| gives a segment force known
  // to about eps |r| EA/l.
  double extent = 0.0;
  for (const Vec3& r : rest) extent = std::max(extent, norm(r));
  const double floor =
      64.0 * std::numeric_limits<double>::epsilon() * stiffness * std::max(extent, p.length);
  auto scale_now = [&] {
    double t = 0.0;
    for (double s : line.segment_force()) t = std::max(t, std::abs(s));
    return std::max({weight, t, 1e-300});
  };
  Eigen::VectorXd x(3 * std::max(n - 1, 0)), f(x.size());
  for (int i = 1; i < n; ++i)
    for (int c = 0; c < 3; ++c) x[3 * (i - 1) + c] = rest[std::size_t(i)][c];
  place(line, rest, x);
  res.residual = residual(line, f);
  res.scale = scale_now();
  if (n < 2) {
    res.converged = true;
    return res;
  }
  if (o.max_iterations <= 0) return res;  // asked not to solve: the start is not checked
  double mu = 1e-8;                       // Levenberg-Marquardt factor: lambda = mu * EA / l
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  for (res.iterations = 0; res.iterations < o.max_iterations; ++res.iterations) {
    res.scale = scale_now();
    if (res.residual <= std::max(o.tolerance * res.scale, floor)) {
      res.converged = true;
      break;
    }
    const double e0 = line.potential_energy();
    ldlt.compute(hessian(line, mu * stiffness));
    if (ldlt.info() != Eigen::Success) {
      mu *= 10.0;
      continue;
    }
    const Eigen::VectorXd d = ldlt.solve(f);  // the step: (H + lambda I) d = -grad E = f
    const double slope = f.dot(d);            // > 0: d descends E
    double alpha = 1.0;
    bool accepted = false;
    Eigen::VectorXd f_try(f.size());
    for (int k = 0; k < 60; ++k, alpha *= 0.5) {
      const Eigen::VectorXd x_try = x + alpha * d;
      place(line, rest, x_try);
      const double r_try = residual(line, f_try);
      const double e = line.potential_energy();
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
      place(line, rest, x);
      res.residual = residual(line, f);
      mu *= 1e3;
      if (mu > 1e8) break;
      continue;
    }
    mu = alpha == 1.0 ? std::max(mu / 3.0, 1e-14) : std::min(mu * 2.0, 1e8);
  }
  res.scale = scale_now();
  return res;
}

}  // namespace wavetank::solver::mooring
