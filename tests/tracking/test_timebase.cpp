// The time base: zero tail timestamps, variable frame rate, slow-motion rescaling.
#include <gtest/gtest.h>

#include <stdexcept>

#include "wavetank/tracking/timebase.hpp"

namespace wavetank::tracking {
namespace {

TEST(TimeBase, ZeroTailOfBFrameFilesIsExtrapolated) {
  std::vector<double> ms;
  for (int i = 0; i < 27; ++i) ms.push_back(i * 1000.0 / 30.0);
  ms.insert(ms.end(), {0.0, 0.0, 0.0});  // what CAP_PROP_POS_MSEC gives for the last frames
  const TimeBase tb = make_time_base(ms, 30.0);
  ASSERT_EQ(tb.t.size(), 30u);
  EXPECT_EQ(tb.repaired, 3u);
  for (std::size_t i = 0; i < 30; ++i)
    EXPECT_NEAR(tb.t[i], static_cast<double>(i) / 30.0, 1e-9) << i;
  EXPECT_FALSE(tb.variable_rate);
  EXPECT_FALSE(tb.warnings.empty());
}

TEST(TimeBase, TimesStartAtZeroAndFollowTheContainer) {
  // A stream starting at 500 ms with a true rate of 29.97 fps (nominal 30).
  std::vector<double> ms;
  for (int i = 0; i < 60; ++i) ms.push_back(500.0 + i * 1000.0 / 29.97);
  const TimeBase tb = make_time_base(ms, 30.0);
  EXPECT_NEAR(tb.t.front(), 0.0, 1e-12);
  EXPECT_NEAR(tb.t.back(), 59.0 / 29.97, 1e-9);
  EXPECT_NEAR(tb.median_dt, 1.0 / 29.97, 1e-9);
}

TEST(TimeBase, VariableFrameRateIsDetected) {
  std::vector<double> ms;
  double t = 0.0;
  for (int i = 0; i < 40; ++i) {
    ms.push_back(t);
    t += (i % 3 == 0) ? 40.0 : 30.0;  // phone clip: 25 to 33 fps
  }
  const TimeBase tb = make_time_base(ms, 30.0);
  EXPECT_TRUE(tb.variable_rate);
  EXPECT_NEAR(tb.dt_min, 0.030, 1e-12);
  EXPECT_NEAR(tb.dt_max, 0.040, 1e-12);
  EXPECT_NEAR(tb.t[4], 0.040 + 0.030 + 0.030 + 0.040, 1e-12);
}

TEST(TimeBase, ZeroTailOfAVariableRateClipFollowsItsLastRate) {
  // 60 fps for a second, then 30 fps; the last two stamps are the backend's zeros.
  std::vector<double> ms, want;
  for (int i = 0; i < 60; ++i) want.push_back(i / 60.0);
  for (int i = 0; i < 12; ++i) want.push_back(1.0 + i / 30.0);
  for (std::size_t i = 0; i + 2 < want.size(); ++i) ms.push_back(want[i] * 1e3);
  ms.insert(ms.end(), {0.0, 0.0});
  const TimeBase tb = make_time_base(ms, 46.0);
  ASSERT_EQ(tb.t.size(), want.size());
  EXPECT_EQ(tb.repaired, 2u);
  EXPECT_TRUE(tb.variable_rate);
  // The clip's median interval is 1/60 s; the tail runs at 1/30 s.
  EXPECT_NEAR(tb.median_dt, 1.0 / 60.0, 1e-9);
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(tb.t[i], want[i], 1e-9) << i;
}

TEST(FrameClock, CountsNominalIntervalsFromTheStamps) {
  FrameClock c(30.0);
  EXPECT_NEAR(c.next(0.0), 0.0, 1e-12);
  EXPECT_NEAR(c.next(1000.0 / 30.0), 1.0, 1e-12);
  EXPECT_NEAR(c.next(3000.0 / 30.0), 3.0, 1e-12);  // one frame dropped: two intervals
  EXPECT_NEAR(c.next(3500.0 / 30.0), 3.5, 1e-12);  // a faster stretch
  EXPECT_NEAR(c.next(0.0), 4.0, 1e-12);            // a B-frame tail zero: the last step again
  EXPECT_NEAR(c.next(0.0), 4.5, 1e-12);
}

TEST(TimeBase, CaptureFpsRescales) {
  std::vector<double> ms;
  for (int i = 0; i < 10; ++i) ms.push_back(i * 1000.0 / 30.0);
  const TimeBase tb = make_time_base(ms, 30.0, 240.0);
  EXPECT_NEAR(tb.t[9], 9.0 / 240.0, 1e-12);
  EXPECT_NEAR(tb.median_dt, 1.0 / 240.0, 1e-12);
  EXPECT_THROW(make_time_base(ms, 30.0, 0.0), std::invalid_argument);
  EXPECT_THROW(make_time_base(ms, 0.0, 240.0), std::invalid_argument);
}

}  // namespace
}  // namespace wavetank::tracking
