// Circle fits to edge points: algebraic (Taubin 1991), geometric (least squares of the
// orthogonal distances, Gauss-Newton as in Chernov & Lesort 2005), and a RANSAC wrapper
// (Fischler & Bolles 1981) that rejects waterline, reflection and clutter points.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace wavetank::tracking {

/// A circle in image coordinates: centre (cx, cy) [px], radius r [px].
struct Circle {
  double cx = 0.0;
  double cy = 0.0;
  double r = 0.0;
};

/// A fitted circle with its residuals and the standard errors of its parameters.
struct CircleFit {
  Circle circle;
  double rms = 0.0;       ///< RMS orthogonal distance of the used points [px]
  double sigma_cx = 0.0;  ///< standard error of cx [px], from sigma^2 (J^T J)^-1
  double sigma_cy = 0.0;  ///< standard error of cy [px]
  double sigma_r = 0.0;   ///< standard error of r [px]
  int used = 0;           ///< points used (inliers)
};

/// Taubin's algebraic fit (G. Taubin, IEEE PAMI 13(11), 1991; Newton root of the
/// characteristic polynomial as in N. Chernov's CircleFitByTaubin). Needs >= 3 points not on a
/// line; std::nullopt otherwise.
std::optional<Circle> fit_circle_taubin(const std::vector<cv::Point2d>& pts);

/// Geometric fit: minimises sum (|p_i - c| - r)^2 by Gauss-Newton from `start` (Chernov &
/// Lesort, J. Math. Imaging Vision 23, 2005). std::nullopt when it does not converge.
std::optional<CircleFit> fit_circle_geometric(const std::vector<cv::Point2d>& pts, Circle start,
                                              int max_iterations = 20);

/// Robust fit: RANSAC over 3-point circles (inlier when the orthogonal distance < `threshold`
/// [px]), then Taubin + geometric fits on the inliers. `inliers` (optional) receives one flag a
/// point. Deterministic for a given `seed`.
std::optional<CircleFit> fit_circle_ransac(const std::vector<cv::Point2d>& pts, double threshold,
                                           int iterations = 100, std::uint64_t seed = 1,
                                           std::vector<bool>* inliers = nullptr);

/// A standard error of the fitted centre that sees correlated errors (a background edge, a
/// shadow or an occluder pulling a stretch of the outline): the delete-a-group jackknife
/// (Efron 1982, SIAM CBMS-NSF 38, ch. 2) over `groups` angular sectors of the points about
/// `fit`'s centre: s^2 = (G - 1) / G sum_g |c_(g) - c_mean|^2 / 2, per coordinate, with c_(g)
/// the geometric fit without sector g [px]. NaN with fewer than 3 points a sector.
double jackknife_centre_sigma(const std::vector<cv::Point2d>& pts, const Circle& fit,
                              int groups = 6);

}  // namespace wavetank::tracking
