// The synthetic clip generator's own truth, against linear wave kinematics (Dean & Dalrymple
// 1991 sec. 4.6) for a small body at the surface of a wave travelling away from the paddle:
// the surge velocity is in phase with the heave (the surface elevation), so the body moves
// away from the paddle under a crest; the surge oscillates about the drift with no offset;
// at rest both are zero at the rest position; the image moves the right way for either side.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "wavetank/tracking/synth.hpp"

namespace tk = wavetank::tracking;

namespace {

tk::SynthOptions clip(const std::string& paddle) {
  tk::SynthOptions o;
  o.fps = 200.0;
  o.duration = 1.0 + 10 * 0.9;
  o.still = 1.0;
  o.period = 0.9;
  o.heave_amplitude = 0.0133;
  o.surge_amplitude = 0.0186;
  o.surge_drift = 0.004;
  o.paddle = paddle;
  return o;
}

}  // namespace

TEST(SynthTruth, AtRestAtTheRestPosition) {
  const auto o = clip("left");
  const auto tr = tk::synth_truth(o);
  for (const auto& s : tr) {
    if (s.t > o.still) break;
    EXPECT_NEAR(s.surge, 0.0, 1e-15);
    EXPECT_NEAR(s.heave, 0.0, 1e-15);
    EXPECT_NEAR(s.x_px, 0.5 * o.width, 1e-9);
    EXPECT_NEAR(s.z_px, 0.5 * o.height, 1e-9);
  }
}

TEST(SynthTruth, SurgeVelocityInPhaseWithHeaveAndNoOffset) {
  for (const char* side : {"left", "right"}) {
    const auto o = clip(side);
    const auto tr = tk::synth_truth(o);
    // After the one-period ramp: correlation of d(surge)/dt with heave, by central differences.
    double suh = 0, su2 = 0, sh2 = 0;
    double mean_dev = 0;
    int n = 0;
    const double dt = 1.0 / o.fps;
    for (std::size_t i = 1; i + 1 < tr.size(); ++i) {
      if (tr[i].t < o.still + 2 * o.period) continue;
      const double u = (tr[i + 1].surge - tr[i - 1].surge) / (2 * dt) - o.surge_drift;
      suh += u * tr[i].heave;
      su2 += u * u;
      sh2 += tr[i].heave * tr[i].heave;
      mean_dev += tr[i].surge - o.surge_drift * (tr[i].t - o.still);
      ++n;
    }
    EXPECT_GT(suh / std::sqrt(su2 * sh2), 0.999) << side;
    // Eight whole periods from still + 2T: the oscillation averages out about the drift line.
    EXPECT_NEAR(mean_dev / n, 0.0, 2e-4) << side;
    // The image: surge positive away from the paddle moves the centre to the right for a paddle
    // on the left, to the left for one on the right.
    const auto& last = tr.back();
    const double dx = (last.x_px - 0.5 * o.width) / o.scale;
    EXPECT_NEAR(dx, std::string(side) == "left" ? last.surge : -last.surge, 1e-12) << side;
    // The heave is up: the centre's row goes up the image (row numbers down).
    EXPECT_NEAR((0.5 * o.height - last.z_px) / o.scale, last.heave, 1e-12) << side;
  }
}

TEST(SynthTruth, ABadPaddleSideIsAnError) {
  auto o = clip("left");
  o.paddle = "up";
  EXPECT_THROW(tk::synth_truth(o), std::invalid_argument);
}
