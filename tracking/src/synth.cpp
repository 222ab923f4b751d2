#include "wavetank/tracking/synth.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "synth_effects.hpp"
#include "synth_encode.hpp"
#include "synth_occluders.hpp"
#include "wavetank/tracking/video.hpp"

namespace wavetank::tracking {

namespace {
constexpr double kPi = std::numbers::pi;

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("synthetic video: " + what);
}

void validate(const SynthOptions& o) {
  check(o.width >= 64 && o.height >= 64, "width/height: expected at least 64 px");
  check(o.fps > 0.0, "fps: expected a positive rate [1/s]");
  check(o.duration > 0.0, "duration: expected a positive length [s]");
  check(o.scale > 0.0, "scale: expected a positive value [px/m]");
  check(o.radius > 0.0, "radius: expected a positive value [m]");
  check(o.period > 0.0, "period: expected a positive value [s]");
  check(o.wavelength > 0.0, "wavelength: expected a positive value [m]");
  check(o.blur >= 0.0 && o.noise >= 0.0, "blur/noise: expected values >= 0");
  check(o.marker == "none" || o.marker == "centre" || o.marker == "offset",
        "marker: expected none, centre or offset, got '" + o.marker + "'");
  check(o.marker_radius > 0.0 && o.marker_radius < 0.5, "marker radius: expected 0 < m < 0.5 R");
  check(o.submergence >= 0.0 && o.submergence <= 1.0, "submergence: expected 0..1 (of D)");
  check(o.paddle == "left" || o.paddle == "right",
        "paddle: expected left or right, got '" + o.paddle + "'");
  for (const auto* iv : {&o.occlusions, &o.out_of_view, &o.hands, &o.splashes})
    for (const auto& [t0, t1] : *iv)
      check(t1 > t0,
            "interval " + std::to_string(t0) + "," + std::to_string(t1) + ": expected t0 < t1 [s]");
  check(o.occluder_blur >= 0.0, "occluder blur: expected a sigma >= 0 [px]");
  check(o.subframes >= 1 && o.subframes <= 64, "subframes: expected 1..64");
  check(o.shutter > 0.0 && o.shutter <= 1.0,
        "shutter: expected a share of the frame interval in (0, 1]");
  check(o.shot_noise >= 0.0, "shot noise: expected a variance per grey level >= 0");
  check(o.flicker >= 0.0 && o.flicker < 0.5,
        "flicker: expected a relative gain amplitude in [0, 0.5)");
  check(std::abs(o.lens_k1) < 1.0 && std::abs(o.lens_k2) < 1.0, "lens k1, k2: expected |k| < 1");
  check(o.bitrate == 0.0 || o.bitrate >= 1e4,
        "bitrate: expected 0 (OpenCV's) or at least 10000 bit/s");
  check(o.background == "wall" || o.background == "lab",
        "background: expected wall or lab, got '" + o.background + "'");
  check(o.background_blur >= 0.0, "background blur: expected a sigma >= 0 [px]");
  check(o.meniscus_band >= 0.0, "meniscus band: expected a height >= 0 [px]");
  check(o.camera_distance > 0.0 && o.wall_to_buoy >= 0.0,
        "camera distance > 0 and wall-to-buoy distance >= 0 expected [m]");
  check(o.water_index >= 1.0, "water index: expected n >= 1");
  check(o.caustics >= 0.0, "caustics: expected a peak >= 0 [grey levels]");
}

double rest_x(const SynthOptions& o) { return o.x0 > 0.0 ? o.x0 : 0.5 * o.width; }
/// +1 when the wave travels to the image's right (paddle on the left), else -1.
double away(const SynthOptions& o) { return o.paddle == "right" ? -1.0 : 1.0; }
double rest_z(const SynthOptions& o) { return o.z0 > 0.0 ? o.z0 : 0.5 * o.height; }

/// Smooth start of the motion over one period: 0 before `still`, 1 after still + T.
double ramp(double tau, double T) {
  if (tau <= 0.0) return 0.0;
  if (tau >= T) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * tau / T));
}

bool in_any(double t, const std::vector<std::pair<double, double>>& iv) {
  return std::any_of(iv.begin(), iv.end(),
                     [t](const auto& p) { return t >= p.first && t <= p.second; });
}

/// Row of the water line at column u [px] for time t [s].
double waterline_row(const SynthOptions& o, double u, double t) {
  const double tau = t - o.still;
  const double w = 2.0 * kPi / o.period, k = 2.0 * kPi / o.wavelength;
  const double xr = rest_x(o);
  const double eta = ramp(tau, o.period) * o.heave_amplitude *
                     std::sin(w * std::max(tau, 0.0) + 0.3 - k * away(o) * (u - xr) / o.scale);
  const double rest = rest_z(o) + o.scale * o.radius * (2.0 * o.submergence - 1.0);
  return rest - o.scale * eta;
}
}  // namespace

namespace {
/// The buoy's state at time t [s]: the motion, the marker, and whether the buoy is in view and
/// not behind the bar (no visible share, no lens: synth_truth adds those).
SynthTruth state_at(const SynthOptions& o, double t) {
  SynthTruth s;
  const double w = 2.0 * kPi / o.period;
  const double moff = o.marker == "offset" ? 0.55 : 0.0;
  s.t = t;
  const double tau = s.t - o.still;
  const double rp = ramp(tau, o.period), ph = w * std::max(tau, 0.0);
  s.heave = rp * o.heave_amplitude * std::sin(ph);
  // Zero at rest; then -A cos(phi) about the drift: forward (d surge/dt > 0) while eta > 0.
  s.surge = -rp * o.surge_amplitude * std::cos(ph) + o.surge_drift * std::max(tau, 0.0);
  s.pitch = rp * o.pitch_amplitude * std::sin(ph + 0.25 * kPi);
  s.radius_px = o.scale * o.radius;
  s.x_px = rest_x(o) + away(o) * o.scale * s.surge;
  s.z_px = rest_z(o) - o.scale * s.heave;
  // Marker: at angle 90 deg (straight up) at rest, turned by the pitch (counter-clockwise).
  const double ang = 0.5 * kPi + s.pitch;
  s.marker_x_px = s.x_px + moff * s.radius_px * std::cos(ang);
  s.marker_z_px = s.z_px - moff * s.radius_px * std::sin(ang);
  s.visible = !in_any(s.t, o.occlusions) && !in_any(s.t, o.out_of_view);
  s.x_px_lens = s.x_px;
  s.z_px_lens = s.z_px;
  return s;
}
}  // namespace

std::vector<SynthTruth> synth_truth(const SynthOptions& o) {
  validate(o);
  const int n = static_cast<int>(std::floor(o.duration * o.fps + 1e-9));
  std::vector<SynthTruth> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    SynthTruth& s = out[static_cast<std::size_t>(i)];
    s = state_at(o, i / o.fps);
    s.visible_fraction = detail::visible_fraction(o, s);
    if (o.lens_k1 != 0.0 || o.lens_k2 != 0.0) {
      const cv::Point2d d = detail::lens_distort(o, {s.x_px, s.z_px});
      s.x_px_lens = d.x;
      s.z_px_lens = d.y;
    }
  }
  return out;
}

cv::Mat synth_background(const SynthOptions& o) {
  if (o.background == "lab") return detail::lab_background(o);
  cv::Mat bg(o.height, o.width, CV_8UC3);
  for (int y = 0; y < o.height; ++y) {
    auto* row = bg.ptr<cv::Vec3b>(y);
    const double g = 42.0 + 22.0 * y / o.height;
    for (int x = 0; x < o.width; ++x) {
      row[x] = cv::Vec3b(cv::saturate_cast<uchar>(g + 12), cv::saturate_cast<uchar>(g + 4),
                         cv::saturate_cast<uchar>(g));
    }
  }
  // Texture: soft blobs and a faint grid (a back wall with tape and marks).
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> ux(0.0, o.width), uy(0.0, o.height), ur(10.0, 60.0),
      uc(-18.0, 18.0);
  cv::Mat tex(o.height, o.width, CV_16SC3, cv::Scalar::all(0));
  for (int i = 0; i < 40; ++i) {
    const double c = uc(rng);
    cv::circle(tex, cv::Point(static_cast<int>(ux(rng)), static_cast<int>(uy(rng))),
               static_cast<int>(ur(rng)), cv::Scalar(c, c, c), cv::FILLED, cv::LINE_AA);
  }
  const int grid = std::max(20, static_cast<int>(0.05 * o.scale));
  for (int x = grid / 2; x < o.width; x += grid)
    cv::line(tex, {x, 0}, {x, o.height - 1}, cv::Scalar::all(10), 1, cv::LINE_AA);
  for (int y = grid / 2; y < o.height; y += grid)
    cv::line(tex, {0, y}, {o.width - 1, y}, cv::Scalar::all(10), 1, cv::LINE_AA);
  cv::GaussianBlur(tex, tex, cv::Size(0, 0), 3.0);
  cv::Mat bg16;
  bg.convertTo(bg16, CV_16SC3);
  bg16 += tex;
  bg16.convertTo(bg, CV_8UC3);
  return bg;
}

namespace {
/// The scene at the state s (its time s.t): background, buoy, water, occluders, before the
/// camera (exposure, lens, optics, gain, noise).
cv::Mat3f render_scene(const SynthOptions& o, const SynthTruth& s, const cv::Mat& background) {
  cv::Mat3f img;
  background.convertTo(img, CV_32FC3);
  const double R = s.radius_px;
  // Lambertian sphere, light from above, a little from the left and in front (unit vector, image
  // axes x right, y down, z towards the camera), with ambient light.
  const double lx = -0.30, ly = -0.80, lz = 0.52;  // |l| = 1: mostly from above (ceiling lights)
  const double ambient = 0.45, diffuse = 0.55;
  const bool marker = o.marker != "none";
  const double rm = o.marker_radius * R;
  if (s.visible && !in_any(s.t, o.out_of_view)) {
    const int x0 = std::max(0, static_cast<int>(s.x_px - R - 3));
    const int x1 = std::min(o.width - 1, static_cast<int>(s.x_px + R + 3));
    const int y0 = std::max(0, static_cast<int>(s.z_px - R - 3));
    const int y1 = std::min(o.height - 1, static_cast<int>(s.z_px + R + 3));
    for (int y = y0; y <= y1; ++y) {
      auto* row = img[y];
      for (int x = x0; x <= x1; ++x) {
        const double dx = x - s.x_px, dy = y - s.z_px;  // pixel centres at integer coordinates
        const double d = std::hypot(dx, dy);
        const double cov = std::clamp(R - d + 0.5, 0.0, 1.0);  // area coverage of the disc edge
        if (cov <= 0.0) continue;
        const double rho = std::min(d / R, 1.0);
        const double nz = std::sqrt(std::max(0.0, 1.0 - rho * rho));
        const double nx = d > 0 ? dx / d * rho : 0.0, ny = d > 0 ? dy / d * rho : 0.0;
        const double shade = ambient + diffuse * std::max(0.0, nx * lx + ny * ly + nz * lz);
        cv::Vec3d c(o.sphere_bgr[0] * shade, o.sphere_bgr[1] * shade, o.sphere_bgr[2] * shade);
        if (marker) {
          const double md = std::hypot(x - s.marker_x_px, y - s.marker_z_px);
          const double mc = std::clamp(rm - md + 0.5, 0.0, 1.0);
          const cv::Vec3d m(o.marker_bgr[0] * shade, o.marker_bgr[1] * shade,
                            o.marker_bgr[2] * shade);
          c = c * (1.0 - mc) + m * mc;
        }
        cv::Vec3f& px = row[x];
        for (int ch = 0; ch < 3; ++ch)
          px[ch] = static_cast<float>(px[ch] * (1.0 - cov) + c[ch] * cov);
      }
    }
  }
  std::vector<double> wl(static_cast<std::size_t>(o.width));
  for (int x = 0; x < o.width; ++x) wl[static_cast<std::size_t>(x)] = waterline_row(o, x, s.t);
  if (o.refraction) detail::refract_submerged(o, wl, img);
  detail::add_caustics(o, wl, s.t, img);
  // Water: below the (anti-aliased) water line, tinted and with less contrast; a dark
  // meniscus band 2 px wide at the line.
  const cv::Vec3f water(120.f, 105.f, 60.f);
  for (int x = 0; x < o.width; ++x) {
    const double yw = wl[static_cast<std::size_t>(x)];
    const int ys = std::max(0, static_cast<int>(std::floor(yw)) - 2);
    for (int y = ys; y < o.height; ++y) {
      const double a = std::clamp(y - yw + 0.5, 0.0, 1.0) * 0.55;
      const double men = std::clamp(1.0 - std::abs(y - yw) / 1.5, 0.0, 1.0) * 0.45;
      cv::Vec3f& px = img(y, x);
      for (int ch = 0; ch < 3; ++ch) {
        const double v = px[ch] * (1.0 - a) + water[ch] * a;
        px[ch] = static_cast<float>(v * (1.0 - men));
      }
    }
  }
  for (const auto& [t0, t1] : o.occlusions) {
    if (s.t >= t0 && s.t <= t1) {
      const double w = 3.0 * R;
      cv::rectangle(img, cv::Point(static_cast<int>(rest_x(o) - w), 0),
                    cv::Point(static_cast<int>(rest_x(o) + w), o.height - 1),
                    cv::Scalar(45, 40, 40), cv::FILLED);
    }
  }
  detail::add_meniscus_band(o, wl, img);
  detail::draw_occluders(o, s.t, img);
  return img;
}

bool has_lens(const SynthOptions& o) { return o.lens_k1 != 0.0 || o.lens_k2 != 0.0; }

/// The recorded frame: the exposure (sub-frames), the lens, the optics' blur, the exposure
/// gain, the sensor noise, 8-bit quantisation (saturating).
cv::Mat render_frame(const SynthOptions& o, const SynthTruth& s, const cv::Mat& background,
                     const cv::Mat& map_x, const cv::Mat& map_y) {
  cv::Mat3f img;
  if (o.subframes <= 1) {
    img = render_scene(o, s, background);
  } else {
    const double e = o.shutter / o.fps;
    img = cv::Mat3f::zeros(o.height, o.width);
    for (int k = 0; k < o.subframes; ++k) {
      const double tk = s.t + e * ((k + 0.5) / o.subframes - 0.5);
      img += render_scene(o, state_at(o, tk), background);
    }
    img *= 1.0 / o.subframes;
  }
  if (!map_x.empty()) {
    cv::Mat3f d;
    cv::remap(img, d, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    img = d;
  }
  if (o.blur > 0.0) cv::GaussianBlur(img, img, cv::Size(0, 0), o.blur);
  const double gain = detail::exposure_gain(o, std::lround(s.t * o.fps));
  if (gain != 1.0) img *= gain;
  detail::add_sensor_noise(o, s.t, img);
  cv::Mat out;
  img.convertTo(out, CV_8UC3);
  return out;
}
}  // namespace

cv::Mat synth_frame(const SynthOptions& o, const SynthTruth& s, const cv::Mat& background) {
  cv::Mat mx, my;
  if (has_lens(o)) detail::lens_maps(o, mx, my);
  return render_frame(o, s, background, mx, my);
}

std::filesystem::path truth_path_for(const std::filesystem::path& video) {
  std::filesystem::path p = video;
  p.replace_extension(".truth.csv");
  return p;
}

void write_synthetic_video(const SynthOptions& o, const std::filesystem::path& video,
                           const std::filesystem::path& truth_csv,
                           const std::function<void(int, int)>& progress) {
  const auto truth = synth_truth(o);
  const cv::Mat bg = synth_background(o);
  cv::Mat mx, my;
  if (has_lens(o)) detail::lens_maps(o, mx, my);
  const int n = static_cast<int>(truth.size());
  const cv::Size size(o.width, o.height);
  if (o.bitrate > 0.0) {
    detail::FfmpegH264Writer w(video, o.fps, size, o.bitrate);
    for (int i = 0; i < n; ++i) {
      w.write(render_frame(o, truth[static_cast<std::size_t>(i)], bg, mx, my));
      if (progress) progress(i + 1, n);
    }
    w.close();
  } else {
    cv::VideoWriter w = open_h264_writer(video, o.fps, size);
    for (int i = 0; i < n; ++i) {
      w.write(render_frame(o, truth[static_cast<std::size_t>(i)], bg, mx, my));
      if (progress) progress(i + 1, n);
    }
    w.release();
  }
  if (truth_csv.has_parent_path()) std::filesystem::create_directories(truth_csv.parent_path());
  std::ofstream out(truth_csv);
  if (!out) throw std::runtime_error("cannot open '" + truth_csv.string() + "' for writing");
  out.precision(10);
  out << "frame,t [s],x_px [px],z_px [px],radius_px [px],surge [m],heave [m],pitch [rad],"
         "marker_x_px [px],marker_z_px [px],visible,visible_fraction [-],x_px_lens [px],"
         "z_px_lens [px]\n";
  for (int i = 0; i < n; ++i) {
    const auto& s = truth[static_cast<std::size_t>(i)];
    out << i << ',' << s.t << ',' << s.x_px << ',' << s.z_px << ',' << s.radius_px << ',' << s.surge
        << ',' << s.heave << ',' << s.pitch << ',' << s.marker_x_px << ',' << s.marker_z_px << ','
        << (s.visible ? 1 : 0) << ',' << s.visible_fraction << ',' << s.x_px_lens << ','
        << s.z_px_lens << '\n';
  }
  if (!out) throw std::runtime_error("error writing '" + truth_csv.string() + "'");
}

}  // namespace wavetank::tracking
