// The accuracy goals of issue 25 on short clips of the harder generator (phone-rate H.264
// through ffmpeg, 640x360 crops of the 720p view: the nanoCIEM buoy at 2500 px/m, R = 77 px),
// against the generator's truth: surge and heave RMS over the trusted frames, the share of
// trusted frames, and no trusted frame more than 1 px off. The full-length figures are in
// bench/RESULTS.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "clip_util.hpp"

namespace wavetank::tracking {
namespace {

SynthOptions phone_clip() {
  SynthOptions o;
  o.width = 640;
  o.height = 360;
  o.duration = 3.0;
  o.still = 1.0;
  o.blur = 1.0;
  o.noise = 1.0;
  o.bitrate = 4e6;  // 8 Mbit/s for the full 720p frame, per pixel
  o.seed = 3;
  return o;
}

struct Score {
  double rms = 0.0;      ///< surge and heave, RMS per coordinate [m]
  double trusted = 0.0;  ///< share of trusted frames [-]
  double worst = 0.0;    ///< largest centre error of a trusted frame [px]
};

Score score(const SynthOptions& o, const std::string& name) {
  const auto clip = testing::make_clip(o, name);
  TrackOptions t;
  t.method = Method::outline;
  t.diameter = 2.0 * o.radius;
  t.rest_window = {0.0, 0.9};
  const TrackResult r = track_video(clip, t);
  const auto truth = synth_truth(o);
  EXPECT_EQ(r.samples.size(), truth.size());
  Score s;
  double se = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < truth.size() && i < r.samples.size(); ++i) {
    const Sample& x = r.samples[i];
    if (x.status != "ok" && x.status != "reacquired") continue;
    se += std::pow(x.surge - truth[i].surge, 2) + std::pow(x.heave - truth[i].heave, 2);
    s.worst = std::max(s.worst, std::hypot(x.x_px - truth[i].x_px, x.z_px - truth[i].z_px));
    ++n;
  }
  s.rms = n > 0 ? std::sqrt(se / (2.0 * n)) : 1.0;
  s.trusted = static_cast<double>(n) / static_cast<double>(truth.size());
  std::cout << name << ": surge+heave " << s.rms * 1e3 << " mm RMS over " << n << " of "
            << truth.size() << " trusted frames, worst trusted " << s.worst << " px\n";
  return s;
}

bool have_ffmpeg() { return std::system("ffmpeg -version > /dev/null 2>&1") == 0; }

TEST(TrackingGoals, CleanPhoneClipFiveHundredthsOfAMillimetre) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  const Score s = score(phone_clip(), "goal_clean");
  EXPECT_LE(s.rms, 0.05e-3);
  EXPECT_GE(s.trusted, 0.9);
  EXPECT_LE(s.worst, 1.0);
}

SynthOptions blurred_clip() {
  SynthOptions o = phone_clip();
  o.subframes = 5;
  o.noise = 3.0;
  o.shot_noise = 0.3;
  o.flicker = 0.05;
  return o;
}

TEST(TrackingGoals, BlurNoiseAndFlickerFifteenHundredthsOfAMillimetre) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  const Score s = score(blurred_clip(), "goal_blurred");
  EXPECT_LE(s.rms, 0.15e-3);
  EXPECT_GE(s.trusted, 0.9);
  EXPECT_LE(s.worst, 1.0);
}

TEST(TrackingGoals, AHandOverTheBuoyQuarterMillimetreOverNinetyPercentTrusted) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  SynthOptions o = blurred_clip();
  o.duration = 4.0;  // the hand over the buoy for about 0.25 s of it (the 6 s clip: 17 frames)
  o.hands = {{2.0, 2.4}};
  const Score s = score(o, "goal_occluded");
  EXPECT_LE(s.rms, 0.25e-3);
  EXPECT_GE(s.trusted, 0.9);
  EXPECT_LE(s.worst, 1.0);
}

// A clean clip before a cluttered laboratory (saturated shelves and posters, defocused, and the
// flume's supports): where the background behind the limb is as bright as the limb there is no
// edge, and elsewhere its polarity turns. Most frames must be trusted, at the clean clip's
// accuracy, and none of them more than 1 px off (bench/RESULTS.md has the 720p figures).
TEST(TrackingGoals, ACleanClipBeforeAClutteredLabIsMostlyTrusted) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  SynthOptions o = phone_clip();
  o.background = "lab";
  const Score s = score(o, "goal_lab");
  EXPECT_LE(s.rms, 0.05e-3);
  EXPECT_GE(s.trusted, 0.7);
  EXPECT_LE(s.worst, 1.0);
}

}  // namespace
}  // namespace wavetank::tracking
