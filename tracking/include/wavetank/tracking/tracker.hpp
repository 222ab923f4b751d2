// The tracker: one video -> one trajectory. Reads the frames, runs the chosen detector(s) with
// a constant-velocity prediction, re-acquires the buoy after a loss (wider search, flagged
// frames), and converts pixels to metres (calibration or the buoy's known diameter), surge and
// heave relative to the still-water rest position, and pitch from an off-centre marker.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "wavetank/tracking/calibration.hpp"
#include "wavetank/tracking/colour.hpp"
#include "wavetank/tracking/consistency.hpp"
#include "wavetank/tracking/gap_fill.hpp"
#include "wavetank/tracking/outline.hpp"
#include "wavetank/tracking/timebase.hpp"
#include "wavetank/tracking/video.hpp"

namespace wavetank::tracking {

/// How the buoy is found in each frame. auto: the outline, falling back to the colour marker
/// (when a colour is given) and then to the key template for frames where the outline fails.
enum class Method { outline, colour, template_match, automatic };

/// Parses "outline", "colour" (or "color"), "template", "auto"; std::invalid_argument otherwise.
Method parse_method(const std::string& name);
std::string method_name(Method m);

/// Everything `wavetank track` can be told (unit and default of each).
struct TrackOptions {
  Method method = Method::automatic;
  std::optional<double> diameter;         ///< buoy diameter [m] (nanoCIEM: 0.06159)
  bool scale_per_frame = false;           ///< diameter scale of each frame, not the fixed median
  std::optional<cv::Rect> roi;            ///< where to look in the first frame [px]
  std::optional<HsvRange> colour;         ///< marker colour (colour method, pitch)
  std::optional<cv::Rect> colour_region;  ///< pick the marker colour from this box of frame 0
  bool pitch = false;                     ///< track the colour marker off the centre for pitch
  std::optional<Calibration> calibration;
  std::optional<std::pair<double, double>> rest_window;  ///< still segment [s, s]
  std::optional<cv::Point2d> rest_position;              ///< given rest position (x, z) [m]
  std::optional<double> capture_fps;  ///< real capture rate of a slow-motion file [1/s]
  /// Where the paddle is in the image: surge is positive away from it ("left": to the image's
  /// right; "right": to its left).
  std::string paddle = "left";
  OutlineParams outline;
  /// The per-frame checks that decide between `ok` and `suspect` (consistency.hpp).
  ConsistencyParams consistency;
  /// Interpolation of the `lost` and `suspect` frames (marked `filled`); none by default.
  Fill fill = Fill::none;
  double fill_max_gap = 0.3;  ///< longest gap filled, between the trusted frames either side [s]
  double min_template_score = 0.6;  ///< NCC below this is no match [-]
  int max_lost_local = 10;          ///< lost frames searched near the last position [-]
  long max_frames = 0;              ///< stop after this many frames (0: all)
  std::filesystem::path overlay;    ///< overlay video (.mp4, H.264); empty: none
};

/// One frame of the trajectory. Status: "ok" (every check passed: the independent estimates
/// agree within their uncertainty and the fit is as healthy as the clip's typical frame),
/// "reacquired" (the first trusted frame after a loss; as trustworthy as ok), "suspect" (the
/// buoy was found but a check failed: the numbers are the detector's, not to be trusted),
/// "lost" (not found; NaN positions) or "filled" (interpolated, TrackOptions::fill).
struct Sample {
  long frame = 0;
  double t = 0.0;            ///< [s]
  double x_px = 0.0;         ///< centre column [px] (as recorded, distortion not removed)
  double z_px = 0.0;         ///< centre row [px] (downwards)
  double radius_px = 0.0;    ///< fitted radius [px] (outline) or NaN
  double x = 0.0;            ///< [m] (x right / along the flume)
  double z = 0.0;            ///< [m] (z up)
  double surge = 0.0;        ///< x - x_rest [m], sign turned so that it is positive away from
                             ///< the paddle (TrackOptions::paddle)
  double heave = 0.0;        ///< z - z_rest [m]
  double pitch = 0.0;        ///< marker angle about the centre minus its rest angle,
                             ///< counter-clockwise in the image [rad] (NaN without a marker)
  double quality = 0.0;      ///< 0..1 (outline: inlier share of the rays; colour: area ratio;
                             ///< template: NCC peak)
  double residual = 0.0;     ///< outline fit RMS [px] (NaN for the other methods)
  double uncertainty = 0.0;  ///< standard uncertainty of a centre coordinate [m] (or [px]
                             ///< without a scale), from the fit and the estimates' agreement
  std::string status;        ///< "ok", "reacquired", "suspect", "lost" or "filled"
  std::string method;        ///< detector that produced the sample ("fill-linear", ...)
  std::string why;           ///< the failed check of a suspect frame ("" otherwise)
};

struct TrackResult {
  std::vector<Sample> samples;
  VideoInfo video;
  TimeBase time;
  std::string scale_source;              ///< "two_points", "homography", "diameter" or "none"
  double metres_per_px = 0.0;            ///< fixed scale used [m/px] (NaN: none / per frame)
  std::optional<double> diameter_scale;  ///< median D / (2 r) over the used frames [m/px]
  double diameter_scale_spread = 0.0;    ///< relative MAD of the per-frame diameter scale [-]
  cv::Point2d rest;                      ///< rest position (x, z) [m]
  bool has_pitch = false;
  /// tracked: frames with a position from a detector (ok, reacquired and suspect).
  long frames = 0, tracked = 0, lost = 0, reacquisitions = 0;
  long suspect = 0, filled = 0;
  /// Learnt standard uncertainties of one coordinate (three-cornered hat) [px]: outline,
  /// template, motion model; NaN where not used.
  double sigma_outline_px = 0.0, sigma_template_px = 0.0, sigma_model_px = 0.0;
  double seconds = 0.0;  ///< wall time of reading + tracking [s]
  std::vector<std::string> warnings;
};

/// Tracks the buoy through `video`. `progress` (optional) gets (frames done, frames announced).
/// Throws std::invalid_argument for inconsistent options, std::runtime_error for an
/// unreadable video or a video where nothing can be found. Messages and warnings name the
/// option by its field and value ("TrackOptions::rest_window 1,0.5: expected t0 < t1 [s]").
TrackResult track_video(const std::filesystem::path& video, const TrackOptions& options,
                        const std::function<void(long, long)>& progress = {});

/// Writes the trajectory CSV: t [s],x_px [px],z_px [px],x [m],z [m],surge [m],heave [m],
/// (pitch [rad],)quality [-],residual [px],uncertainty [m],status,method.
void write_trajectory_csv(const std::filesystem::path& file, const TrackResult& r);

/// Draws surge and heave against time (and pitch when tracked) into a PNG (OpenCV drawing).
void write_trajectory_png(const std::filesystem::path& file, const TrackResult& r,
                          const std::string& title);

}  // namespace wavetank::tracking
