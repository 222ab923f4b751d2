#include "synth_occluders.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <opencv2/imgproc.hpp>

namespace wavetank::tracking::detail {

namespace {
double rest_x(const SynthOptions& o) { return o.x0 > 0.0 ? o.x0 : 0.5 * o.width; }
double rest_z(const SynthOptions& o) { return o.z0 > 0.0 ? o.z0 : 0.5 * o.height; }

double capsule_distance(const Capsule& c, cv::Point2d p) {
  const cv::Point2d ab = c.b - c.a;
  const double L2 = ab.dot(ab);
  const double u = L2 > 0.0 ? std::clamp((p - c.a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return cv::norm(p - (c.a + u * ab)) - c.r;
}

/// The bounding box of a shape, grown by `pad` [px], clipped to the image.
cv::Rect bounds(const std::vector<Capsule>& shape, double pad, cv::Size size) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& c : shape) {
    x0 = std::min({x0, c.a.x - c.r, c.b.x - c.r});
    x1 = std::max({x1, c.a.x + c.r, c.b.x + c.r});
    y0 = std::min({y0, c.a.y - c.r, c.b.y - c.r});
    y1 = std::max({y1, c.a.y + c.r, c.b.y + c.r});
  }
  const cv::Rect r(static_cast<int>(std::floor(x0 - pad)), static_cast<int>(std::floor(y0 - pad)),
                   static_cast<int>(std::ceil(x1 - x0 + 2 * pad)) + 1,
                   static_cast<int>(std::ceil(y1 - y0 + 2 * pad)) + 1);
  return r & cv::Rect(0, 0, size.width, size.height);
}

/// Fills the coverage (0..1, anti-aliased by the signed distance) of a shape in `box`.
void coverage(const std::vector<Capsule>& shape, cv::Rect box, cv::Mat1f& cov) {
  cov.create(box.height, box.width);
  for (int y = 0; y < box.height; ++y)
    for (int x = 0; x < box.width; ++x) {
      const double sd =
          signed_distance(shape, {static_cast<double>(box.x + x), static_cast<double>(box.y + y)});
      cov(y, x) = static_cast<float>(std::clamp(0.5 - sd, 0.0, 1.0));
    }
}
}  // namespace

double signed_distance(const std::vector<Capsule>& shape, cv::Point2d p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& c : shape) d = std::min(d, capsule_distance(c, p));
  return d;
}

std::vector<Capsule> hand_shape(const SynthOptions& o, double t) {
  std::vector<Capsule> h;
  for (const auto& [t0, t1] : o.hands) {
    if (t < t0 || t > t1) continue;
    const double R = o.scale * o.radius;
    const double f = (t - t0) / (t1 - t0);
    const double hx = rest_x(o) + (-3.0 + 6.0 * f) * R, hy = rest_z(o) - 0.3 * R;
    const cv::Point2d c(hx, hy);
    auto P = [&](double dx, double dy) { return c + cv::Point2d(dx * R, dy * R); };
    h.push_back({P(0.3, -8.0), P(0.0, -0.6), 0.45 * R});  // arm, from above the frame
    h.push_back({P(0.0, -0.4), P(0.0, 0.2), 0.55 * R});   // palm
    for (double dx : {-0.39, -0.13, 0.13, 0.39})          // fingers, a little spread
      h.push_back({P(dx, 0.4), P(1.2 * dx, 1.25 + 0.1 * (0.4 - std::abs(dx))), 0.12 * R});
    h.push_back({P(0.5, 0.0), P(0.95, 0.45), 0.13 * R});  // thumb
  }
  return h;
}

std::vector<Capsule> splash_shape(const SynthOptions& o, double t) {
  std::vector<Capsule> s;
  const double R = o.scale * o.radius;
  const double g = 9.81 * o.scale;  // [px/s^2]
  int k = 0;
  for (const auto& [t0, t1] : o.splashes) {
    ++k;
    if (t < t0 || t > t1) continue;
    std::mt19937_64 rng(o.seed * 1000003u + static_cast<std::uint64_t>(k));
    std::uniform_real_distribution<double> ux(-1.2, 1.2), uh(0.6, 1.6), ur(0.03, 0.10),
        us(-0.5, 0.5), ul(0.0, 1.0);
    const double base = rest_z(o) + 0.2 * R;  // about the waterline
    const double span = t1 - t0;
    for (int i = 0; i < 40; ++i) {
      // A droplet rises to 0.6..1.6 R above the base and falls back (flight 2 sqrt(2 h / g));
      // launches spread over the interval so that the last lands by t1.
      const double x = rest_x(o) + ux(rng) * R, hgt = uh(rng) * R;
      const double vy = -std::sqrt(2.0 * g * hgt), flight = 2.0 * -vy / g;
      const double launch = t0 + ul(rng) * std::max(0.0, span - flight);
      const double vx = us(rng) * R / flight, r = ur(rng) * R;
      const double tau = t - launch;
      if (tau < 0.0 || tau > flight) continue;
      const cv::Point2d p(x + vx * tau, base + vy * tau + 0.5 * g * tau * tau);
      // A short streak along the velocity (the droplet moves during the exposure).
      const cv::Point2d v(vx, vy + g * tau);
      s.push_back({p, p - v * (0.25 / o.fps), r});
    }
  }
  return s;
}

double visible_fraction(const SynthOptions& o, const SynthTruth& s) {
  for (const auto& [t0, t1] : o.out_of_view)
    if (s.t >= t0 && s.t <= t1) return 0.0;
  for (const auto& [t0, t1] : o.occlusions)
    if (s.t >= t0 && s.t <= t1) return 0.0;  // the bar (6 R wide) covers the buoy
  auto shape = hand_shape(o, s.t);
  const auto sp = splash_shape(o, s.t);
  shape.insert(shape.end(), sp.begin(), sp.end());
  if (shape.empty()) return 1.0;
  const double R = s.radius_px, h = 0.5;
  long in = 0, seen = 0;
  for (double y = -R; y <= R; y += h)
    for (double x = -R; x <= R; x += h) {
      if (x * x + y * y > R * R) continue;
      ++in;
      if (signed_distance(shape, {s.x_px + x, s.z_px + y}) > 0.0) ++seen;
    }
  return in > 0 ? static_cast<double>(seen) / static_cast<double>(in) : 1.0;
}

void draw_occluders(const SynthOptions& o, double t, cv::Mat3f& img) {
  const auto hand = hand_shape(o, t);
  if (!hand.empty()) {
    const double pad = 3.0 * o.occluder_blur + 2.0;
    const cv::Rect box = bounds(hand, pad, img.size());
    if (box.area() > 0) {
      cv::Mat1f cov;
      coverage(hand, box, cov);
      if (o.occluder_blur > 0.0) cv::GaussianBlur(cov, cov, cv::Size(0, 0), o.occluder_blur);
      // Skin, lit from above: brighter at the top of the box.
      for (int y = 0; y < box.height; ++y) {
        const float shade = static_cast<float>(1.05 - 0.25 * y / std::max(1, box.height));
        const cv::Vec3f skin(110.f * shade, 140.f * shade, 200.f * shade);
        for (int x = 0; x < box.width; ++x) {
          const float a = cov(y, x);
          if (a <= 0.f) continue;
          cv::Vec3f& px = img(box.y + y, box.x + x);
          px = px * (1.f - a) + skin * a;
        }
      }
    }
  }
  const auto drops = splash_shape(o, t);
  if (!drops.empty()) {
    const cv::Rect box = bounds(drops, 2.0, img.size());
    if (box.area() > 0) {
      cv::Mat1f cov;
      coverage(drops, box, cov);
      const cv::Vec3f white(235.f, 238.f, 240.f);
      for (int y = 0; y < box.height; ++y)
        for (int x = 0; x < box.width; ++x) {
          const float a = 0.85f * cov(y, x);
          if (a <= 0.f) continue;
          cv::Vec3f& px = img(box.y + y, box.x + x);
          px = px * (1.f - a) + white * a;
        }
    }
  }
}

}  // namespace wavetank::tracking::detail
