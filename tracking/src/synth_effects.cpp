#include "synth_effects.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace wavetank::tracking::detail {

namespace {
constexpr double kPi = std::numbers::pi;
double rest_x(const SynthOptions& o) { return o.x0 > 0.0 ? o.x0 : 0.5 * o.width; }
}  // namespace

cv::Mat lab_background(const SynthOptions& o) {
  cv::Mat3f bg(o.height, o.width, cv::Vec3f(70.f, 75.f, 80.f));
  std::mt19937_64 rng(o.seed * 31u + 7u);
  std::uniform_real_distribution<double> ux(-0.1 * o.width, o.width), uy(-0.1 * o.height, o.height),
      uw(0.05, 0.4), uc(30.0, 190.0);
  for (int i = 0; i < 60; ++i) {
    const int x = static_cast<int>(ux(rng)), y = static_cast<int>(uy(rng));
    const int w = static_cast<int>(uw(rng) * o.width), h = static_cast<int>(uw(rng) * o.height);
    const double b = uc(rng), g = uc(rng), r = uc(rng);
    cv::rectangle(bg, cv::Rect(x, y, w, h), cv::Scalar(b, g, r), cv::FILLED);
  }
  if (o.background_blur > 0.0) cv::GaussianBlur(bg, bg, cv::Size(0, 0), o.background_blur);
  // The supports, at the glass (in focus): 40 mm uprights and a bottom rail.
  const double half = 0.02 * o.scale;
  for (double off : {-0.22, 0.22}) {
    const double c = rest_x(o) + off * o.scale;
    cv::rectangle(bg, cv::Point2d(c - half, 0), cv::Point2d(c + half, o.height - 1),
                  cv::Scalar(28, 30, 34), cv::FILLED);
    cv::line(bg, cv::Point2d(c - 0.5 * half, 0), cv::Point2d(c - 0.5 * half, o.height - 1),
             cv::Scalar(60, 64, 70), 2);  // a highlight on the steel
  }
  cv::rectangle(bg, cv::Point2d(0, o.height - 0.03 * o.scale),
                cv::Point2d(o.width - 1, o.height - 1), cv::Scalar(28, 30, 34), cv::FILLED);
  cv::Mat out;
  bg.convertTo(out, CV_8UC3);
  return out;
}

double refraction_magnification(const SynthOptions& o) {
  const double D = o.camera_distance, d = o.wall_to_buoy, n = o.water_index;
  return (D + d) / (D + d / n);
}

void refract_submerged(const SynthOptions& o, const std::vector<double>& waterline,
                       cv::Mat3f& img) {
  const double M = refraction_magnification(o);
  const cv::Matx33d K = camera_matrix(o);
  const double ax = K(0, 2), ay = K(1, 2);
  cv::Mat1f mx(img.size()), my(img.size());
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      mx(y, x) = static_cast<float>(ax + (x - ax) / M);
      my(y, x) = static_cast<float>(ay + (y - ay) / M);
    }
  cv::Mat3f seen;
  cv::remap(img, seen, mx, my, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  for (int x = 0; x < img.cols; ++x) {
    const double yw = waterline[static_cast<std::size_t>(x)];
    for (int y = std::max(0, static_cast<int>(std::floor(yw))); y < img.rows; ++y) {
      // Anti-aliased at the line: the share of the pixel below it.
      const float a = static_cast<float>(std::clamp(y - yw + 0.5, 0.0, 1.0));
      img(y, x) = img(y, x) * (1.f - a) + seen(y, x) * a;
    }
  }
}

void add_meniscus_band(const SynthOptions& o, const std::vector<double>& waterline,
                       cv::Mat3f& img) {
  const double h = o.meniscus_band;
  if (h <= 0.0) return;
  for (int x = 0; x < img.cols; ++x) {
    const double yc = waterline[static_cast<std::size_t>(x)] - 0.5 * h - 1.0;
    const int y0 = std::max(0, static_cast<int>(yc - 2.0 * h)),
              y1 = std::min(img.rows - 1, static_cast<int>(yc + 2.0 * h));
    for (int y = y0; y <= y1; ++y) {
      const double z = (y - yc) / (0.4 * h);
      const float add = static_cast<float>(90.0 * std::exp(-0.5 * z * z));
      img(y, x) += cv::Vec3f(add, add, add);
    }
  }
}

void add_caustics(const SynthOptions& o, const std::vector<double>& waterline, double t,
                  cv::Mat3f& img) {
  if (o.caustics <= 0.0) return;
  // Two crossed families of lines about 1/8 wavelength apart, moving with the wave.
  const double k = 2.0 * kPi / (0.125 * o.wavelength * o.scale);  // [rad/px]
  const double c = o.wavelength / o.period * o.scale;             // [px/s]
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const double yw = waterline[static_cast<std::size_t>(x)];
      if (y < yw) continue;
      const double xs = x - c * t;
      const double p1 = std::cos(k * (0.8 * xs + 0.6 * y) + 1.3 * std::sin(0.37 * k * y));
      const double p2 = std::cos(k * (0.7 * xs - 0.7 * y) + 1.1 * std::sin(0.29 * k * xs));
      const double line = std::pow(std::max(0.0, p1 * p2), 6.0);
      const double fade = std::exp(-(y - yw) / (0.25 * img.rows));  // fades with depth
      const float add = static_cast<float>(o.caustics * line * fade);
      img(y, x) += cv::Vec3f(add, add, add);
    }
}

cv::Matx33d camera_matrix(const SynthOptions& o) {
  return {static_cast<double>(o.width),
          0.0,
          0.5 * (o.width - 1),
          0.0,
          static_cast<double>(o.width),
          0.5 * (o.height - 1),
          0.0,
          0.0,
          1.0};
}

cv::Point2d lens_distort(const SynthOptions& o, cv::Point2d p) {
  const cv::Matx33d K = camera_matrix(o);
  const double xn = (p.x - K(0, 2)) / K(0, 0), yn = (p.y - K(1, 2)) / K(1, 1);
  const double r2 = xn * xn + yn * yn;
  const double f = 1.0 + o.lens_k1 * r2 + o.lens_k2 * r2 * r2;
  return {K(0, 2) + K(0, 0) * xn * f, K(1, 2) + K(1, 1) * yn * f};
}

void lens_maps(const SynthOptions& o, cv::Mat& map_x, cv::Mat& map_y) {
  // For each recorded (distorted) pixel the ideal one it shows: OpenCV's iterative inverse.
  std::vector<cv::Point2f> rec;
  rec.reserve(static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height));
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x)
      rec.emplace_back(static_cast<float>(x), static_cast<float>(y));
  std::vector<cv::Point2f> ideal;
  const cv::Matx33d K = camera_matrix(o);
  const std::vector<double> dist = {o.lens_k1, o.lens_k2, 0.0, 0.0, 0.0};
  cv::undistortPoints(rec, ideal, K, dist, cv::noArray(), K,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 1e-6));
  map_x.create(o.height, o.width, CV_32FC1);
  map_y.create(o.height, o.width, CV_32FC1);
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      const cv::Point2f& q = ideal[static_cast<std::size_t>(y) * static_cast<std::size_t>(o.width) +
                                   static_cast<std::size_t>(x)];
      map_x.at<float>(y, x) = q.x;
      map_y.at<float>(y, x) = q.y;
    }
}

double exposure_gain(const SynthOptions& o, long frame) {
  if (o.flicker <= 0.0) return 1.0;
  std::mt19937_64 rng(o.seed * 2654435761u + static_cast<std::uint64_t>(frame));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double t = static_cast<double>(frame) / o.fps;
  return 1.0 + o.flicker * (0.7 * std::sin(2.0 * kPi * 0.5 * t + 1.0) + 0.3 * u(rng));
}

void add_sensor_noise(const SynthOptions& o, double t, cv::Mat3f& img) {
  if (o.noise <= 0.0 && o.shot_noise <= 0.0) return;
  cv::Mat3f n(img.size());
  cv::theRNG().state = o.seed * 7919u + static_cast<std::uint64_t>(t * 1e6);
  if (o.shot_noise <= 0.0) {
    cv::randn(n, cv::Scalar::all(0.0), cv::Scalar::all(o.noise));
    img += n;
    return;
  }
  cv::randn(n, cv::Scalar::all(0.0), cv::Scalar::all(1.0));
  const float read2 = static_cast<float>(o.noise * o.noise),
              shot = static_cast<float>(o.shot_noise);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      cv::Vec3f& p = img(y, x);
      const cv::Vec3f& z = n(y, x);
      for (int c = 0; c < 3; ++c) p[c] += z[c] * std::sqrt(read2 + shot * std::max(0.f, p[c]));
    }
}

}  // namespace wavetank::tracking::detail
