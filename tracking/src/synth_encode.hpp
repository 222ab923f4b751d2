// H.264 at a chosen bit rate (private to synth.cpp): OpenCV 4.6's VideoWriter cannot set the
// bit rate of its FFmpeg backend (it picks about 120 kbit/s for a 720p clip), so frames are
// piped as raw BGR to the ffmpeg command (Debian's ffmpeg, libx264; scripts/install-deps.sh)
// with a phone camera's settings: High profile, constant-ish bit rate (maxrate 1.5x, buffer
// 2x), a 1 s GOP, 2 B-frames, yuv420p; one encoder thread, because libx264's rate control
// with several threads does not give the same file twice (a clip must be reproducible).
#pragma once

#include <cstdio>
#include <filesystem>

#include <opencv2/core.hpp>

namespace wavetank::tracking::detail {

class FfmpegH264Writer {
 public:
  /// Starts `ffmpeg`; throws std::runtime_error naming the file when it cannot (no ffmpeg
  /// command, a path with a quote).
  FfmpegH264Writer(const std::filesystem::path& path, double fps, cv::Size size,
                   double bits_per_second);
  ~FfmpegH264Writer();
  FfmpegH264Writer(const FfmpegH264Writer&) = delete;
  FfmpegH264Writer& operator=(const FfmpegH264Writer&) = delete;
  void write(const cv::Mat& bgr);
  /// Waits for ffmpeg; throws std::runtime_error when it failed.
  void close();

 private:
  std::filesystem::path path_;
  cv::Size size_;
  std::FILE* pipe_ = nullptr;
};

}  // namespace wavetank::tracking::detail
