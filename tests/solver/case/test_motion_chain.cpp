// DualSPHysics's motion chains and the movements beyond the sinusoids (case_special.cpp's
// read_motion, bodies/motion.cpp): each movement continues from where the previous one left
// the boundary, for its duration, then hands over to its next (a loop runs on), and
// <begin finish> stops it. Checked against positions worked out by hand from the movements'
// definitions (piecewise constant velocity and acceleration, a file's angles), and every
// malformed or unsupported chain refused naming the element.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "case_text.hpp"
#include "wavetank/solver/bodies/motion.hpp"

namespace wavetank::solver::test {
namespace {

constexpr double kPi = std::numbers::pi;

Case with_motion(const std::string& objreal) {
  CaseText t = paddle_tank();
  t.casedef_extra = "<motion><objreal ref=\"10\">" + objreal + "</objreal></motion>";
  return t.read();
}

// The template's own loop (GenCase_CaseTemplate.xml, objreal 11, in the x-z plane of a 2D
// case and at a fifth of its speed): 0.5 s at (0.2, 0, -0.2) m/s, 0.5 s back, again and again
// from t = 0.01 s, until finish = 2 s.
TEST(MotionChain, LoopOfTwoRectilinearMovesUntilFinish) {
  const Case c = with_motion(R"(<begin mov="1" start="0.01" finish="2" />
      <mvrect id="1" duration="0.5" next="2"><vel x="0.2" y="0" z="-0.2" /></mvrect>
      <mvrect id="2" duration="0.5" next="1"><vel x="-0.2" y="0" z="0.2" /></mvrect>)");
  ASSERT_EQ(c.motions.size(), 1u);
  const Motion& m = c.motions[0];
  EXPECT_EQ(m.type, Motion::Type::chain);
  ASSERT_EQ(m.segments.size(), 2u);
  // (t, x / 0.2): out for 0.5 s from 0.01, back for 0.5 s, repeated.
  const std::pair<double, double> expect[] = {{0.0, 0.0},   {0.26, 0.25}, {0.51, 0.5},
                                              {0.76, 0.25}, {1.01, 0.0},  {1.31, 0.3},
                                              {1.76, 0.25}, {1.99, 0.02}};
  for (auto [t, y] : expect) {
    const MotionSample s = sample_motion(m, t);
    EXPECT_NEAR(s.displacement[0], 0.2 * y, 1e-12) << "t = " << t;
    EXPECT_NEAR(s.displacement[2], -0.2 * y, 1e-12) << "t = " << t;
    EXPECT_NEAR(s.displacement[1], 0.0, 1e-15);
  }
  EXPECT_NEAR(sample_motion(m, 1.3).velocity[0], 0.2, 1e-12);
  EXPECT_NEAR(sample_motion(m, 1.8).velocity[0], -0.2, 1e-12);
  // After finish (t = 2: x = 0.002) it stays, at rest.
  for (double t : {2.0, 2.4, 10.0}) {
    const MotionSample s = sample_motion(m, t);
    EXPECT_NEAR(s.displacement[0], 0.002, 1e-12);
    EXPECT_NEAR(s.velocity[0], 0.0, 1e-15);
  }
}

// A constant-acceleration movement without <velini> starts at the velocity its predecessor
// ended with: 1 m/s for 1 s, then -0.5 m/s^2 for 2 s (to rest at x = 1 + 2 - 1 = 2 m), then a
// pause, then 0.5 m/s^2 from rest (velini 0) for 1 s.
TEST(MotionChain, AccelerationContinuesThePreviousVelocity) {
  const Case c = with_motion(R"(<begin mov="1" start="0" />
      <mvrect id="1" duration="1" next="2"><vel x="1" y="0" z="0" /></mvrect>
      <mvrectace id="2" duration="2" next="3"><ace x="-0.5" y="0" z="0" /></mvrectace>
      <wait id="3" duration="0.5" next="4" />
      <mvrectace id="4" duration="1"><velini x="0" y="0" z="0" /><ace x="0.5" y="0" z="0" /></mvrectace>)");
  const Motion& m = c.motions[0];
  EXPECT_NEAR(sample_motion(m, 0.5).displacement[0], 0.5, 1e-12);
  EXPECT_NEAR(sample_motion(m, 2.0).displacement[0], 1.0 + 1.0 - 0.25, 1e-12);
  EXPECT_NEAR(sample_motion(m, 2.0).velocity[0], 0.5, 1e-12);
  EXPECT_NEAR(sample_motion(m, 3.0).displacement[0], 2.0, 1e-12);
  EXPECT_NEAR(sample_motion(m, 3.3).displacement[0], 2.0, 1e-12);
  EXPECT_NEAR(sample_motion(m, 3.3).velocity[0], 0.0, 1e-12);
  EXPECT_NEAR(sample_motion(m, 4.5).displacement[0], 2.25, 1e-12);
  // The chain ended (no next): the boundary stays where it was left, at rest.
  EXPECT_NEAR(sample_motion(m, 9.0).displacement[0], 2.25, 1e-12);
  EXPECT_NEAR(sample_motion(m, 9.0).velocity[0], 0.0, 1e-12);
}

// Turns about one axis: 90 deg/s for 1 s, then -90 deg/s^2 for 1 s (3 pi / 4 at its end).
TEST(MotionChain, TurnsAboutOneAxis) {
  const Case c = with_motion(R"(<begin mov="1" start="0" />
      <mvrot id="1" duration="1" anglesunits="degrees" next="2"><vel ang="90" />
        <axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" /></mvrot>
      <mvrotace id="2" duration="1" anglesunits="degrees"><ace ang="-90" />
        <axisp1 x="0" y="-1" z="0" /><axisp2 x="0" y="3" z="0" /></mvrotace>)");
  const Motion& m = c.motions[0];
  EXPECT_TRUE(m.turns);
  EXPECT_NEAR(m.axis_dir[1], 1.0, 1e-15);
  EXPECT_NEAR(turn_angle(sample_motion(m, 0.5), m.axis_dir), kPi / 4, 1e-12);
  EXPECT_NEAR(turn_angle(sample_motion(m, 2.0), m.axis_dir), 0.75 * kPi, 1e-12);
  EXPECT_NEAR(sample_motion(m, 1.5).angular_velocity[1], kPi / 4, 1e-12);
}

// <mvrotfile>: time and angle columns, in anglesunits, interpolated linearly (a rolling tank).
TEST(MotionChain, RotationFromAFile) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "mvrotfile";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "roll.csv") << "time;angle\n0;0\n1;10\n2;-10\n";
  CaseText t = paddle_tank();
  t.casedef_extra = R"(<motion><objreal ref="10"><begin mov="1" start="0" />
      <mvrotfile id="1" duration="100" anglesunits="degrees"><file name="roll.csv" />
      <axisp1 x="0.3" y="-0.01" z="0" /><axisp2 x="0.3" y="0.02" z="0" /></mvrotfile>
      </objreal></motion>)";
  const Case c = read_case_text(t.str(), (dir / "case.xml").string(), dir);
  const Motion& m = c.motions[0];
  EXPECT_EQ(m.type, Motion::Type::rot_file);
  EXPECT_TRUE(m.turns);
  const double deg = kPi / 180.0;
  EXPECT_NEAR(turn_angle(sample_motion(m, 0.5), m.axis_dir), 5 * deg, 1e-12);
  EXPECT_NEAR(turn_angle(sample_motion(m, 1.5), m.axis_dir), 0.0, 1e-12);
  EXPECT_NEAR(sample_motion(m, 1.5).angular_velocity[1], -20 * deg, 1e-12);
  EXPECT_NEAR(turn_angle(sample_motion(m, 5.0), m.axis_dir), -10 * deg, 1e-12);
}

// DualSPHysics reads a movement's file from its first time and moves the boundary by the
// change from its first row (JMotionObj::ProcesTime: t = timestep - Start + DfTimes[0];
// DfLastPos = DfPos[0], DfLastAng = DfAng[0]). By hand: rows (0.5 s, x 0.1, z 0) and (1.5 s,
// x 0.3, z 0.2): at 0.5 s into the movement the file is read at 1.0 s, (0.2, 0, 0.1) m, so the
// boundary has moved by (0.1, 0, 0.1) m at (0.2, 0, 0.2) m/s; then angles 10 and 30 degrees at
// 2 and 3 s: 0.25 s into the mvrotfile it has turned by 15 - 10 = 5 degrees at 20 deg/s.
TEST(MotionChain, FilesStartAtTheirFirstRow) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "mvfile_first_row";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "path.csv") << "t x z\n0.5 0.1 0\n1.5 0.3 0.2\n";
  std::ofstream(dir / "roll.csv") << "2 10\n3 30\n";
  CaseText t = paddle_tank();
  t.casedef_extra = R"(<motion><objreal ref="10"><begin mov="1" start="0" />
      <mvrectfile id="1" duration="1" next="2"><file name="path.csv" fields="3" fieldtime="0"
        fieldx="1" fieldz="2" /></mvrectfile>
      <mvrotfile id="2" duration="1" anglesunits="degrees"><file name="roll.csv" />
        <axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" /></mvrotfile>
      </objreal></motion>)";
  const Case c = read_case_text(t.str(), (dir / "case.xml").string(), dir);
  const Motion& m = c.motions.at(0);
  const MotionSample a = sample_motion(m, 0.5);
  EXPECT_NEAR(a.displacement[0], 0.1, 1e-12);
  EXPECT_NEAR(a.displacement[2], 0.1, 1e-12);
  EXPECT_NEAR(a.velocity[0], 0.2, 1e-12);
  EXPECT_NEAR(a.velocity[2], 0.2, 1e-12);
  const MotionSample b = sample_motion(m, 1.25);
  EXPECT_NEAR(turn_angle(b, {0.0, 1.0, 0.0}), 5.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(b.angular_velocity[1], 20.0 * kPi / 180.0, 1e-12);
}

// mvpredef and mvfile are DualSPHysics's older names of mvrectfile (JMotion::ReadXml reads the
// three alike): the same file, the same hand-computed motion as above.
TEST(MotionChain, MvpredefAndMvfileAreMvrectfile) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "mvpredef";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "path.csv") << "t x z\n0.5 0.1 0\n1.5 0.3 0.2\n";
  for (const char* name : {"mvpredef", "mvfile"}) {
    CaseText t = paddle_tank();
    t.casedef_extra = std::string(R"(<motion><objreal ref="10"><begin mov="1" start="0" /><)") +
                      name +
                      R"( id="1" duration="1"><file name="path.csv" fields="3" fieldtime="0"
        fieldx="1" fieldz="2" /></)" +
                      name + "></objreal></motion>";
    const Case c = read_case_text(t.str(), (dir / "case.xml").string(), dir);
    const Motion& m = c.motions.at(0);
    EXPECT_EQ(m.type, Motion::Type::file) << name;
    const MotionSample a = sample_motion(m, 0.5);
    EXPECT_NEAR(a.displacement[0], 0.1, 1e-12) << name;
    EXPECT_NEAR(a.displacement[2], 0.1, 1e-12) << name;
    EXPECT_NEAR(a.velocity[0], 0.2, 1e-12) << name;
    EXPECT_NEAR(a.velocity[2], 0.2, 1e-12) << name;
  }
}

TEST(MotionChain, BadChainsAreRefusedNamingTheElement) {
  expect_refusals(
      {
          {R"(<begin mov="1" start="0" /><mvnull id="1" /><mvnull id="1" />)",
           "a second movement with id 1"},
          {R"(<begin mov="1" start="1" finish="0.5" /><mvnull id="1" />)", "must be after start"},
          {R"(<begin mov="3" start="0" /><mvnull id="1" />)", "no movement with id 3"},
          // Two events at once (DualSPHysics runs them together): refused, not the first alone.
          {R"(<begin mov="1" start="0" /><begin mov="2" start="0.5" />
          <mvrect id="1" duration="1"><vel x="1" y="0" z="0" /></mvrect>
          <mvrect id="2" duration="1"><vel x="0" y="0" z="1" /></mvrect>)",
           "a second <begin>"},
          {R"(<begin mov="1" start="0" />
          <mvrect id="1" duration="1" next="-2"><vel x="1" y="0" z="0" /></mvrect>)",
           "expected a movement id (0: none)"},
          {R"(<begin mov="1" start="0" /><mvrot id="1" duration="1" anglesunits="grads"><vel ang="90" />
          <axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" /></mvrot>)",
           "expected degrees or radians"},
      },
      [](const std::string& o) { return with_motion(o); });
}

// next="0" is no next, as DualSPHysics reads it (JMotionObj::LinkMovs links only a non-zero
// NextId): 1 m/s for 1 s, then held at x = 1 m, although a movement of id 0 exists.
TEST(MotionChain, NextZeroEndsTheChain) {
  const Case c = with_motion(R"(<begin mov="1" start="0" />
      <mvrect id="1" duration="1" next="0"><vel x="1" y="0" z="0" /></mvrect>
      <mvrect id="0" duration="1"><vel x="0" y="0" z="5" /></mvrect>)");
  ASSERT_EQ(c.motions.size(), 1u);
  for (double t : {0.5, 1.5, 3.0}) {
    const MotionSample s = sample_motion(c.motions[0], t);
    EXPECT_NEAR(s.displacement[0], std::min(t, 1.0), 1e-12) << "t = " << t;
    EXPECT_NEAR(s.displacement[2], 0.0, 1e-15) << "t = " << t;
  }
}

// DualSPHysics reads no next= and no duration for an <mvnull> (JMotion::ReadXml,
// MovAddNull): a chain that reaches one ends there. 1 m/s along x for 1 s, then the mvnull:
// held at x = 1 m at 1.5 s and 5 s, although the mvnull's next= names a movement that would
// move it on (which is not reached: its warning), and a next= to a missing id is no error.
TEST(MotionChain, MvnullEndsTheChainAsInDualSPHysics) {
  const Case c = with_motion(R"(<begin mov="1" start="0" />
      <mvrect id="1" duration="1" next="2"><vel x="1" y="0" z="0" /></mvrect>
      <mvnull id="2" duration="0.5" next="3" />
      <mvrect id="3" duration="1"><vel x="0" y="0" z="1" /></mvrect>)");
  const Motion& m = c.motions.at(0);
  for (double t : {1.5, 5.0}) {
    const MotionSample s = sample_motion(m, t);
    EXPECT_NEAR(s.displacement[0], 1.0, 1e-12) << "t = " << t;
    EXPECT_NEAR(s.displacement[2], 0.0, 1e-15) << "t = " << t;
    EXPECT_NEAR(s.velocity[0], 0.0, 1e-15) << "t = " << t;
  }
  bool next_said = false, duration_said = false, unreached = false;
  for (const std::string& w : c.warnings) {
    next_said |= w.find("<mvnull> next=") != std::string::npos;
    duration_said |= w.find("<mvnull> duration=") != std::string::npos;
    unreached |= w.find("movement id 3") != std::string::npos;
  }
  EXPECT_TRUE(next_said);
  EXPECT_TRUE(duration_said);
  EXPECT_TRUE(unreached);
  const Case d = with_motion(R"(<begin mov="1" start="0" /><mvnull id="1" next="9" />)");
  EXPECT_NEAR(sample_motion(d.motions.at(0), 2.0).displacement[0], 0.0, 1e-15);
}

// A movement the chain never reaches is read past with a warning naming it.
TEST(MotionChain, UnreachedMovementIsNamedInAWarning) {
  const Case c = with_motion(R"(<begin mov="1" start="0" /><mvnull id="1" />
      <mvrect id="7" duration="1"><vel x="1" y="0" z="0" /></mvrect>)");
  bool named = false;
  for (const std::string& w : c.warnings) named |= w.find("movement id 7") != std::string::npos;
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace wavetank::solver::test
