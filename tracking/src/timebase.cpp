#include "wavetank/tracking/timebase.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wavetank::tracking {

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}
}  // namespace

TimeBase make_time_base(const std::vector<double>& stamps_ms, double nominal_fps,
                        std::optional<double> capture_fps) {
  TimeBase tb;
  tb.nominal_fps = nominal_fps;
  if (capture_fps && !(*capture_fps > 0.0)) {
    throw std::invalid_argument("capture fps: expected a positive rate [1/s], got " +
                                std::to_string(*capture_fps));
  }
  if (capture_fps && !(nominal_fps > 0.0)) {
    throw std::invalid_argument(
        "capture fps: the container gives no nominal frame rate to rescale from");
  }
  const std::size_t n = stamps_ms.size();
  if (n == 0) return tb;

  // Valid = finite and strictly increasing over the last valid stamp (a zero after the first
  // frame is the FFmpeg backend's "no timestamp" for B-frame tails).
  std::vector<bool> valid(n, false);
  double last = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = stamps_ms[i];
    if (std::isfinite(s) && s > last && !(i > 0 && s == 0.0)) {
      valid[i] = true;
      last = s;
    }
  }
  std::vector<double> dts;
  std::ptrdiff_t prev = -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid[i]) continue;
    if (prev >= 0 && static_cast<std::size_t>(prev) + 1 == i) {
      dts.push_back((stamps_ms[i] - stamps_ms[static_cast<std::size_t>(prev)]) * 1e-3);
    }
    prev = static_cast<std::ptrdiff_t>(i);
  }
  double dt = median(dts);
  if (!(dt > 0.0)) dt = nominal_fps > 0.0 ? 1.0 / nominal_fps : 0.0;
  if (!(dt > 0.0)) {
    throw std::invalid_argument(
        "video time base: no usable timestamps and no nominal frame rate in the container");
  }

  // Fill: valid stamps as given, repaired ones by extrapolation from the last known time with
  // the local interval (the median of the last five valid ones): in a variable-rate clip the
  // tail runs at its own rate, not the clip's median.
  tb.t.resize(n);
  double t0 = 0.0;
  bool have_t0 = false;
  double last_t = 0.0;
  std::vector<double> recent;  // the last valid consecutive intervals [s]
  for (std::size_t i = 0; i < n; ++i) {
    if (valid[i]) {
      if (!have_t0) {
        t0 = stamps_ms[i] * 1e-3 - static_cast<double>(i) * dt;
        have_t0 = true;
      }
      const double t = stamps_ms[i] * 1e-3 - t0;
      if (i > 0 && valid[i - 1]) {
        recent.push_back(t - last_t);
        if (recent.size() > 5) recent.erase(recent.begin());
      }
      last_t = t;
      tb.t[i] = last_t;
    } else {
      last_t = (i == 0 ? 0.0 : last_t + (recent.empty() ? dt : median(recent)));
      tb.t[i] = last_t;
      ++tb.repaired;
    }
  }
  if (!have_t0) {
    for (std::size_t i = 0; i < n; ++i) tb.t[i] = static_cast<double>(i) * dt;
  }
  if (tb.repaired > 0) {
    tb.warnings.push_back("video time base: " + std::to_string(tb.repaired) +
                          " frame(s) had no increasing container timestamp (B-frame tail); "
                          "their times were extrapolated from the local interval");
  }

  if (!dts.empty()) {
    tb.dt_min = *std::min_element(dts.begin(), dts.end());
    tb.dt_max = *std::max_element(dts.begin(), dts.end());
    tb.variable_rate = (tb.dt_max - tb.dt_min) > 0.05 * dt;
    if (tb.variable_rate) {
      tb.warnings.push_back(
          "video time base: variable frame rate (intervals " + std::to_string(tb.dt_min * 1e3) +
          " to " + std::to_string(tb.dt_max * 1e3) + " ms); per-frame container times are used");
    }
  } else {
    tb.dt_min = tb.dt_max = dt;
  }
  tb.median_dt = dt;
  if (nominal_fps > 0.0 && std::abs(dt * nominal_fps - 1.0) > 0.05) {
    tb.warnings.push_back("video time base: the median interval " + std::to_string(dt * 1e3) +
                          " ms does not match the nominal " + std::to_string(nominal_fps) +
                          " fps; container times are used");
  }
  if (capture_fps) {
    const double k = nominal_fps / *capture_fps;
    for (double& v : tb.t) v *= k;
    tb.median_dt *= k;
    tb.dt_min *= k;
    tb.dt_max *= k;
  }
  return tb;
}

FrameClock::FrameClock(double nominal_fps)
    : unit_ms_(nominal_fps > 0.0 ? 1000.0 / nominal_fps : 1000.0 / 30.0) {}

double FrameClock::next(double stamp_ms) {
  const bool valid = std::isfinite(stamp_ms) && (!have_ || stamp_ms > last_ms_) &&
                     !(count_ > 0 && stamp_ms == 0.0);
  double tick = 0.0;
  if (valid && have_) {
    tick = last_tick_ + (stamp_ms - last_ms_) / unit_ms_;
    step_ = tick - last_tick_;
  } else if (valid) {
    tick = static_cast<double>(count_);  // frames before the first stamp counted as regular
  } else {
    tick = count_ == 0 ? 0.0 : last_tick_ + step_;
  }
  if (valid) {
    last_ms_ = stamp_ms;
    have_ = true;
  } else if (have_) {
    last_ms_ += step_ * unit_ms_;
  }
  last_tick_ = tick;
  ++count_;
  return tick;
}

}  // namespace wavetank::tracking
