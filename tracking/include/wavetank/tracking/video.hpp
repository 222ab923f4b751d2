// Video input through OpenCV's FFmpeg backend: frames in decoding order with the container's
// timestamp of each, and the clip's nominal properties.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace wavetank::tracking {

/// What the container says about a clip.
struct VideoInfo {
  int width = 0;         ///< [px]
  int height = 0;        ///< [px]
  double fps = 0.0;      ///< nominal frame rate [1/s] (0 when unknown)
  long frame_count = 0;  ///< frames the container announces (may be approximate)
  std::string codec;     ///< FourCC as text
  /// Display rotation from the container's display matrix (a phone held upright writes 90 or
  /// 270), counter-clockwise [deg]: 0, 90, 180 or 270. The frames are delivered turned by it,
  /// as a player shows them; width and height are those of the turned frame.
  int rotation = 0;
};

/// Sequential reader of one video file (FFmpeg backend).
class VideoReader {
 public:
  /// Opens `path`; throws std::runtime_error naming the file when it is missing or undecodable.
  explicit VideoReader(const std::filesystem::path& path);

  const VideoInfo& info() const { return info_; }

  /// Decodes the next frame into `bgr` (8-bit, 3 channels, turned by info().rotation) and its
  /// container timestamp into `stamp_ms` [ms] (CAP_PROP_POS_MSEC: the frame's presentation
  /// time, so a variable frame rate comes through; may be 0 for the last frames of B-frame
  /// files, see make_time_base). Returns false at the end of the clip.
  bool read(cv::Mat& bgr, double& stamp_ms);

 private:
  cv::VideoCapture cap_;
  cv::Mat coded_;  ///< the frame as decoded, before the display rotation
  VideoInfo info_;
  std::filesystem::path path_;
};

/// Opens an H.264 (.mp4, FourCC 'avc1') writer through the FFmpeg backend; throws
/// std::runtime_error naming the file when the backend cannot encode H.264.
cv::VideoWriter open_h264_writer(const std::filesystem::path& path, double fps, cv::Size size);

}  // namespace wavetank::tracking
