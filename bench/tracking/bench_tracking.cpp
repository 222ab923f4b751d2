// bench_tracking: throughput of `wavetank track` (decode + detect) on synthetic H.264 clips at
// 720p, 1080p and 4K, encoded as a phone does (libx264 through the ffmpeg command, 2 B-frames,
// 8, 17 and 45 Mbit/s). Prints one line a case: frames, seconds, frames per second (best of N
// runs).
//
//   bench_tracking [--seconds 4] [--repeat 3] [--method outline|colour|template|auto]
//                  [--sizes 720p,1080p,4k] [--fps 30]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "wavetank/tracking/synth.hpp"
#include "wavetank/tracking/tracker.hpp"

namespace tk = wavetank::tracking;

int main(int argc, char** argv) {
  double seconds = 4.0;
  int repeat = 3;
  std::string method = "outline";
  std::string sizes = "720p,1080p,4k";
  double fps = 30.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seconds")
      seconds = std::atof(argv[i + 1]);
    else if (a == "--repeat")
      repeat = std::atoi(argv[i + 1]);
    else if (a == "--method")
      method = argv[i + 1];
    else if (a == "--sizes")
      sizes = argv[i + 1];
    else if (a == "--fps")
      fps = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "bench_tracking: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  const auto dir = std::filesystem::temp_directory_path() / "wavetank_bench_tracking";
  std::filesystem::create_directories(dir);
  std::printf("bench_tracking: method %s, OpenCV %s, %d threads\n", method.c_str(), CV_VERSION,
              cv::getNumThreads());
  struct Case {
    const char* name;
    int w, h;
    double scale;
    double bitrate;  ///< [bit/s] at 30 fps
  };
  for (const Case c :
       {Case{"720p", 1280, 720, 2500.0, 8e6}, Case{"1080p", 1920, 1080, 3750.0, 17e6},
        Case{"4k", 3840, 2160, 7500.0, 45e6}}) {
    if (("," + sizes + ",").find("," + std::string(c.name) + ",") == std::string::npos) continue;
    tk::SynthOptions o;
    o.fps = fps;
    o.bitrate = c.bitrate * fps / 30.0;
    o.width = c.w;
    o.height = c.h;
    o.scale = c.scale;  // the buoy spans the same share of the frame
    o.duration = seconds;
    o.marker = "offset";
    o.blur = 1.0;
    o.noise = 3.0;
    const auto clip = dir / (std::string("bench_") + c.name + "_" +
                             std::to_string(static_cast<int>(fps)) + ".mp4");
    tk::write_synthetic_video(o, clip, tk::truth_path_for(clip));
    tk::TrackOptions t;
    t.method = tk::parse_method(method);
    t.diameter = 2.0 * o.radius;
    if (t.method == tk::Method::colour) t.colour = tk::parse_colour("red");
    if (t.method == tk::Method::template_match) {
      const int r = static_cast<int>(o.scale * o.radius);
      t.roi = cv::Rect(c.w / 2 - r, c.h / 2 - r, 2 * r, r);
    }
    double best = 1e300;
    long frames = 0;
    for (int k = 0; k < repeat; ++k) {
      const auto r = tk::track_video(clip, t);
      frames = r.frames;
      best = std::min(best, r.seconds);
    }
    std::printf("%-6s %dx%d  %ld frames  %.3f s  %.1f fps\n", c.name, c.w, c.h, frames, best,
                static_cast<double>(frames) / best);
  }
  return 0;
}
