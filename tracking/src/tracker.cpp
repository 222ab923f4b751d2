#include "wavetank/tracking/tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "wavetank/tracking/template_match.hpp"

namespace wavetank::tracking {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A value as a message shows it (shortest of fixed and scientific, as %g).
std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/// A box as TrackOptions::roi is given: x,y,w,h [px].
std::string box(const cv::Rect& r) {
  return std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.width) + "," +
         std::to_string(r.height);
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

cv::Rect around(cv::Point2d c, double half_w, double half_h) {
  return cv::Rect(static_cast<int>(c.x - half_w), static_cast<int>(c.y - half_h),
                  static_cast<int>(2 * half_w), static_cast<int>(2 * half_h));
}

/// The key template's box for a buoy of centre c and radius r [px]: its upper part, from
/// 0.95 r to 0.3 r above the centre and 0.7 r either side, so that neither the background
/// nor the waterline (which do not move with the buoy, and rise to 0.15 r above the centre
/// of a buoy floating half-submerged in a wave) dominate the correlation.
cv::Rect upper_key_box(cv::Point2d c, double r) {
  return cv::Rect(static_cast<int>(c.x - 0.7 * r), static_cast<int>(c.y - 0.95 * r),
                  static_cast<int>(1.4 * r), static_cast<int>(0.65 * r));
}

/// Per-frame detection in pixels, before any conversion to metres.
struct Detection {
  bool ok = false;
  cv::Point2d c;
  double r = kNaN;
  double quality = 0.0, residual = kNaN, sigma = kNaN;
  double coverage = -1.0;  ///< outline: inlier rays / rays above the water [-]
  std::string method;
  std::optional<cv::Point2d> marker;
  bool trusted = false;  ///< passed the consistency checks (consistency.hpp)
  double u_px = kNaN;    ///< standard uncertainty of one coordinate [px]
  std::string why;       ///< the failed check when found but not trusted
};

/// The detectors and the state that carries from frame to frame.
class FrameTracker {
 public:
  FrameTracker(const TrackOptions& o, cv::Size size)
      : o_(o), size_(size), judge_(o.consistency), model_(o.consistency.model_frames) {}

  /// `tick`: the frame's time in nominal intervals (FrameClock), from its container timestamp.
  Detection step(const cv::Mat& bgr, const cv::Mat& grey, long frame, double tick);
  bool locked() const { return locked_; }
  const ConsistencyJudge& judge() const { return judge_; }

 private:
  Detection outline(const cv::Mat& grey, long frame);
  Detection colour(const cv::Mat& bgr, long frame);
  Detection templ(const cv::Mat& grey, long frame);
  cv::Rect search_window(double half) const;
  bool plausible_jump(cv::Point2d c) const;
  void accept(const Detection& d);
  void check(Detection& d, const cv::Mat& grey, long frame, bool fallback);
  /// Where the constant-velocity prediction puts the buoy in this frame [px].
  cv::Point2d ahead() const { return last_ + vel_ * (locked_ ? tick_ - last_tick_ : 1.0); }

  const TrackOptions& o_;
  cv::Size size_;
  bool locked_ = false;
  bool ever_ = false;
  int lost_ = 0;
  cv::Point2d last_, vel_{0, 0};         ///< last accepted centre [px], velocity [px / interval]
  double tick_ = 0.0, last_tick_ = 0.0;  ///< this frame's and the last accepted one's time [-]
  double r_ref_ = kNaN, contrast_ref_ = kNaN, area_ref_ = kNaN;
  std::vector<double> r_hist_;
  std::unique_ptr<TemplateMatcher> key_;
  std::optional<HsvRange> colour_;
  std::optional<cv::Point2d> marker_last_;
  ConsistencyJudge judge_;
  MotionModel model_;
};

cv::Rect FrameTracker::search_window(double half) const {
  if (!ever_) {
    return o_.roi ? *o_.roi : cv::Rect(0, 0, size_.width, size_.height);
  }
  if (lost_ > o_.max_lost_local) return cv::Rect(0, 0, size_.width, size_.height);
  const double grow = half * (1.0 + 0.5 * lost_);
  return around(ahead(), grow, grow) & cv::Rect(0, 0, size_.width, size_.height);
}

bool FrameTracker::plausible_jump(cv::Point2d c) const {
  if (!locked_) return true;
  const double lim = std::max(
      10.0, 3.0 * cv::norm(ahead() - last_) + (std::isfinite(r_ref_) ? 0.3 * r_ref_ : 20.0));
  return cv::norm(c - ahead()) < lim;
}

void FrameTracker::check(Detection& d, const cv::Mat& grey, long frame, bool fallback) {
  FrameEvidence e;
  e.frame = frame;
  e.tick = tick_;
  e.method = d.method;
  e.fallback = fallback;
  if (d.method == "template") {
    // The template's systematic offset from the outline, learnt on this clip.
    d.c += judge_.template_bias(tick_);
    e.score = d.quality;
  } else if (key_ && o_.method != Method::template_match) {
    // The independent template estimate, searched a few pixels around this frame's centre.
    const cv::Point2d tl = d.c - key_->offset();
    const cv::Rect win(static_cast<int>(tl.x) - 6, static_cast<int>(tl.y) - 6,
                       key_->size().width + 13, key_->size().height + 13);
    const auto t = key_->match(grey, win, 0.0);
    if (t.ok) {
      e.templ = t.centre;
      e.score = t.score;
    }
  }
  e.centre = d.c;
  e.fit_sigma = std::isfinite(d.sigma) ? d.sigma : 0.0;
  e.coverage = d.coverage;
  e.residual = d.method == "outline" && std::isfinite(d.residual) ? d.residual : -1.0;
  e.predict = model_.predict(tick_);
  e.prediction_age = model_.age(tick_);
  const FrameVerdict v = judge_.judge(e);
  d.trusted = v.ok;
  d.u_px = v.uncertainty_px;
  d.why = v.why;
  if (v.healthy) judge_.learn(e);
  // The motion model follows every healthy frame that it does not grossly contradict (more
  // than three times its agreement bound): a model fed only with the frames it agrees with
  // would starve after one surprise and then reject everything.
  if (v.healthy &&
      (!e.predict || cv::norm(d.c - *e.predict) <
                         3.0 * o_.consistency.k * std::max(1.0, judge_.sigma_prediction())))
    model_.add(tick_, d.c);
}

void FrameTracker::accept(const Detection& d) {
  const double dt = tick_ - last_tick_;
  if (locked_ && dt > 0.0) {
    vel_ = 0.5 * vel_ + 0.5 * (d.c - last_) / dt;
  } else {
    vel_ = {0, 0};
  }
  last_ = d.c;
  last_tick_ = tick_;
  locked_ = true;
  ever_ = true;
  lost_ = 0;
}

Detection FrameTracker::outline(const cv::Mat& grey, long /*frame*/) {
  Detection d;
  d.method = "outline";
  std::optional<OutlineResult> res;
  if (locked_ && std::isfinite(r_ref_)) {
    OutlineParams p = o_.outline;
    p.search = std::max(p.search > 0 ? p.search : std::max(5.0, 0.15 * r_ref_),
                        0.5 * cv::norm(ahead() - last_) + 4.0);
    const cv::Point2d g = ahead();
    auto r = detect_outline(grey, Circle{g.x, g.y, r_ref_}, p);
    if (r.ok) res = r;
  }
  if (!res) {
    double rmin = 6.0, rmax = std::min(size_.width, size_.height) / 3.0;
    if (std::isfinite(r_ref_)) {
      rmin = 0.85 * r_ref_;
      rmax = 1.15 * r_ref_;
    } else if (o_.roi) {
      rmin = std::max(6.0, 0.1 * std::min(o_.roi->width, o_.roi->height));
      rmax = 0.6 * std::max(o_.roi->width, o_.roi->height);
    }
    const cv::Rect win = search_window(std::isfinite(r_ref_) ? 2.0 * r_ref_ : 100.0);
    const auto cands = acquire_outline(grey, win, rmin, rmax, o_.outline);
    for (const auto& c : cands) {
      if (std::isfinite(r_ref_) && std::abs(c.fit.circle.r - r_ref_) > 0.1 * r_ref_) continue;
      res = c;
      break;
    }
  }
  if (!res) return d;
  const Circle& c = res->fit.circle;
  const double rays_above = std::max(1, res->edge_points);
  d.quality = std::clamp(res->fit.used / rays_above * res->inlier_fraction, 0.0, 1.0);
  if (std::isfinite(r_ref_) && std::abs(c.r - r_ref_) > 0.1 * r_ref_) return d;
  if (res->fit.rms > 1.5 || res->inlier_fraction < 0.5) return d;
  if (!plausible_jump({c.cx, c.cy})) return d;
  d.ok = true;
  d.c = {c.cx, c.cy};
  d.r = c.r;
  d.residual = res->fit.rms;
  d.sigma = std::max(res->fit.sigma_cx, res->fit.sigma_cy);
  // The covariance assumes independent edge errors; clutter pulls whole stretches of the
  // outline, which the sector jackknife sees.
  const double jk = jackknife_centre_sigma(res->inliers, c);
  if (std::isfinite(jk)) d.sigma = std::max(d.sigma, jk);
  d.quality = res->inlier_fraction;
  d.coverage = res->rays_above > 0 ? static_cast<double>(res->fit.used) / res->rays_above : 0.0;
  r_hist_.push_back(c.r);
  if (r_hist_.size() <= 15) r_ref_ = median(r_hist_);
  (void)contrast_ref_;
  return d;
}

Detection FrameTracker::colour(const cv::Mat& bgr, long /*frame*/) {
  Detection d;
  d.method = "colour";
  if (!colour_) {
    if (o_.colour) {
      colour_ = *o_.colour;
    } else if (o_.colour_region) {
      colour_ = pick_colour(bgr, *o_.colour_region);
    } else {
      return d;
    }
  }
  const double half = std::isfinite(area_ref_) ? std::max(30.0, 3.0 * std::sqrt(area_ref_)) : 100.0;
  const cv::Rect win = search_window(half);
  const auto res = detect_colour(bgr, win, *colour_,
                                 locked_ ? std::optional<cv::Point2d>(ahead()) : std::nullopt);
  if (!res.ok) return d;
  d.quality = std::isfinite(area_ref_) ? std::min(res.area / area_ref_, area_ref_ / res.area) : 1.0;
  if (std::isfinite(area_ref_) && d.quality < 0.6) return d;
  if (!plausible_jump(res.centre)) return d;
  if (!std::isfinite(area_ref_)) area_ref_ = res.area;
  d.ok = true;
  d.c = res.centre;
  d.sigma = res.sigma;
  return d;
}

Detection FrameTracker::templ(const cv::Mat& grey, long /*frame*/) {
  Detection d;
  d.method = "template";
  if (!key_) {
    // The key: the ROI of the first frame (its centre tracked), or the box around the first
    // outline found.
    if (o_.roi) {
      const cv::Rect b = *o_.roi & cv::Rect(0, 0, size_.width, size_.height);
      key_ = std::make_unique<TemplateMatcher>(
          grey, b, cv::Point2d(b.x + 0.5 * (b.width - 1), b.y + 0.5 * (b.height - 1)));
      last_ = cv::Point2d(b.x + 0.5 * (b.width - 1), b.y + 0.5 * (b.height - 1));
    } else if (locked_ && std::isfinite(r_ref_)) {
      const cv::Rect b = upper_key_box(last_, r_ref_) & cv::Rect(0, 0, size_.width, size_.height);
      key_ = std::make_unique<TemplateMatcher>(grey, b, last_);
    } else {
      return d;
    }
  }
  const cv::Size ks = key_->size();
  const double half = 0.5 * std::max(ks.width, ks.height) + 24.0;
  cv::Rect win;
  if (!ever_) {
    win = around(last_, half, half);
  } else {
    win = search_window(half);
  }
  // In auto mode the template only bridges frames where the outline fails: a stricter score.
  const double min_score = o_.method == Method::automatic ? std::max(0.85, o_.min_template_score)
                                                          : o_.min_template_score;
  const auto res = key_->match(grey, win, min_score);
  d.quality = res.score;
  if (!res.ok || !plausible_jump(res.centre)) return d;
  d.ok = true;
  d.c = res.centre;
  d.sigma = res.sigma;
  return d;
}

Detection FrameTracker::step(const cv::Mat& bgr, const cv::Mat& grey, long frame, double tick) {
  tick_ = tick;
  Detection d;
  switch (o_.method) {
    case Method::outline:
      d = outline(grey, frame);
      break;
    case Method::colour:
      d = colour(bgr, frame);
      break;
    case Method::template_match:
      d = templ(grey, frame);
      break;
    case Method::automatic: {
      d = outline(grey, frame);
      if (!d.ok && (o_.colour || o_.colour_region)) d = colour(bgr, frame);
      if (!d.ok && key_) d = templ(grey, frame);
      break;
    }
  }
  // The key template (the outline and auto methods): taken from the first outline, it is the
  // independent estimate every later outline is checked against, and auto's fallback.
  if (d.ok && d.method == "outline" && !key_ && std::isfinite(r_ref_)) {
    // Key: the buoy's upper part (above the waterline, which does not move with it).
    const cv::Rect b = upper_key_box(d.c, r_ref_);
    if ((b & cv::Rect(0, 0, size_.width, size_.height)) == b)
      key_ = std::make_unique<TemplateMatcher>(grey, b, d.c);
  }
  if (d.ok) {
    check(d, grey, frame, o_.method == Method::automatic && d.method != "outline");
    accept(d);
    if (o_.pitch && std::isfinite(d.r)) {
      if (!colour_) colour_ = o_.colour ? *o_.colour : pick_colour(bgr, *o_.colour_region);
      const cv::Rect win = around(d.c, 1.05 * d.r, 1.05 * d.r);
      const auto m = detect_colour(bgr, win, *colour_, marker_last_);
      if (m.ok) {
        d.marker = m.centre;
        marker_last_ = m.centre;
      }
    }
  } else {
    locked_ = false;
    ++lost_;
  }
  return d;
}

void draw_overlay(cv::Mat& img, const Detection& d, const std::deque<cv::Point2d>& trail, double t,
                  const std::string& status) {
  constexpr int shift = 4;
  constexpr double k = 1 << shift;
  auto P = [](cv::Point2d p) {
    return cv::Point(static_cast<int>(std::lround(p.x * k)),
                     static_cast<int>(std::lround(p.y * k)));
  };
  for (std::size_t i = 1; i < trail.size(); ++i)
    cv::line(img, P(trail[i - 1]), P(trail[i]), cv::Scalar(0, 200, 255), 1, cv::LINE_AA, shift);
  if (d.ok) {
    if (std::isfinite(d.r))
      cv::circle(img, P(d.c), static_cast<int>(std::lround(d.r * k)), cv::Scalar(0, 255, 0), 1,
                 cv::LINE_AA, shift);
    cv::drawMarker(img, cv::Point(static_cast<int>(d.c.x), static_cast<int>(d.c.y)),
                   cv::Scalar(0, 0, 255), cv::MARKER_CROSS, 12, 1);
    if (d.marker)
      cv::line(img, P(d.c), P(*d.marker), cv::Scalar(255, 0, 255), 1, cv::LINE_AA, shift);
  }
  char text[160];
  std::snprintf(text, sizeof text, "t=%.3f s  %s  %s  q=%.2f", t, status.c_str(), d.method.c_str(),
                d.quality);
  cv::putText(img, text, cv::Point(12, 28), cv::FONT_HERSHEY_SIMPLEX, 0.7,
              status == "lost" ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
}
}  // namespace

Method parse_method(const std::string& name) {
  if (name == "outline") return Method::outline;
  if (name == "colour" || name == "color") return Method::colour;
  if (name == "template") return Method::template_match;
  if (name == "auto") return Method::automatic;
  throw std::invalid_argument("method '" + name + "': expected outline, colour, template or auto");
}

std::string method_name(Method m) {
  switch (m) {
    case Method::outline:
      return "outline";
    case Method::colour:
      return "colour";
    case Method::template_match:
      return "template";
    case Method::automatic:
      return "auto";
  }
  return "auto";
}

// Messages and warnings name the option field (TrackOptions::colour) and its value: a library
// caller has no command line. `wavetank track` turns the fields into its flags.
TrackResult track_video(const std::filesystem::path& video, const TrackOptions& o,
                        const std::function<void(long, long)>& progress) {
  if (o.diameter && !(*o.diameter > 0.0))
    throw std::invalid_argument("TrackOptions::diameter " + num(*o.diameter) +
                                ": expected a length > 0 [m]");
  if (o.method == Method::colour && !o.colour && !o.colour_region)
    throw std::invalid_argument(
        "TrackOptions::method colour needs the marker colour: TrackOptions::colour or "
        "TrackOptions::colour_region");
  if (o.pitch && !o.colour && !o.colour_region)
    throw std::invalid_argument(
        "TrackOptions::pitch needs the off-centre marker's colour: TrackOptions::colour or "
        "TrackOptions::colour_region");
  if (o.pitch && o.method == Method::colour)
    throw std::invalid_argument(
        "TrackOptions::pitch needs the outline (or auto) method for the centre, not "
        "TrackOptions::method colour");
  if (o.rest_window && !(o.rest_window->second > o.rest_window->first))
    throw std::invalid_argument("TrackOptions::rest_window " + num(o.rest_window->first) + "," +
                                num(o.rest_window->second) + ": expected t0 < t1 [s]");
  if (o.paddle != "left" && o.paddle != "right")
    throw std::invalid_argument("TrackOptions::paddle '" + o.paddle + "': expected left or right");
  if (o.fill != Fill::none && !(o.fill_max_gap > 0.0))
    throw std::invalid_argument("TrackOptions::fill_max_gap " + num(o.fill_max_gap) +
                                ": expected a duration > 0 [s]");
  if (!(o.consistency.k > 0.0))
    throw std::invalid_argument("TrackOptions::consistency.k " + num(o.consistency.k) +
                                ": expected a factor > 0 [-]");
  if (!(o.consistency.max_uncertainty_px > 0.0))
    throw std::invalid_argument("TrackOptions::consistency.max_uncertainty_px " +
                                num(o.consistency.max_uncertainty_px) +
                                ": expected a length > 0 [px]");
  if (o.consistency.model_frames < 5)
    throw std::invalid_argument("TrackOptions::consistency.model_frames " +
                                std::to_string(o.consistency.model_frames) +
                                ": expected at least 5 frames for the cubic");
  if (o.method == Method::template_match && !o.roi)
    throw std::invalid_argument(
        "TrackOptions::method template needs the key template's box: TrackOptions::roi");

  const auto t_start = std::chrono::steady_clock::now();
  VideoReader reader(video);
  TrackResult res;
  res.video = reader.info();
  const cv::Size size(res.video.width, res.video.height);
  if (o.roi && (*o.roi & cv::Rect(0, 0, size.width, size.height)).area() <= 0)
    throw std::invalid_argument("TrackOptions::roi " + box(*o.roi) + ": the box lies outside the " +
                                std::to_string(size.width) + "x" + std::to_string(size.height) +
                                " frame");
  std::optional<PixelToWorld> map;
  if (o.calibration) map.emplace(*o.calibration, size);

  cv::VideoWriter overlay;
  if (!o.overlay.empty())
    overlay = open_h264_writer(o.overlay, res.video.fps > 0 ? res.video.fps : 30.0, size);

  FrameTracker ft(o, size);
  FrameClock clock(res.video.fps);
  std::vector<double> stamps;
  std::vector<Detection> dets;
  std::deque<cv::Point2d> trail;
  cv::Mat bgr, grey;
  double stamp = 0.0;
  long frame = 0;
  bool was_lost = false;
  while ((o.max_frames <= 0 || frame < o.max_frames) && reader.read(bgr, stamp)) {
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    Detection d = ft.step(bgr, grey, frame, clock.next(stamp));
    stamps.push_back(stamp);
    if (d.ok && was_lost) ++res.reacquisitions;
    if (d.ok)
      was_lost = false;
    else if (!dets.empty() || frame > 0)
      was_lost = true;
    if (overlay.isOpened()) {
      if (d.ok) {
        trail.push_back(d.c);
        if (trail.size() > 90) trail.pop_front();
      }
      draw_overlay(bgr, d, trail, stamp * 1e-3, !d.ok ? "lost" : d.trusted ? "ok" : "suspect");
      overlay.write(bgr);
    }
    dets.push_back(std::move(d));
    ++frame;
    if (progress) progress(frame, res.video.frame_count);
  }
  if (dets.empty()) throw std::runtime_error("video '" + video.string() + "': no frames decoded");
  res.time = make_time_base(stamps, res.video.fps, o.capture_fps);
  res.warnings = res.time.warnings;
  if (res.video.rotation != 0)
    res.warnings.push_back("video: the container's display matrix turns the frames " +
                           std::to_string(res.video.rotation) +
                           " degrees counter-clockwise; they are tracked as a player shows them");
  res.frames = frame;

  // Samples in pixels with status: a found frame is ok only when the checks passed; the first
  // trusted frame after a loss (suspect frames in between or not) is `reacquired`.
  res.samples.resize(dets.size());
  bool after_loss = false;
  bool any_found = false;
  std::string first_why;
  double first_why_t = 0.0;
  for (std::size_t i = 0; i < dets.size(); ++i) {
    const Detection& d = dets[i];
    Sample& s = res.samples[i];
    s.frame = static_cast<long>(i);
    s.t = res.time.t[i];
    s.method = d.method;
    s.quality = d.quality;
    if (d.ok) {
      s.x_px = d.c.x;
      s.z_px = d.c.y;
      s.radius_px = d.r;
      s.residual = d.residual;
      if (d.trusted) {
        s.status = after_loss ? "reacquired" : "ok";
        after_loss = false;
      } else {
        s.status = "suspect";
        s.why = d.why;
        ++res.suspect;
        if (first_why.empty()) {
          first_why = d.why;
          first_why_t = s.t;
        }
      }
      ++res.tracked;
      any_found = true;
    } else {
      s.x_px = s.z_px = s.radius_px = s.residual = kNaN;
      s.status = "lost";
      ++res.lost;
      if (any_found) after_loss = true;
    }
  }
  res.sigma_outline_px = ft.judge().sigma_outline();
  res.sigma_template_px = ft.judge().sigma_template();
  res.sigma_model_px = ft.judge().sigma_prediction();
  if (res.tracked == 0) {
    throw std::runtime_error("video '" + video.string() + "': the buoy was found in no frame (" +
                             method_name(o.method) + " method" +
                             (o.roi ? ", in the TrackOptions::roi box " + box(*o.roi) : "") + ")");
  }
  auto in_rest = [&](double t) {
    return o.rest_window && t >= o.rest_window->first && t <= o.rest_window->second;
  };

  // Scale from the diameter: D / (2 r) in undistorted pixels, per frame; the fixed value is the
  // median over the rest window (when given) or over all tracked frames.
  std::vector<double> per_frame(dets.size(), kNaN);
  if (o.diameter) {
    std::vector<double> used, all;
    for (std::size_t i = 0; i < dets.size(); ++i) {
      const Detection& d = dets[i];
      if (!d.ok || !std::isfinite(d.r)) continue;
      double r = d.r;
      if (map) {
        const cv::Point2d c = map->undistort(d.c);
        r = 0.5 * (cv::norm(map->undistort(d.c + cv::Point2d(d.r, 0)) - c) +
                   cv::norm(map->undistort(d.c + cv::Point2d(0, d.r)) - c));
      }
      per_frame[i] = *o.diameter / (2.0 * r);
      all.push_back(per_frame[i]);
      if (in_rest(res.samples[i].t)) used.push_back(per_frame[i]);
    }
    if (used.empty()) used = all;
    if (!used.empty()) {
      res.diameter_scale = median(used);
      std::vector<double> dev;
      for (double v : used) dev.push_back(std::abs(v - *res.diameter_scale));
      res.diameter_scale_spread = median(dev) / *res.diameter_scale;
    } else {
      res.warnings.push_back(
          "TrackOptions::diameter: no outline fit in any frame, so no scale from it (the " +
          method_name(o.method) + " method gives no radius)");
    }
  }

  // Pixels -> metres.
  const bool have_ref = map && map->has_reference();
  res.scale_source = have_ref ? (o.calibration->homography ? "homography" : "two_points")
                     : res.diameter_scale ? "diameter"
                                          : "none";
  res.metres_per_px = kNaN;
  if (res.scale_source == "diameter" && !o.scale_per_frame) res.metres_per_px = *res.diameter_scale;
  if (res.scale_source == "none") {
    res.warnings.push_back(
        "no scale: give TrackOptions::diameter (outline) or TrackOptions::calibration with a "
        "reference; x, z, surge and heave are NaN");
  }
  for (std::size_t i = 0; i < dets.size(); ++i) {
    Sample& s = res.samples[i];
    const Detection& d = dets[i];
    s.x = s.z = s.uncertainty = kNaN;
    if (!d.ok || res.scale_source == "none") {
      s.uncertainty = d.ok ? d.u_px : kNaN;
      continue;
    }
    const cv::Point2d u = map ? map->undistort(d.c) : d.c;
    double scale = 0.0;
    if (have_ref) {
      const cv::Point2d w = map->to_world(u);
      s.x = w.x;
      s.z = w.y;
      scale = map->local_scale(u);
    } else {
      scale = o.scale_per_frame && std::isfinite(per_frame[i]) ? per_frame[i] : *res.diameter_scale;
      s.x = scale * u.x;
      s.z = scale * (size.height - 1 - u.y);
    }
    s.uncertainty = d.u_px * scale;
  }
  if (res.diameter_scale && have_ref) {
    // Both scales: report how well they agree near the rest position.
    std::size_t first = 0;
    while (first < dets.size() && !dets[first].ok) ++first;
    const double ref = map->local_scale(map->undistort(dets[first].c));
    const double rel = *res.diameter_scale / ref - 1.0;
    if (std::abs(rel) > 0.02) {
      res.warnings.push_back(
          "scale: the calibration's " + std::to_string(ref * 1e3) + " mm/px and the diameter's " +
          std::to_string(*res.diameter_scale * 1e3) + " mm/px differ by " +
          std::to_string(rel * 100.0) + " % (parallax between the reference plane and the buoy?)");
    }
  }

  // Rest position and surge/heave.
  if (res.scale_source != "none") {
    if (o.rest_position) {
      res.rest = *o.rest_position;
    } else if (o.rest_window) {
      // The trusted frames of the window; if it has none, its suspect ones, said.
      auto mean_over = [&](bool suspect_too, int& n) {
        double sx = 0, sz = 0;
        n = 0;
        for (const auto& s : res.samples)
          if (in_rest(s.t) && (s.status == "ok" || s.status == "reacquired" ||
                               (suspect_too && s.status == "suspect"))) {
            sx += s.x;
            sz += s.z;
            ++n;
          }
        return n > 0 ? cv::Point2d(sx / n, sz / n) : cv::Point2d(0, 0);
      };
      int n = 0;
      res.rest = mean_over(false, n);
      if (n == 0) {
        res.rest = mean_over(true, n);
        if (n > 0)
          res.warnings.push_back(
              "TrackOptions::rest_window " + num(o.rest_window->first) + "," +
              num(o.rest_window->second) + " [s]: no trusted frame in this window; the rest " +
              "position is the mean of its " + std::to_string(n) + " suspect frames");
      }
      if (n == 0)
        throw std::runtime_error("TrackOptions::rest_window " + num(o.rest_window->first) + "," +
                                 num(o.rest_window->second) +
                                 " [s]: no tracked frame in this time window");
    } else {
      for (const auto& s : res.samples)
        if (s.status != "lost") {
          res.rest = {s.x, s.z};
          break;
        }
      res.warnings.push_back(
          "rest: no TrackOptions::rest_window or TrackOptions::rest_position given; surge and "
          "heave are relative to the first tracked frame");
    }
  }
  const double away = o.paddle == "right" ? -1.0 : 1.0;
  for (auto& s : res.samples) {
    s.surge = away * (s.x - res.rest.x);
    s.heave = s.z - res.rest.y;
  }

  // Pitch: the marker's angle about the centre (counter-clockwise, z up), relative to rest,
  // unwrapped.
  res.has_pitch = o.pitch;
  std::vector<double> ang(dets.size(), kNaN);
  for (std::size_t i = 0; i < dets.size(); ++i) {
    if (dets[i].ok && dets[i].marker) {
      const cv::Point2d v = *dets[i].marker - dets[i].c;
      ang[i] = std::atan2(-v.y, v.x);
    }
  }
  double prev = kNaN, offset = 0.0;
  for (double& a : ang) {
    if (!std::isfinite(a)) continue;
    if (std::isfinite(prev)) {
      while (a + offset - prev > std::numbers::pi) offset -= 2 * std::numbers::pi;
      while (a + offset - prev < -std::numbers::pi) offset += 2 * std::numbers::pi;
    }
    a += offset;
    prev = a;
  }
  double a_rest = kNaN;
  if (o.pitch) {
    std::vector<double> rest_a;
    for (std::size_t i = 0; i < ang.size(); ++i)
      if (std::isfinite(ang[i]) && (!o.rest_window || in_rest(res.samples[i].t)))
        rest_a.push_back(ang[i]);
    if (!o.rest_window) {
      for (double a : ang)
        if (std::isfinite(a)) {
          rest_a = {a};
          break;
        }
    }
    a_rest = rest_a.empty() ? kNaN : median(rest_a);
    if (!std::isfinite(a_rest)) res.warnings.push_back("pitch: the marker was not found");
  }
  for (std::size_t i = 0; i < ang.size(); ++i) res.samples[i].pitch = ang[i] - a_rest;

  if (res.lost > 0) {
    res.warnings.push_back(std::to_string(res.lost) + " of " + std::to_string(res.frames) +
                           " frames lost (status 'lost' in the CSV), " +
                           std::to_string(res.reacquisitions) + " re-acquisition(s)");
  }
  if (res.suspect > 0) {
    res.warnings.push_back(std::to_string(res.suspect) + " of " + std::to_string(res.frames) +
                           " frames suspect (status 'suspect' in the CSV: found, but a check "
                           "failed; the first at t = " +
                           num(first_why_t) + " s: " + first_why + ")");
  }
  res.filled = fill_gaps(res.samples, o.fill, o.fill_max_gap);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}

}  // namespace wavetank::tracking
