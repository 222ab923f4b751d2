// The large-amplitude sphere release (wavetheory/sphere.hpp) sampled like a record and analysed
// by the decay analysis, so that theory and record share the window and the method.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "wavetank/analysis/decay.hpp"

namespace wavetank::analysis {

SphereReleaseDecay analyse_sphere_release(const wavetheory::FloatingSphere& sphere, double release,
                                          const std::vector<double>& times,
                                          const DecayOptions& options) {
  if (times.size() < 16)
    throw std::invalid_argument("sphere release: at least 16 sample times are needed");
  if (!std::is_sorted(times.begin(), times.end()) || times.front() < 0.0)
    throw std::invalid_argument(
        fmt::format("sphere release: the sample times must increase from t >= 0 s (the "
                    "release), got {} s to {} s",
                    times.front(), times.back()));
  constexpr double dt = 1e-5;  // [s]: 1/30000 of the buoy's period, RK4 error far below 1e-9 m
  const wavetheory::HeaveSeries h =
      wavetheory::sphere_release_heave(sphere, release, times.back() + 2.0 * dt, dt);
  SphereReleaseDecay r;
  r.series.t = times;
  r.series.x.reserve(times.size());
  for (double t : times) {
    const auto i = std::min(static_cast<std::size_t>(t / dt), h.t.size() - 2);
    const double f = (t - h.t[i]) / dt;
    r.series.x.push_back(h.z[i] + f * (h.z[i + 1] - h.z[i]));
  }
  r.decay = analyse_decay(r.series, options);
  return r;
}

}  // namespace wavetank::analysis
