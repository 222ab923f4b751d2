// `wavetank track`: the buoy's trajectory from a video (or a TOML list of videos), as CSV with
// units, an optional overlay video and a trajectory figure.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#ifdef WAVETANK_HAVE_TRACKING
#include <toml++/toml.h>

#include "wavetank/tracking/tracker.hpp"
#endif

namespace wavetank::cli {

namespace {
constexpr const char* kNoTracking =
    "this build has no tracking (OpenCV); rebuild with WAVETANK_WITH_TRACKING=ON";

#ifdef WAVETANK_HAVE_TRACKING
namespace tk = wavetank::tracking;

/// The options of one tracking job, as text (flags or one [[video]] entry of a batch file).
struct Job {
  std::string video, output, overlay, figure, calibration;
  std::string method = "auto";
  std::string paddle = "left";
  std::string fill = "none";
  double fill_max_gap = 0.3;
  std::optional<double> diameter, capture_fps;
  std::string roi, colour, colour_from, rest, rest_xz;
  bool pitch = false, scale_per_frame = false;
  long max_frames = 0;
};

/// TrackOptions's fields as this command's flags (a batch file's keys are the flags' names
/// with '_'): the library's messages and warnings name the fields.
constexpr FieldFlag kTrackFlags[] = {
    {"TrackOptions::method", "--method"},
    {"TrackOptions::diameter", "--diameter"},
    {"TrackOptions::scale_per_frame", "--scale-per-frame"},
    {"TrackOptions::roi", "--roi"},
    {"TrackOptions::colour_region", "--colour-from"},
    {"TrackOptions::colour", "--colour"},
    {"TrackOptions::pitch", "--pitch"},
    {"TrackOptions::calibration", "--calibration"},
    {"TrackOptions::rest_window", "--rest"},
    {"TrackOptions::rest_position", "--rest-xz"},
    {"TrackOptions::capture_fps", "--capture-fps"},
    {"TrackOptions::paddle", "--paddle"},
    {"TrackOptions::max_frames", "--max-frames"},
    {"TrackOptions::overlay", "--overlay"},
    {"TrackOptions::fill_max_gap", "--fill-max-gap"},
    {"TrackOptions::fill", "--fill"},
};

cv::Rect parse_rect(const std::string& text, const std::string& flag) {
  const auto v = parse_numbers(text, 4, flag);
  if (!(v[2] > 0 && v[3] > 0)) throw UsageError(flag + ": width and height must be > 0");
  return cv::Rect(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]),
                  static_cast<int>(v[3]));
}

tk::TrackOptions to_options(const Job& j) {
  tk::TrackOptions o;
  try {
    o.method = tk::parse_method(j.method);
    if (!j.colour.empty()) o.colour = tk::parse_colour(j.colour);
    o.fill = tk::parse_fill(j.fill);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  o.diameter = j.diameter;
  o.capture_fps = j.capture_fps;
  o.paddle = j.paddle;
  o.pitch = j.pitch;
  o.scale_per_frame = j.scale_per_frame;
  o.max_frames = j.max_frames;
  o.fill_max_gap = j.fill_max_gap;
  if (!j.roi.empty()) o.roi = parse_rect(j.roi, "--roi");
  if (!j.colour_from.empty()) o.colour_region = parse_rect(j.colour_from, "--colour-from");
  if (!j.rest.empty()) {
    const auto v = parse_numbers(j.rest, 2, "--rest");
    o.rest_window = std::make_pair(v[0], v[1]);
  }
  if (!j.rest_xz.empty()) {
    const auto v = parse_numbers(j.rest_xz, 2, "--rest-xz");
    o.rest_position = cv::Point2d(v[0], v[1]);
  }
  if (o.rest_window && o.rest_position) throw UsageError("give --rest or --rest-xz, not both");
  if (!j.calibration.empty()) o.calibration = tk::read_calibration(j.calibration);
  o.overlay = j.overlay;
  return o;
}

// The unit of every number of a track summary (docs/json.md).
const nlohmann::json& track_units() {
  static const nlohmann::json u = {{"frames", "1"},
                                   {"tracked", "1"},
                                   {"lost", "1"},
                                   {"ok", "1"},
                                   {"suspect", "1"},
                                   {"filled", "1"},
                                   {"fill_max_gap", "s"},
                                   {"sigma_outline_px", "px"},
                                   {"sigma_template_px", "px"},
                                   {"sigma_model_px", "px"},
                                   {"reacquisitions", "1"},
                                   {"width", "px"},
                                   {"rotation", "deg"},
                                   {"height", "px"},
                                   {"nominal_fps", "1/s"},
                                   {"fps", "1/s"},
                                   {"median_dt", "s"},
                                   {"repaired_timestamps", "1"},
                                   {"metres_per_px", "m/px"},
                                   {"rest_x", "m"},
                                   {"rest_z", "m"},
                                   {"seconds", "s"},
                                   {"processing_fps", "1/s"},
                                   {"clip_fps", "1/s"},
                                   {"diameter_scale", "m/px"},
                                   {"diameter_scale_spread", "1"},
                                   {"surge_range", "m"},
                                   {"heave_range", "m"}};
  return u;
}

nlohmann::json summary(const Job& j, const tk::TrackResult& r) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json d = {
      {"video", j.video},
      {"output", j.output},
      {"frames", r.frames},
      {"tracked", r.tracked},
      {"lost", r.lost},
      {"ok", r.tracked - r.suspect},
      {"suspect", r.suspect},
      {"filled", r.filled},
      {"fill", j.fill},
      {"fill_max_gap", j.fill_max_gap},
      {"sigma_outline_px", num(r.sigma_outline_px)},
      {"sigma_template_px", num(r.sigma_template_px)},
      {"sigma_model_px", num(r.sigma_model_px)},
      {"reacquisitions", r.reacquisitions},
      {"width", r.video.width},
      {"height", r.video.height},
      {"rotation", r.video.rotation},
      {"nominal_fps", r.video.fps},
      {"median_dt", r.time.median_dt},
      {"variable_frame_rate", r.time.variable_rate},
      {"repaired_timestamps", r.time.repaired},
      {"scale_source", r.scale_source},
      {"metres_per_px", num(r.metres_per_px)},
      {"paddle", j.paddle},
      {"clip_fps", r.time.median_dt > 0 ? num(1.0 / r.time.median_dt) : nlohmann::json()},
      {"rest_x", num(r.rest.x)},
      {"rest_z", num(r.rest.y)},
      {"seconds", r.seconds},
      {"processing_fps", static_cast<double>(r.frames) / r.seconds},
      {"warnings", r.warnings}};
  if (r.diameter_scale) {
    d["diameter_scale"] = *r.diameter_scale;
    d["diameter_scale_spread"] = r.diameter_scale_spread;
  }
  double smin = 1e300, smax = -1e300, hmin = 1e300, hmax = -1e300;
  for (const auto& s : r.samples)
    if (std::isfinite(s.surge)) {
      smin = std::min(smin, s.surge);
      smax = std::max(smax, s.surge);
      hmin = std::min(hmin, s.heave);
      hmax = std::max(hmax, s.heave);
    }
  if (smax >= smin) {
    d["surge_range"] = {smin, smax};
    d["heave_range"] = {hmin, hmax};
  }
  return d;
}

nlohmann::json run_job(const Job& j, bool quiet) {
  const tk::TrackOptions o = to_options(j);
  tk::TrackResult r;
  try {
    r = tk::track_video(j.video, o, [&](long done, long total) {
      if (!quiet && done % 30 == 0)
        fmt::print(stderr, "\rtrack {}: frame {}/{}", j.video, done, total);
    });
  } catch (const std::invalid_argument& e) {
    throw UsageError(with_flags(e.what(), kTrackFlags));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(with_flags(e.what(), kTrackFlags));
  }
  if (!quiet) fmt::print(stderr, "\n");
  for (auto& w : r.warnings) {
    w = with_flags(w, kTrackFlags);
    warn(j.video + ": " + w);
  }
  if (!j.output.empty()) tk::write_trajectory_csv(j.output, r);
  if (!j.figure.empty())
    tk::write_trajectory_png(j.figure, r, std::filesystem::path(j.video).filename().string());
  return summary(j, r);
}

void print_summary(const nlohmann::json& d) {
  // The clip's own rate (from its timestamps) and the scale in mm/px; the processing rate
  // apart, so that neither is taken for the other.
  const std::string scale =
      d["metres_per_px"].is_number()
          ? fmt::format("{:.4f} mm/px ({})", 1e3 * d["metres_per_px"].get<double>(),
                        d["scale_source"].get<std::string>())
          : std::string("none");
  const std::string rate =
      d["clip_fps"].is_number()
          ? fmt::format("{:.3f} fps{}", d["clip_fps"].get<double>(),
                        d["variable_frame_rate"].get<bool>() ? " (variable)" : "")
          : std::string("n/a");
  const int rotation = d["rotation"].get<int>();
  const std::string turned =
      rotation != 0 ? fmt::format(" (shown turned {} deg, as its display matrix says)", rotation)
                    : std::string();
  fmt::print(
      "{}: {} frames{} at {}, {} ok, {} suspect, {} lost, {} re-acquired, {} filled; scale {}; "
      "surge positive away from the paddle ({}); processed at {:.1f} frames/s\n",
      d["video"].get<std::string>(), d["frames"].get<long>(), turned, rate, d["ok"].get<long>(),
      d["suspect"].get<long>(), d["lost"].get<long>(), d["reacquisitions"].get<long>(),
      d["filled"].get<long>(), scale, d["paddle"].get<std::string>(),
      d["processing_fps"].get<double>());
  if (d.contains("surge_range")) {
    fmt::print("  surge {:.4f} .. {:.4f} m, heave {:.4f} .. {:.4f} m\n",
               d["surge_range"][0].get<double>(), d["surge_range"][1].get<double>(),
               d["heave_range"][0].get<double>(), d["heave_range"][1].get<double>());
  }
  if (!d["output"].get<std::string>().empty())
    fmt::print("  wrote {}\n", d["output"].get<std::string>());
}

/// One [[video]] entry (or the file's top level): keys as the flags' long names with '_'.
void apply_toml(const toml::table& t, Job& j, const std::filesystem::path& base,
                const std::string& file) {
  auto where = [&](const toml::node& n) {
    return file + ":" + std::to_string(n.source().begin.line) + ":" +
           std::to_string(n.source().begin.column);
  };
  auto path = [&](const std::string& p) {
    const std::filesystem::path q(p);
    return (q.is_absolute() ? q : base / q).string();
  };
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    auto str = [&]() {
      if (auto s = v.value<std::string>()) return *s;
      throw UsageError(where(v) + ": " + key + ": expected a string");
    };
    auto num = [&]() {
      if (auto d = v.value<double>()) return *d;
      throw UsageError(where(v) + ": " + key + ": expected a number");
    };
    auto flag = [&]() {
      if (auto b = v.value<bool>()) return *b;
      throw UsageError(where(v) + ": " + key + ": expected true or false");
    };
    auto list = [&]() {
      const toml::array* a = v.as_array();
      if (!a) throw UsageError(where(v) + ": " + key + ": expected an array of numbers");
      std::string s;
      for (const auto& e : *a) {
        auto d = e.value<double>();
        if (!d) throw UsageError(where(e) + ": " + key + ": expected numbers");
        s += (s.empty() ? "" : ",") + fmt::format("{}", *d);
      }
      return s;
    };
    if (key == "video") continue;  // the [[video]] array itself
    if (key == "file")
      j.video = path(str());
    else if (key == "output")
      j.output = path(str());
    else if (key == "overlay")
      j.overlay = path(str());
    else if (key == "figure")
      j.figure = path(str());
    else if (key == "calibration")
      j.calibration = path(str());
    else if (key == "method")
      j.method = str();
    else if (key == "diameter")
      j.diameter = num();
    else if (key == "capture_fps")
      j.capture_fps = num();
    else if (key == "paddle")
      j.paddle = str();
    else if (key == "roi")
      j.roi = list();
    else if (key == "colour" || key == "color")
      j.colour = str();
    else if (key == "colour_from")
      j.colour_from = list();
    else if (key == "rest")
      j.rest = list();
    else if (key == "rest_xz")
      j.rest_xz = list();
    else if (key == "pitch")
      j.pitch = flag();
    else if (key == "scale_per_frame")
      j.scale_per_frame = flag();
    else if (key == "fill")
      j.fill = str();
    else if (key == "fill_max_gap")
      j.fill_max_gap = num();
    else
      throw UsageError(where(v) + ": unknown key '" + key +
                       "' (expected file, output, overlay, figure, calibration, method, diameter, "
                       "capture_fps, paddle, roi, colour, colour_from, rest, rest_xz, pitch, "
                       "scale_per_frame, fill, fill_max_gap)");
  }
}

void run_batch(const std::string& file, const Job& defaults, bool json, bool quiet) {
  toml::table root;
  try {
    root = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw UsageError(fmt::format("{}:{}:{}: {}", file, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  Job shared = defaults;
  apply_toml(root, shared, base, file);
  const toml::array* videos = root["video"].as_array();
  if (!videos || videos->empty())
    throw UsageError(file + ": expected a [[video]] table with file = \"...\" for each video");
  nlohmann::json all = nlohmann::json::array();
  int i = 0;
  for (const auto& v : *videos) {
    ++i;
    const toml::table* t = v.as_table();
    if (!t) throw UsageError(file + ": [[video]] entry " + std::to_string(i) + " is not a table");
    Job j = shared;
    apply_toml(*t, j, base, file);
    if (j.video.empty())
      throw UsageError(file + ": [[video]] entry " + std::to_string(i) + " has no file = \"...\"");
    if (!quiet) fmt::print(stderr, "track: video {}/{}: {}\n", i, videos->size(), j.video);
    const auto d = run_job(j, quiet);
    if (!json) print_summary(d);
    all.push_back(d);
  }
  if (json) print_json({{"videos", all}}, track_units());
}
#endif
}  // namespace

void add_track(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("track", "Track the buoy in a video: surge, heave (pitch)");
  sub->footer(
      "Example:\n  wavetank track data/tracking/nanociem_waveC_synthetic.mp4 --method outline "
      "--diameter 0.06159 --rest 0,0.9 -o traj.csv --figure traj.png\n"
      "  wavetank track clip.mp4 --diameter 0.06159 --rest 0,0.9 --fill cubic --fill-max-gap 0.2 "
      "-o traj.csv   (interpolate short gaps, marked 'filled')\n"
      "  wavetank track --batch videos.toml --json   (one [[video]] table per clip, same keys)");
#ifdef WAVETANK_HAVE_TRACKING
  auto j = std::make_shared<Job>();
  auto batch = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto bench = std::make_shared<bool>(false);
  auto* video = sub->add_option("video", j->video, "Video file (.mp4, .mov, ...)");
  auto* b = sub->add_option("--batch", *batch, "TOML list of videos ([[video]] file = ...)");
  video->excludes(b);
  sub->add_option("--method", j->method, "Detector: outline, colour, template or auto")
      ->check(CLI::IsMember({"outline", "colour", "color", "template", "auto"}))
      ->capture_default_str();
  sub->add_option("--diameter", j->diameter, "Buoy diameter [m] (scale from the outline)");
  sub->add_flag("--scale-per-frame", j->scale_per_frame,
                "Diameter scale of each frame instead of the median");
  sub->add_option("--roi", j->roi, "Search box in the first frame x,y,w,h [px] (template key)");
  sub->add_option("--colour,--color", j->colour, "Marker colour: a name or h,s,v (H 0..180)");
  sub->add_option("--colour-from", j->colour_from, "Pick the marker colour from box x,y,w,h");
  sub->add_flag("--pitch", j->pitch, "Pitch from the off-centre colour marker (with outline)");
  sub->add_option("--calibration", j->calibration, "Calibration TOML (wavetank calibrate)");
  sub->add_option("--rest", j->rest, "Still-water segment t0,t1 [s] for the rest position");
  sub->add_option("--rest-xz", j->rest_xz, "Rest position x,z [m] (instead of --rest)");
  sub->add_option("--capture-fps", j->capture_fps, "Real capture rate of a slow-motion file [1/s]");
  sub->add_option("--paddle", j->paddle,
                  "Side of the image the paddle is on: surge is positive away from it")
      ->check(CLI::IsMember({"left", "right"}))
      ->capture_default_str();
  sub->add_option("--fill", j->fill,
                  "Interpolate lost and suspect frames (status 'filled'): none, linear, cubic")
      ->check(CLI::IsMember({"none", "linear", "cubic"}))
      ->capture_default_str();
  sub->add_option("--fill-max-gap", j->fill_max_gap,
                  "Longest gap --fill interpolates, between trusted frames [s]")
      ->capture_default_str();
  sub->add_option("-o,--output", j->output, "Trajectory CSV");
  sub->add_option("--overlay", j->overlay, "Overlay video (.mp4): outline, centre, trail");
  sub->add_option("--figure", j->figure, "Trajectory figure (.png)");
  sub->add_option("--max-frames", j->max_frames, "Stop after N frames (0: all)");
  sub->add_flag("--bench", *bench, "Report the processing rate only (frames per second)");
  sub->add_flag("--json", *json, "Print a JSON summary");
  sub->callback([j, batch, json, bench] {
    if (!batch->empty()) {
      run_batch(*batch, *j, *json, *json);
      return;
    }
    if (j->video.empty()) throw UsageError("track: give a VIDEO or --batch FILE");
    const auto d = run_job(*j, *json || *bench);
    if (*bench) {
      if (*json)
        print_json({{"video", j->video},
                    {"frames", d["frames"]},
                    {"width", d["width"]},
                    {"height", d["height"]},
                    {"seconds", d["seconds"]},
                    {"fps", d["processing_fps"]}},
                   track_units());
      else
        fmt::print("{}: {}x{}, {} frames in {:.3f} s: {:.1f} fps\n", j->video,
                   d["width"].get<int>(), d["height"].get<int>(), d["frames"].get<long>(),
                   d["seconds"].get<double>(), d["processing_fps"].get<double>());
      return;
    }
    if (*json)
      print_json(d, track_units());
    else
      print_summary(d);
  });
#else
  sub->allow_extras();
  sub->callback([] { throw std::runtime_error(kNoTracking); });
#endif
}

}  // namespace wavetank::cli
