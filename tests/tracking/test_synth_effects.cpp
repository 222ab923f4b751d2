// The harder generator's effects against expectations that do not come from its own code:
// OpenCV's lens model (cv::projectPoints) for where the lens puts the centre, a Snell's-law ray
// trace for the refraction's magnification, the rendered pixels for the hand's coverage and for
// the centre of a motion-blurred buoy, the file size for the bit rate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "clip_util.hpp"
#include "wavetank/tracking/synth.hpp"

namespace wavetank::tracking {
namespace {

/// A small, sharp, noiseless frame set-up (the buoy's R = 77 px at 2500 px/m).
SynthOptions clean(int w = 480, int h = 320) {
  SynthOptions o;
  o.width = w;
  o.height = h;
  o.duration = 1.0;
  o.blur = 0.0;
  o.noise = 0.0;
  return o;
}

/// Intensity-weighted centroid of |a - b| (grey) [px].
cv::Point2d centroid_of_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d, g;
  cv::absdiff(a, b, d);
  cv::cvtColor(d, g, cv::COLOR_BGR2GRAY);
  const cv::Moments m = cv::moments(g, false);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

TEST(SynthEffects, LensTruthIsWhereOpenCVsModelPutsTheCentre) {
  SynthOptions o = clean(1280, 720);
  o.lens_k1 = -0.12;
  o.lens_k2 = 0.03;
  o.x0 = 300.0;  // off the axis, where the distortion is large
  o.z0 = 200.0;
  o.scale = 1000.0;  // R = 31 px: the disc's own second-order distortion stays below 0.1 px
  const auto tr = synth_truth(o);
  const cv::Matx33d K(1280, 0, 639.5, 0, 1280, 359.5, 0, 0, 1);
  const std::vector<double> dist = {o.lens_k1, o.lens_k2, 0, 0, 0};
  for (std::size_t i = 0; i < tr.size(); i += 7) {
    const std::vector<cv::Point3d> p = {
        {(tr[i].x_px - 639.5) / 1280.0, (tr[i].z_px - 359.5) / 1280.0, 1.0}};
    std::vector<cv::Point2d> q;
    cv::projectPoints(p, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, dist, q);
    EXPECT_NEAR(tr[i].x_px_lens, q[0].x, 1e-6);
    EXPECT_NEAR(tr[i].z_px_lens, q[0].y, 1e-6);
  }
  EXPECT_GT(std::hypot(tr[0].x_px_lens - tr[0].x_px, tr[0].z_px_lens - tr[0].z_px), 3.0);
  // The rendering moves the buoy there: the shift of the rendered buoy's centroid between the
  // distorted and the ideal frame is the truth's shift (shading cancels in the difference).
  SynthOptions ideal = o;
  ideal.lens_k1 = ideal.lens_k2 = 0.0;
  SynthOptions empty_o = o, empty_ideal = ideal;
  empty_o.out_of_view = empty_ideal.out_of_view = {{0.0, 1.0}};
  const auto& s = tr[0];
  const auto c_lens = centroid_of_difference(synth_frame(o, s, synth_background(o)),
                                             synth_frame(empty_o, s, synth_background(o)));
  const auto c_ideal = centroid_of_difference(synth_frame(ideal, s, synth_background(ideal)),
                                              synth_frame(empty_ideal, s, synth_background(ideal)));
  EXPECT_NEAR(c_lens.x - c_ideal.x, s.x_px_lens - s.x_px, 0.25);
  EXPECT_NEAR(c_lens.y - c_ideal.y, s.z_px_lens - s.z_px, 0.25);
}

TEST(SynthEffects, MotionBlurredBuoyIsCentredOnTheTruthAtTheFrameTime) {
  SynthOptions o = clean();
  o.heave_amplitude = 0.0;  // a flat water line: only the buoy moves
  o.surge_drift = 0.0;
  o.surge_amplitude = 0.02;  // 0.14 m/s: 7 px during a 1/60 s exposure
  o.duration = 2.0;
  o.subframes = 9;
  o.shutter = 0.5;
  SynthOptions sharp = o;
  sharp.subframes = 1;
  SynthOptions empty = o;
  empty.out_of_view = {{0.0, 10.0}};
  const auto tr = synth_truth(o);
  const cv::Mat bg = synth_background(o);
  // A frame at full surge speed (phase pi/2 after the one-period ramp).
  const SynthTruth& s = tr[static_cast<std::size_t>(std::lround((0.9 + 0.225) * o.fps))];
  const cv::Mat blurred = synth_frame(o, s, bg), crisp = synth_frame(sharp, s, bg);
  const cv::Mat none = synth_frame(empty, s, bg);
  double moved = cv::norm(blurred, crisp, cv::NORM_L1);
  EXPECT_GT(moved, 1e4);  // the blur is there
  const auto cb = centroid_of_difference(blurred, none), cs = centroid_of_difference(crisp, none);
  // The mean over an exposure centred on t is the state at t to O(a e^2 / 24).
  EXPECT_NEAR(cb.x, cs.x, 0.05);
  EXPECT_NEAR(cb.y, cs.y, 0.05);
}

TEST(SynthEffects, VisibleShareIsTheShareOfTheRenderedDiscTheHandLeaves) {
  SynthOptions o = clean();
  o.hands = {{0.2, 0.6}};
  o.occluder_blur = 0.0;
  SynthOptions bare = o;
  bare.hands.clear();
  const auto tr = synth_truth(o);
  const cv::Mat bg = synth_background(o);
  int checked = 0;
  for (double t : {0.33, 0.38, 0.42, 0.47}) {
    const SynthTruth& s = tr[static_cast<std::size_t>(std::lround(t * o.fps))];
    cv::Mat d;
    cv::absdiff(synth_frame(o, s, bg), synth_frame(bare, s, bg), d);
    long in = 0, hidden = 0;
    const double R = s.radius_px - 1.0;  // away from the anti-aliased rim
    for (int y = 0; y < o.height; ++y)
      for (int x = 0; x < o.width; ++x) {
        if (std::hypot(x - s.x_px, y - s.z_px) > R) continue;
        ++in;
        const cv::Vec3b v = d.at<cv::Vec3b>(y, x);
        if (v[0] + v[1] + v[2] > 3) ++hidden;
      }
    const double rendered = 1.0 - static_cast<double>(hidden) / static_cast<double>(in);
    EXPECT_NEAR(s.visible_fraction, rendered, 0.04) << "t = " << t;
    if (s.visible_fraction < 0.95) ++checked;
  }
  EXPECT_GE(checked, 2);  // the hand does cover the buoy in some of them
}

TEST(SynthEffects, RefractionMagnificationAgreesWithSnellsLaw) {
  SynthOptions o = clean();
  o.refraction = true;
  // Ray trace: a point h off the axis in the buoy's plane (d behind the glass, in water) is
  // seen along the ray through the pinhole (D in front of the glass) that obeys
  // sin(a) = n sin(w): h = D tan(a) + d tan(w). An unrefracted pinhole would place it at
  // (D + d) tan(a): the magnification is their ratio, for a small h.
  const double D = o.camera_distance, d = o.wall_to_buoy, n = o.water_index, h = 1e-4;
  double lo = 0.0, hi = 0.5;
  for (int i = 0; i < 200; ++i) {
    const double a = 0.5 * (lo + hi), w = std::asin(std::sin(a) / n);
    (D * std::tan(a) + d * std::tan(w) < h ? lo : hi) = a;
  }
  const double M_ray = (D + d) * std::tan(0.5 * (lo + hi)) / h;
  // The rendering: the buoy's bottom edge in the centre column, under water, moves from
  // c + R to c + M R about the frame centre c (the buoy rests there).
  o.width = 480;
  o.height = 320;
  o.heave_amplitude = o.surge_amplitude = o.surge_drift = 0.0;
  SynthOptions flat = o;
  flat.refraction = false;
  const auto tr = synth_truth(o);
  const cv::Mat bg = synth_background(o);
  auto bottom_edge = [&](const SynthOptions& q) {
    cv::Mat g;
    cv::cvtColor(synth_frame(q, tr[0], bg), g, cv::COLOR_BGR2GRAY);
    const int x = static_cast<int>(tr[0].x_px);
    int best = 0;
    double step = 0.0;
    for (int y = static_cast<int>(tr[0].z_px) + 20; y + 1 < g.rows; ++y) {
      const double s = static_cast<double>(g.at<uchar>(y, x)) - g.at<uchar>(y + 1, x);
      if (s > step) {
        step = s;
        best = y;
      }
    }
    return best + 0.5;
  };
  const double cy = 0.5 * (o.height - 1);
  const double flat_edge = bottom_edge(flat), seen = bottom_edge(o);
  EXPECT_NEAR(seen - cy, M_ray * (flat_edge - cy), 1.0);
  EXPECT_GT(seen - flat_edge, 1.5);  // the effect is visible
}

TEST(SynthEffects, FlickerChangesTheExposureOnly) {
  SynthOptions o = clean(160, 120);
  o.scale = 1000.0;
  o.flicker = 0.1;
  SynthOptions steady = o;
  steady.flicker = 0.0;
  const auto tr = synth_truth(o), tr0 = synth_truth(steady);
  const cv::Mat bg = synth_background(o);
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    EXPECT_NEAR(tr[i].x_px, tr0[i].x_px, 1e-12);
    const double ratio =
        cv::mean(synth_frame(o, tr[i], bg))[1] / cv::mean(synth_frame(steady, tr[i], bg))[1];
    lo = std::min(lo, ratio);
    hi = std::max(hi, ratio);
  }
  EXPECT_GT(hi - lo, 0.05);  // the gain swings by about +-A
  EXPECT_LT(hi, 1.11);
  EXPECT_GT(lo, 0.89);
}

TEST(SynthEffects, BitRateSetsTheFileSize) {
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg command";
  SynthOptions o = clean(320, 240);
  o.duration = 2.0;
  o.noise = 3.0;  // something to spend the bits on
  for (double rate : {2e5, 1e6}) {
    o.bitrate = rate;
    const auto clip = testing::temp_dir() / ("bitrate_" + std::to_string(long(rate)) + ".mp4");
    write_synthetic_video(o, clip, truth_path_for(clip));
    const double bits = 8.0 * static_cast<double>(std::filesystem::file_size(clip));
    EXPECT_NEAR(bits / (rate * o.duration), 1.0, 0.5) << rate;
    // And it reads back with the right number of frames.
    VideoReader r(clip);
    cv::Mat f;
    double ms = 0;
    int n = 0;
    while (r.read(f, ms)) ++n;
    EXPECT_EQ(n, 60);
  }
}

TEST(SynthEffects, BadEffectValuesAreNamed) {
  SynthOptions o = clean();
  o.subframes = 0;
  EXPECT_THROW(synth_truth(o), std::invalid_argument);
  o = clean();
  o.background = "beach";
  try {
    synth_truth(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("background"), std::string::npos);
  }
}

}  // namespace
}  // namespace wavetank::tracking
