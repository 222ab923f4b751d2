// The time base of a video: per-frame times from the container's timestamps, repaired where the
// demuxer reports none, rescaled for slow-motion files, and checked for a variable frame rate.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace wavetank::tracking {

/// Per-frame times of one clip and what was found doubtful about them.
struct TimeBase {
  std::vector<double> t;       ///< time of each frame from the first one [s]
  double median_dt = 0.0;      ///< median frame interval [s]
  double nominal_fps = 0.0;    ///< the container's nominal rate [1/s] (0 when unknown)
  bool variable_rate = false;  ///< intervals spread by more than 5 % around the median
  double dt_min = 0.0;         ///< smallest valid interval [s]
  double dt_max = 0.0;         ///< largest valid interval [s]
  std::size_t repaired = 0;    ///< frames whose timestamp was missing or not increasing
  std::vector<std::string> warnings;
};

/// Builds the time base from the container timestamps `stamps_ms` [ms] (CAP_PROP_POS_MSEC of
/// each decoded frame, in decoding order) and the nominal rate `nominal_fps` [1/s].
///
/// - A timestamp that is not finite, or not larger than the last valid one (the FFmpeg backend
///   returns 0 for the last frames of B-frame H.264 files), is repaired by extrapolating the
///   median interval of the valid ones; each repair is counted and reported.
/// - `capture_fps` [1/s] (slow-motion files: recorded at 240 fps, played at 30 fps): times are
///   rescaled by nominal_fps / capture_fps, so that t is real time.
/// - Variable frame rate: reported when (dt_max - dt_min) > 0.05 * median_dt.
/// Throws std::invalid_argument when `capture_fps` is not positive, or when it is given but the
/// nominal rate is unknown.
TimeBase make_time_base(const std::vector<double>& stamps_ms, double nominal_fps,
                        std::optional<double> capture_fps = std::nullopt);

/// The running clock of the tracker while a clip is read: each frame's time from its container
/// timestamp, in units of the nominal frame interval (a frame after a dropped one is 2 later,
/// a frame of a 60 fps stretch in a 30 fps clip 0.5), so that the motion model extrapolates
/// over the real time between frames. A missing or non-increasing stamp (make_time_base)
/// advances the clock by the last interval.
class FrameClock {
 public:
  /// `nominal_fps` [1/s]: the container's rate (0 when unknown: 30 is taken as the unit).
  explicit FrameClock(double nominal_fps);
  /// The time of the next frame, whose container timestamp is `stamp_ms` [ms], in nominal
  /// frame intervals from the first frame [-].
  double next(double stamp_ms);

 private:
  double unit_ms_;
  double last_ms_ = 0.0, last_tick_ = 0.0, step_ = 1.0;
  bool have_ = false;
  long count_ = 0;
};

}  // namespace wavetank::tracking
