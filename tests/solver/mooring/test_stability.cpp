// The dtM stability limit: the closed form of the semi-implicit Euler scheme for a damped
// oscillator (Jury conditions on its 2x2 amplification matrix), the refusal of a dtM above
// the limit, and a demonstration on the lumped chain that the limit is where growth starts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "helpers.hpp"
#include "wavetank/solver/mooring/stability.hpp"

namespace {

using namespace mooring_test;

// Spectral radius of the semi-implicit Euler step for x'' = -w^2 x - 2 z w x', computed
// directly from the amplification matrix [[1 - (wh)^2, h (1 - 2 z w h)], [-w^2 h, 1 - 2 z w h]]
// (an independent check of the closed form).
double spectral_radius(double w, double z, double h) {
  const double a = 1.0 - w * w * h * h, b = h * (1.0 - 2.0 * z * w * h);
  const double c = -w * w * h, d = 1.0 - 2.0 * z * w * h;
  const double tr = a + d, det = a * d - b * c;
  const double disc = tr * tr / 4.0 - det;
  if (disc >= 0.0)
    return std::max(std::abs(tr / 2.0 + std::sqrt(disc)), std::abs(tr / 2.0 - std::sqrt(disc)));
  return std::sqrt(det);
}

TEST(MooringStability, ClosedFormIsWhereTheAmplificationReachesOne) {
  for (double z : {0.0, 0.3, 0.8, 1.0, 5.0, 140.0}) {
    const double w = 1000.0;
    const double h = mr::symplectic_euler_limit(w, z);
    EXPECT_LE(spectral_radius(w, z, 0.999 * h), 1.0 + 1e-12) << "zeta " << z;
    EXPECT_GT(spectral_radius(w, z, 1.001 * h), 1.0) << "zeta " << z;
  }
  EXPECT_NEAR(mr::symplectic_euler_limit(100.0, 0.0), 0.02, 1e-15);  // 2 / omega
}

TEST(MooringStability, SeedLineLimitFromTheAxialWaveSpeed) {
  // The seed's line (EA = 4995 N, w = 0.77 g/m, L = 7.5 cm, N = 5, BA = -0.8):
  // omega = (2N/L) sqrt(EA/w) = 3.396e5 rad/s, zeta = 0.8, limit = 2/((sqrt(1.64)+0.8) omega).
  mr::MooringEnvironment env = deep_env();
  mr::LineConfig l;
  l.props.ea = 4995.0;
  l.props.mass_per_length = 0.00077;
  l.props.diameter = 0.002;
  l.props.length = 0.075;
  l.props.segments = 5;
  l.anchor = {0, 0, -0.1};
  l.fairlead = {0, 0, -0.0368};
  const double ba = 0.8 * 0.015 * std::sqrt(4995.0 * 0.00077);
  const mr::LineStability s = mr::line_stability(l, env, ba, -100.0);
  const double omega = 2.0 * 5 / 0.075 * std::sqrt(4995.0 / 0.00077);
  EXPECT_NEAR(s.omega_axial, omega, 1e-9 * omega);
  EXPECT_NEAR(s.zeta_axial, 0.8, 1e-12);
  EXPECT_NEAR(s.dt_limit, 2.0 / ((std::sqrt(1.64) + 0.8) * omega), 1e-18);
  EXPECT_GT(s.dt_limit, 1e-6);  // the seed's dtM = 1e-6 s is stable
  // Taken literally as EA (REFERENCE.md), 1.59e9 N needs a step far below 1e-6 s.
  l.props.ea = 1.59e9;
  const double ba2 = 0.8 * 0.015 * std::sqrt(1.59e9 * 0.00077);
  EXPECT_LT(mr::line_stability(l, env, ba2, -100.0).dt_limit, 1e-8);
}

TEST(MooringStability, DtMAboveTheLimitIsRefusedWithBothValues) {
  mr::MooringEnvironment env = deep_env();
  env.dt_m_auto = false;
  const mr::LineProperties p = neutral_line(100.0, 1.0, 20);
  auto cfg = single_line(env, p, {0, 0, 0}, {1.01, 0, 0});
  const double limit = mr::MooringSystem(cfg, {false}).stability().limit;
  cfg.env.dt_m = 1.01 * limit;
  try {
    mr::MooringSystem sys(cfg);
    FAIL() << "dtM above the limit was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("dtM"), std::string::npos) << msg;
    EXPECT_NE(msg.find("stability limit"), std::string::npos) << msg;
  }
  cfg.env.dt_m = 0.99 * limit;
  EXPECT_NO_THROW(mr::MooringSystem sys(cfg));
  // auto: dtM becomes half the limit.
  cfg.env.dt_m_auto = true;
  cfg.env.dt_m = 1.0;
  EXPECT_NEAR(mr::MooringSystem(cfg).dt_m(), 0.5 * limit, 1e-15);
}

// Runs a taut 20-segment chain from a tiny highest-mode perturbation at h = factor * limit,
// with the check off, and returns the growth of the largest node displacement.
double growth(double factor, double ba) {
  mr::MooringEnvironment env = deep_env();
  env.dt_m_auto = false;
  mr::LineProperties p = neutral_line(100.0, 1.0, 20);
  p.ba = ba;
  auto cfg = single_line(env, p, {0, 0, 0}, {1.01, 0, 0});
  cfg.env.dt_m = 1.0;
  mr::MooringSystem probe(cfg, {false});
  cfg.env.dt_m = factor * probe.stability().limit;
  mr::MooringSystem sys(cfg, {false});
  mr::Line& line = sys.line(0);
  std::vector<Vec3> r = line.positions(), v(r.size(), Vec3{});
  const std::vector<Vec3> r_eq = r;
  for (int i = 1; i < 20; ++i) r[i][0] += 1e-9 * ((i % 2) ? 1.0 : -1.0);
  line.set_state(r, v);
  const auto poses = rest_pose(cfg);
  double amp = 0.0;
  for (int k = 0; k < 4000 && amp < 1e-5; ++k) {  // stop once grown 1e4 times
    sys.step(k * cfg.env.dt_m, cfg.env.dt_m, poses);
    for (int i = 1; i < 20; ++i) amp = std::max(amp, std::abs(line.positions()[i][0] - r_eq[i][0]));
  }
  return amp / 1e-9;
}

TEST(MooringStability, TheChainGrowsJustAboveTheLimitAndNotBelow) {
  // Below the limit the amplitude stays bounded (the scheme's invariant ellipse stretches the
  // displacement by up to 1/sqrt(1 - (omega h / 2)^2) ~ 3.2 at 0.95); above it grows 1e4 times.
  EXPECT_LT(growth(0.95, 0.0), 10.0);
  EXPECT_GT(growth(1.05, 0.0), 1e3);
  EXPECT_LT(growth(0.95, -0.8), 10.0);
  EXPECT_GT(growth(1.05, -0.8), 1e3);
}

// A light free point (0.1 kg) between two taut single-segment lines, one to an anchor and one
// to a body: no interior node, so the lines set no limit, and the point's own oscillator is
// the only integrated mode, exactly: along the lines omega^2 = (k_1 + k_2) / (M + w l / 2 x 2)
// (Cat = 0: no added mass along them), damped by BA_1/l + BA_2/l.
mr::MooringConfig light_point(double ba) {
  mr::MooringEnvironment env = deep_env();
  mr::LineProperties p = neutral_line(1.0e5, 1.0, 1);
  p.ba = ba;
  auto cfg = single_line(env, p, {0.0, 0.0, 0.0}, {2.02, 0.0, 0.0});
  cfg.points.push_back({"buoy", {1.01, 0.0, 0.0}, false, 0.1, 0.0, 0.0, 0.0});
  mr::LineConfig a = cfg.lines[0], b = cfg.lines[0];
  a.fairlead_point = 0;
  b.name = "line 1";
  b.anchor_point = 0;
  cfg.lines = {a, b};
  return cfg;
}

// Growth of the point's displacement from a 1e-9 m kick along the lines, stepped at
// h = factor x the point's reported limit (the check off).
double point_growth(double factor, double ba) {
  mr::MooringConfig cfg = light_point(ba);
  cfg.env.dt_m_auto = false;
  cfg.env.dt_m = 1.0;
  const double limit = mr::MooringSystem(cfg, {false}).stability().points.at(0).dt_limit;
  cfg.env.dt_m = factor * limit;
  mr::MooringSystem sys(cfg, {false});
  std::vector<double> st = sys.state();
  // The state ends with the point's position and velocity: kick its x.
  st[st.size() - 6] += 1e-9;
  sys.set_state(st);
  const auto poses = rest_pose(cfg);
  double amp = 0.0;
  for (int k = 0; k < 4000 && amp < 1e-5; ++k) {
    sys.step(k * cfg.env.dt_m, cfg.env.dt_m, poses);
    amp = std::max(amp, std::abs(sys.point_position(0)[0] - 1.01));
  }
  return amp / 1e-9;
}

TEST(MooringStability, LightPointLimitIsItsOwnOscillatorAndBindsOnSingleSegmentLines) {
  const mr::MooringConfig cfg = light_point(0.0);
  const mr::MooringSystem sys(cfg, {false});
  ASSERT_EQ(sys.stability().points.size(), 1u);
  const mr::PointStability& ps = sys.stability().points[0];
  const double w = cfg.lines[0].props.mass_per_length;
  const double omega = std::sqrt(2.0e5 / (0.1 + w));  // k1 + k2 on M + two half-segments
  EXPECT_NEAR(ps.omega, omega, 1e-9 * omega);
  EXPECT_NEAR(ps.dt_limit, 2.0 / omega, 1e-9 / omega);
  EXPECT_NEAR(sys.stability().limit, ps.dt_limit, 0.0);  // the lines have no interior node
  // Brute force: just below the limit the kick stays bounded, just above it grows, with and
  // without the lines' internal damping.
  EXPECT_LT(point_growth(0.95, 0.0), 10.0);
  EXPECT_GT(point_growth(1.05, 0.0), 1e3);
  EXPECT_LT(point_growth(0.95, -0.8), 10.0);
  EXPECT_GT(point_growth(1.05, -0.8), 1e3);
}

TEST(MooringStability, LightPointThatBlewUpIsNowSteppedBelowItsLimitOrRefused) {
  // dtM = 10 ms, 6.7 times the point's limit: before the point had a limit, auto dtM kept it
  // (the lines gave none) and the point blew up.
  mr::MooringConfig cfg = light_point(-0.8);
  cfg.env.dt_m = 1e-2;
  EXPECT_GT(point_growth(1e-2 / mr::MooringSystem(cfg, {false}).stability().limit, -0.8), 1e3);
  // auto: dtM = half the point's limit, and the kicked point stays put.
  cfg.env.dt_m_auto = true;
  mr::MooringSystem sys(cfg);
  EXPECT_NEAR(sys.dt_m(), 0.5 * sys.stability().points[0].dt_limit, 1e-18);
  std::vector<double> st = sys.state();
  st[st.size() - 6] += 1e-6;
  sys.set_state(st);
  for (int k = 0; k < 200; ++k) sys.step(k * 1e-2, 1e-2, rest_pose(cfg));
  EXPECT_LT(std::abs(sys.point_position(0)[0] - 1.01), 1e-6);
  // A fixed dtM above it is refused, naming the point and the limit.
  cfg.env.dt_m_auto = false;
  try {
    mr::MooringSystem refused(cfg);
    ADD_FAILURE() << "dtM above the point's limit was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("connection point buoy"), std::string::npos) << msg;
    EXPECT_NE(msg.find("stability limit"), std::string::npos) << msg;
    EXPECT_NE(msg.find("dtM = 0.01 s"), std::string::npos) << msg;
  }
}

TEST(MooringStability, PointOnMultiSegmentLinesDoesNotLowerTheLinesLimit) {
  // With interior nodes, the point's bound 2 sum k / (M + sum m) is a mediant of the lines'
  // 2 k / m (stability.hpp): never below their limit, whatever the point's mass.
  for (const double mass : {0.0, 1e-3, 10.0}) {
    mr::MooringConfig cfg = light_point(0.0);
    cfg.points[0].mass = mass;
    cfg.lines[0].props.segments = 4;
    cfg.lines[1].props.segments = 7;
    cfg.lines[1].props.ea = 3.0e5;
    const mr::MooringSystem sys(cfg, {false});
    const double lines =
        std::min(sys.stability().lines[0].dt_limit, sys.stability().lines[1].dt_limit);
    EXPECT_GE(sys.stability().points[0].dt_limit, lines) << "M = " << mass << " kg";
  }
}

TEST(MooringStability, PointDragAboveTheExplicitLimitIsRefusedBeforeItBlowsUp) {
  // A 10 g point with a 1 m^2 drag area thrown at 10 m/s: h rho_w CdA |v| / m is far above 2
  // at dtM = 0.5 ms (below the point's stiffness limit, 0.93 ms), so the explicit update of
  // its velocity overshoots each step and grows.
  mr::MooringConfig cfg = light_point(0.0);
  cfg.points[0].mass = 0.01;
  cfg.points[0].cda = 1.0;
  cfg.lines[0].props.length = cfg.lines[1].props.length = 1.5;  // slack: drag alone
  cfg.env.dt_m_auto = false;
  cfg.env.dt_m = 5e-4;
  auto thrown = [&](mr::MooringSystem& sys) {
    std::vector<double> st = sys.state();
    st[st.size() - 2] = 10.0;  // v_y
    sys.set_state(st);
  };
  {
    mr::MooringSystem sys(cfg, {false});  // the check off: it blows up
    thrown(sys);
    double v = 10.0;
    for (int k = 0; k < 5 && std::isfinite(v) && v < 1e6; ++k) {
      sys.step(k * 5e-4, 5e-4, rest_pose(cfg));
      v = std::abs(sys.point_velocity(0)[1]);
    }
    EXPECT_TRUE(!std::isfinite(v) || v > 1e6) << v;
  }
  mr::MooringSystem sys(cfg);
  thrown(sys);
  try {
    sys.step(0.0, 5e-4, rest_pose(cfg));
    ADD_FAILURE() << "the unstable drag step was taken";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("connection point buoy"), std::string::npos) << msg;
    EXPECT_NE(msg.find("reduce dtM"), std::string::npos) << msg;
  }
  // At dtM = 1 us (h rho_w CdA |v| / m = 0.35) the drag slows the point down, no overshoot.
  cfg.env.dt_m = 1e-6;
  mr::MooringSystem slow(cfg);
  thrown(slow);
  slow.step(0.0, 1e-4, rest_pose(cfg));
  const double v1 = slow.point_velocity(0)[1];
  EXPECT_GT(v1, 0.0);
  EXPECT_LT(v1, 10.0);
}

}  // namespace
