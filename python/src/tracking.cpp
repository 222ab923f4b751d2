// wavetank.tracking (built with OpenCV only): track a video to numpy arrays (status, method and
// uncertainty per frame) with the GIL released, the progress callback re-acquiring it; read
// a calibration file; the two-point scale.
#include <optional>
#include <stdexcept>
#include <utility>

#include "common.hpp"
#include "wavetank/tracking/calibration.hpp"
#include "wavetank/tracking/colour.hpp"
#include "wavetank/tracking/tracker.hpp"

namespace wavetank::python {

namespace tk = wavetank::tracking;
using namespace pybind11::literals;

namespace {

cv::Rect rect(const std::vector<int>& v, const char* what) {
  if (v.size() != 4)
    throw std::invalid_argument(std::string(what) + ": expected (x, y, width, height) [px], got " +
                                std::to_string(v.size()) + " numbers");
  return {v[0], v[1], v[2], v[3]};
}

py::dict track(const std::string& video, std::optional<double> diameter, const std::string& method,
               std::optional<std::pair<double, double>> rest,
               std::optional<std::pair<double, double>> rest_xz,
               std::optional<std::vector<int>> roi, std::optional<std::string> colour,
               std::optional<std::vector<int>> colour_from, bool pitch,
               std::optional<std::string> calibration, std::optional<double> capture_fps,
               bool scale_per_frame, long max_frames, py::object progress) {
  tk::TrackOptions o;
  o.method = tk::parse_method(method);
  o.diameter = diameter;
  o.scale_per_frame = scale_per_frame;
  if (roi) o.roi = rect(*roi, "roi");
  if (colour) o.colour = tk::parse_colour(*colour);
  if (colour_from) o.colour_region = rect(*colour_from, "colour_from");
  o.pitch = pitch;
  if (calibration) o.calibration = tk::read_calibration(*calibration);
  o.rest_window = rest;
  if (rest_xz) o.rest_position = cv::Point2d(rest_xz->first, rest_xz->second);
  if (rest && rest_xz) throw std::invalid_argument("give rest or rest_xz, not both");
  o.capture_fps = capture_fps;
  o.max_frames = max_frames;
  std::optional<py::error_already_set> error;
  std::function<void(long, long)> cb;
  if (!progress.is_none())
    cb = [&](long done, long total) {
      py::gil_scoped_acquire gil;
      if (error) return;
      try {
        progress(done, total);
      } catch (py::error_already_set& e) {
        error.emplace(std::move(e));
      }
    };
  tk::TrackResult r;
  {
    py::gil_scoped_release nogil;
    r = tk::track_video(video, o, cb);
  }
  if (error) throw std::move(*error);
  const std::size_t n = r.samples.size();
  std::vector<double> t(n), xp(n), zp(n), rp(n), x(n), z(n), surge(n), heave(n), pt(n), q(n),
      res(n), unc(n);
  std::vector<long> frame(n);
  py::list status, meth;
  for (std::size_t i = 0; i < n; ++i) {
    const tk::Sample& s = r.samples[i];
    frame[i] = s.frame;
    t[i] = s.t;
    xp[i] = s.x_px;
    zp[i] = s.z_px;
    rp[i] = s.radius_px;
    x[i] = s.x;
    z[i] = s.z;
    surge[i] = s.surge;
    heave[i] = s.heave;
    pt[i] = s.pitch;
    q[i] = s.quality;
    res[i] = s.residual;
    unc[i] = s.uncertainty;
    status.append(s.status);
    meth.append(s.method);
  }
  py::dict samples("frame"_a = take(std::move(frame)), "t"_a = take(std::move(t)),
                   "x_px"_a = take(std::move(xp)), "z_px"_a = take(std::move(zp)),
                   "radius_px"_a = take(std::move(rp)), "x"_a = take(std::move(x)),
                   "z"_a = take(std::move(z)), "surge"_a = take(std::move(surge)),
                   "heave"_a = take(std::move(heave)), "pitch"_a = take(std::move(pt)),
                   "quality"_a = take(std::move(q)), "residual"_a = take(std::move(res)),
                   "uncertainty"_a = take(std::move(unc)), "status"_a = status, "method"_a = meth);
  return py::dict(
      "samples"_a = samples,
      "video"_a =
          py::dict("fps"_a = r.video.fps, "width"_a = r.video.width, "height"_a = r.video.height,
                   "frames"_a = r.video.frame_count, "codec"_a = r.video.codec),
      "scale_source"_a = r.scale_source, "metres_per_px"_a = r.metres_per_px,
      "diameter_scale"_a = r.diameter_scale, "diameter_scale_spread"_a = r.diameter_scale_spread,
      "rest"_a = py::make_tuple(r.rest.x, r.rest.y), "has_pitch"_a = r.has_pitch,
      "frames"_a = r.frames, "tracked"_a = r.tracked, "lost"_a = r.lost,
      "reacquisitions"_a = r.reacquisitions, "seconds"_a = r.seconds, "warnings"_a = r.warnings);
}

}  // namespace

void bind_tracking(py::module_& m) {
  m.def("track_video", &track, "video"_a, py::kw_only(), "diameter"_a = py::none(),
        "method"_a = "auto", "rest"_a = py::none(), "rest_xz"_a = py::none(), "roi"_a = py::none(),
        "colour"_a = py::none(), "colour_from"_a = py::none(), "pitch"_a = false,
        "calibration"_a = py::none(), "capture_fps"_a = py::none(), "scale_per_frame"_a = false,
        "max_frames"_a = 0, "progress"_a = py::none(),
        "Tracks the buoy through `video` (as `wavetank track`); see wavetank.tracking.track.");
  m.def(
      "calibration_summary",
      [](const std::string& path) {
        const tk::Calibration c = tk::read_calibration(path);
        tk::validate(c);
        py::dict d;
        if (c.two_points) d["metres_per_px"] = c.two_points->metres_per_px();
        d["homography"] = c.homography.has_value();
        d["lens"] = c.lens.has_value();
        if (c.lens) d["lens_rms_px"] = c.lens->rms;
        if (c.parallax) d["parallax_factor"] = c.parallax->factor();
        return d;
      },
      "path"_a,
      "Reads and checks a calibration TOML (docs/tracking.md): a dict of what it holds\n"
      "(metres_per_px [m/px] of a two-point scale, homography, lens and its rms [px],\n"
      "parallax_factor [-]). Errors name the file and key.");
  m.def(
      "two_point_scale",
      [](std::pair<double, double> a, std::pair<double, double> b, double length) {
        tk::TwoPointScale s{{a.first, a.second}, {b.first, b.second}, length};
        tk::Calibration c;
        c.two_points = s;
        tk::validate(c);
        return s.metres_per_px();
      },
      "a"_a, "b"_a, "length"_a,
      "Scale [m/px] of two image points a, b [px] a known length [m] apart.");
}

}  // namespace wavetank::python
