// Peak tension capture: a slack line whose fairlead moves sinusoidally snaps taut for a few
// milliseconds. The peak recorded within each output interval must equal the maximum of a
// brute-force record of the instantaneous tension at every sub-step of the same run (the
// oracle), and exceed what sampling at the interval ends sees (REFERENCE.md: the seed's
// 0.02 s sampling missed such peaks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <vector>

#include "helpers.hpp"
#include "wavetank/solver/mooring/prescribed_motion.hpp"

namespace {

using namespace mooring_test;

constexpr double kAmp = 0.1, kPeriod = 1.0, kDtOut = 0.05, kTmax = 2.0, kDtM = 1e-5;

mr::MooringConfig snap_config() {
  mr::MooringEnvironment env = deep_env();
  env.dt_m_auto = false;
  env.dt_m = kDtM;
  // A weightless line (no sag: slack means slack) with drag and BA = -0.8; the fairlead
  // 0.9 m from the anchor oscillates out to exactly L = 1 m: each segment snaps taut in turn.
  mr::LineProperties p = neutral_line(1e4, 1.0, 20);
  p.ba = -0.8;
  p.cdn = 1.6;
  p.cdt = 0.05;
  return single_line(env, p, {0.0, 0.0, 0.0}, {0.9, 0.0, 0.0});
}

mr::PrescribedMotion sinusoid() {
  mr::PrescribedMotion m;
  m.source = "sinusoid";
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 1e-3;
    m.t.push_back(t);
    m.displacement.push_back({kAmp * std::sin(2.0 * std::numbers::pi * t / kPeriod), 0.0, 0.0});
  }
  return m;
}

TEST(MooringPeaks, PeakWithinEachIntervalIsTheFullResolutionMaximum) {
  mr::MooringSystem sys(snap_config());
  // The brute-force record: every sub-step's fairlead tension.
  std::vector<double> t_all, ten_all;
  sys.set_substep_observer([&](std::size_t, double t, double fair, double) {
    t_all.push_back(t);
    ten_all.push_back(fair);
  });
  std::vector<mr::MooringSample> samples;
  mr::StandaloneOptions o;
  o.t_max = kTmax;
  o.dt_out = kDtOut;
  o.dt_outer = 1e-3;
  std::vector<std::size_t> marks;  // records seen when each sample was written
  mr::run_standalone(sys, {sinusoid()}, o, [&](const mr::MooringSample& s) {
    samples.push_back(s);
    marks.push_back(t_all.size());
  });
  ASSERT_EQ(samples.size(), static_cast<std::size_t>(kTmax / kDtOut + 1.5));
  ASSERT_GT(t_all.size(), static_cast<std::size_t>(kTmax / kDtM));  // every sub-step seen

  double worst = 0.0, max_peak = 0.0, max_sampled = 0.0, missed = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const double t0 = samples[k - 1].t, t1 = samples[k].t;
    // From the value current at the previous sample to the last record before this one.
    ASSERT_GE(marks[k - 1], 1u);
    double oracle = 0.0;
    for (std::size_t i = marks[k - 1] - 1; i < marks[k]; ++i) oracle = std::max(oracle, ten_all[i]);
    const double peak = samples[k].tensions[0].fairlead_peak;
    worst = std::max(worst, std::abs(peak - oracle));
    max_peak = std::max(max_peak, peak);
    max_sampled = std::max(max_sampled, samples[k].tensions[0].fairlead);
    missed = std::max(missed, peak / std::max({samples[k - 1].tensions[0].fairlead,
                                               samples[k].tensions[0].fairlead, 1e-300}));
    // The peak's time lies in the interval.
    EXPECT_GE(samples[k].tensions[0].fairlead_peak_time, t0 - 1e-12);
    EXPECT_LE(samples[k].tensions[0].fairlead_peak_time, t1 + 1e-12);
  }
  EXPECT_LT(worst, 1e-12);
  // The snaps are real (newtons, where the slack line carries hundredths), above anything
  // sampled at the interval ends, and some interval's peak is more than five times the values
  // at both of its ends: sampling misses it. (The damping of slack segments, as in MoorDyn,
  // softens the snaps: without it they are tenfold the sampled values.)
  EXPECT_GT(max_peak, 3.0);
  EXPECT_GT(max_peak, max_sampled);
  EXPECT_GT(missed, 5.0);
}

}  // namespace
