// Honest flags under occlusion: on a rendered clip where a hand sweeps across the buoy, no
// frame the tracker reports as trusted (`ok` or `reacquired`) is more than 1 px off the
// generator's exact centre (an independent expectation: the rendering's truth), and at least
// 90 % of the frames are trusted. --fill then interpolates the flagged frames and marks them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "clip_util.hpp"

namespace wavetank::tracking {
namespace {

using testing::make_clip;

SynthOptions hand_clip() {
  SynthOptions o;  // the nanoCIEM buoy at 2500 px/m (R = 77 px), in a small frame for speed
  o.width = 640;
  o.height = 360;
  o.duration = 4.0;
  o.still = 0.5;
  o.blur = 1.0;
  o.noise = 3.0;
  o.hands = {{1.6, 2.0}};
  return o;
}

/// The clip, rendered once for the tests of this file.
const std::filesystem::path& hand_clip_file() {
  static const auto clip = make_clip(hand_clip(), "hand");
  return clip;
}

bool trusted(const Sample& s) { return s.status == "ok" || s.status == "reacquired"; }

struct Tally {
  int n = 0, trusted = 0, touched = 0;
  double worst = 0.0;  ///< largest centre error of a trusted frame [px]
};

Tally tally(const TrackResult& r, const std::vector<SynthTruth>& truth) {
  Tally t;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Sample& s = r.samples[i];
    ++t.n;
    if (truth[i].visible_fraction < 0.999) ++t.touched;
    if (!trusted(s)) continue;
    ++t.trusted;
    t.worst = std::max(t.worst, std::hypot(s.x_px - truth[i].x_px, s.z_px - truth[i].z_px));
  }
  return t;
}

TEST(TrackingStatus, NoTrustedFrameOffByMoreThanOnePixelWhenAHandCrossesTheBuoy) {
  const SynthOptions o = hand_clip();
  const auto& clip = hand_clip_file();
  const auto truth = synth_truth(o);
  for (Method m : {Method::outline, Method::automatic}) {
    TrackOptions t;
    t.method = m;
    t.diameter = 2.0 * o.radius;
    t.rest_window = {0.0, 0.45};
    const TrackResult r = track_video(clip, t);
    ASSERT_EQ(r.samples.size(), truth.size());
    const Tally k = tally(r, truth);
    std::cout << method_name(m) << ": " << k.trusted << " of " << k.n << " trusted, " << k.touched
              << " with the hand over the buoy, worst trusted error " << k.worst << " px; "
              << r.suspect << " suspect, " << r.lost << " lost\n";
    if (std::getenv("WAVETANK_TEST_VERBOSE"))
      for (std::size_t i = 0; i < truth.size(); ++i)
        std::cout << i << " " << r.samples[i].status << " vis " << truth[i].visible_fraction
                  << " err "
                  << std::hypot(r.samples[i].x_px - truth[i].x_px,
                                r.samples[i].z_px - truth[i].z_px)
                  << " u " << r.samples[i].uncertainty / *r.diameter_scale << " "
                  << r.samples[i].why << "\n";
    EXPECT_GT(k.touched, 3);  // the hand does cover the buoy
    EXPECT_LE(k.worst, 1.0) << method_name(m);
    EXPECT_GE(k.trusted, 0.9 * k.n) << method_name(m);
    // Every frame with the hand over most of the buoy is flagged.
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (truth[i].visible_fraction < 0.5) {
        EXPECT_FALSE(trusted(r.samples[i])) << method_name(m) << " frame " << i;
      }
    }
  }
}

TEST(TrackingStatus, FillInterpolatesTheFlaggedFramesAndMarksThem) {
  const SynthOptions o = hand_clip();
  const auto& clip = hand_clip_file();
  const auto truth = synth_truth(o);
  TrackOptions t;
  t.method = Method::outline;
  t.diameter = 2.0 * o.radius;
  t.rest_window = {0.0, 0.45};
  t.fill = Fill::cubic;
  t.fill_max_gap = 0.5;
  const TrackResult r = track_video(clip, t);
  ASSERT_EQ(r.samples.size(), truth.size());
  EXPECT_GT(r.filled, 0);
  // Every untrusted frame with trusted frames within 0.5 s on both sides is filled.
  const std::size_t n = truth.size();
  std::vector<double> prev(n, -1e9), next(n, 1e9);
  for (std::size_t i = 1; i < n; ++i)
    prev[i] = trusted(r.samples[i - 1]) ? r.samples[i - 1].t : prev[i - 1];
  for (std::size_t i = n - 1; i-- > 0;)
    next[i] = trusted(r.samples[i + 1]) ? r.samples[i + 1].t : next[i + 1];
  double worst = 0.0;
  const double px = 1.0 / o.scale;  // [m/px] of the rendering
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& s = r.samples[i];
    if (!trusted(s) && next[i] - prev[i] <= 0.5) {
      EXPECT_EQ(s.status, "filled") << "frame " << i << " " << prev[i] << " " << next[i];
    }
    if (s.status != "filled") continue;
    EXPECT_EQ(s.method, "fill-cubic");
    EXPECT_TRUE(std::isnan(s.quality));
    const double e = std::hypot(s.x_px - truth[i].x_px, s.z_px - truth[i].z_px);
    worst = std::max(worst, e);
    // The stated uncertainty (one coordinate, [m]) covers the error: 3 sigma per coordinate.
    EXPECT_LE(e, 3.0 * std::sqrt(2.0) * s.uncertainty / px + 0.3) << "frame " << i;
  }
  std::cout << r.filled << " frames filled, worst centre error " << worst << " px\n";
  // A 0.4 s gap in a 13 mm, 0.9 s wave (32 px heave amplitude): the cubic stays within 5 px.
  EXPECT_LT(worst, 5.0);
}

TEST(TrackingStatus, AClutteredBackgroundIsFlaggedAndTheRestWindowStillServes) {
  // A saturated laboratory behind the buoy, with the default noise: where it pulls the outline
  // (bench/RESULTS.md) the frames must not be trusted, and a rest window holding only suspect
  // frames gives the rest position from them, with a warning, rather than an error.
  SynthOptions o;
  o.width = 640;
  o.height = 360;
  o.duration = 1.2;
  o.still = 1.0;
  o.background = "lab";
  const auto clip = make_clip(o, "lab");
  const auto truth = synth_truth(o);
  TrackOptions t;
  t.method = Method::outline;
  t.diameter = 2.0 * o.radius;
  t.rest_window = {0.0, 0.9};
  const TrackResult r = track_video(clip, t);
  ASSERT_EQ(r.samples.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Sample& s = r.samples[i];
    if (trusted(s)) {
      EXPECT_LE(std::hypot(s.x_px - truth[i].x_px, s.z_px - truth[i].z_px), 1.0) << "frame " << i;
    }
  }
  if (r.tracked - r.suspect == 0) {
    bool said = false;
    for (const auto& w : r.warnings) said = said || w.find("TrackOptions::rest_window") == 0;
    EXPECT_TRUE(said);
  }
}

}  // namespace
}  // namespace wavetank::tracking
