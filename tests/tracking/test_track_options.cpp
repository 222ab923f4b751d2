// track_video's option checks: a library caller gets the option field and its value in the
// message (TrackOptions::colour), never a command-line flag; `wavetank track` maps the fields
// to its flags (cli/cmd_track.cpp). The checks run before the video is opened, so no clip is
// needed.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "wavetank/tracking/tracker.hpp"

namespace wavetank::tracking {
namespace {

/// The message of the std::invalid_argument that track_video throws for `o`.
std::string rejection(const TrackOptions& o) {
  try {
    (void)track_video("no_such_clip.mp4", o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("another exception: ") + e.what();
  }
  return "no exception";
}

void expect_field_not_flag(const std::string& msg, const std::string& field,
                           const std::string& value) {
  EXPECT_NE(msg.find("TrackOptions::" + field), std::string::npos) << msg;
  EXPECT_NE(msg.find(value), std::string::npos) << msg;
  EXPECT_EQ(msg.find("--"), std::string::npos) << msg;  // no command-line flag
}

TEST(TrackOptions, MessagesNameTheFieldAndItsValue) {
  TrackOptions o;
  o.diameter = -0.06;
  expect_field_not_flag(rejection(o), "diameter", "-0.06");

  o = TrackOptions{};
  o.method = Method::colour;
  std::string msg = rejection(o);
  expect_field_not_flag(msg, "method", "colour");
  EXPECT_NE(msg.find("TrackOptions::colour_region"), std::string::npos) << msg;

  o = TrackOptions{};
  o.pitch = true;
  expect_field_not_flag(rejection(o), "pitch", "TrackOptions::colour");

  o = TrackOptions{};
  o.rest_window = std::make_pair(1.0, 0.5);
  expect_field_not_flag(rejection(o), "rest_window", "1,0.5");

  o = TrackOptions{};
  o.method = Method::template_match;
  msg = rejection(o);
  expect_field_not_flag(msg, "method", "template");
  EXPECT_NE(msg.find("TrackOptions::roi"), std::string::npos) << msg;

  o = TrackOptions{};
  o.fill = Fill::cubic;
  o.fill_max_gap = -0.2;
  expect_field_not_flag(rejection(o), "fill_max_gap", "-0.2");

  o = TrackOptions{};
  o.consistency.k = 0.0;
  expect_field_not_flag(rejection(o), "consistency.k", "0");

  o = TrackOptions{};
  o.consistency.model_frames = 3;
  expect_field_not_flag(rejection(o), "consistency.model_frames", "3");
}

TEST(TrackOptions, FillNamesParse) {
  EXPECT_EQ(parse_fill("none"), Fill::none);
  EXPECT_EQ(parse_fill("linear"), Fill::linear);
  EXPECT_EQ(parse_fill("cubic"), Fill::cubic);
  EXPECT_EQ(fill_name(Fill::cubic), "cubic");
  EXPECT_THROW(parse_fill("spline"), std::invalid_argument);
}

}  // namespace
}  // namespace wavetank::tracking
