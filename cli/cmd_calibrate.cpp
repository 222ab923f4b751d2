// `wavetank calibrate`: writes (or extends) a calibration TOML: scale from two points and a
// length, a 4-point homography, lens intrinsics from a chessboard clip, the wall-to-buoy
// parallax.
#include <filesystem>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#ifdef WAVETANK_HAVE_TRACKING
#include "wavetank/tracking/calibration.hpp"
#endif

namespace wavetank::cli {

namespace {
constexpr const char* kNoTracking =
    "this build has no tracking (OpenCV); rebuild with WAVETANK_WITH_TRACKING=ON";

#ifdef WAVETANK_HAVE_TRACKING
namespace tk = wavetank::tracking;

struct CalibrateCli {
  std::string out, update, chessboard, pattern = "9x6", two_points, homography_px, homography_m,
                                       parallax;
  double square = 0.0, length = 0.0;
  int step = 5, max_views = 30;
  bool json = false;
};

void run(const CalibrateCli& c) {
  tk::Calibration cal;
  if (!c.update.empty()) cal = tk::read_calibration(c.update);
  bool any = false;
  if (!c.two_points.empty()) {
    const auto v = parse_numbers(c.two_points, 4, "--two-points");
    if (!(c.length > 0.0)) throw UsageError("--two-points needs --length L [m] > 0");
    cal.two_points = tk::TwoPointScale{{v[0], v[1]}, {v[2], v[3]}, c.length};
    any = true;
  }
  if (!c.homography_px.empty() || !c.homography_m.empty()) {
    if (c.homography_px.empty() || c.homography_m.empty())
      throw UsageError("--homography-px and --homography-m go together (4 points each)");
    const auto p = parse_numbers(c.homography_px, 8, "--homography-px");
    const auto m = parse_numbers(c.homography_m, 8, "--homography-m");
    tk::Homography h;
    for (std::size_t i = 0; i < 4; ++i) {
      h.image[i] = {p[2 * i], p[2 * i + 1]};
      h.world[i] = {m[2 * i], m[2 * i + 1]};
    }
    cal.homography = h;
    any = true;
  }
  if (!c.parallax.empty()) {
    const auto v = parse_numbers(c.parallax, 2, "--parallax");
    cal.parallax = tk::Parallax{v[0], v[1]};
    any = true;
  }
  if (!c.chessboard.empty()) {
    const auto x = c.pattern.find('x');
    if (x == std::string::npos) throw UsageError("--pattern: expected COLSxROWS inner corners");
    const auto n =
        parse_numbers(c.pattern.substr(0, x) + "," + c.pattern.substr(x + 1), 2, "--pattern");
    if (!(c.square > 0.0)) throw UsageError("--chessboard needs --square S [m] > 0");
    try {
      cal.lens = tk::calibrate_lens_video(
          c.chessboard, cv::Size(static_cast<int>(n[0]), static_cast<int>(n[1])), c.square, c.step,
          c.max_views, [](int frames, int views) {
            if (frames % 25 == 0)
              fmt::print(stderr, "\rcalibrate: {} frames read, {} boards found", frames, views);
          });
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    fmt::print(stderr, "\n");
    any = true;
  }
  if (!any)
    throw UsageError("calibrate: give --two-points, --homography-*, --chessboard or --parallax");
  try {
    tk::write_calibration(c.out, cal);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  nlohmann::json d = {{"output", c.out}};
  if (cal.two_points) d["metres_per_px"] = cal.two_points->metres_per_px();
  if (cal.parallax) d["parallax_factor"] = cal.parallax->factor();
  if (cal.lens) {
    d["lens"] = {{"fx", cal.lens->K(0, 0)},
                 {"fy", cal.lens->K(1, 1)},
                 {"cx", cal.lens->K(0, 2)},
                 {"cy", cal.lens->K(1, 2)},
                 {"distortion", cal.lens->distortion},
                 {"rms_px", cal.lens->rms},
                 {"views", cal.lens->views}};
  }
  if (c.json) {
    print_json(d, {{"metres_per_px", "m/px"},
                   {"parallax_factor", "1"},
                   {"fx", "px"},
                   {"fy", "px"},
                   {"cx", "px"},
                   {"cy", "px"},
                   {"distortion", "1"},
                   {"rms_px", "px"},
                   {"views", "1"}});
    return;
  }
  fmt::print("wrote {}\n", c.out);
  if (cal.two_points) fmt::print("  scale {:.6f} mm/px\n", cal.two_points->metres_per_px() * 1e3);
  if (cal.parallax) fmt::print("  parallax factor {:.5f}\n", cal.parallax->factor());
  if (cal.lens)
    fmt::print("  lens fx {:.2f} px, fy {:.2f} px, rms {:.3f} px over {} views\n",
               cal.lens->K(0, 0), cal.lens->K(1, 1), cal.lens->rms, cal.lens->views);
}
#endif
}  // namespace

void add_calibrate(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "calibrate", "Write a calibration for `wavetank track`: scale, homography, lens, parallax");
  sub->footer(
      "Example:\n  wavetank calibrate --chessboard board.mp4 --pattern 9x6 --square 0.025 "
      "-o cal.toml\n  wavetank calibrate --update cal.toml --two-points 102,610,1180,612 "
      "--length 0.5 --parallax 0.80,0.11 -o cal.toml");
#ifdef WAVETANK_HAVE_TRACKING
  auto c = std::make_shared<CalibrateCli>();
  sub->add_option("-o,--output", c->out, "Calibration TOML to write")->required();
  sub->add_option("--update", c->update, "Start from this calibration file");
  sub->add_option("--two-points", c->two_points, "Two points u1,v1,u2,v2 [px] ...");
  sub->add_option("--length", c->length, "... a known length apart [m]");
  sub->add_option("--homography-px", c->homography_px, "Four image points u,v,... [px]");
  sub->add_option("--homography-m", c->homography_m, "Their world points x,z,... [m]");
  sub->add_option("--chessboard", c->chessboard, "Chessboard clip for the lens intrinsics");
  sub->add_option("--pattern", c->pattern, "Inner corners COLSxROWS")->capture_default_str();
  sub->add_option("--square", c->square, "Chessboard square size [m]");
  sub->add_option("--step", c->step, "Use every N-th frame of the clip")->capture_default_str();
  sub->add_option("--max-views", c->max_views, "At most this many board views")
      ->capture_default_str();
  sub->add_option("--parallax", c->parallax,
                  "Camera-to-reference-plane D and reference-to-buoy-plane delta, D,delta [m]");
  sub->add_flag("--json", c->json, "Print one JSON object");
  sub->callback([c] { run(*c); });
#else
  sub->allow_extras();
  sub->callback([] { throw std::runtime_error(kNoTracking); });
#endif
}

}  // namespace wavetank::cli
