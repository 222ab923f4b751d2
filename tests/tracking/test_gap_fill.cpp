// Gap filling against exact expectations: a cubic Hermite whose end slopes come from the
// quadratic through three samples reproduces any quadratic exactly, and the linear fill's error
// on a quadratic is c (t - ta)(t - tb), the cubic-minus-linear difference that the filled
// frames' uncertainty reports.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "wavetank/tracking/gap_fill.hpp"
#include "wavetank/tracking/tracker.hpp"

namespace wavetank::tracking {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Samples of heave = z = a + b t + c t^2 at 30 fps, frames [g0, g1) lost.
std::vector<Sample> quadratic_track(double a, double b, double c, int g0, int g1) {
  std::vector<Sample> s(30);
  for (int i = 0; i < 30; ++i) {
    Sample& x = s[static_cast<std::size_t>(i)];
    x.frame = i;
    x.t = i / 30.0;
    const double v = a + b * x.t + c * x.t * x.t;
    x.x_px = x.z_px = x.x = x.surge = 0.0;
    x.z = x.heave = v;
    x.pitch = kNaN;  // no marker: stays NaN
    x.uncertainty = 0.0;
    x.status = "ok";
    x.method = "outline";
    if (i >= g0 && i < g1) {
      x.status = i == g0 ? "suspect" : "lost";
      x.z = x.heave = kNaN;
    }
  }
  return s;
}

TEST(GapFill, CubicReproducesAQuadraticAndLinearReportsItsOwnError) {
  const double a = 0.01, b = -0.03, c = 0.2;
  auto s = quadratic_track(a, b, c, 10, 16);
  EXPECT_EQ(fill_gaps(s, Fill::cubic, 0.3), 6);
  const double ta = s[9].t, tb = s[16].t;
  for (int i = 10; i < 16; ++i) {
    const Sample& x = s[static_cast<std::size_t>(i)];
    EXPECT_EQ(x.status, "filled");
    EXPECT_EQ(x.method, "fill-cubic");
    EXPECT_NEAR(x.heave, a + b * x.t + c * x.t * x.t, 1e-12);
    EXPECT_TRUE(std::isnan(x.pitch));
    EXPECT_TRUE(std::isnan(x.quality));
    // |cubic - linear| = |c (t - ta)(t - tb)|, one coordinate's share (z only moves here).
    EXPECT_NEAR(x.uncertainty, std::abs(c * (x.t - ta) * (x.t - tb)) / std::sqrt(2.0), 1e-12);
  }
  auto l = quadratic_track(a, b, c, 10, 16);
  EXPECT_EQ(fill_gaps(l, Fill::linear, 0.3), 6);
  for (int i = 10; i < 16; ++i) {
    const Sample& x = l[static_cast<std::size_t>(i)];
    // f - L = c (t - ta)(t - tb) for the chord L of a quadratic f.
    EXPECT_NEAR((a + b * x.t + c * x.t * x.t) - x.heave, c * (x.t - ta) * (x.t - tb), 1e-12);
  }
}

TEST(GapFill, LongGapsAndGapsAtTheEndsStayAsTheyAre) {
  auto s = quadratic_track(0.0, 0.1, 0.0, 10, 25);  // 0.53 s between trusted frames
  EXPECT_EQ(fill_gaps(s, Fill::linear, 0.3), 0);
  EXPECT_EQ(s[12].status, "lost");
  auto e = quadratic_track(0.0, 0.1, 0.0, 25, 30);  // no trusted frame after the gap
  EXPECT_EQ(fill_gaps(e, Fill::cubic, 1.0), 0);
  auto n = quadratic_track(0.0, 0.1, 0.0, 10, 12);
  EXPECT_EQ(fill_gaps(n, Fill::none, 1.0), 0);
  EXPECT_EQ(n[10].status, "suspect");
}

}  // namespace
}  // namespace wavetank::tracking
