// Filling the frames a tracker could not trust (`lost` or `suspect`) by interpolation between
// the trusted frames either side, only when asked (`wavetank track --fill`), only over gaps no
// longer than a given time, and marked `filled` so that no reader takes them for measurements.
#pragma once

#include <string>
#include <vector>

namespace wavetank::tracking {

struct Sample;

/// How gaps are filled: none; linear between the two bounding trusted samples; cubic Hermite
/// with the end slopes of the quadratic through the three trusted samples on each side
/// (second-order one-sided differences), which follows a wave's curvature over a short gap.
enum class Fill { none, linear, cubic };

/// Parses "none", "linear", "cubic"; std::invalid_argument otherwise.
Fill parse_fill(const std::string& name);
std::string fill_name(Fill f);

/// Fills every run of `lost` / `suspect` samples bounded on both sides by trusted ones (`ok` or
/// `reacquired`) and spanning at most `max_gap` [s] between them: x_px, z_px, x, z, surge,
/// heave and pitch (where the ends have one) are interpolated in time, quality and residual
/// are NaN, status becomes "filled" and method "fill-linear" or "fill-cubic". The uncertainty
/// (the samples' unit: [m], or [px] without a scale) is the root sum of squares of the ends'
/// larger uncertainty and the per-coordinate difference between the cubic and the linear
/// interpolant (the linear fill's leading error; a conservative figure for the cubic). Returns
/// the number of samples filled.
long fill_gaps(std::vector<Sample>& samples, Fill method, double max_gap);

}  // namespace wavetank::tracking
