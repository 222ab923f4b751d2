// Run-time faults of `wavetank run`: SIGINT mid-run writes a checkpoint and the
// outputs so far, exits 130 and marks run_status.json "interrupted"; `--resume` then finishes the
// run, and its gauges.csv and probes.csv are byte-for-byte those of an uninterrupted run (the
// checkpoint holds the whole state bitwise, the pair sums do not depend on the schedule:
// docs/solver.md), on the CPU and (where there is one) on the GPU. An unwritable output folder
// is refused before the run; a full disk is reported at the write that failed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_cli.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using wavetank::test::run_cli;

const std::string kCase =
    std::string(WAVETANK_SOURCE_DIR) + "/tests/bad_inputs/files/base_flume.xml";
const std::string kArgs = " --tmax 0.4 --no-snapshots --threads 1 --gauge 0.5 --probe 0.5,0.1";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t lines_of(const fs::path& p) {
  const std::string s = slurp(p);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

fs::path fresh(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("wavetank-resume-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  return d;
}

/// Starts `args` (args[0] the program) in the background, stdout and stderr to /dev/null;
/// returns its pid, or -1 when it could not be started.
pid_t spawn_quiet(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

/// Waits (at most 60 s) until `file` exists.
void wait_for_file(const fs::path& file) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(file) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

/// The kill-and-resume check on one backend: an uninterrupted run of tmax seconds, the same
/// run interrupted by SIGINT at 40 % of its wall time and resumed, byte-for-byte the same
/// gauges.csv and probes.csv.
void sigint_then_resume(const std::string& device, const std::string& tmax) {
  const fs::path whole = fresh("whole-" + device), split = fresh("split-" + device);
  const std::string args = " --tmax " + tmax + " --device " + device +
                           " --no-snapshots --threads 1 --gauge 0.5 --probe 0.5,0.1";
  const auto tw = std::chrono::steady_clock::now();
  const auto w = run_cli("run " + kCase + " -o " + whole.string() + args);
  const auto whole_wall = std::chrono::steady_clock::now() - tw;
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NE(slurp(whole / "run_status.json").find("\"completed\": true"), std::string::npos);

  // The same run in the background, interrupted once it has written a few output rows.
  std::vector<std::string> argv_s = {WAVETANK_EXE, "run", kCase,      "-o",   split.string(),
                                     "--tmax",     tmax,  "--device", device, "--no-snapshots",
                                     "--threads",  "1",   "--gauge",  "0.5",  "--probe",
                                     "0.5,0.1"};
  const pid_t pid = spawn_quiet(argv_s);
  ASSERT_GT(pid, 0);
  // The series are buffered, so the signal is timed on the clock: once the run has started
  // stepping (run_status.json appears after the set-up), at 40 % of the uninterrupted run's time.
  wait_for_file(split / "run_status.json");
  std::this_thread::sleep_for(whole_wall * 2 / 5);
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  ASSERT_EQ(WEXITSTATUS(status), 128 + SIGINT) << "the run ended before the signal came";
  EXPECT_TRUE(fs::exists(split / "checkpoint.bin"));
  EXPECT_NE(slurp(split / "run_status.json").find("\"status\": \"interrupted\""),
            std::string::npos);
  const std::size_t rows_at_stop = lines_of(split / "gauges.csv");
  EXPECT_LT(rows_at_stop, lines_of(whole / "gauges.csv"));

  const auto r = run_cli("run " + kCase + " --resume " + split.string() + args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(split / "run_status.json").find("\"completed\": true"), std::string::npos);
  // Bitwise: tolerance zero, as the checkpoint is the state's bytes.
  EXPECT_EQ(slurp(split / "gauges.csv"), slurp(whole / "gauges.csv"));
  EXPECT_EQ(slurp(split / "probes.csv"), slurp(whole / "probes.csv"));
  fs::remove_all(whole);
  fs::remove_all(split);
}

/// Whether `wavetank run --device cuda` runs here (a CUDA build and a device); else `why` says
/// why (its error names --device cuda). A run that fails for another reason fails the test.
bool cuda_runs(std::string& why) {
  const fs::path probe = fresh("probe-cuda");
  const auto p = run_cli("run " + kCase + " -o " + probe.string() +
                         " --device cuda --tmax 0.001 --no-snapshots");
  fs::remove_all(probe);
  if (p.exit_code != 0 && p.err.find("--device cuda:") != std::string::npos) {
    why = p.err;
    return false;
  }
  EXPECT_EQ(p.exit_code, 0) << p.err;
  return true;
}

TEST(RunFaults, SigintThenResumeEqualsAnUninterruptedRun) { sigint_then_resume("cpu", "0.4"); }

// The same on the GPU (skipped without a CUDA build and device): a longer run, as the GPU
// covers 0.4 s of this case in a fraction of a second.
TEST(RunFaults, SigintThenResumeEqualsAnUninterruptedRunOnTheGpu) {
  std::string why;
  if (!cuda_runs(why)) GTEST_SKIP() << why;
  sigint_then_resume("cuda", "3");
}

// `timeout -s INT LIMIT wavetank run ...` delivers SIGINT twice (GNU timeout signals the
// command, then its own process group, the command included), microseconds apart: the run
// takes both as one request and stops with its checkpoint, as after one (exit 130); the
// second must not kill it. Sent here as timeout does, to the run and then again.
TEST(RunFaults, TheSameSignalTwiceAtOnceStopsTheRunOnce) {
  const fs::path d = fresh("twice");
  std::vector<std::string> argv_s = {WAVETANK_EXE, "run",    kCase,     "-o",
                                     d.string(),   "--tmax", "2",       "--no-snapshots",
                                     "--threads",  "1",      "--gauge", "0.5"};
  const pid_t pid = spawn_quiet(argv_s);
  ASSERT_GT(pid, 0);
  wait_for_file(d / "run_status.json");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  // Long enough for the first to be delivered and its handler run, as on a free core.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGINT);  // may find the run already gone
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  ASSERT_EQ(WEXITSTATUS(status), 128 + SIGINT) << "the run ended before the signal came";
  EXPECT_TRUE(fs::exists(d / "checkpoint.bin"));
  EXPECT_NE(slurp(d / "run_status.json").find("\"status\": \"interrupted\""), std::string::npos);
  fs::remove_all(d);
}

// A run killed outright (SIGKILL: no handler, nothing flushed) leaves run_status.json saying
// "running" with how far it got at its last periodic checkpoint (here every 30 ms of wall
// time), not the t = 0 of its start.
TEST(RunFaults, AHardKillLeavesTheLastCheckpointsTimeInTheStatus) {
  const fs::path d = fresh("sigkill");
  std::vector<std::string> argv_s = {
      WAVETANK_EXE, "run", kCase,     "-o",  d.string(),           "--tmax", "2", "--no-snapshots",
      "--threads",  "1",   "--gauge", "0.5", "--checkpoint-every", "0.0005"};
  const pid_t pid = spawn_quiet(argv_s);
  ASSERT_GT(pid, 0);
  // Wait for the first periodic checkpoint, then a little more, and kill.
  wait_for_file(d / "checkpoint.bin");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill";
  const std::string st = slurp(d / "run_status.json");
  EXPECT_NE(st.find("\"status\": \"running\""), std::string::npos) << st;
  const auto at = st.find("\"t\": ");
  ASSERT_NE(at, std::string::npos) << st;
  const double t = std::stod(st.substr(at + 5));
  EXPECT_GT(t, 0.0) << st;
  EXPECT_LT(t, 2.0) << st;
  fs::remove_all(d);
}

TEST(RunFaults, UnwritableOutputFolderIsRefusedBeforeTheRun) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes anywhere; the permission check cannot fail";
  const fs::path ro = fresh("readonly");
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  const auto r = run_cli("run " + kCase + " -o " + (ro / "out").string() + kArgs);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((ro / "out").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected a folder you can write to"), std::string::npos) << r.err;
  fs::permissions(ro, fs::perms::owner_all);
  fs::remove_all(ro);
}

/// A full disk under one series: gauges.csv is a link to /dev/full (every write fails with
/// ENOSPC). The rows are buffered, so the failure shows at a flush: the run must report it
/// (exit 1, the folder and the reason, run_status.json "failed"), never "completed", and keep
/// the other series and the checkpoint.
void full_disk(const std::string& device) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  const fs::path d = fresh("full-" + device);
  fs::create_directories(d);
  fs::create_symlink("/dev/full", d / "gauges.csv");
  const auto r = run_cli("run " + kCase + " -o " + d.string() + " --device " + device +
                         " --tmax 0.4 --no-snapshots --threads 1 --gauge 0.5 --probe 0.5,0.1");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("writing the series in " + d.string() + " failed"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  const std::string status = slurp(d / "run_status.json");
  EXPECT_NE(status.find("\"status\": \"failed\""), std::string::npos) << status;
  EXPECT_EQ(status.find("\"completed\": true"), std::string::npos) << status;
  EXPECT_GT(lines_of(d / "probes.csv"), 10u);  // the other series are whole
  EXPECT_TRUE(fs::exists(d / "checkpoint.bin"));
  fs::remove_all(d);
}

TEST(RunFaults, AFullDiskIsReportedNotCompleted) { full_disk("cpu"); }

TEST(RunFaults, AFullDiskIsReportedNotCompletedOnTheGpu) {
  std::string why;
  if (!cuda_runs(why)) GTEST_SKIP() << why;
  full_disk("cuda");
}

TEST(RunFaults, AFileWhereTheOutputFolderShouldBeIsRefused) {
  const fs::path f = fresh("a-file");
  std::ofstream(f) << "not a folder\n";
  const auto r = run_cli("run " + kCase + " -o " + f.string() + kArgs);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot create the output folder " + f.string()), std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(f), "not a folder\n");  // untouched
  fs::remove(f);
}

}  // namespace
