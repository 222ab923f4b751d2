// The camera and scene effects of a synthetic clip (private to synth.cpp), each switched by its
// own SynthOptions field: a laboratory background with flume supports, refraction of the
// submerged part, a meniscus band at the glass, moving caustics, lens distortion, exposure
// flicker, photon (shot) noise.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "wavetank/tracking/synth.hpp"

namespace wavetank::tracking::detail {

/// The out-of-focus laboratory behind the flume (shelves, posters, a door: random rectangles,
/// defocused by SynthOptions::background_blur) and the flume's steel supports in front of it
/// (dark uprights 40 mm wide, 0.22 m either side of the buoy's rest column, and a bottom rail).
cv::Mat lab_background(const SynthOptions& o);

/// The apparent magnification of what lies under the water, seen square through the glass
/// wall: M = (D + delta) / (D + delta / n) for a camera D from the glass and an object delta
/// behind it in water of index n (paraxial; a flat interface brings the object apparently to
/// delta / n). [-]
double refraction_magnification(const SynthOptions& o);

/// Replaces, below the waterline (`waterline[u]`, the row of column u [px]), the scene by its
/// image magnified by refraction_magnification about the principal point (the frame centre).
void refract_submerged(const SynthOptions& o, const std::vector<double>& waterline, cv::Mat3f& img);

/// A bright band SynthOptions::meniscus_band px high just above the waterline: the meniscus
/// climbing the glass reflects the ceiling lights (a Gaussian profile, +90 grey levels peak).
void add_meniscus_band(const SynthOptions& o, const std::vector<double>& waterline, cv::Mat3f& img);

/// Moving caustics under the water: a network of bright lines of SynthOptions::caustics grey
/// levels peak, travelling with the wave's phase speed L / T, at time t [s].
void add_caustics(const SynthOptions& o, const std::vector<double>& waterline, double t,
                  cv::Mat3f& img);

/// The principal point and focal length of the synthetic camera [px]: the frame centre and
/// f = the frame width (a 53 deg horizontal field, a phone's main camera).
cv::Matx33d camera_matrix(const SynthOptions& o);

/// Where the lens (Brown-Conrady radial k1, k2 about the principal point, OpenCV's model)
/// puts the ideal pinhole pixel p [px].
cv::Point2d lens_distort(const SynthOptions& o, cv::Point2d p);

/// The remap tables (for each recorded pixel, the ideal pixel it shows), CV_32FC1 each.
void lens_maps(const SynthOptions& o, cv::Mat& map_x, cv::Mat& map_y);

/// The exposure gain of frame `frame` under auto-exposure flicker: 1 + A (0.7 sin(2 pi 0.5 t
/// + 1) + 0.3 u) with A = SynthOptions::flicker and u uniform in [-1, 1] per frame. [-]
double exposure_gain(const SynthOptions& o, long frame);

/// Sensor noise: Gaussian of variance noise^2 + shot_noise * I (read noise plus photon noise,
/// I the grey level), seeded by the frame's time t [s].
void add_sensor_noise(const SynthOptions& o, double t, cv::Mat3f& img);

}  // namespace wavetank::tracking::detail
