// Command-line mistakes caught by CLI11 itself (unknown flag, missing or malformed value) and
// "not given" values: the same one-line `wavetank: error:` message and exit code 2 as every
// other usage error, naming the flag and, for a typo, the closest valid one.
#include <gtest/gtest.h>

#include <string>

#include "run_cli.hpp"

using wavetank::test::run_cli;

namespace {
const std::string kFlume =
    std::string(WAVETANK_SOURCE_DIR) + "/data/flume2d/flume2d_waveC_dp0.01.xml";

void expect_usage_error(const std::string& args, const std::string& expect) {
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << args << " -> " << r.err;
  EXPECT_EQ(r.err.rfind("wavetank: error: ", 0), 0u) << args << " -> " << r.err;
  EXPECT_NE(r.err.find(expect), std::string::npos) << args << " -> " << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << ": one line -> " << r.err;
  EXPECT_TRUE(r.out.empty()) << args;
}
}  // namespace

TEST(CliErrors, MistypedFlagIsNamedWithTheClosestValidOne) {
  // The typo, not the "--depth is required" it causes, is what the user must fix.
  expect_usage_error("wave --depht 0.13 --period 0.9 --stroke 0.03",
                     "unknown option '--depht' (did you mean '--depth'?)");
  expect_usage_error("run " + kFlume + " -o x --tmaxx 3", "did you mean '--tmax'?");
  expect_usage_error("wave --depth 0.13 --period 0.9 --stroke 0.03 --zzzzzzzz", "'--zzzzzzzz'");
  const auto far = run_cli("wave --depth 0.13 --period 0.9 --stroke 0.03 --zzzzzzzz");
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
  expect_usage_error("wav --depth 0.13", "unknown subcommand 'wav' (did you mean 'wave'?)");
  expect_usage_error("--verison", "did you mean '--version'?");
}

TEST(CliErrors, MissingAndMalformedValues) {
  expect_usage_error("wave --period 0.9 --stroke 0.03", "wave: --depth is required");
  expect_usage_error("wave --depth abc --period 0.9 --stroke 0.03",
                     "--depth: 'abc' is not a valid");
  expect_usage_error("run --device gpu " + kFlume, "--device");
  expect_usage_error("wave --depth 0.13 --period 0.9 --stroke 0.03 surplus",
                     "unexpected argument 'surplus'");
  expect_usage_error("", "a subcommand is required");
}

// A value the user gives is taken as written: no value is the internal "not given".
TEST(CliErrors, NoSentinelValues) {
  expect_usage_error("run " + kFlume + " -o x --tmax -1", "--tmax must be a time > 0 s, got -1");
  expect_usage_error("run " + kFlume + " -o x --tmax 0", "--tmax");
  const std::string g =
      std::string(WAVETANK_SOURCE_DIR) + "/data/flume2d/recorded/waveC_dp0.005/gauges.csv";
  expect_usage_error("spectrum " + g + " --column 1 --segment 0", "--segment must be >= 8");
#ifdef WAVETANK_HAVE_TRACKING
  expect_usage_error("synth-video -o x.mp4 --x0 0", "--x0 must lie inside the frame");
  expect_usage_error("synth-video -o x.mp4 --diameter 0", "--diameter must be > 0 m");
#endif
}

TEST(CliErrors, HelpAndVersionStillExitZero) {
  const auto h = run_cli("run --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("--tmax"), std::string::npos);
  const auto v = run_cli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("wavetank "), std::string::npos);
}
