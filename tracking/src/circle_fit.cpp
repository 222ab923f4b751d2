#include "wavetank/tracking/circle_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace wavetank::tracking {

std::optional<Circle> fit_circle_taubin(const std::vector<cv::Point2d>& pts) {
  const std::size_t n = pts.size();
  if (n < 3) return std::nullopt;
  double mx = 0.0, my = 0.0;
  for (const auto& p : pts) {
    mx += p.x;
    my += p.y;
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double Mxx = 0, Myy = 0, Mxy = 0, Mxz = 0, Myz = 0, Mzz = 0;
  for (const auto& p : pts) {
    const double X = p.x - mx, Y = p.y - my, Z = X * X + Y * Y;
    Mxy += X * Y;
    Mxx += X * X;
    Myy += Y * Y;
    Mxz += X * Z;
    Myz += Y * Z;
    Mzz += Z * Z;
  }
  const double dn = static_cast<double>(n);
  Mxx /= dn;
  Myy /= dn;
  Mxy /= dn;
  Mxz /= dn;
  Myz /= dn;
  Mzz /= dn;
  // Characteristic polynomial of Taubin's generalised eigenproblem (Chernov's notation).
  const double Mz = Mxx + Myy;
  const double Cov_xy = Mxx * Myy - Mxy * Mxy;
  const double Var_z = Mzz - Mz * Mz;
  const double A3 = 4.0 * Mz;
  const double A2 = -3.0 * Mz * Mz - Mzz;
  const double A1 = Var_z * Mz + 4.0 * Cov_xy * Mz - Mxz * Mxz - Myz * Myz;
  const double A0 = Mxz * (Mxz * Myy - Myz * Mxy) + Myz * (Myz * Mxx - Mxz * Mxy) - Var_z * Cov_xy;
  double x = 0.0, y = 1e20;
  for (int it = 0; it < 99; ++it) {
    const double yold = y;
    y = A0 + x * (A1 + x * (A2 + x * A3));
    if (std::abs(y) > std::abs(yold)) {
      x = 0.0;
      break;
    }
    const double Dy = A1 + x * (2.0 * A2 + 3.0 * x * A3);
    const double xold = x;
    x = xold - y / Dy;
    if (!std::isfinite(x)) return std::nullopt;
    if (std::abs((x - xold) / x) < 1e-12) break;
    if (x < 0.0) {
      x = 0.0;
      break;
    }
  }
  const double det = x * x - x * Mz + Cov_xy;
  if (std::abs(det) < 1e-300) return std::nullopt;
  const double cx = (Mxz * (Myy - x) - Myz * Mxy) / det / 2.0;
  const double cy = (Myz * (Mxx - x) - Mxz * Mxy) / det / 2.0;
  Circle c{cx + mx, cy + my, std::sqrt(cx * cx + cy * cy + Mz)};
  if (!std::isfinite(c.cx) || !std::isfinite(c.cy) || !std::isfinite(c.r)) return std::nullopt;
  return c;
}

std::optional<CircleFit> fit_circle_geometric(const std::vector<cv::Point2d>& pts, Circle start,
                                              int max_iterations) {
  const std::size_t n = pts.size();
  if (n < 4) return std::nullopt;
  Circle c = start;
  cv::Matx33d JtJ;
  double ss = 0.0;
  for (int it = 0; it <= max_iterations; ++it) {
    JtJ = cv::Matx33d::zeros();
    cv::Vec3d Jtd(0, 0, 0);
    ss = 0.0;
    for (const auto& p : pts) {
      const double dx = p.x - c.cx, dy = p.y - c.cy;
      const double rho = std::hypot(dx, dy);
      if (rho < 1e-12) continue;
      const double d = rho - c.r;
      const cv::Vec3d J(-dx / rho, -dy / rho, -1.0);
      JtJ += J * J.t();
      Jtd += J * d;
      ss += d * d;
    }
    if (it == max_iterations) break;
    if (!(cv::determinant(JtJ) > 1e-12)) return std::nullopt;
    const cv::Vec3d step = JtJ.solve(-Jtd, cv::DECOMP_LU);
    c.cx += step[0];
    c.cy += step[1];
    c.r += step[2];
    if (!std::isfinite(c.cx) || !std::isfinite(c.r) || c.r <= 0.0) return std::nullopt;
    if (std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) < 1e-9) {
      max_iterations = it + 1;  // one more pass to evaluate J and the residuals at the solution
    }
  }
  const double dof = static_cast<double>(n) - 3.0;
  const double s2 = ss / dof;
  cv::Matx33d cov;
  if (cv::invert(JtJ, cov, cv::DECOMP_CHOLESKY) == 0.0) return std::nullopt;
  CircleFit f;
  f.circle = c;
  f.rms = std::sqrt(ss / static_cast<double>(n));
  f.sigma_cx = std::sqrt(std::max(0.0, s2 * cov(0, 0)));
  f.sigma_cy = std::sqrt(std::max(0.0, s2 * cov(1, 1)));
  f.sigma_r = std::sqrt(std::max(0.0, s2 * cov(2, 2)));
  f.used = static_cast<int>(n);
  return f;
}

namespace {
std::optional<Circle> circle_through(const cv::Point2d& a, const cv::Point2d& b,
                                     const cv::Point2d& c) {
  const double d = 2.0 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
  if (std::abs(d) < 1e-9) return std::nullopt;
  const double a2 = a.dot(a), b2 = b.dot(b), c2 = c.dot(c);
  const double ux = (a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d;
  const double uy = (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d;
  return Circle{ux, uy, std::hypot(a.x - ux, a.y - uy)};
}

std::vector<bool> inliers_of(const std::vector<cv::Point2d>& pts, const Circle& c, double thr,
                             int& count) {
  std::vector<bool> in(pts.size(), false);
  count = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = std::abs(std::hypot(pts[i].x - c.cx, pts[i].y - c.cy) - c.r);
    if (d < thr) {
      in[i] = true;
      ++count;
    }
  }
  return in;
}
}  // namespace

std::optional<CircleFit> fit_circle_ransac(const std::vector<cv::Point2d>& pts, double threshold,
                                           int iterations, std::uint64_t seed,
                                           std::vector<bool>* inliers) {
  const std::size_t n = pts.size();
  if (n < 5) return std::nullopt;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  int best = -1;
  Circle best_c;
  for (int it = 0; it < iterations; ++it) {
    const std::size_t i = pick(rng), j = pick(rng), k = pick(rng);
    if (i == j || j == k || i == k) continue;
    const auto c = circle_through(pts[i], pts[j], pts[k]);
    if (!c) continue;
    int count = 0;
    inliers_of(pts, *c, threshold, count);
    if (count > best) {
      best = count;
      best_c = *c;
    }
  }
  if (best < 5) return std::nullopt;
  // Refine twice: fit the inliers, then re-select the inliers of the refined circle.
  int count = 0;
  std::vector<bool> in = inliers_of(pts, best_c, threshold, count);
  std::optional<CircleFit> fit;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<cv::Point2d> sel;
    sel.reserve(static_cast<std::size_t>(count));
    for (std::size_t i = 0; i < n; ++i)
      if (in[i]) sel.push_back(pts[i]);
    const auto start = fit_circle_taubin(sel);
    if (!start) return std::nullopt;
    fit = fit_circle_geometric(sel, *start);
    if (!fit) return std::nullopt;
    in = inliers_of(pts, fit->circle, threshold, count);
    if (count < 5) return std::nullopt;
  }
  if (inliers) *inliers = in;
  return fit;
}

double jackknife_centre_sigma(const std::vector<cv::Point2d>& pts, const Circle& fit, int groups) {
  if (groups < 2 || pts.size() < static_cast<std::size_t>(3 * groups))
    return std::numeric_limits<double>::quiet_NaN();
  // Sectors of equal point counts in angle order about the centre (the arc may be partial).
  std::vector<std::pair<double, std::size_t>> ang;
  ang.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    ang.emplace_back(std::atan2(pts[i].y - fit.cy, pts[i].x - fit.cx), i);
  std::sort(ang.begin(), ang.end());
  std::vector<cv::Point2d> cs;
  for (int g = 0; g < groups; ++g) {
    const std::size_t b = pts.size() * static_cast<std::size_t>(g) /
                          static_cast<std::size_t>(groups),
                      e = pts.size() * static_cast<std::size_t>(g + 1) /
                          static_cast<std::size_t>(groups);
    std::vector<cv::Point2d> rest;
    rest.reserve(pts.size());
    for (std::size_t k = 0; k < ang.size(); ++k)
      if (k < b || k >= e) rest.push_back(pts[ang[k].second]);
    const auto f = fit_circle_geometric(rest, fit);
    if (!f) return std::numeric_limits<double>::quiet_NaN();
    cs.emplace_back(f->circle.cx, f->circle.cy);
  }
  cv::Point2d m(0, 0);
  for (const auto& c : cs) m += c;
  m *= 1.0 / groups;
  double ss = 0.0;
  for (const auto& c : cs) ss += (c - m).dot(c - m);
  return std::sqrt((groups - 1.0) / groups * ss / 2.0);
}

}  // namespace wavetank::tracking
