// The stop handlers of a run (solver/stop.hpp), in a child process each (gtest death tests):
// a signal sets the request; the same signal again at once (GNU timeout sends it to the
// command and then to its process group) is the same request and does not end the process;
// one 2 s or more after the first ends it by the signal's default action.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "wavetank/solver/stop.hpp"

namespace sv = wavetank::solver;

namespace {
/// In the child: install, signal twice `gap` apart, exit 0 when the request is `sig`'s.
[[noreturn]] void twice(int sig, std::chrono::milliseconds gap) {
  sv::install_stop_handlers();
  ::raise(sig);
  std::this_thread::sleep_for(gap);
  ::raise(sig);
  ::_exit(sv::stop_requested() == sig ? 0 : 3);
}
}  // namespace

TEST(StopSignals, ARepeatWithinTwoSecondsIsTheSameRequest) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(twice(SIGINT, std::chrono::milliseconds(0)), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(twice(SIGINT, std::chrono::milliseconds(20)), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(twice(SIGTERM, std::chrono::milliseconds(5)), ::testing::ExitedWithCode(0), "");
}

TEST(StopSignals, ASecondSignalAfterTwoSecondsEndsTheProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(twice(SIGINT, std::chrono::milliseconds(2100)), ::testing::KilledBySignal(SIGINT),
              "");
}

TEST(StopSignals, ClearStopForgetsTheRequest) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // After clear_stop a new signal is a first request again, however soon it comes.
  EXPECT_EXIT(
      {
        sv::install_stop_handlers();
        ::raise(SIGINT);
        sv::clear_stop();
        const bool cleared = sv::stop_requested() == 0;
        ::raise(SIGTERM);
        ::_exit(cleared && sv::stop_requested() == SIGTERM ? 0 : 3);
      },
      ::testing::ExitedWithCode(0), "");
}
