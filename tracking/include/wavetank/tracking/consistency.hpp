// Per-frame trust: every frame's centre is checked against the tracker's other, independent
// estimates of it (the key template, and a motion model extrapolated from the frames before),
// and against its own fit's health (outline coverage and residual, template score). The scatter
// of each estimate is learnt on the clip itself from the pairwise differences of the three
// (the "three-cornered hat": Grubbs 1948, JASA 43; Gray & Allan 1974, 28th Freq. Control
// Symp.): for independent errors, var(a - b) = s_a^2 + s_b^2, so
// s_a^2 = (var(a-b) + var(a-c) - var(b-c)) / 2. A frame is `ok` only when every available
// estimate agrees with it within k times their combined standard uncertainty and its fit is
// as healthy as the clip's typical frame; otherwise it is `suspect` (numbers kept, flagged).
#pragma once

#include <deque>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace wavetank::tracking {

/// Thresholds of the per-frame checks (each with its unit and default).
struct ConsistencyParams {
  /// Agreement: two estimates agree when their distance is at most k times the root sum of
  /// squares of their per-coordinate standard uncertainties [-]. For Gaussian errors the
  /// distance of a 2-D pair exceeds k sigma with probability exp(-k^2 / 2): 0.2 % at 3.5.
  double k = 3.5;
  /// An `ok` frame's uncertainty (one coordinate) may not exceed this [px].
  double max_uncertainty_px = 0.35;
  /// Outline: the share of rays above the water with an inlier edge may fall at most this far
  /// below the clip's typical (rolling median) share [-].
  double coverage_drop = 0.12;
  /// Outline: the fit RMS may be at most this factor times the typical RMS, plus 0.15 px [-].
  double residual_factor = 2.0;
  /// Template: the NCC loss (1 - peak) may be at most this factor times the typical loss,
  /// plus 0.01 [-].
  double score_loss_factor = 3.0;
  /// Frames of history for the motion model (a least-squares cubic in time) [-].
  int model_frames = 6;
  /// Frames over which the typical fit health and the scatters are learnt (rolling) [-].
  int window = 60;
};

/// A motion model: the least-squares cubic through the last `frames` trusted centres against
/// their times, extrapolated to the next frame. Times are in nominal frame intervals
/// (FrameClock): the container's timestamps, so that a variable frame rate or a dropped frame
/// is extrapolated over the real time.
class MotionModel {
 public:
  explicit MotionModel(int frames = 6) : frames_(frames) {}
  void add(double tick, cv::Point2d c);
  /// Forgets the history (after a loss longer than the model can bridge).
  void clear() { hist_.clear(); }
  /// The predicted centre at time `tick` [frame intervals], or nullopt with fewer than 5 points
  /// or when the newest is more than 5 intervals old.
  std::optional<cv::Point2d> predict(double tick) const;
  /// Frame intervals from the newest trusted point to `tick` [-].
  double age(double tick) const { return hist_.empty() ? 0.0 : tick - hist_.back().first; }

 private:
  int frames_;
  std::deque<std::pair<double, cv::Point2d>> hist_;
};

/// A rolling variance of 2-D differences: the mean over x and z of the mean square about the
/// median over the last `window` values [px^2].
class RollingScatter {
 public:
  explicit RollingScatter(int window = 60) : window_(window) {}
  void add(cv::Point2d d);
  int count() const { return static_cast<int>(v_.size()); }
  double variance() const;
  cv::Point2d median() const;  ///< per coordinate [px]; (0, 0) when empty

 private:
  int window_;
  std::deque<cv::Point2d> v_;
};

/// A rolling median of a scalar (typical fit health).
class RollingMedian {
 public:
  explicit RollingMedian(int window = 60) : window_(window) {}
  void add(double v);
  int count() const { return static_cast<int>(v_.size()); }
  double value() const;  ///< NaN when empty

 private:
  int window_;
  std::deque<double> v_;
};

/// What one frame offers the judge: the primary estimate and whatever else is available [px].
struct FrameEvidence {
  long frame = 0;                      ///< frame index [-]
  double tick = 0.0;                   ///< frame time in nominal intervals (FrameClock) [-]
  std::string method;                  ///< "outline", "colour" or "template" (the primary)
  cv::Point2d centre;                  ///< primary estimate [px]
  double fit_sigma = 0.0;              ///< the primary's own standard error [px]
  double coverage = -1.0;              ///< outline: inlier rays / rays above water [-]; <0: n/a
  double residual = -1.0;              ///< outline: fit RMS [px]; <0: n/a
  double score = -1.0;                 ///< the key template's NCC peak [-]; <0: not matched
  std::optional<cv::Point2d> templ;    ///< independent template estimate [px]
  std::optional<cv::Point2d> predict;  ///< motion model's prediction [px]
  double prediction_age = 1.0;         ///< intervals the prediction extrapolates over [-]
  bool fallback = false;               ///< the primary detector failed; this is a fallback
};

/// The verdict on one frame.
struct FrameVerdict {
  bool ok = false;
  bool healthy = false;          ///< the fit-health checks passed (agreement aside)
  bool template_agrees = false;  ///< an independent template was matched and agrees
  double uncertainty_px = 0.0;   ///< standard uncertainty of one centre coordinate [px]
  std::string why;               ///< the failed check, when !ok ("" when ok)
};

/// Learns the clip's typical fit health and the scatter of each estimate from the frames it
/// is told were trusted, and judges each new frame against them.
class ConsistencyJudge {
 public:
  explicit ConsistencyJudge(const ConsistencyParams& p = {});
  FrameVerdict judge(const FrameEvidence& e) const;
  /// Adds a frame to the statistics. Call it for every healthy frame, trusted or not: the
  /// scatters are robust (MAD) to the few wrong ones, and a judge that learnt only from the
  /// frames it trusts would keep the scatter of the first (often still) frames for ever.
  void learn(const FrameEvidence& e);
  /// Standard uncertainties (one coordinate) learnt so far [px]: outline, template, prediction.
  double sigma_outline() const;
  double sigma_template() const;
  double sigma_prediction() const;
  /// The template's offset from the outline at time `tick` [frame intervals] [px]: the key's
  /// corners hold static background, and a turning buoy (a marker on it) or changing light pull it
  /// smoothly, so it is followed by the motion model's cubic extrapolation of outline - template
  /// over the last healthy frames (their running median before there are five): only a sudden
  /// change, such as something in front of the buoy, is a disagreement.
  cv::Point2d template_bias(double tick) const;

 private:
  ConsistencyParams p_;
  RollingScatter ot_, op_, tp_, recent_ot_;
  MotionModel offset_;  ///< the template's offset from the outline, followed in time
  RollingMedian coverage_, residual_, loss_;
  /// The three-cornered hat's split of the pairwise variances, each floored.
  void split(double& so2, double& st2, double& sp2) const;
  /// Whether the key template matched as well as it typically does (score < 0: not matched).
  bool template_healthy(double score) const;
};

}  // namespace wavetank::tracking
