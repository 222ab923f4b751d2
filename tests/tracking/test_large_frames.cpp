// 1080p and 4K clips (label `long`: rendering a 4K clip takes tens of seconds on 2 cores): the
// same scene as the 720p tests at 1.5x and 3x the image scale, H.264 at a phone's bit rate
// through ffmpeg. The centre error scales with the pixel size, so the goals are the 720p
// clip's in millimetres: surge and heave 0.05 mm RMS over the trusted frames, at least 90 % of
// them trusted, none more than 1 px off.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "clip_util.hpp"
#include "ffmpeg_util.hpp"

namespace wavetank::tracking {
namespace {

void large(int width, int height, double scale, double bitrate, const std::string& name) {
  SynthOptions o;
  o.width = width;
  o.height = height;
  o.scale = scale;
  o.duration = 1.5;
  o.still = 0.5;
  o.blur = 1.0;
  o.noise = 1.0;
  o.bitrate = bitrate;
  o.seed = 7;
  const auto clip = testing::make_clip(o, name);
  TrackOptions t;
  t.method = Method::outline;
  t.diameter = 2.0 * o.radius;
  t.rest_window = {0.0, 0.45};
  const TrackResult r = track_video(clip, t);
  const auto truth = synth_truth(o);
  ASSERT_EQ(r.samples.size(), truth.size());
  EXPECT_EQ(r.video.width, width);
  double se = 0.0, worst = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Sample& s = r.samples[i];
    EXPECT_NEAR(s.t, truth[i].t, 1e-3) << i;
    if (s.status != "ok" && s.status != "reacquired") continue;
    se += std::pow(s.surge - truth[i].surge, 2) + std::pow(s.heave - truth[i].heave, 2);
    worst = std::max(worst, std::hypot(s.x_px - truth[i].x_px, s.z_px - truth[i].z_px));
    ++n;
  }
  const double rms = n > 0 ? std::sqrt(se / (2.0 * n)) : 1.0;
  std::cout << name << ": surge+heave " << rms * 1e3 << " mm RMS over " << n << " of "
            << truth.size() << " trusted frames, worst trusted " << worst << " px, "
            << static_cast<double>(r.frames) / r.seconds << " frames/s\n";
  EXPECT_LE(rms, 0.05e-3);
  EXPECT_GE(n, static_cast<int>(0.9 * static_cast<double>(truth.size())));
  EXPECT_LE(worst, 1.0);
}

TEST(LargeFrames, FullHd) {
  if (!testing::have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  large(1920, 1080, 3750.0, 17e6, "fullhd");
}

TEST(LargeFrames, FourK) {
  if (!testing::have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  large(3840, 2160, 7500.0, 45e6, "fourk");
}

}  // namespace
}  // namespace wavetank::tracking
