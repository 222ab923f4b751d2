// Time alignment against known offsets (a ramped regular wave with noise, as the paddle and the
// buoy records are), resampling, and the buoy record readers on small files written here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "wavetank/pipeline/align.hpp"
#include "wavetank/pipeline/records.hpp"

namespace pl = wavetank::pipeline;
namespace an = wavetank::analysis;
namespace fs = std::filesystem;

namespace {

/// Rest for `still` s, one period of linear ramp, then a 0.9 s sine of amplitude a.
double ramped(double t, double still, double a = 0.013, double T = 0.9) {
  const double tau = t - still;
  if (tau <= 0) return 0.0;
  return a * std::min(1.0, tau / T) * std::sin(2 * M_PI * tau / T);
}

fs::path tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wt_pipe_rec_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

}  // namespace

TEST(PipelineAlign, RecoversAKnownOffsetWithinItsUncertainty) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.0005);
  an::Signal ref, sig;
  for (int i = 0; i <= 1200; ++i) {  // reference: 100 Hz, 12 s, the wave starting at 1 s
    ref.t.push_back(i * 0.01);
    ref.x.push_back(ramped(i * 0.01, 1.0));
  }
  const double offset = 2.3456;     // the other clock reads 2.3456 s more
  for (int i = 0; i <= 360; ++i) {  // 30 fps, 12 s, unevenly jittered frame times
    const double t = i / 30.0 + 0.002 * std::sin(i * 1.7);
    sig.t.push_back(t);
    sig.x.push_back(ramped(t - offset, 1.0) + noise(rng));
  }
  pl::AlignOptions o;
  o.period = 0.9;
  o.min_offset = -5;
  o.max_offset = 5;
  const auto e = pl::estimate_offset(ref, sig, o);
  EXPECT_NEAR(e.offset, offset, std::max(3 * e.uncertainty, 0.002));
  EXPECT_LT(e.uncertainty, 0.01);
  EXPECT_GT(e.uncertainty, 0.0);
  EXPECT_GT(e.correlation, 0.95);
  // The next peak is one period away and lower: the ramp tells the periods apart.
  EXPECT_LT(e.runner_up, e.correlation);
  // Shifted onto the reference clock, the records agree sample by sample.
  const an::Signal back = pl::shift(sig, e.offset);
  const auto base = pl::time_base(3.0, 9.0, 0.01);
  const auto a = pl::resample(ref, base), b = pl::resample(back, base);
  double rms = 0;
  for (std::size_t i = 0; i < base.size(); ++i) rms += (a.x[i] - b.x[i]) * (a.x[i] - b.x[i]);
  EXPECT_LT(std::sqrt(rms / static_cast<double>(base.size())), 0.001);
}

TEST(PipelineAlign, NoOverlapIsAnError) {
  an::Signal a{{0, 1, 2, 3, 4}, {0, 1, 0, 1, 0}}, b{{100, 101, 102, 103, 104}, {0, 1, 0, 1, 0}};
  pl::AlignOptions o;
  o.period = 1.0;
  o.min_offset = -1;
  o.max_offset = 1;
  EXPECT_THROW(pl::estimate_offset(a, b, o), std::invalid_argument);
}

TEST(PipelineRecords, BodiesCsvByMkAndMooringAndTrajectory) {
  // bodies.csv as the solver writes it, two bodies (mk 61 and 62).
  const auto bodies = tmp("bodies.csv");
  {
    std::ofstream o(bodies);
    o << "t [s]";
    for (int mk : {61, 62}) {
      const std::string m = "(mk" + std::to_string(mk) + ")";
      for (const char* q : {"x", "y", "z"}) o << ',' << q << m << " [m]";
      for (const char* q : {"vx", "vy", "vz"}) o << ',' << q << m << " [m/s]";
      for (const char* q : {"wx", "wy", "wz"}) o << ',' << q << m << " [rad/s]";
      for (const char* q : {"qw", "qx", "qy", "qz"}) o << ',' << q << m << " [-]";
      for (const char* q : {"fx", "fy", "fz"}) o << ',' << q << m << " [N]";
      for (const char* q : {"mx", "my", "mz"}) o << ',' << q << m << " [N m]";
    }
    o << '\n';
    for (int i = 0; i < 5; ++i) {
      o << i * 0.1;
      for (int b = 0; b < 2; ++b) {
        o << ',' << 1.0 + b + 0.01 * i << ",0," << 0.1 - 0.002 * i * (b + 1);
        for (int k = 0; k < 16; ++k) o << ",0";
      }
      o << '\n';
    }
  }
  const auto m = pl::read_body_motion(bodies, 62);
  ASSERT_EQ(m.heave.x.size(), 5u);
  EXPECT_NEAR(m.x0, 2.0, 1e-12);
  EXPECT_NEAR(m.surge.x[4], 0.04, 1e-12);
  EXPECT_NEAR(m.heave.x[4], -0.016, 1e-12);
  try {
    pl::read_body_motion(bodies, 7);
    ADD_FAILURE() << "mk 7 does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x(mk7)"), std::string::npos) << e.what();
  }

  const auto moor = tmp("mooring.csv");
  std::ofstream(moor) << "t [s],line0_fairlead_tension [N],line0_anchor_tension [N],"
                         "line0_fairlead_peak [N],line0_anchor_peak [N]\n0,0.1,0.09,0.2,0.1\n"
                         "0.02,0.3,0.28,0.9,0.3\n";
  const auto mt = pl::read_mooring_tension(moor);
  ASSERT_EQ(mt.names.size(), 2u);
  EXPECT_EQ(mt.names[0], "line0 fairlead");
  EXPECT_NEAR(mt.peak[0].x[1], 0.9, 1e-12);

  // The tracker's CSV: text columns; lost frames (NaN) and suspect ones (a failed check) left
  // out and counted, filled ones kept and counted (docs/tracking.md's statuses).
  const auto traj = tmp("traj.csv");
  std::ofstream(traj) << "t [s],x [m],surge [m],heave [m],status,method\n"
                         "0,0,0,0,ok,outline\n0.033,0,nan,nan,lost,outline\n"
                         "0.067,0,0.001,0.002,reacquired,outline\n"
                         "0.1,0,0.5,0.5,suspect,template\n0.133,0,0.002,0.003,filled,linear\n";
  const auto tr = pl::read_trajectory(traj);
  ASSERT_EQ(tr.heave.x.size(), 3u);
  EXPECT_NEAR(tr.heave.x[1], 0.002, 1e-12);
  EXPECT_NEAR(tr.heave.x[2], 0.003, 1e-12);
  ASSERT_EQ(tr.notes.size(), 3u);
  EXPECT_NE(tr.notes[1].find("1 suspect"), std::string::npos) << tr.notes[1];
  EXPECT_NE(tr.notes[2].find("1 frames filled"), std::string::npos) << tr.notes[2];
  std::ofstream(traj) << "t [s],surge [m],heave [m]\n0,0,0\n0.1,0,abc\n";
  try {
    pl::read_trajectory(traj);
    ADD_FAILURE() << "a non-number was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("traj.csv:3:3"), std::string::npos) << e.what();
  }
  fs::remove_all(bodies.parent_path());
}
