#include "synth_encode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <sys/wait.h>

namespace wavetank::tracking::detail {

FfmpegH264Writer::FfmpegH264Writer(const std::filesystem::path& path, double fps, cv::Size size,
                                   double bits_per_second)
    : path_(path), size_(size) {
  const std::string p = path.string();
  if (p.find('\'') != std::string::npos)
    throw std::runtime_error("video '" + p +
                             "': a path with a single quote cannot be passed to ffmpeg");
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const long b = std::lround(bits_per_second);
  const std::string cmd =
      "ffmpeg -y -loglevel error -f rawvideo -pix_fmt bgr24 -s " + std::to_string(size.width) +
      "x" + std::to_string(size.height) + " -r " + std::to_string(fps) +
      " -i - -c:v libx264 -profile:v high -preset veryfast -b:v " + std::to_string(b) +
      " -maxrate " + std::to_string(b * 3 / 2) + " -bufsize " + std::to_string(2 * b) + " -g " +
      std::to_string(std::max(1L, std::lround(fps))) + " -bf 2 -threads 1 -pix_fmt yuv420p '" + p +
      "'";
  pipe_ = ::popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error("video '" + p + "': cannot start the ffmpeg command");
}

FfmpegH264Writer::~FfmpegH264Writer() {
  if (pipe_) ::pclose(pipe_);
}

void FfmpegH264Writer::write(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3 && bgr.size() == size_);
  const cv::Mat c = bgr.isContinuous() ? bgr : bgr.clone();
  const std::size_t n = c.total() * c.elemSize();
  if (std::fwrite(c.data, 1, n, pipe_) != n)
    throw std::runtime_error("video '" + path_.string() + "': ffmpeg stopped reading frames");
}

void FfmpegH264Writer::close() {
  if (!pipe_) return;
  const int st = ::pclose(pipe_);
  pipe_ = nullptr;
  if (st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) != 0)
    throw std::runtime_error("video '" + path_.string() +
                             "': the ffmpeg command failed (exit status " +
                             std::to_string(WIFEXITED(st) ? WEXITSTATUS(st) : -1) +
                             "; is ffmpeg installed with libx264?)");
}

}  // namespace wavetank::tracking::detail
