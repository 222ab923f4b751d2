// <wavepaddles> beyond the regular piston (solver/case/case_wavepaddles.cpp,
// bodies/motion.cpp, cpu/integrator.cpp's move):
// - each element reads into a paddle_law motion whose law is wavetheory's (the same law built
//   here from the same numbers gives the same stroke), with its geometry;
// - the flap turns rigidly about its hinge: after a step, distances between flap particles are
//   those at rest, the flap's face crosses the still-water level at the law's X(t) (the
//   definition of a flap's stroke), its velocity is the time derivative of its position (central
//   differences of two runs), and its mDBC normals stay perpendicular to the face;
// - wrong input is refused naming the element: an unknown spectrum, serieini autofit, a
//   degenerate hinge axis, a hinge above the water, a bad solitary theory, waveorder 3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "case_text.hpp"
#include "wavetank/solver/bodies/motion.hpp"
#include "wavetank/solver/simulation.hpp"
#include "wavetank/wavetheory/dispersion.hpp"
#include "wavetank/wavetheory/paddle_law.hpp"

namespace wavetank::solver::test {
namespace {

namespace wt = wavetank::wavetheory;

const char* kFlapFile = "/data/flume2d/flume2d_flap_waveC_dp0.01.xml";

/// The paddle tank of case_text.hpp with `paddle` in <wavepaddles>.
CaseText tank(const std::string& paddle) {
  CaseText t = paddle_tank();
  t.special = "<wavepaddles>" + paddle + "</wavepaddles>";
  return t;
}

const char* kFlap = R"(<flap><mkbound value="10" /><depth value="0.5" />
    <variabledraft value="0.1" /><flapaxis0 x="0" y="0" z="-0.1" /><flapaxis1 x="0" y="1" z="-0.1" />
    <waveheight value="0.05" /><waveperiod value="1.2" /><ramp value="1" /></flap>)";

TEST(WavePaddles, FlapReadsIntoATurningMotion) {
  const Case c = tank(kFlap).read();
  ASSERT_EQ(c.motions.size(), 1u);
  const Motion& m = c.motions[0];
  EXPECT_EQ(m.type, Motion::Type::paddle_law);
  EXPECT_TRUE(m.turns);
  EXPECT_NEAR(m.hinge_depth, 0.6, 1e-12);  // depth + variabledraft (hinge below the bed)
  EXPECT_NEAR(m.axis_dir[1], 1.0, 1e-12);
  EXPECT_NEAR(m.axis_point[2], -0.1, 1e-12);
  ASSERT_TRUE(m.law);
  // The same law from wavetheory: a flap hinged 0.6 m below the still water in 0.5 m.
  wt::RegularPaddleOptions o;
  o.paddle.kind = wt::Paddle::flap;
  o.paddle.depth = 0.5;
  o.paddle.hinge_depth = 0.6;
  o.paddle.gravity = 9.81;
  o.height = 0.05;
  o.period = 1.2;
  o.ramp_time = 1.2;
  const auto law = wt::make_regular_paddle(o);
  for (double t : {0.3, 1.0, 2.7}) EXPECT_NEAR(m.law->position(t), law->position(t), 1e-12);
}

TEST(WavePaddles, EveryKindReads) {
  const char* spectrum = R"(<piston_spectrum><mkbound value="10" /><depth value="0.5" />
      <spectrum value="jonswap" /><discretization value="stretched" /><waveheight value="0.04" />
      <waveperiod value="1.2" /><peakcoef value="3.3" /><waves value="40" /><randomseed value="7" />
      <ramptime value="2" /><duration value="30" /></piston_spectrum>)";
  const char* flap_spectrum = R"(<flap_spectrum><mkbound value="10" /><depth value="0.5" />
      <flapaxis0 x="0" y="0" z="0" /><flapaxis1 x="0" y="1" z="0" />
      <spectrum value="pierson-moskowitz" /><waveheight value="0.04" /><waveperiod value="1.2" />
      <waves value="30" /></flap_spectrum>)";
  const char* solitary = R"(<piston_solitary><mkbound value="10" /><theory value="2" />
      <depth value="0.5" /><waveheight value="0.1" /><waves value="2" /><startcoef2 value="0.8" />
      <waveheight2 value="0.12" /></piston_solitary>)";
  const char* focused = R"(<piston_focused><mkbound value="10" /><depth value="0.5" />
      <spectrum value="jonswap" /><waveheight value="0.05" /><waveperiod value="1.2" />
      <waves value="60" /><focusx value="1.5" /><focustime value="12" />
      <amplitude value="0.04" /></piston_focused>)";
  for (const char* p : {spectrum, flap_spectrum, solitary, focused}) {
    SCOPED_TRACE(p);
    const Case c = tank(p).read();
    ASSERT_EQ(c.motions.size(), 1u);
    EXPECT_EQ(c.motions[0].type, Motion::Type::paddle_law);
    ASSERT_TRUE(c.motions[0].law);
    EXPECT_EQ(c.motions[0].turns, std::string(p).find("<flap_") == 0);
  }
  // The focused group's law: its theoretical crest at the focus is the amplitude given.
  const Case c = tank(focused).read();
  const auto* f = dynamic_cast<const wt::FocusedPaddle*>(c.motions[0].law.get());
  ASSERT_NE(f, nullptr);
  EXPECT_NEAR(f->eta(1.5, 12.0), 0.04, 1e-9);
}

TEST(WavePaddles, FlapTurnsRigidlyAndCrossesTheStillWaterAtTheStroke) {
  const Case c = read_case(std::string(WAVETANK_SOURCE_DIR) + kFlapFile);
  ASSERT_EQ(c.motions.size(), 1u);
  const Motion& m = c.motions[0];
  ASSERT_TRUE(m.turns);
  const double l = m.hinge_depth, zh = m.axis_point[2];
  EXPECT_NEAR(zh + l, 0.0, 1e-12);  // the hinge sits l below the still water at z = 0
  // Two runs to nearby times: positions, and their difference against the velocities.
  Simulation a(c, SimulationOptions{2});
  while (a.time() < 0.4) a.step();
  Simulation b = a;
  b.step();
  const double ta = a.time(), tb = b.time();
  const ParticleState& sa = a.state();
  const ParticleState& sb = b.state();
  std::vector<std::size_t> flap;
  for (std::size_t i = 0; i < sa.size(); ++i)
    if (sa.motion[i] >= 0) flap.push_back(i);
  ASSERT_GT(flap.size(), 20u);
  // Rigid: the distance of every flap particle from the hinge is its rest distance.
  const Vec3& k = m.axis_dir;
  for (std::size_t i : flap) {
    const double rx = sa.x_ref[i] - m.axis_point[0], rz = sa.z_ref[i] - zh;
    const double px = sa.x[i] - m.axis_point[0], pz = sa.z[i] - zh;
    EXPECT_NEAR(std::hypot(px, pz), std::hypot(rx, rz), 1e-12);
    EXPECT_NEAR(sa.y[i], sa.y_ref[i], 1e-12);
  }
  // The face (the particles at rest on x = 0): a line through the hinge whose crossing with
  // z = 0 is the law's X at ta.
  double sxz = 0.0, szz = 0.0;
  for (std::size_t i : flap)
    if (std::abs(sa.x_ref[i]) < 1e-9 && sa.z_ref[i] > zh + 1e-9) {
      sxz += (sa.x[i] - m.axis_point[0]) * (sa.z[i] - zh);
      szz += (sa.z[i] - zh) * (sa.z[i] - zh);
    }
  ASSERT_GT(szz, 0.0);
  const double x_swl = sxz / szz * (0.0 - zh);  // x = slope * (z - zh) through the hinge
  const double stroke = m.law->position(ta - m.start);
  EXPECT_GT(std::abs(stroke), 1e-3);  // the flap is well away from its rest position
  EXPECT_NEAR(x_swl, stroke, 1e-9);
  (void)k;
  // Velocities: central differences of the two positions, against the mean of the two
  // velocities (the error is O(dt^2) of the motion's curvature).
  const double dt = tb - ta;
  for (std::size_t n = 0; n < flap.size(); n += 7) {
    const std::size_t i = flap[n];
    std::size_t j = 0;
    while (sb.id[j] != sa.id[i]) ++j;
    const double fx = (sb.x[j] - sa.x[i]) / dt, fz = (sb.z[j] - sa.z[i]) / dt;
    EXPECT_NEAR(0.5 * (sa.vx[i] + sb.vx[j]), fx, 1e-6);
    EXPECT_NEAR(0.5 * (sa.vz[i] + sb.vz[j]), fz, 1e-6);
    // mDBC normal: perpendicular to the turned face, as at rest.
    const double fxd = sxz / szz, n2 = std::hypot(sa.nx[i], sa.nz[i]);
    if (n2 > 0) {
      EXPECT_NEAR((sa.nx[i] * fxd + sa.nz[i]) / (n2 * std::hypot(fxd, 1.0)), 0.0, 1e-9);
    }
  }
}

// <mvrot> and <mvrotsinu> (DualSPHysics motions about the axis axisp1 -> axisp2): read in
// radians, and after a few steps every particle of the mk has turned about the axis by the
// motion's angle (measured by atan2 of its position about the axis, against its rest position).
TEST(TurningMotions, MvrotAndMvrotsinuTurnAboutTheirAxis) {
  struct M {
    std::string xml;
    double (*angle)(double t);
  } motions[] = {
      {R"(<mvrot id="1" anglesunits="degrees"><vel ang="30" />
          <axisp1 x="-0.1" y="0" z="0.5" /><axisp2 x="-0.1" y="1" z="0.5" /></mvrot>)",
       [](double t) { return 30.0 * std::numbers::pi / 180.0 * t; }},
      {R"(<mvrotsinu id="1" anglesunits="radians"><freq v="2" /><ampl v="0.2" /><phase v="0.3" />
          <axisp1 x="-0.1" y="0" z="0.5" /><axisp2 x="-0.1" y="1" z="0.5" /></mvrotsinu>)",
       [](double t) {
         return 0.2 * (std::sin(2.0 * std::numbers::pi * 2.0 * t + 0.3) - std::sin(0.3));
       }},
  };
  for (const M& mo : motions) {
    SCOPED_TRACE(mo.xml);
    CaseText t = tank("");
    t.special = "";
    t.casedef_extra =
        R"(<motion><objreal ref="10"><begin mov="1" start="0" />)" + mo.xml + "</objreal></motion>";
    const Case c = t.read();
    ASSERT_EQ(c.motions.size(), 1u);
    const Motion& m = c.motions[0];
    EXPECT_TRUE(m.turns);
    EXPECT_NEAR(m.axis_dir[1], 1.0, 1e-12);
    Simulation sim(c, SimulationOptions{2});
    while (sim.time() < 0.1) sim.step();
    const double a = mo.angle(sim.time());
    EXPECT_GT(std::abs(a), 0.01);
    const ParticleState& s = sim.state();
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.motion[i] < 0) continue;
      const double rx = s.x_ref[i] + 0.1, rz = s.z_ref[i] - 0.5;
      const double px = s.x[i] + 0.1, pz = s.z[i] - 0.5;
      if (std::hypot(rx, rz) < 1e-6) continue;
      EXPECT_NEAR(std::hypot(px, pz), std::hypot(rx, rz), 1e-12);
      // Right-handed about +y: x' = x cos a + z sin a, z' = -x sin a + z cos a, so the turn
      // from (rx, rz) to (px, pz) is atan2(rz, rx) - atan2(pz, px).
      double d = std::atan2(rz, rx) - std::atan2(pz, px);
      d = std::remainder(d, 2.0 * std::numbers::pi);
      EXPECT_NEAR(d, a, 1e-9);
      ++n;
    }
    EXPECT_GT(n, 10u);
  }
}

TEST(WavePaddles, BadInputIsRefusedNamingTheElement) {
  expect_refusals(
      {
          {R"(<piston_spectrum><mkbound value="10" /><depth value="0.5" /><spectrum value="bretschneider" />
          <waveheight value="0.05" /><waveperiod value="1.2" /></piston_spectrum>)",
           "expected jonswap or pierson-moskowitz"},
          {R"(<piston_spectrum><mkbound value="10" /><depth value="0.5" /><spectrum value="jonswap" />
          <waveheight value="0.05" /><waveperiod value="1.2" />
          <serieini value="3" autofit="true" /></piston_spectrum>)",
           "autofit"},
          {R"(<flap><mkbound value="10" /><depth value="0.5" /><flapaxis0 x="0" y="0" z="0" />
          <flapaxis1 x="0" y="0" z="0" /><waveheight value="0.05" /><waveperiod value="1.2" /></flap>)",
           "flapaxis1 equals flapaxis0"},
          {R"(<flap><mkbound value="10" /><depth value="0.5" /><variabledraft value="-0.6" />
          <flapaxis0 x="0" y="0" z="0" /><flapaxis1 x="0" y="1" z="0" />
          <waveheight value="0.05" /><waveperiod value="1.2" /></flap>)",
           "above the still water"},
          {R"(<piston_solitary><mkbound value="10" /><theory value="4" /><depth value="0.5" />
          <waveheight value="0.1" /></piston_solitary>)",
           "<theory>"},
          {R"(<flap><mkbound value="10" /><depth value="0.5" /><waveorder value="3" />
          <flapaxis0 x="0" y="0" z="0" /><flapaxis1 x="0" y="1" z="0" />
          <waveheight value="0.05" /><waveperiod value="1.2" /></flap>)",
           "waveorder must be 1 or 2"},
          {R"(<piston_wavemaker><mkbound value="10" /></piston_wavemaker>)", "not supported"},
      },
      [](const std::string& p) { return tank(p).read(); });
}

// <mvcir>, <mvcirace>, <mvcirsinu> (DualSPHysics JMotionMovCir*): a translation that carries
// the point <ref> round the axis; the boundary keeps its orientation. Expected by hand: ref
// (0.2, 0, 0.5) about the +y axis through (0.1, 0, 0.5), so r0 = (0.1, 0, 0) and, right-handed
// about +y, r(a) = (0.1 cos a, 0, -0.1 sin a): the displacement r(a) - r0 and the velocity
// a' (-0.1 sin a, 0, -0.1 cos a).
TEST(CircularMotions, CarryTheBoundaryRoundTheAxisWithoutTurningIt) {
  const double deg = std::numbers::pi / 180.0;
  struct M {
    std::string law;
    double t;
    double a, rate;  // the angle [rad] and its rate [rad/s] at t, by hand
  } motions[] = {
      {R"(<mvcir id="1" anglesunits="degrees"><vel ang="90" />)", 1.0, 90.0 * deg, 90.0 * deg},
      {R"(<mvcirace id="1" anglesunits="radians"><ace ang="2" /><velini ang="0.5" />)", 0.5,
       0.5 * 0.5 + 0.5 * 2.0 * 0.25, 0.5 + 2.0 * 0.5},
      {R"(<mvcirsinu id="1" anglesunits="radians"><freq v="2" /><ampl v="0.3" /><phase v="0.2" />)",
       0.1, 0.3 * (std::sin(2.0 * std::numbers::pi * 2.0 * 0.1 + 0.2) - std::sin(0.2)),
       0.3 * 2.0 * std::numbers::pi * 2.0 * std::cos(2.0 * std::numbers::pi * 2.0 * 0.1 + 0.2)},
  };
  for (const M& mo : motions) {
    SCOPED_TRACE(mo.law);
    CaseText t = tank("");
    t.special = "";
    const std::string kind = mo.law.substr(1, mo.law.find(' ') - 1);
    t.casedef_extra = R"(<motion><objreal ref="10"><begin mov="1" start="0" />)" + mo.law +
                      R"(<ref x="0.2" y="0" z="0.5" /><axisp1 x="0.1" y="0" z="0.5" />
        <axisp2 x="0.1" y="1" z="0.5" /></)" +
                      kind + "></objreal></motion>";
    const Case c = t.read();
    ASSERT_EQ(c.motions.size(), 1u);
    EXPECT_FALSE(c.motions[0].turns);
    const MotionSample s = sample_motion(c.motions[0], mo.t);
    EXPECT_NEAR(s.displacement[0], 0.1 * std::cos(mo.a) - 0.1, 1e-12);
    EXPECT_NEAR(s.displacement[1], 0.0, 1e-12);
    EXPECT_NEAR(s.displacement[2], -0.1 * std::sin(mo.a), 1e-12);
    EXPECT_NEAR(s.velocity[0], -0.1 * std::sin(mo.a) * mo.rate, 1e-12);
    EXPECT_NEAR(s.velocity[2], -0.1 * std::cos(mo.a) * mo.rate, 1e-12);
    EXPECT_NEAR(s.rotation.w, 1.0, 1e-15);  // no turn
    // In a run every particle of the mk moves by the same vector (no turn).
    Simulation sim(c, SimulationOptions{2});
    while (sim.time() < 0.05) sim.step();
    const MotionSample now = sample_motion(c.motions[0], sim.time());
    const ParticleState& st = sim.state();
    std::size_t n = 0;
    for (std::size_t i = 0; i < st.size(); ++i) {
      if (st.motion[i] < 0) continue;
      EXPECT_NEAR(st.x[i] - st.x_ref[i], now.displacement[0], 1e-12);
      EXPECT_NEAR(st.z[i] - st.z_ref[i], now.displacement[2], 1e-12);
      ++n;
    }
    EXPECT_GT(n, 0u);
  }
  // Without its <ref>: refused naming the movement (in a chain, and mvcirace without
  // <velini>, are test_motion_chain.cpp's).
  const std::pair<std::string, std::string> bad[] = {
      {R"(<mvcir id="1" anglesunits="degrees"><vel ang="90" />
        <axisp1 x="0.1" y="0" z="0.5" /><axisp2 x="0.1" y="1" z="0.5" /></mvcir>)",
       "ref"},
  };
  for (const auto& [xml, says] : bad) {
    SCOPED_TRACE(xml);
    CaseText t = tank("");
    t.special = "";
    t.casedef_extra =
        R"(<motion><objreal ref="10"><begin mov="1" start="0" />)" + xml + "</objreal></motion>";
    try {
      (void)t.read();
      ADD_FAILURE() << "accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("test.xml:"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace wavetank::solver::test
