// Helpers of the phone-clip tests: the ffmpeg command (scripts/install-deps.sh installs it) turns
// a synthetic clip into what a phone writes (a variable frame rate, a display rotation), and
// decodes a frame the way a player shows it, as the independent reference.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace wavetank::tracking::testing {

inline bool have_ffmpeg() {
  return std::system("ffmpeg -version > /dev/null 2>&1") == 0 &&
         std::system("ffprobe -version > /dev/null 2>&1") == 0;
}

/// Runs a shell command; true when it exits with 0.
inline bool sh(const std::string& cmd) { return std::system((cmd + " 2>&1").c_str()) == 0; }

/// The standard output of a command.
inline std::string capture(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  ::pclose(p);
  return out;
}

/// The display rotation ffprobe reads from the clip's display matrix [deg] (0 when none).
inline int ffprobe_rotation(const std::filesystem::path& clip) {
  const std::string out = capture(
      "ffprobe -v error -select_streams v:0 -show_entries stream_side_data=rotation -of "
      "default=nw=1:nk=1 '" +
      clip.string() + "'");
  return out.empty() ? 0 : std::atoi(out.c_str());
}

/// The first frame as the ffmpeg command shows it (its autorotation applied), in grey levels;
/// empty when ffmpeg fails.
inline cv::Mat ffmpeg_grey_frame(const std::filesystem::path& clip, int width, int height) {
  const auto raw = clip.parent_path() / (clip.stem().string() + ".frame0.gray");
  if (!sh("ffmpeg -y -loglevel error -i '" + clip.string() +
          "' -frames:v 1 -f rawvideo -pix_fmt gray '" + raw.string() + "'"))
    return {};
  cv::Mat g(height, width, CV_8UC1);
  FILE* f = std::fopen(raw.string().c_str(), "rb");
  if (!f) return {};
  const std::size_t n = std::fread(g.data, 1, g.total(), f);
  std::fclose(f);
  return n == g.total() ? g : cv::Mat();
}

}  // namespace wavetank::tracking::testing
