// Synthetic flume clips with a known buoy trajectory: a shaded sphere (optional colour marker,
// on or off the centre), a water line with a travelling wave, a textured background, Gaussian
// blur, sensor noise and H.264 compression. The true trajectory is written beside the clip.
// The buoy moves as a small body at the surface of a progressive wave travelling away from the
// paddle (linear theory, Dean & Dalrymple 1991 sec. 4.6): its heave is the surface elevation
// eta = a sin(phi), its surge the horizontal particle excursion -A cos(phi), whose velocity is in
// phase with eta (forward under a crest), plus the drift; both start from rest.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace wavetank::tracking {

/// Every parameter of a synthetic clip, with its unit and default (a 720p, 30 fps view of the
/// nanoCIEM buoy under a wave like the study's wave C).
struct SynthOptions {
  int width = 1280;                ///< [px]
  int height = 720;                ///< [px]
  double fps = 30.0;               ///< frame rate [1/s]
  double duration = 2.0;           ///< clip length [s]
  double scale = 2500.0;           ///< image scale in the buoy's plane [px/m]
  double radius = 0.030795;        ///< buoy radius R [m] (nanoCIEM: 0.030795)
  double x0 = 0.0;                 ///< rest centre column [px]; 0: width / 2
  double z0 = 0.0;                 ///< rest centre row [px]; 0: height / 2
  double still = 0.0;              ///< still water before the motion starts [s]
  double period = 0.9;             ///< wave period T [s]
  double heave_amplitude = 0.013;  ///< [m]
  double surge_amplitude = 0.010;  ///< [m]
  double surge_drift = 0.004;      ///< mean surge velocity (drift) [m/s], away from the paddle
  /// Where the paddle is in the image: "left" (the wave travels to the right) or "right".
  std::string paddle = "left";
  double pitch_amplitude = 0.0;  ///< [rad]
  double wavelength = 0.9065;    ///< of the drawn water line [m]
  double submergence = 0.5;      ///< rest waterline below the top of the sphere, in D [-]
  std::string marker = "none";   ///< "none", "centre" or "offset" (a disc 0.55 R off centre)
  double marker_radius = 0.2;    ///< marker disc radius, in R [-]
  cv::Scalar sphere_bgr{200, 215, 235};                ///< albedo of the sphere (BGR, 0..255)
  cv::Scalar marker_bgr{30, 30, 210};                  ///< marker colour (BGR), red by default
  double blur = 1.0;                                   ///< Gaussian blur sigma [px] (0: none)
  double noise = 3.0;                                  ///< sensor noise sigma [grey levels]
  std::vector<std::pair<double, double>> occlusions;   ///< [t0, t1] [s]: a bar hides the buoy
  std::vector<std::pair<double, double>> out_of_view;  ///< [t0, t1] [s]: buoy not in the frame
  /// [t0, t1] [s]: a hand (arm from the top, palm, fingers) sweeps across the buoy, from 3 R
  /// left of its rest position to 3 R right of it, in front of the glass (out of focus).
  std::vector<std::pair<double, double>> hands;
  /// [t0, t1] [s]: a splash: 40 droplets thrown from the waterline within +-1.2 R of the rest
  /// column, 0.6..1.6 R high, ballistic.
  std::vector<std::pair<double, double>> splashes;
  double occluder_blur = 2.0;  ///< defocus of the hand, Gaussian sigma [px]
  // The harder clip: each effect off by default, each on its own field (and flag).
  /// Motion blur: each frame the mean of this many renders spread over the exposure, centred on
  /// the frame's time (1: none) [-]. The truth stays the state at the frame's time (the mean
  /// over an exposure e differs from it by a e^2 / 24, 0.02 px for this wave at e = 1/60 s).
  int subframes = 1;
  double shutter = 0.5;     ///< exposure as a share of the frame interval [-] (with subframes)
  double shot_noise = 0.0;  ///< photon noise: variance per grey level [grey levels]; the
                            ///< noise variance is noise^2 + shot_noise * I
  double flicker = 0.0;     ///< auto-exposure flicker: relative gain amplitude [-]
  /// Radial lens distortion (OpenCV's k1, k2) about the frame centre, focal length = the frame
  /// width [px]; the truth's x_px_lens, z_px_lens are where it puts the centre [-].
  double lens_k1 = 0.0, lens_k2 = 0.0;
  /// H.264 bit rate [bit/s] through the ffmpeg command (libx264, High profile, 1 s GOP, 2
  /// B-frames: a phone's settings; 8e6 for 720p30, 17e6 for 1080p30); 0: OpenCV's own writer.
  double bitrate = 0.0;
  /// "wall" (a plain textured back wall) or "lab": an out-of-focus laboratory behind the flume
  /// and its steel supports in front (in focus).
  std::string background = "wall";
  double background_blur = 6.0;  ///< defocus of the lab background, Gaussian sigma [px]
  double meniscus_band = 0.0;    ///< height of the bright meniscus band at the glass [px]; 0: none
  /// Refraction: the submerged part seen through water and glass, magnified about the frame
  /// centre by (D + delta) / (D + delta / n) (camera_distance D, wall_to_buoy delta).
  bool refraction = false;
  double camera_distance = 0.8;  ///< camera to the glass [m]
  double wall_to_buoy = 0.11;    ///< glass to the buoy's plane [m]
  double water_index = 1.333;    ///< refractive index of the water [-]
  double caustics = 0.0;         ///< moving caustics under the water: peak [grey levels]
  std::uint64_t seed = 1;        ///< noise and background texture seed
};

/// The true state of the buoy in one frame.
struct SynthTruth {
  double t = 0.0;                 ///< [s]
  double x_px = 0.0;              ///< centre column [px]
  double z_px = 0.0;              ///< centre row [px] (downwards)
  double radius_px = 0.0;         ///< [px]
  double surge = 0.0;             ///< from rest, positive away from the paddle [m]
  double heave = 0.0;             ///< from rest, positive up [m]
  double pitch = 0.0;             ///< counter-clockwise in the image [rad]
  double marker_x_px = 0.0;       ///< marker centre column [px]
  double marker_z_px = 0.0;       ///< marker centre row [px]
  bool visible = true;            ///< false while fully hidden (bar) or out of view
  double visible_fraction = 1.0;  ///< share of the disc not behind an occluder [-]
  double x_px_lens = 0.0;         ///< where the lens puts the centre: column [px]
  double z_px_lens = 0.0;         ///< row [px] (= x_px, z_px without lens distortion)
};

/// The true trajectory of the clip described by `o` (no rendering).
std::vector<SynthTruth> synth_truth(const SynthOptions& o);

/// Renders the frame of `truth` (8-bit BGR, before compression). With lens distortion the remap
/// tables are computed at each call; write_synthetic_video computes them once.
cv::Mat synth_frame(const SynthOptions& o, const SynthTruth& truth, const cv::Mat& background);

/// The static background of a clip (textured back wall, or the lab), deterministic in o.seed.
cv::Mat synth_background(const SynthOptions& o);

/// Writes the clip as H.264 .mp4 to `video` and its truth CSV to `truth_csv`; `progress`
/// (optional) receives (frames done, frames total). Throws std::invalid_argument for a
/// parameter out of range (named), std::runtime_error when the file cannot be written.
void write_synthetic_video(const SynthOptions& o, const std::filesystem::path& video,
                           const std::filesystem::path& truth_csv,
                           const std::function<void(int, int)>& progress = {});

/// The truth CSV path beside a clip: clip.mp4 -> clip.truth.csv.
std::filesystem::path truth_path_for(const std::filesystem::path& video);

}  // namespace wavetank::tracking
