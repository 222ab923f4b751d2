// The outline detector: a sub-pixel circle fit to the buoy's visible outline above the
// waterline. Edge points are the sub-pixel maxima of the intensity gradient along rays from the
// predicted centre; points at or below the waterline (and its reflection) are rejected before a
// RANSAC + geometric circle fit.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "wavetank/tracking/circle_fit.hpp"

namespace wavetank::tracking {

/// Parameters of the outline detector (each with its unit and default).
struct OutlineParams {
  int rays = 180;                   ///< rays over the full turn [-]; those under water are skipped
  double search = 0.0;              ///< radial half-window around the predicted radius [px];
                                    ///< 0: max(5, 0.15 r)
  double waterline_margin = 3.0;    ///< edge points closer than this above the waterline are
                                    ///< rejected [px]
  bool detect_waterline = true;     ///< find the waterline beside the buoy in each frame
  std::optional<double> waterline;  ///< fixed waterline row [px] (overrides the detection)
  double ransac_threshold = 1.0;    ///< inlier distance of the RANSAC fit [px]
  int min_points = 12;              ///< fewer inliers than this: no detection [-]
  /// Sub-pixel edge along a ray: `gradient` = the parabolic maximum of |dI/ds|; `midlevel` =
  /// where the profile crosses the level halfway between the plateaus `plateau` px inside and
  /// outside the gradient peak (less biased by the shading ramp of a blurred sphere).
  enum class Edge { gradient, midlevel };
  Edge edge = Edge::gradient;
  double plateau = 3.0;  ///< [px], see `edge`
  /// An edge point is kept only when its step (the difference of the profile `plateau` px
  /// either side of it) is at least this share of the median step of the frame's edges [-].
  /// Where the background behind the limb is as bright as the limb, there is no step, and
  /// the gradient maximum is the sphere's own shading ramp just inside it (a Lambertian
  /// sphere's brightness falls steeply towards the limb): 1 to 2.5 px inside the outline.
  double min_contrast = 0.25;
};

/// One detection.
struct OutlineResult {
  bool ok = false;
  CircleFit fit;                          ///< the circle and its standard errors
  int edge_points = 0;                    ///< edge points found above the waterline [-]
  int rays_above = 0;                     ///< rays searched above the waterline [-]
  int low_contrast = 0;                   ///< edge points left out for a weak step [-]
  double inlier_fraction = 0.0;           ///< RANSAC inliers / edge points of a clear step [-]
  std::optional<double> waterline_left;   ///< waterline row left of the buoy [px]
  std::optional<double> waterline_right;  ///< waterline row right of the buoy [px]
  std::vector<cv::Point2d> inliers;       ///< the RANSAC inlier edge points [px]
  std::string why;                        ///< reason when !ok
};

/// Fits the outline near `guess` in the 8-bit grey image `grey`.
OutlineResult detect_outline(const cv::Mat& grey, const Circle& guess, const OutlineParams& p);

/// Candidate circles for (re-)acquisition: Hough gradient circles (cv::HoughCircles) of radius
/// in [r_min, r_max] [px] inside `window` (clipped to the image), each refined by
/// detect_outline; best first (most inliers times radius: the longest supported outline).
/// Empty when none fits.
std::vector<OutlineResult> acquire_outline(const cv::Mat& grey, cv::Rect window, double r_min,
                                           double r_max, const OutlineParams& p);

}  // namespace wavetank::tracking
