// Time alignment of records that start on different clocks (video, wavemaker .dat, SPH run):
// the offset by cross-correlation with its uncertainty, a manual fallback, and resampling of
// every record onto one time base before comparing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "wavetank/analysis/series.hpp"

namespace wavetank::pipeline {

/// The clock offset of one source: t_master = t_source - offset [s].
struct OffsetEstimate {
  std::string source;        ///< e.g. "wave C wavemaker .dat"
  std::string method;        ///< "cross-correlation", "manual" or "none"
  std::string against;       ///< what it was correlated with
  double offset = 0.0;       ///< [s]
  double uncertainty = 0.0;  ///< standard uncertainty [s]
  double correlation = 0.0;  ///< normalised correlation at the peak [-]
  /// Normalised correlation of the best other peak at least half a period away [-]: close to
  /// `correlation` means a regular wave leaves the offset ambiguous by whole periods.
  double runner_up = 0.0;
  std::vector<std::string> warnings;
};

struct AlignOptions {
  double min_offset = -30.0;  ///< search range of the offset [s]
  double max_offset = 30.0;
  double period = 0.0;  ///< wave period T [s] (segments, ambiguity check); 0: unknown
  double dt = 0.0;      ///< correlation grid [s]; 0: min(median intervals, T/40)
  int segments = 4;     ///< sub-windows for the uncertainty (>= 2)
};

/// The offset d such that signal(t + d) best matches reference(t), by the maximum of the
/// normalised cross-correlation over the records' overlap (Bendat & Piersol 2010, "Random
/// Data", sec. 5.1.4), refined by a parabola through the three highest lags. The uncertainty
/// combines the grid's quantisation (dt / sqrt 12) with the scatter of the offsets found in
/// `segments` sub-windows (standard error of their mean), a jackknife-like estimate that
/// grows with noise and with any drift between the clocks. Throws std::invalid_argument when
/// the records do not overlap over at least two periods at any offset in the range.
OffsetEstimate estimate_offset(const analysis::Signal& reference, const analysis::Signal& signal,
                               const AlignOptions& options);

/// The signal on the master clock: t - offset.
analysis::Signal shift(analysis::Signal s, double offset);

/// A uniform time base t0, t0 + dt, ... <= t1 [s].
std::vector<double> time_base(double t0, double t1, double dt);

/// `s` linearly interpolated onto `base` (every time of `base` must lie inside the record).
analysis::Signal resample(const analysis::Signal& s, const std::vector<double>& base);

/// The overlap [max of starts, min of ends] of the records [s]; t0 >= t1 when they do not meet.
std::pair<double, double> overlap(const std::vector<const analysis::Signal*>& records);

}  // namespace wavetank::pipeline
