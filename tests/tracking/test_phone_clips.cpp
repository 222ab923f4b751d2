// Phone videos as they come (issue 25): a variable frame rate (frames dropped and a change of
// rate, made with ffmpeg from a synthetic clip), a display rotation (a clip held upright), and
// 60 and 120 fps clips. The times must be the container's (checked against the frame times the
// generator rendered), the centres those of the displayed frame (checked against the generator's
// truth, and the displayed frame against what the ffmpeg command shows).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "clip_util.hpp"
#include "ffmpeg_util.hpp"
#include "wavetank/tracking/video.hpp"

namespace wavetank::tracking {
namespace {

using testing::have_ffmpeg;
using testing::sh;

SynthOptions small_clip(double fps, double duration) {
  SynthOptions o;
  o.width = 640;
  o.height = 360;
  o.fps = fps;
  o.duration = duration;
  o.still = 0.4;
  o.blur = 1.0;
  o.noise = 1.0;
  o.bitrate = 12e6;  // the first generation: a little better than a phone, re-encoded below
  o.seed = 5;
  return o;
}

TrackOptions outline_options(const SynthOptions& o) {
  TrackOptions t;
  t.method = Method::outline;
  t.diameter = 2.0 * o.radius;
  t.rest_window = {0.0, o.still - 0.05};
  return t;
}

struct Score {
  double rms = 0.0;      ///< surge and heave against the truth, per coordinate [m]
  double trusted = 0.0;  ///< share of ok / reacquired frames [-]
  double worst = 0.0;    ///< largest centre error of a trusted frame [px]
};

/// Scores samples[i] against truth[index[i]].
Score score(const TrackResult& r, const std::vector<SynthTruth>& truth,
            const std::vector<int>& index, const std::string& name) {
  Score s;
  double se = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < r.samples.size() && i < index.size(); ++i) {
    const Sample& x = r.samples[i];
    if (x.status != "ok" && x.status != "reacquired") continue;
    const SynthTruth& tr = truth[static_cast<std::size_t>(index[i])];
    se += std::pow(x.surge - tr.surge, 2) + std::pow(x.heave - tr.heave, 2);
    s.worst = std::max(s.worst, std::hypot(x.x_px - tr.x_px, x.z_px - tr.z_px));
    ++n;
  }
  s.rms = n > 0 ? std::sqrt(se / (2.0 * n)) : 1.0;
  s.trusted = static_cast<double>(n) / static_cast<double>(index.size());
  std::cout << name << ": surge+heave " << s.rms * 1e3 << " mm RMS over " << n << " of "
            << index.size() << " trusted frames, worst trusted " << s.worst << " px\n";
  return s;
}

/// Mean absolute difference of two grey images [grey levels].
double mean_abs_diff(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L1) / static_cast<double>(a.total());
}

/// The `t [s]` column of a trajectory CSV.
std::vector<double> time_column(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::vector<double> t;
  std::getline(in, line);  // header
  EXPECT_EQ(line.rfind("t [s],", 0), 0u) << line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    t.push_back(std::stod(line.substr(0, line.find(','))));
  }
  return t;
}

// A phone's variable frame rate: 60 fps, two single frames dropped, then 0.6 s at 30 fps
// (every other frame dropped), then 60 fps again. ffmpeg keeps the presentation time of each
// kept frame; the tracker must report those times, not index / nominal rate, and its motion
// model must extrapolate over them (a frame after a gap is no `suspect` for it).
TEST(PhoneClips, VariableFrameRateUsesTheContainerTimes) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  const SynthOptions o = small_clip(60.0, 1.8);
  const auto src = testing::make_clip(o, "vfr_source");
  const auto vfr = testing::temp_dir() / "vfr.mp4";
  // Kept: frames 0..47 but 20 and 41; 48..83 the even ones; 84..107 all.
  auto kept = [](int n) {
    if (n < 48) return n != 20 && n != 41;
    if (n < 84) return n % 2 == 0;
    return true;
  };
  const std::string select =
      "select='if(lt(n\\,48)\\,not(eq(n\\,20)+eq(n\\,41))\\,if(lt(n\\,84)\\,not(mod(n\\,2))\\,1))'";
  const std::string enc =
      " -c:v libx264 -preset veryfast -b:v 4M -bf 2 -g 30 -threads 1 "
      "-pix_fmt yuv420p '" +
      vfr.string() + "'";
  const std::string in =
      "ffmpeg -y -loglevel error -i '" + src.string() + "' -vf \"" + select + "\" ";
  ASSERT_TRUE(sh(in + "-fps_mode vfr" + enc) || sh(in + "-vsync vfr" + enc))
      << "ffmpeg could not write the variable-rate clip";

  const auto truth = synth_truth(o);
  std::vector<int> index;
  for (int n = 0; n < static_cast<int>(truth.size()); ++n)
    if (kept(n)) index.push_back(n);

  TrackOptions t = outline_options(o);
  const TrackResult r = track_video(vfr, t);
  ASSERT_EQ(r.samples.size(), index.size());
  EXPECT_TRUE(r.time.variable_rate);
  // The nominal rate the container announces is the average one: index / nominal would be
  // off by tens of milliseconds here.
  EXPECT_GT(std::abs(r.video.fps - 60.0), 3.0) << r.video.fps;
  const auto csv = testing::temp_dir() / "vfr.csv";
  write_trajectory_csv(csv, r);
  const auto col = time_column(csv);
  ASSERT_EQ(col.size(), index.size());
  double worst_dt = 0.0;
  for (std::size_t i = 0; i < index.size(); ++i) {
    const double truth_t = truth[static_cast<std::size_t>(index[i])].t;
    worst_dt = std::max(worst_dt, std::abs(r.samples[i].t - truth_t));
    EXPECT_NEAR(col[i], truth_t, 1e-3) << "frame " << i << " (source frame " << index[i] << ")";
  }
  std::cout << "vfr: worst time error " << worst_dt * 1e3 << " ms over " << index.size()
            << " frames (" << r.time.repaired << " repaired), nominal " << r.video.fps << " fps\n";
  const Score s = score(r, truth, index, "vfr");
  EXPECT_LE(s.rms, 0.05e-3);
  EXPECT_GE(s.trusted, 0.9);
  EXPECT_LE(s.worst, 1.0);
}

// A clip held upright: the sensor's frames are stored turned and the container's display matrix
// says how to turn them back. The clip below stores the 360x640 scene turned 90 degrees
// clockwise with a display rotation of 90 (counter-clockwise, ffprobe's convention): the player
// shows the scene upright, and so must the tracker.
TEST(PhoneClips, DisplayRotationIsHonoured) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  SynthOptions o = small_clip(30.0, 1.5);
  o.width = 360;
  o.height = 640;
  const auto src = testing::make_clip(o, "upright_source");
  const auto turned = testing::temp_dir() / "upright_coded.mp4";
  const auto tagged = testing::temp_dir() / "upright.mp4";
  ASSERT_TRUE(sh("ffmpeg -y -loglevel error -i '" + src.string() +
                 "' -vf transpose=clock -c:v libx264 -preset veryfast -b:v 4M -bf 2 -g 30 "
                 "-threads 1 -pix_fmt yuv420p '" +
                 turned.string() + "'"));
  // ffmpeg 5 sets the display matrix from the `rotate` tag; ffmpeg 6 and later from
  // -display_rotation (an input option, counter-clockwise).
  if (!sh("ffmpeg -y -loglevel error -i '" + turned.string() +
          "' -c copy -metadata:s:v:0 rotate=90 '" + tagged.string() + "'") ||
      testing::ffprobe_rotation(tagged) == 0) {
    ASSERT_TRUE(sh("ffmpeg -y -loglevel error -display_rotation:v:0 90 -i '" + turned.string() +
                   "' -c copy '" + tagged.string() + "'"));
  }
  const int rot = testing::ffprobe_rotation(tagged);
  ASSERT_TRUE(rot == 90 || rot == -270) << "ffprobe rotation " << rot;

  // The reference: the ffmpeg command shows the scene upright (the clip's first frame as
  // rendered, before any compression of ours, within the two encodings' error).
  VideoReader reader(tagged);
  EXPECT_EQ(reader.info().rotation, 90);
  ASSERT_EQ(reader.info().width, 360);
  ASSERT_EQ(reader.info().height, 640);
  cv::Mat bgr, grey;
  double ms = 0.0;
  ASSERT_TRUE(reader.read(bgr, ms));
  ASSERT_EQ(bgr.cols, 360);
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  const cv::Mat shown = testing::ffmpeg_grey_frame(tagged, 360, 640);
  ASSERT_FALSE(shown.empty());
  cv::Mat rendered;
  cv::cvtColor(synth_frame(o, synth_truth(o).front(), synth_background(o)), rendered,
               cv::COLOR_BGR2GRAY);
  EXPECT_LT(mean_abs_diff(shown, rendered), 4.0)
      << "the ffmpeg command does not show the scene upright: the tag is not what this test "
         "assumes";
  EXPECT_LT(mean_abs_diff(grey, shown), 4.0);

  const TrackResult r = track_video(tagged, outline_options(o));
  const auto truth = synth_truth(o);
  std::vector<int> index(truth.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = static_cast<int>(i);
  ASSERT_EQ(r.samples.size(), truth.size());
  const Score s = score(r, truth, index, "upright");
  EXPECT_LE(s.rms, 0.05e-3);
  EXPECT_GE(s.trusted, 0.9);
  EXPECT_LE(s.worst, 1.0);
}

// The other angles against the player: 180 and 270 degrees (and 90 again, tagged on the
// un-turned clip), one frame each.
TEST(PhoneClips, EveryQuarterTurnMatchesThePlayer) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  SynthOptions o = small_clip(30.0, 0.2);
  const auto src = testing::make_clip(o, "quarter_source");
  for (int angle : {90, 180, 270}) {
    const auto tagged = testing::temp_dir() / ("quarter_" + std::to_string(angle) + ".mp4");
    if (!sh("ffmpeg -y -loglevel error -i '" + src.string() + "' -c copy -metadata:s:v:0 rotate=" +
            std::to_string(angle) + " '" + tagged.string() + "'") ||
        testing::ffprobe_rotation(tagged) == 0) {
      ASSERT_TRUE(sh("ffmpeg -y -loglevel error -display_rotation:v:0 " + std::to_string(angle) +
                     " -i '" + src.string() + "' -c copy '" + tagged.string() + "'"));
    }
    VideoReader reader(tagged);
    const bool quarter = angle != 180;
    const int w = quarter ? o.height : o.width, h = quarter ? o.width : o.height;
    EXPECT_EQ(reader.info().width, w) << angle;
    EXPECT_EQ(reader.info().height, h) << angle;
    cv::Mat bgr, grey;
    double ms = 0.0;
    ASSERT_TRUE(reader.read(bgr, ms));
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    const cv::Mat shown = testing::ffmpeg_grey_frame(tagged, w, h);
    ASSERT_FALSE(shown.empty()) << angle;
    ASSERT_EQ(grey.size(), shown.size()) << angle;
    // The same decoded pictures: only the two grey conversions differ.
    EXPECT_LT(mean_abs_diff(grey, shown), 2.0) << angle;
  }
}

// 60 and 120 fps: the times are i / fps from the container and the accuracy is that of a
// 30 fps clip (the motion model's history spans fewer milliseconds, not fewer frames).
void high_rate(double fps) {
  SynthOptions o = small_clip(fps, fps > 100.0 ? 1.0 : 1.3);
  o.bitrate = 8e6;
  const auto clip = testing::make_clip(o, "rate_" + std::to_string(static_cast<int>(fps)));
  const TrackResult r = track_video(clip, outline_options(o));
  const auto truth = synth_truth(o);
  ASSERT_EQ(r.samples.size(), truth.size());
  EXPECT_NEAR(r.time.median_dt, 1.0 / fps, 1e-4);
  for (std::size_t i = 0; i < truth.size(); ++i)
    EXPECT_NEAR(r.samples[i].t, static_cast<double>(i) / fps, 1e-3) << i;
  std::vector<int> index(truth.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = static_cast<int>(i);
  const Score s = score(r, truth, index, "fps " + std::to_string(fps));
  EXPECT_LE(s.rms, 0.05e-3);
  EXPECT_GE(s.trusted, 0.9);
  EXPECT_LE(s.worst, 1.0);
}

TEST(PhoneClips, SixtyFps) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  high_rate(60.0);
}

TEST(PhoneClips, HundredTwentyFps) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg command";
  high_rate(120.0);
}

}  // namespace
}  // namespace wavetank::tracking
