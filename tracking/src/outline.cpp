#include "wavetank/tracking/outline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace wavetank::tracking {

namespace {

/// Bilinear sample of an 8-bit grey image (caller keeps (x, y) inside [0, w-1) x [0, h-1)).
inline double sample(const cv::Mat& g, double x, double y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const uchar* r0 = g.ptr<uchar>(y0) + x0;
  const uchar* r1 = g.ptr<uchar>(y0 + 1) + x0;
  return (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
}

/// Waterline row in the column band [x0, x1): the row of the strongest vertical step of the
/// band's mean intensity within rows [y0, y1); nullopt when no step stands out (peak below
/// 4x the median absolute step).
std::optional<double> waterline_in_band(const cv::Mat& g, int x0, int x1, int y0, int y1) {
  x0 = std::clamp(x0, 0, g.cols);
  x1 = std::clamp(x1, 0, g.cols);
  y0 = std::clamp(y0, 1, g.rows - 2);
  y1 = std::clamp(y1, 1, g.rows - 2);
  if (x1 - x0 < 3 || y1 - y0 < 5) return std::nullopt;
  std::vector<double> mean(static_cast<std::size_t>(y1 - y0 + 2), 0.0);
  for (int y = y0 - 1; y <= y1; ++y) {
    const uchar* row = g.ptr<uchar>(y);
    double s = 0.0;
    for (int x = x0; x < x1; ++x) s += row[x];
    mean[static_cast<std::size_t>(y - y0 + 1)] = s / (x1 - x0);
  }
  std::vector<double> step(static_cast<std::size_t>(y1 - y0), 0.0);
  for (std::size_t i = 0; i < step.size(); ++i) step[i] = std::abs(mean[i + 2] - mean[i]);
  const auto it = std::max_element(step.begin(), step.end());
  std::vector<double> sorted = step;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double med = sorted[sorted.size() / 2];
  if (*it < 4.0 * med + 2.0) return std::nullopt;
  return static_cast<double>(y0 + (it - step.begin()));
}

}  // namespace

OutlineResult detect_outline(const cv::Mat& grey, const Circle& guess, const OutlineParams& p) {
  CV_Assert(grey.type() == CV_8UC1);
  OutlineResult res;
  const double r0 = guess.r;
  const double L = p.search > 0.0 ? p.search : std::max(5.0, 0.15 * r0);
  const double margin = 3.0;

  // Waterline beside the buoy: bands a quarter radius outside the disc, rows over the disc.
  if (p.waterline) {
    res.waterline_left = res.waterline_right = *p.waterline;
  } else if (p.detect_waterline) {
    const int yb0 = static_cast<int>(guess.cy - 0.9 * r0), yb1 = static_cast<int>(guess.cy + r0);
    const int bw = std::max(4, static_cast<int>(0.4 * r0));
    const int xl1 = static_cast<int>(guess.cx - r0 - L - 2),
              xr0 = static_cast<int>(guess.cx + r0 + L + 2);
    res.waterline_left = waterline_in_band(grey, xl1 - bw, xl1, yb0, yb1);
    res.waterline_right = waterline_in_band(grey, xr0, xr0 + bw, yb0, yb1);
    if (res.waterline_left && !res.waterline_right) res.waterline_right = res.waterline_left;
    if (res.waterline_right && !res.waterline_left) res.waterline_left = res.waterline_right;
  }
  const bool have_wl = res.waterline_left.has_value();
  auto waterline_at = [&](double x) {
    const double xl = guess.cx - r0, xr = guess.cx + r0;
    const double f = std::clamp((x - xl) / (xr - xl), 0.0, 1.0);
    return (1 - f) * *res.waterline_left + f * *res.waterline_right;
  };

  // Edge points: along each ray, the sub-pixel maximum of |dI/ds| (parabola through the
  // largest sample and its two neighbours), samples every 0.5 px.
  const double h = 0.5;
  const int ns = static_cast<int>(2.0 * L / h) + 1;
  std::vector<double> prof(static_cast<std::size_t>(ns));
  struct Edge {
    cv::Point2d pt;
    double step;  ///< profile difference across the edge, `plateau` px either side [grey]
  };
  std::vector<Edge> edges;
  edges.reserve(static_cast<std::size_t>(p.rays));
  const double xmax = grey.cols - 2.0 - margin, ymax = grey.rows - 2.0 - margin;
  for (int k = 0; k < p.rays; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + 0.5) / p.rays;
    const double ux = std::cos(a), uy = std::sin(a);
    const double px = guess.cx + r0 * ux, py = guess.cy + r0 * uy;
    if (have_wl && py > waterline_at(px) - p.waterline_margin) continue;
    const double s0 = std::max(0.3 * r0, r0 - L), s1 = r0 + L;
    const double xa = guess.cx + s0 * ux, ya = guess.cy + s0 * uy;
    const double xb = guess.cx + s1 * ux, yb = guess.cy + s1 * uy;
    if (std::min(xa, xb) < margin || std::max(xa, xb) > xmax || std::min(ya, yb) < margin ||
        std::max(ya, yb) > ymax) {
      continue;
    }
    const int n = std::min(ns, static_cast<int>((s1 - s0) / h) + 1);
    if (n < 5) continue;
    ++res.rays_above;
    // Profile averaged over three parallel lines 1 px apart (tangential), against noise.
    for (int i = 0; i < n; ++i) {
      const double s = s0 + i * h;
      const double x = guess.cx + s * ux, y = guess.cy + s * uy;
      prof[static_cast<std::size_t>(i)] =
          sample(grey, x, y) + sample(grey, x - uy, y + ux) + sample(grey, x + uy, y - ux);
    }
    int best = -1;
    double bestg = 0.0;
    for (int i = 2; i + 2 < n; ++i) {
      const double g =
          prof[static_cast<std::size_t>(i + 2)] - prof[static_cast<std::size_t>(i - 2)];
      if (std::abs(g) > std::abs(bestg)) {
        bestg = g;
        best = i;
      }
    }
    if (best < 3 || best > n - 4) continue;  // at the window's end: no interior maximum
    auto grad = [&](int i) {
      return std::abs(prof[static_cast<std::size_t>(i + 2)] -
                      prof[static_cast<std::size_t>(i - 2)]);
    };
    const double gm = grad(best - 1), g0 = grad(best), gp = grad(best + 1);
    const double den = gm - 2.0 * g0 + gp;
    const double off = den < 0.0 ? std::clamp(0.5 * (gm - gp) / den, -0.5, 0.5) : 0.0;
    double s = s0 + (best + off) * h;
    const int dp = static_cast<int>(std::lround(p.plateau / h));
    const double step = std::abs(prof[static_cast<std::size_t>(std::min(n - 1, best + dp))] -
                                 prof[static_cast<std::size_t>(std::max(0, best - dp))]) /
                        3.0;
    if (p.edge == OutlineParams::Edge::midlevel) {
      // Level halfway between the plateaus `d` px either side of the gradient peak; the edge is
      // where the profile crosses it (linear interpolation between samples).
      const int di = static_cast<int>(std::lround(p.plateau / h));
      const int ia = best - di, ib = best + di;
      if (ia >= 0 && ib < n) {
        const double level =
            0.5 * (prof[static_cast<std::size_t>(ia)] + prof[static_cast<std::size_t>(ib)]);
        for (int i = ia; i < ib; ++i) {
          const double fa = prof[static_cast<std::size_t>(i)] - level;
          const double fb = prof[static_cast<std::size_t>(i + 1)] - level;
          if ((fa <= 0.0 && fb > 0.0) || (fa >= 0.0 && fb < 0.0)) {
            s = s0 + (i + fa / (fa - fb)) * h;
            break;
          }
        }
      }
    }
    const cv::Point2d e(guess.cx + s * ux, guess.cy + s * uy);
    if (have_wl && e.y > waterline_at(e.x) - p.waterline_margin) continue;
    edges.push_back({e, step});
  }
  res.edge_points = static_cast<int>(edges.size());
  if (res.edge_points < p.min_points) {
    res.why = "too few edge points above the waterline (" + std::to_string(res.edge_points) + ")";
    return res;
  }
  // No polarity rule: before a cluttered background the limb is brighter than what is behind it
  // in some directions and darker in others, and a majority rule threw the true edges of the
  // minority away and kept the shading ramp next to them. What has no clear step is left out
  // (min_contrast); clutter off the circle is RANSAC's.
  std::vector<double> steps;
  steps.reserve(edges.size());
  for (const auto& e : edges) steps.push_back(e.step);
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  const double min_step = p.min_contrast * steps[steps.size() / 2];
  std::vector<cv::Point2d> pts;
  pts.reserve(edges.size());
  for (const auto& e : edges) {
    if (e.step < min_step) {
      ++res.low_contrast;
      continue;
    }
    pts.push_back(e.pt);
  }

  std::vector<bool> in;
  const auto fit = fit_circle_ransac(pts, p.ransac_threshold, 60, 12345, &in);
  if (!fit) {
    res.why = "no consistent circle among the edge points";
    return res;
  }
  res.fit = *fit;
  // Of the points with a clear step (a ray whose step is too weak shows no edge at all).
  res.inlier_fraction =
      static_cast<double>(fit->used) / std::max(1, res.edge_points - res.low_contrast);
  if (fit->used < p.min_points) {
    res.why = "too few inliers (" + std::to_string(fit->used) + ")";
    return res;
  }
  for (std::size_t i = 0; i < pts.size() && i < in.size(); ++i)
    if (in[i]) res.inliers.push_back(pts[i]);
  res.ok = true;
  return res;
}

std::vector<OutlineResult> acquire_outline(const cv::Mat& grey, cv::Rect window, double r_min,
                                           double r_max, const OutlineParams& p) {
  window &= cv::Rect(0, 0, grey.cols, grey.rows);
  std::vector<OutlineResult> out;
  if (window.width < 8 || window.height < 8) return out;
  cv::Mat roi;
  cv::GaussianBlur(grey(window), roi, cv::Size(5, 5), 1.0);
  std::vector<cv::Vec3f> circles;
  const double mn = std::max(4.0, r_min), mx = std::max(mn + 1.0, r_max);
  cv::HoughCircles(roi, circles, cv::HOUGH_GRADIENT, 1.0, mn, 80.0, 25.0, static_cast<int>(mn),
                   static_cast<int>(mx));
  if (circles.size() > 8) circles.resize(8);
  for (const auto& c : circles) {
    Circle guess{c[0] + static_cast<double>(window.x), c[1] + static_cast<double>(window.y), c[2]};
    OutlineParams q = p;
    q.search = std::max(6.0, 0.25 * guess.r);
    auto r = detect_outline(grey, guess, q);
    if (!r.ok) continue;
    // Second pass from the refined circle with the normal window.
    auto r2 = detect_outline(grey, r.fit.circle, p);
    if (r2.ok) out.push_back(r2);
  }
  // Best first: the longest supported outline (inliers times radius), so that the buoy wins
  // over a marker or a blob inside or near it.
  std::sort(out.begin(), out.end(), [](const OutlineResult& a, const OutlineResult& b) {
    return a.fit.used * a.fit.circle.r > b.fit.used * b.fit.circle.r;
  });
  return out;
}

}  // namespace wavetank::tracking
