// The moored buoy under wave C on the CPU backend, coarse (data/buoy3d/README.md):
// the seed's flume and line (nanociem_moored_waveC.xml) at dp = 0.0105 m (5.9 particles across
// the buoy), y periodic over 0.16 m, DBC, for 3 s: data/buoy3d/nanociem_moored_waveC_ci.xml,
// run through run_case as `wavetank run` runs it. Label `long` (about 18 minutes on 2 cores):
// the test command leaves it out to keep CI under its time budget; `ctest -L long` runs it.
//
// What it checks, each against an expectation set before the run:
//  - the seed's observation that the moored buoy never moves more than 4 cm from its rest
//    position in surge (REFERENCE.md sec. 6.5; the 12 s GPU record at 9.5 across: -0.8 to
//    +3.5 cm, data/buoy3d/recorded/README.md);
//  - the wave reached it: between 1.5 s and 3 s (the paddle's one-period ramp, then 0.925 m at
//    a group velocity of 0.9 m/s from linear dispersion) the heave spans more than a third of
//    the wave height H = 2.67 cm (a small floating body follows the surface: heave RAO near 1);
//  - the line's tension peaks are those of its full resolution: in every output interval the
//    peak at each end is at least the tension sampled at the interval's end, tensions are
//    finite and never negative, and the line comes taut at least once (a peak above 0.01 N,
//    the buoy's drift pulling on it);
//  - no particle is lost.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "wavetank/analysis/readers.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/run.hpp"

namespace {

namespace fs = std::filesystem;
namespace sv = wavetank::solver;
namespace an = wavetank::analysis;

constexpr double kWaveHeight = 0.0267;  // wave C at the paddle [m] (REFERENCE.md Table 6.2)

TEST(MooredBuoy, CoarseWaveCStaysWithin4CmOfRestInSurge) {
  const sv::Case c =
      sv::read_case(std::string(WAVETANK_SOURCE_DIR) + "/data/buoy3d/nanociem_moored_waveC_ci.xml");
  ASSERT_EQ(c.floatings.size(), 1u);
  const fs::path out =
      fs::temp_directory_path() / ("wavetank-moored-" + std::to_string(::getpid()));
  fs::remove_all(out);
  sv::RunOptions o;
  o.out = out;
  o.snapshots = false;
  o.threads = 2;
  const sv::RunResult r = sv::run_case(c, o);
  EXPECT_EQ(r.diagnostics.excluded(), 0u);
  ASSERT_GE(r.t_end, 3.0 - 1e-9);

  const an::TimeSeries b = an::read_csv((out / "bodies.csv").string());
  const std::vector<double>& x = b.channel("x(mk15) [m]").values;
  const std::vector<double>& z = b.channel("z(mk15) [m]").values;
  double surge_lo = 0.0, surge_hi = 0.0, heave_lo = 1e9, heave_hi = -1e9;
  for (std::size_t k = 0; k < b.size(); ++k) {
    surge_lo = std::min(surge_lo, x[k] - x[0]);
    surge_hi = std::max(surge_hi, x[k] - x[0]);
    if (b.time[k] >= 1.5) {
      heave_lo = std::min(heave_lo, z[k]);
      heave_hi = std::max(heave_hi, z[k]);
    }
  }
  std::printf("[moored] surge %.2f .. %.2f cm, heave range after 1.5 s %.2f cm (H %.2f cm)\n",
              100 * surge_lo, 100 * surge_hi, 100 * (heave_hi - heave_lo), 100 * kWaveHeight);
  EXPECT_GT(surge_lo, -0.04);
  EXPECT_LT(surge_hi, 0.04);
  EXPECT_GT(heave_hi - heave_lo, kWaveHeight / 3.0);

  const an::TimeSeries m = an::read_csv((out / "mooring.csv").string());
  double largest_peak = 0.0;
  for (const char* end : {"fairlead", "anchor"}) {
    const std::string col = std::string("line0_") + end;
    const std::vector<double>& t = m.channel(col + "_tension [N]").values;
    const std::vector<double>& p = m.channel(col + "_peak [N]").values;
    for (std::size_t k = 0; k < m.size(); ++k) {
      ASSERT_TRUE(std::isfinite(t[k]) && std::isfinite(p[k])) << col << " at t = " << m.time[k];
      EXPECT_GE(t[k], 0.0);
      EXPECT_GE(p[k], t[k] * (1.0 - 1e-12)) << col << " at t = " << m.time[k];
      largest_peak = std::max(largest_peak, p[k]);
    }
  }
  std::printf("[moored] largest tension peak %.3f N\n", largest_peak);
  EXPECT_GT(largest_peak, 0.01);
  fs::remove_all(out);
}

}  // namespace
