#include "wavetank/tracking/video.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace wavetank::tracking {

VideoReader::VideoReader(const std::filesystem::path& path) : path_(path) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error("video '" + path.string() + "': no such file");
  }
  if (!cap_.open(path.string(), cv::CAP_FFMPEG)) {
    throw std::runtime_error("video '" + path.string() +
                             "': the FFmpeg backend of OpenCV cannot open it");
  }
  // The display rotation is applied here, not by OpenCV: OpenCV 4.6 (Debian 12) turns 90 and
  // 270 degree clips the wrong way (av_display_rotation_get is counter-clockwise, OpenCV
  // rotates clockwise by it), 180 degrees from what ffmpeg and every player show.
  const bool manual = cap_.set(cv::CAP_PROP_ORIENTATION_AUTO, 0.0);
  const double meta = cap_.get(cv::CAP_PROP_ORIENTATION_META);
  const int angle = std::isfinite(meta) ? static_cast<int>(std::lround(meta)) % 360 : 0;
  info_.rotation = angle < 0 ? angle + 360 : angle;
  if (info_.rotation % 90 != 0) {
    throw std::runtime_error("video '" + path.string() + "': display rotation of " +
                             std::to_string(info_.rotation) +
                             " degrees in the container; only multiples of 90 are supported");
  }
  if (info_.rotation != 0 && !manual) {
    throw std::runtime_error("video '" + path.string() +
                             "': the container asks for a rotation of " +
                             std::to_string(info_.rotation) +
                             " degrees and this OpenCV cannot turn its own rotation off");
  }
  info_.width = static_cast<int>(cap_.get(cv::CAP_PROP_FRAME_WIDTH));
  info_.height = static_cast<int>(cap_.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (info_.rotation == 90 || info_.rotation == 270) std::swap(info_.width, info_.height);
  info_.fps = cap_.get(cv::CAP_PROP_FPS);
  info_.frame_count = static_cast<long>(cap_.get(cv::CAP_PROP_FRAME_COUNT));
  const auto fourcc = static_cast<unsigned>(cap_.get(cv::CAP_PROP_FOURCC));
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((fourcc >> (8 * i)) & 0xFFu);
    if (c >= 32 && c < 127) info_.codec.push_back(c);
  }
  if (info_.width <= 0 || info_.height <= 0) {
    throw std::runtime_error("video '" + path.string() + "': no video stream");
  }
}

bool VideoReader::read(cv::Mat& bgr, double& stamp_ms) {
  if (info_.rotation == 0) {
    if (!cap_.read(bgr) || bgr.empty()) return false;
  } else {
    if (!cap_.read(coded_) || coded_.empty()) return false;
    // Counter-clockwise by the display matrix's angle, as the player shows the clip.
    cv::rotate(coded_, bgr,
               info_.rotation == 90    ? cv::ROTATE_90_COUNTERCLOCKWISE
               : info_.rotation == 180 ? cv::ROTATE_180
                                       : cv::ROTATE_90_CLOCKWISE);
  }
  stamp_ms = cap_.get(cv::CAP_PROP_POS_MSEC);
  return true;
}

cv::VideoWriter open_h264_writer(const std::filesystem::path& path, double fps, cv::Size size) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  cv::VideoWriter w(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps,
                    size, true);
  if (!w.isOpened()) {
    throw std::runtime_error("video '" + path.string() +
                             "': OpenCV's FFmpeg backend cannot write H.264 ('avc1') here "
                             "(is libavcodec built with libx264?)");
  }
  return w;
}

}  // namespace wavetank::tracking
