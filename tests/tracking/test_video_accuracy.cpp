// Accuracy on synthetic 1280x720 H.264 clips with blur and noise, against the generator's
// known trajectory (an independent expectation: the rendering's exact centre).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "clip_util.hpp"

namespace wavetank::tracking {
namespace {

using testing::centre_errors;
using testing::make_clip;

SynthOptions blurred_noisy_720p() {
  SynthOptions o;  // 1280x720, 30 fps, nanoCIEM buoy at 2500 px/m (R = 77 px)
  o.duration = 1.5;
  o.still = 0.3;
  o.blur = 1.2;
  o.noise = 3.0;
  return o;
}

TEST(TrackingVideo, OutlineCentreWithinPointFifteenPixelRms) {
  const SynthOptions o = blurred_noisy_720p();
  const auto clip = make_clip(o, "outline_720p");
  TrackOptions t;
  t.method = Method::outline;
  t.diameter = 2.0 * o.radius;
  const TrackResult r = track_video(clip, t);
  const auto truth = synth_truth(o);
  ASSERT_EQ(r.samples.size(), truth.size());
  EXPECT_EQ(r.lost, 0);
  const auto e = centre_errors(r, truth);
  ASSERT_EQ(e.n, static_cast<int>(truth.size()));
  // The outline method's target: centre error <= 0.15 px RMS.
  EXPECT_LE(e.rms, 0.15) << "rms x " << e.rms_x << " z " << e.rms_z;
  std::cout << "outline centre error " << e.rms << " px RMS, diameter scale error "
            << (*r.diameter_scale * o.scale - 1.0) * 100.0 << " %\n";
  // Scale from the known diameter within 0.3 % of the rendering's 1 / 2500 m/px.
  ASSERT_TRUE(r.diameter_scale.has_value());
  EXPECT_NEAR(*r.diameter_scale * o.scale, 1.0, 0.003);
  // Surge and heave in metres against the truth (rest = first frame, still segment).
  double se = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    se += std::pow(r.samples[i].heave - truth[i].heave, 2);
  }
  // 0.3 % of the 13 mm amplitude from the scale plus the centre error (0.15 px = 0.06 mm).
  EXPECT_LT(std::sqrt(se / static_cast<double>(truth.size())), 1e-4);
}

TEST(TrackingVideo, SurgeIsPositiveAwayFromThePaddleOnEitherSide) {
  for (const char* side : {"left", "right"}) {
    SynthOptions o = blurred_noisy_720p();
    o.duration = 1.5;
    o.paddle = side;
    const auto clip = make_clip(o, std::string("paddle_") + side);
    TrackOptions t;
    t.method = Method::outline;
    t.diameter = 2.0 * o.radius;
    t.paddle = side;
    const TrackResult r = track_video(clip, t);
    const auto truth = synth_truth(o);
    ASSERT_EQ(r.samples.size(), truth.size());
    // The truth's surge is positive away from the paddle (tests/tracking/test_synth_truth.cpp):
    // the tracked surge follows it, not its mirror image.
    double se = 0.0, ss = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      se += std::pow(r.samples[i].surge - truth[i].surge, 2);
      ss += truth[i].surge * truth[i].surge;
    }
    EXPECT_LT(std::sqrt(se / ss), 0.05) << side;
  }
}

TEST(TrackingVideo, ColourCentreWithinPointTwoPixelRms) {
  SynthOptions o = blurred_noisy_720p();
  o.marker = "offset";  // a red disc 0.55 R above the centre (no pitch: moves with the buoy)
  const auto clip = make_clip(o, "colour_720p");
  TrackOptions t;
  t.method = Method::colour;
  t.colour = parse_colour("red");
  const TrackResult r = track_video(clip, t);
  const auto truth = synth_truth(o);
  EXPECT_EQ(r.lost, 0);
  const auto e = centre_errors(r, truth, /*marker=*/true);
  ASSERT_EQ(e.n, static_cast<int>(truth.size()));
  EXPECT_LE(e.rms, 0.2) << "rms x " << e.rms_x << " z " << e.rms_z;
  std::cout << "colour centre error " << e.rms << " px RMS\n";
}

}  // namespace
}  // namespace wavetank::tracking
