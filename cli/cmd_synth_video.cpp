// `wavetank synth-video`: a synthetic flume clip with a known buoy trajectory (tests, set-up
// checks). The truth CSV is written beside the clip.
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#ifdef WAVETANK_HAVE_TRACKING
#include "wavetank/tracking/synth.hpp"
#endif

namespace wavetank::cli {

namespace {
constexpr const char* kNoTracking =
    "this build has no tracking (OpenCV); rebuild with WAVETANK_WITH_TRACKING=ON";

#ifdef WAVETANK_HAVE_TRACKING
struct SynthCli {
  tracking::SynthOptions o;
  std::string out;
  std::string size = "1280x720";
  std::vector<std::string> occlude, hide, hands, splashes;
  std::string bitrate;             ///< e.g. "8M", "800k" or bits per second
  std::optional<double> diameter;  ///< [m]; absent: the library's (nanoCIEM buoy)
  std::optional<double> x0, z0;    ///< [px]; absent: the frame's middle
  bool json = false;
};

std::pair<double, double> interval(const std::string& text, const std::string& flag) {
  const auto v = parse_numbers(text, 2, flag);
  if (!(v[1] > v[0])) throw UsageError(flag + ": expected t0 < t1 [s], got '" + text + "'");
  return {v[0], v[1]};
}

/// "8M", "800k", "8000000" -> bits per second.
double parse_bitrate(const std::string& text) {
  std::string num = text;
  double mult = 1.0;
  if (!num.empty() && (num.back() == 'M' || num.back() == 'm')) {
    mult = 1e6;
    num.pop_back();
  } else if (!num.empty() && (num.back() == 'k' || num.back() == 'K')) {
    mult = 1e3;
    num.pop_back();
  }
  const auto v = parse_numbers(num, 1, "--bitrate");
  if (!(v[0] > 0.0))
    throw UsageError("--bitrate: expected a rate > 0 such as 8M or 800k, got '" + text + "'");
  return v[0] * mult;
}

void run(SynthCli& c) {
  const auto x = c.size.find('x');
  if (x == std::string::npos) throw UsageError("--size: expected WxH, e.g. 1280x720");
  const auto wh = parse_numbers(c.size.substr(0, x) + "," + c.size.substr(x + 1), 2, "--size");
  c.o.width = static_cast<int>(wh[0]);
  c.o.height = static_cast<int>(wh[1]);
  if (c.diameter) {
    if (!(*c.diameter > 0.0))
      throw UsageError(fmt::format("--diameter must be > 0 m, got {}", *c.diameter));
    c.o.radius = 0.5 * *c.diameter;
  }
  // The library reads 0 as "the middle"; a given centre must lie inside the frame.
  if (c.x0) {
    if (!(*c.x0 > 0.0 && *c.x0 < c.o.width))
      throw UsageError(
          fmt::format("--x0 must lie inside the frame, 0 < x0 < {} px, got {}", c.o.width, *c.x0));
    c.o.x0 = *c.x0;
  }
  if (c.z0) {
    if (!(*c.z0 > 0.0 && *c.z0 < c.o.height))
      throw UsageError(
          fmt::format("--z0 must lie inside the frame, 0 < z0 < {} px, got {}", c.o.height, *c.z0));
    c.o.z0 = *c.z0;
  }
  for (const auto& s : c.occlude) c.o.occlusions.push_back(interval(s, "--occlude"));
  for (const auto& s : c.hide) c.o.out_of_view.push_back(interval(s, "--hide"));
  for (const auto& s : c.hands) c.o.hands.push_back(interval(s, "--hand"));
  for (const auto& s : c.splashes) c.o.splashes.push_back(interval(s, "--splash"));
  if (!c.bitrate.empty()) c.o.bitrate = parse_bitrate(c.bitrate);
  const auto truth = tracking::truth_path_for(c.out);
  int total = 0;
  try {
    tracking::write_synthetic_video(c.o, c.out, truth, [&](int done, int n) {
      total = n;
      if (done % 30 == 0 || done == n) fmt::print(stderr, "\rsynth-video: frame {}/{}", done, n);
    });
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  fmt::print(stderr, "\n");
  if (c.json) {
    print_json(
        {{"video", c.out},
         {"truth", truth.string()},
         {"frames", total},
         {"width", c.o.width},
         {"height", c.o.height},
         {"fps", c.o.fps},
         {"scale_px_per_m", c.o.scale},
         {"radius_px", c.o.scale * c.o.radius},
         {"bitrate", c.o.bitrate > 0 ? nlohmann::json(c.o.bitrate) : nlohmann::json()},
         {"lens",
          {{"camera_matrix",
            {c.o.width, 0, 0.5 * (c.o.width - 1), 0, c.o.width, 0.5 * (c.o.height - 1), 0, 0, 1}},
           {"distortion", {c.o.lens_k1, c.o.lens_k2, 0, 0, 0}}}}},
        {{"frames", "1"},
         {"width", "px"},
         {"height", "px"},
         {"fps", "1/s"},
         {"scale_px_per_m", "px/m"},
         {"radius_px", "px"},
         {"bitrate", "bit/s"},
         {"camera_matrix", "px"},
         {"distortion", "1"}});
    return;
  }
  fmt::print("wrote {} ({} frames, {}x{} at {} fps, R = {:.2f} px) and {}\n", c.out, total,
             c.o.width, c.o.height, c.o.fps, c.o.scale * c.o.radius, truth.string());
}
#endif
}  // namespace

void add_synth_video(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "synth-video", "Write a synthetic buoy clip (H.264) and its true trajectory beside it");
  sub->footer(
      "Example:\n  wavetank synth-video -o clip_synthetic.mp4 --duration 4 --still 1 "
      "--blur 1.2 --noise 3\n  (writes clip_synthetic.truth.csv too)\n"
      "  wavetank synth-video -o hard.mp4 --duration 4 --still 1 --subframes 5 --noise 2 "
      "--shot-noise 0.3 --flicker 0.05 --hand 2,2.4 --lens-k1 -0.08 --bitrate 8M --background "
      "lab --meniscus-band 4 --refraction --caustics 25");
#ifdef WAVETANK_HAVE_TRACKING
  auto c = std::make_shared<SynthCli>();
  auto& o = c->o;
  sub->add_option("-o,--output", c->out, "Output clip (.mp4, H.264)")->required();
  sub->add_option("--size", c->size, "Frame size WxH [px]")->capture_default_str();
  sub->add_option("--fps", o.fps, "Frame rate [1/s]")->capture_default_str();
  sub->add_option("--duration", o.duration, "Clip length [s]")->capture_default_str();
  sub->add_option("--scale", o.scale, "Image scale in the buoy's plane [px/m]")
      ->capture_default_str();
  sub->add_option("--diameter", c->diameter, "Buoy diameter [m] (default 0.06159, nanoCIEM)");
  sub->add_option("--x0", c->x0, "Rest centre column [px] (default: middle)");
  sub->add_option("--z0", c->z0, "Rest centre row [px] (default: middle)");
  sub->add_option("--still", o.still, "Still water before the motion [s]")->capture_default_str();
  sub->add_option("--period", o.period, "Wave period T [s]")->capture_default_str();
  sub->add_option("--heave", o.heave_amplitude, "Heave amplitude [m]")->capture_default_str();
  sub->add_option("--surge", o.surge_amplitude, "Surge amplitude [m]")->capture_default_str();
  sub->add_option("--drift", o.surge_drift, "Surge drift velocity, away from the paddle [m/s]")
      ->capture_default_str();
  sub->add_option("--paddle", o.paddle,
                  "Side of the image the paddle is on: the wave travels away from it")
      ->check(CLI::IsMember({"left", "right"}))
      ->capture_default_str();
  sub->add_option("--pitch", o.pitch_amplitude, "Pitch amplitude [rad]")->capture_default_str();
  sub->add_option("--wavelength", o.wavelength, "Wavelength of the drawn water line [m]")
      ->capture_default_str();
  sub->add_option("--marker", o.marker, "Colour marker: none, centre or offset")
      ->check(CLI::IsMember({"none", "centre", "offset"}))
      ->capture_default_str();
  sub->add_option("--blur", o.blur, "Gaussian blur sigma [px]")->capture_default_str();
  sub->add_option("--noise", o.noise, "Noise sigma [grey levels]")->capture_default_str();
  sub->add_option("--occlude", c->occlude, "Hide the buoy behind a bar during t0,t1 [s]");
  sub->add_option("--hide", c->hide, "Buoy out of view during t0,t1 [s]");
  sub->add_option("--hand", c->hands,
                  "A hand sweeps across the buoy during t0,t1 [s] (repeatable)");
  sub->add_option("--splash", c->splashes,
                  "A splash of droplets in front of the buoy during t0,t1 [s] (repeatable)");
  sub->add_option("--occluder-blur", o.occluder_blur, "Defocus of the hand, sigma [px]")
      ->capture_default_str();
  sub->add_option("--subframes", o.subframes,
                  "Motion blur: renders averaged over the exposure per frame (1: none)")
      ->capture_default_str();
  sub->add_option("--shutter", o.shutter, "Exposure as a share of the frame interval (0..1]")
      ->capture_default_str();
  sub->add_option("--shot-noise", o.shot_noise,
                  "Photon noise: variance per grey level [grey levels] (variance noise^2 + k I)")
      ->capture_default_str();
  sub->add_option("--flicker", o.flicker, "Auto-exposure flicker: relative gain amplitude [-]")
      ->capture_default_str();
  sub->add_option("--lens-k1", o.lens_k1, "Radial lens distortion k1 (OpenCV's model, f = width)")
      ->capture_default_str();
  sub->add_option("--lens-k2", o.lens_k2, "Radial lens distortion k2")->capture_default_str();
  sub->add_option("--bitrate", c->bitrate,
                  "H.264 bit rate through ffmpeg (e.g. 8M: a phone at 720p30); default: OpenCV's");
  sub->add_option("--background", o.background,
                  "wall (textured back wall) or lab (out-of-focus lab, flume supports)")
      ->check(CLI::IsMember({"wall", "lab"}))
      ->capture_default_str();
  sub->add_option("--background-blur", o.background_blur, "Defocus of the lab, sigma [px]")
      ->capture_default_str();
  sub->add_option("--meniscus-band", o.meniscus_band,
                  "Height of a bright meniscus band at the glass [px] (0: none)")
      ->capture_default_str();
  sub->add_flag("--refraction", o.refraction,
                "Submerged part magnified through water and glass: (D + d) / (D + d / n)");
  sub->add_option("--camera-distance", o.camera_distance, "Camera to the glass D [m]")
      ->capture_default_str();
  sub->add_option("--wall-to-buoy", o.wall_to_buoy, "Glass to the buoy's plane d [m]")
      ->capture_default_str();
  sub->add_option("--water-index", o.water_index, "Refractive index of the water n")
      ->capture_default_str();
  sub->add_option("--caustics", o.caustics, "Moving caustics under the water, peak [grey levels]")
      ->capture_default_str();
  sub->add_option("--seed", o.seed, "Noise and texture seed")->capture_default_str();
  sub->add_flag("--json", c->json, "Print one JSON object");
  sub->callback([c] { run(*c); });
#else
  sub->allow_extras();
  sub->callback([] { throw std::runtime_error(kNoTracking); });
#endif
}

}  // namespace wavetank::cli
