// The occluders of a synthetic clip (private to synth.cpp): a hand reaching in front of the
// buoy and a splash of droplets, as unions of capsules (segments with a radius) in pixels, so
// that both the renderer (anti-aliased by the signed distance) and the truth (the buoy's
// visible share) read one geometry.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "wavetank/tracking/synth.hpp"

namespace wavetank::tracking::detail {

struct Capsule {
  cv::Point2d a, b;  ///< segment ends [px]
  double r = 0.0;    ///< radius [px]
};

/// Signed distance [px] from p to the union of capsules (negative inside); +inf when empty.
double signed_distance(const std::vector<Capsule>& shape, cv::Point2d p);

/// The hand (arm from the top of the frame, palm, four fingers, thumb) at time t [s]: empty
/// outside every SynthOptions::hands interval; during one it sweeps across the buoy's rest
/// position from 3 R left of it to 3 R right of it at constant speed.
std::vector<Capsule> hand_shape(const SynthOptions& o, double t);

/// The splash droplets at time t [s]: empty outside every SynthOptions::splashes interval;
/// during one, droplets (seeded by o.seed) leave the waterline within +-1.2 R of the rest
/// column and fly ballistically (g = 9.81 m/s^2 at the image scale).
std::vector<Capsule> splash_shape(const SynthOptions& o, double t);

/// The share of the buoy's disc not behind an occluder (bar, hand, splash) [-], by sampling the
/// disc on a 0.5 px grid.
double visible_fraction(const SynthOptions& o, const SynthTruth& s);

/// Draws the hand and the splash over `img` (32-bit float BGR): the hand skin-coloured and
/// out of focus (its coverage blurred by SynthOptions::occluder_blur), the droplets bright.
void draw_occluders(const SynthOptions& o, double t, cv::Mat3f& img);

}  // namespace wavetank::tracking::detail
