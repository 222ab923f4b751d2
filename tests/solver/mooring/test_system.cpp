// MooringSystem as a floating body calls it: the fairlead follows the body's pose (rotation
// about the centre included), the load is the fairlead force with its moment about the
// centre, and the <start>/ramp factor scales it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "wavetank/solver/mooring/prescribed_motion.hpp"
#include "wavetank/solver/mooring/tension_csv.hpp"

namespace {

using namespace mooring_test;

TEST(MooringSystem, FairleadFollowsTheRotatedBodyAndTheMomentIsAboutItsCentre) {
  mr::MooringEnvironment env = deep_env();
  mr::LineProperties p = neutral_line(100.0, 1.0, 4);
  p.mass_per_length *= 2.0;  // some wet weight
  auto cfg = single_line(env, p, {0.0, 0.0, -1.0}, {0.1, 0.0, 0.0});
  cfg.bodies[0].centre = {0.0, 0.0, 0.0};  // the fairlead is 0.1 m from the centre along x
  mr::MooringSystem sys(cfg);
  mr::BodyPose pose;
  pose.rotation = mr::rotation_from_angles({0.0, 0.0, std::numbers::pi / 2.0});  // yaw 90 deg
  const auto loads = sys.step(0.0, 1e-3, {pose});
  const Vec3 fair = sys.line(0).positions().back();
  EXPECT_NEAR(fair[0], 0.0, 1e-12);
  EXPECT_NEAR(fair[1], 0.1, 1e-12);
  const Vec3 f = sys.line(0).fairlead_force();
  ASSERT_EQ(loads.size(), 1u);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(loads[0].force[c], f[c], 1e-12);
  // M = r x F with r = (0, 0.1, 0).
  EXPECT_NEAR(loads[0].moment[0], 0.1 * f[2], 1e-12);
  EXPECT_NEAR(loads[0].moment[1], 0.0, 1e-12);
  EXPECT_NEAR(loads[0].moment[2], -0.1 * f[0], 1e-12);
  // Moving at 1 m/s along y for one step carries the fairlead 1 mm further.
  pose.position = {0.0, 0.0, 0.0};
  pose.velocity = {0.0, 1.0, 0.0};
  sys.step(1e-3, 1e-3, {pose});
  EXPECT_NEAR(sys.line(0).positions().back()[1], 0.101, 1e-12);
}

TEST(MooringSystem, StartAndRampScaleTheLoad) {
  mr::MooringEnvironment env = deep_env();
  mr::LineProperties p = neutral_line(100.0, 1.0, 4);
  p.mass_per_length *= 2.0;
  auto cfg = single_line(env, p, {0.0, 0.0, -1.0}, {0.0, 0.0, 0.0});
  cfg.start_time = 0.01;
  cfg.ramp_time = 0.02;
  mr::MooringSystem sys(cfg);
  const auto poses = rest_pose(cfg);
  EXPECT_NEAR(sys.step(0.0, 0.005, poses)[0].force[2], 0.0, 1e-15);  // before the start
  const double half = sys.step(0.015, 0.005, poses)[0].force[2];     // t = 0.02: half ramp
  EXPECT_NEAR(half, 0.5 * sys.line(0).fairlead_force()[2], 1e-12);
  const double full = sys.step(0.035, 0.005, poses)[0].force[2];
  EXPECT_NEAR(full, sys.line(0).fairlead_force()[2], 1e-12);
}

TEST(MooringSystem, WrongNumberOfPosesIsRefused) {
  mr::MooringEnvironment env = deep_env();
  auto cfg = single_line(env, neutral_line(100.0, 1.0, 4), {0, 0, -1}, {0, 0, 0});
  mr::MooringSystem sys(cfg);
  EXPECT_THROW(sys.step(0.0, 1e-3, {}), std::invalid_argument);
  EXPECT_THROW(sys.step(0.0, -1.0, rest_pose(cfg)), std::invalid_argument);
}

TEST(MooringMotion, RotationAnglesFollowTheFixedAxesConvention) {
  // Roll 90 deg maps y to z; pitch 90 deg maps z to x; yaw 90 deg maps x to y.
  const auto rx = mr::rotation_from_angles({std::numbers::pi / 2, 0, 0});
  EXPECT_NEAR(rx[2][1], 1.0, 1e-15);
  const auto ry = mr::rotation_from_angles({0, std::numbers::pi / 2, 0});
  EXPECT_NEAR(ry[0][2], 1.0, 1e-15);
  const auto rz = mr::rotation_from_angles({0, 0, std::numbers::pi / 2});
  EXPECT_NEAR(rz[1][0], 1.0, 1e-15);
  mr::PrescribedMotion m;
  m.source = "m";
  m.t = {0.0, 1.0};
  m.displacement = {{0, 0, 0}, {0.2, 0, 0}};
  EXPECT_NEAR(mr::pose_at(m, {1, 0, 0}, 0.25).position[0], 1.05, 1e-15);
  m.displacement[0] = {0.01, 0, 0};
  EXPECT_THROW(mr::validate(m), std::invalid_argument);  // not at rest at t = 0
}

TEST(MooringSystem, TwoLinesOneBreaksAtItsBreakTensionAndStopsPulling) {
  // Two weightless, undamped 1 m lines on one body, anchored on either side at 1.01 m (strain
  // 1 %, T = EA / 100 = 1 N each). The body moves away from the first anchor at 1 mm/s: the
  // first line's tension grows as EA (1.01 + v t - 1) / 1, so it reaches its break tension
  // 1.5 N at t = 5 s; the second line's falls and never does. After the break the body feels
  // the second line alone.
  mr::MooringEnvironment env = deep_env();
  env.dt_m_auto = false;
  env.dt_m = 1e-3;
  mr::LineProperties p = neutral_line(100.0, 1.0, 2);
  p.break_tension = 1.5;
  mr::MooringConfig c = single_line(env, p, {-1.01, 0.0, 0.0}, {0.0, 0.0, 0.0});
  mr::LineConfig second = c.lines[0];
  second.name = "line 1";
  second.anchor = {1.01, 0.0, 0.0};
  c.lines.push_back(second);
  c.bodies[0].centre = {0.0, 0.0, 0.0};
  mr::MooringSystem sys(c);
  ASSERT_TRUE(sys.relax().static_converged);
  EXPECT_NEAR(sys.tensions()[0].fairlead, 1.0, 1e-9);
  EXPECT_NEAR(sys.tensions()[1].fairlead, 1.0, 1e-9);
  mr::BodyPose pose;
  pose.velocity = {1e-3, 0.0, 0.0};
  double t_break = -1.0;
  for (int k = 0; k < 8000 && t_break < 0.0; ++k) {
    pose.position = {1e-3 * k * 1e-3, 0.0, 0.0};
    sys.step(k * 1e-3, 1e-3, {pose});
    if (sys.broken(0)) t_break = (k + 1) * 1e-3;
  }
  // Quasi-static: the break within a few steps of 5 s.
  EXPECT_NEAR(t_break, 5.0, 5e-3);
  EXPECT_FALSE(sys.broken(1));
  ASSERT_FALSE(sys.warnings().empty());
  EXPECT_NE(sys.warnings().back().find("broke"), std::string::npos);
  const auto loads = sys.step(t_break, 1e-3, {pose});
  // Only the second line pulls now: its tension EA (1.01 - x - 1), towards +x (within the
  // axial oscillation of its undamped interior node, started with the motion, 3e-4 N).
  const double x = sys.line(1).positions().back()[0];
  EXPECT_NEAR(loads[0].force[0], 100.0 * (1.01 - x - 1.0), 1e-3);
  // The broken line's outputs are zero.
  EXPECT_NEAR(sys.tensions()[0].fairlead, 0.0, 0.0);
  EXPECT_NEAR(mag(sys.tensions()[0].fairlead_force), 0.0, 0.0);
}

TEST(MooringSystem, TensionCsvHasANamedColumnWithUnitForEveryValue) {
  // A line from a fixed point to a free point and a line from it to the body.
  mr::MooringEnvironment env = deep_env();
  mr::LineProperties p = neutral_line(100.0, 1.0, 4);
  p.mass_per_length *= 2.0;
  mr::MooringConfig c = single_line(env, p, {0.0, 0.0, -2.0}, {0.0, 0.0, 0.0});
  c.points.push_back({"anchor", {0.0, 0.0, -2.0}, true, 0.0, 0.0, 0.0, 0.0});
  c.points.push_back({"float", {0.0, 0.0, -1.0}, false, 0.1, 2e-4, 0.0, 0.0});
  mr::LineConfig lower = c.lines[0], upper = c.lines[0];
  lower.anchor_point = 0;
  lower.fairlead_point = 1;
  upper.name = "line 1";
  upper.anchor_point = 1;
  c.lines = {lower, upper};
  mr::MooringSystem sys(c);
  ASSERT_TRUE(sys.relax().static_converged);
  const std::string header = mr::tensions_header(sys);
  std::ostringstream row;
  mr::write_tensions_row(row, 0.5, sys);
  auto split = [](const std::string& text) {
    std::vector<std::string> v;
    std::stringstream ss(text);
    for (std::string f; std::getline(ss, f, ',');) v.push_back(f);
    return v;
  };
  const auto names = split(header), values = split(row.str());
  ASSERT_EQ(names.size(), 1u + 2u * 13u + 2u * 3u);
  ASSERT_EQ(values.size(), names.size());
  for (const std::string& n : names) EXPECT_NE(n.find(" ["), std::string::npos) << n;
  auto value = [&](const std::string& name) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return std::stod(values[k]);
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  EXPECT_NEAR(value("t [s]"), 0.5, 1e-12);
  const auto t = sys.tensions();
  EXPECT_NEAR(value("line1_fairlead_tension [N]"), t[1].fairlead, 1e-5 * t[1].fairlead);
  EXPECT_NEAR(value("line0_anchor_fz [N]"), t[0].anchor_force[2],
              1e-5 * std::abs(t[0].anchor_force[2]));
  EXPECT_NEAR(value("point1_z [m]"), sys.point_position(1)[2], 1e-5);
  EXPECT_NEAR(value("line0_broken [-]"), 0.0, 0.0);
}

// A line between two bodies (MoorDynPlus's two <vesselconnection>): both bodies are pulled.
// At rest the line is in equilibrium under the two end forces and its own weight, so the
// forces of the line on the bodies add up to its wet weight (Newton's third law on the whole
// line); with the ends at one height, symmetry splits the weight equally and the horizontal
// pulls are equal and opposite.
TEST(MooringSystem, LineBetweenTwoBodiesPullsBothAndTheirForcesCarryItsWeight) {
  mr::MooringEnvironment env = deep_env();
  mr::LineProperties p = neutral_line(1.0e6, 25.0, 20, 0.02);
  p.mass_per_length *= 3.0;  // wet weight 2 rho_w A g per metre
  mr::MooringConfig cfg;
  cfg.source = "test";
  cfg.env = env;
  // Centres 5 m above the ends, so that each moment has an arm.
  cfg.bodies = {mr::MooringBody{1, {-10.0, 0.0, 0.0}, -1.0},
                mr::MooringBody{2, {10.0, 0.0, 0.0}, -1.0}};
  mr::LineConfig l;
  l.name = "line 0";
  l.props = p;
  l.anchor = {-10.0, 0.0, -5.0};
  l.anchor_on_body = true;
  l.anchor_body_ref = 1;
  l.fairlead = {10.0, 0.0, -5.0};
  l.body_ref = 2;
  cfg.lines = {l};
  mr::MooringSystem sys(cfg);
  const mr::RelaxationReport rep = sys.relax();
  ASSERT_TRUE(rep.static_converged);
  const auto loads = sys.loads(0.0, rest_pose(cfg));
  ASSERT_EQ(loads.size(), 2u);
  const double w = sys.line(0).wet_weight_per_length() * p.length;  // [N]
  ASSERT_GT(w, 0.0);
  const Vec3& fa = loads[0].force;
  const Vec3& fb = loads[1].force;
  for (int c = 0; c < 2; ++c) EXPECT_NEAR(fa[c] + fb[c], 0.0, 1e-6 * w) << "component " << c;
  EXPECT_NEAR(fa[2] + fb[2], -w, 1e-6 * w);
  EXPECT_NEAR(fa[2], -0.5 * w, 1e-6 * w);
  EXPECT_GT(fa[0], 0.1 * w);  // body 1 is pulled towards body 2
  EXPECT_NEAR(fa[1], 0.0, 1e-9 * w);
  // The loads are the net forces on the end nodes, with their moments about each centre:
  // r x F with r = (0, 0, -5) m.
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fa[c], sys.line(0).anchor_force()[c], 1e-9 * w);
    EXPECT_NEAR(fb[c], sys.line(0).fairlead_force()[c], 1e-9 * w);
  }
  EXPECT_NEAR(loads[0].moment[1], -5.0 * fa[0], 1e-9 * w);
  EXPECT_NEAR(loads[1].moment[1], -5.0 * fb[0], 1e-9 * w);
  EXPECT_NEAR(loads[0].moment[0], 0.0, 1e-9 * w);

  // Both bodies carried 1 m along y together for one outer step: both ends follow.
  std::vector<mr::BodyPose> poses = rest_pose(cfg);
  for (mr::BodyPose& b : poses) b.velocity = {0.0, 1.0, 0.0};
  sys.step(0.0, 1e-3, poses);
  EXPECT_NEAR(sys.line(0).positions().front()[1], 1e-3, 1e-12);
  EXPECT_NEAR(sys.line(0).positions().back()[1], 1e-3, 1e-12);
  EXPECT_NEAR(sys.line(0).velocities().front()[1], 1.0, 1e-12);
}

}  // namespace
