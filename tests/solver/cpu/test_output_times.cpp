// The output schedule (solver/output_times.hpp) against DualSPHysics's definition of
// <special><timeout> (JDsOutputTime::GetNextTime) written out by hand for the table of its
// example others/TimeOut/Dam2d.xml, whose comments say what it means: "First output at
// t=0.05s. Next, output files are stored at 0.01s", "Since t=0.1s ... at 0.07s", "Since t=0.2s
// ... at 0.001s", "Since t=0.3s ... at 0.01s"; and a run on the CPU writes its rows there.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "../save_dt_case.hpp"
#include "wavetank/solver/output_times.hpp"
#include "wavetank/solver/run.hpp"

using namespace wavetank::solver;
namespace fs = std::filesystem;

namespace {

Parameters example_table() {
  Parameters p;
  p.time_out = 0.5;  // not used once there is a table
  p.time_out_table = {{0.05, 0.01}, {0.1, 0.07}, {0.2, 0.001}, {0.3, 0.01}};
  return p;
}

/// The example's output times after t = 0 up to 0.33 s, by its comments: 0.05 to 0.1 every
/// 0.01; from 0.1 every 0.07 (0.17; 0.24 would pass 0.2, so 0.2); from 0.2 every 0.001 to
/// 0.3; from 0.3 every 0.01.
std::vector<double> expected_times() {
  std::vector<double> v;
  for (int k = 0; k <= 5; ++k) v.push_back(0.05 + 0.01 * k);
  v.push_back(0.17);
  v.push_back(0.2);
  for (int k = 1; k <= 100; ++k) v.push_back(0.2 + 0.001 * k);
  for (int k = 1; k <= 3; ++k) v.push_back(0.3 + 0.01 * k);
  return v;
}

}  // namespace

TEST(OutputTimes, EveryTimeOutWithoutATable) {
  Parameters p;
  p.time_out = 0.02;
  EXPECT_NEAR(next_output_time(p, 0.0), 0.02, 1e-15);
  EXPECT_NEAR(next_output_time(p, 0.03), 0.04, 1e-15);
  // On an output time (within rounding) the next one comes.
  EXPECT_NEAR(next_output_time(p, 0.04 - 1e-14), 0.06, 1e-15);
}

TEST(OutputTimes, TheTableOfDualSPHysicsTimeOutExample) {
  const Parameters p = example_table();
  const std::vector<double> want = expected_times();
  double t = 0.0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    t = next_output_time(p, t);
    ASSERT_NEAR(t, want[i], 1e-12) << "output " << i + 1;
  }
  // Between outputs: the next one of the segment the time lies in.
  EXPECT_NEAR(next_output_time(p, 0.123), 0.17, 1e-12);
  EXPECT_NEAR(next_output_time(p, 0.01), 0.05, 1e-12);
}

TEST(OutputTimes, ARunWritesItsRowsOnTheTable) {
  Case c = test::small_still_tank();
  c.parameters.time_out = 0.5;
  c.parameters.time_out_table = example_table().time_out_table;
  const fs::path out = fs::path(testing::TempDir()) / "wavetank_output_times";
  fs::remove_all(out);
  RunOptions o;
  o.out = out;
  o.snapshots = false;
  o.threads = 1;
  o.t_max = 0.205;
  run_case(c, o);
  const auto rows = test::csv_rows(out / "gauges.csv");
  std::vector<double> want = {0.0};
  for (double t : expected_times())
    if (t <= 0.205 + 1e-12) want.push_back(t);
  // A row is written at the end of the step that reaches its time (as DualSPHysics writes a
  // part): at or after it, before the next one. The tank's dt is about 1e-4 s, under the
  // table's finest interval, so every output time gets its own row.
  ASSERT_GE(rows.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_GE(rows[i][0], want[i] - 1e-12) << "row " << i;
    const double next = i + 1 < want.size() ? want[i + 1] : want[i] + 0.001;
    EXPECT_LT(rows[i][0], next) << "row " << i;
  }
  fs::remove_all(out);
}
