// Line statics and dynamics against closed-form results of the lumped chain:
//  - a vertical line under its own wet weight between two points: T_top - T_bottom = w L and,
//    from the stretched length, T_bottom = EA (Z/L - 1) - w L / 2 (elastic bar under its
//    own weight; the lumped chain gives the same exactly);
//  - axial free vibration of a taut chain with fixed ends: omega_j = 2 sqrt(k/m) sin(j pi/2N),
//    k = EA/l, m = w l (e.g. Meirovitch, "Elements of Vibration Analysis", the fixed-fixed
//    spring-mass chain); one interior node: omega = sqrt(2k/m);
//  - energy decay of a mode with internal damping: E(t + T_d) / E(t) = exp(-2 zeta omega T_d),
//    zeta_j = (BA/l) omega_j / (2k); with BA = -zeta0 (MoorDyn) zeta_j = zeta0 sin(j pi/2N);
//  - a line lying on the seabed: at rest, the seabed carries the interior nodes' wet weight.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "helpers.hpp"
#include "wavetank/solver/mooring/line.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"

namespace {

using namespace mooring_test;

TEST(MooringLine, VerticalLineCarriesItsWetWeight) {
  mr::MooringEnvironment env = deep_env();
  env.tmax_ic = 30.0;
  env.dt_ic = 0.5;
  env.thresh_ic = 1e-7;
  mr::LineProperties p;
  p.ea = 200.0;
  p.diameter = 0.004;
  p.mass_per_length = 0.1;
  p.length = 0.99;
  p.segments = 10;
  p.ba = -0.8;
  mr::MooringSystem sys(single_line(env, p, {0.0, 0.0, -1.0}, {0.0, 0.0, 0.0}));
  ASSERT_TRUE(sys.relax().static_converged);
  const double area = std::numbers::pi / 4.0 * p.diameter * p.diameter;
  const double w = (p.mass_per_length - 1000.0 * area) * 9.81;  // wet weight [N/m]
  const double l = p.length / p.segments;
  const auto t = sys.tensions()[0];
  // The lumped bar: the segments' stretches add up to span - L, so their mean tension is
  // EA (1/L - 1); each interior node's weight w l is the step between its two segments.
  // MoorDyn's end tensions are those of the end segments:
  EXPECT_NEAR(t.fairlead - t.anchor, w * (p.length - l), 1e-6);
  EXPECT_NEAR(t.anchor, p.ea * (1.0 / p.length - 1.0) - 0.5 * w * (p.length - l), 1e-6);
  // and the net forces on the end nodes add their half-segment weights w l / 2.
  const double net_f = mag(t.fairlead_force), net_a = mag(t.anchor_force);
  EXPECT_NEAR(net_f - net_a, w * p.length, 1e-6);
  EXPECT_NEAR(net_a, p.ea * (1.0 / p.length - 1.0) - 0.5 * w * p.length, 1e-6);
  // The force on the body points down, along the line.
  EXPECT_NEAR(sys.line(0).fairlead_force()[0], 0.0, 1e-9);
  EXPECT_LT(sys.line(0).fairlead_force()[2], 0.0);
}

// A taut, weightless, drag-free line along x: anchor at 0, fairlead at L (1 + strain).
struct TautLine {
  mr::MooringEnvironment env = deep_env();
  mr::LineConfig cfg;
  TautLine(int n, double ba) {
    cfg.name = "taut";
    cfg.props = neutral_line(100.0, 1.0, n);
    cfg.props.ba = ba;
    cfg.anchor = {0.0, 0.0, 0.0};
    cfg.fairlead = {1.01, 0.0, 0.0};
  }
  double k() const { return cfg.props.ea / (cfg.props.length / cfg.props.segments); }
  double m() const { return cfg.props.mass_per_length * cfg.props.length / cfg.props.segments; }
};

// Sets the interior nodes to the axial mode shape delta sin(j pi i / N) about equilibrium.
void set_mode(mr::Line& line, int j, double delta) {
  const int n = line.segments();
  std::vector<Vec3> r = line.positions(), v(r.size(), Vec3{});
  for (int i = 1; i < n; ++i) r[i][0] += delta * std::sin(j * std::numbers::pi * i / n);
  line.set_state(r, v);
}

double oscillation_energy(const mr::Line& line, double m, double k, double l_eq) {
  double e = 0.0;
  const auto& r = line.positions();
  const auto& v = line.velocities();
  for (std::size_t i = 1; i + 1 < r.size(); ++i)
    e += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const double d =
        std::hypot(r[i + 1][0] - r[i][0], r[i + 1][1] - r[i][1], r[i + 1][2] - r[i][2]) - l_eq;
    e += 0.5 * k * d * d;
  }
  return e;
}

// Period of node `node`'s axial motion from its upward zero crossings (linear interpolation).
double measured_period(mr::Line& line, int node, double h, int steps) {
  const Vec3 fair = line.positions().back();
  const double x_eq =
      line.config().anchor[0] + (fair[0] - line.config().anchor[0]) * node / line.segments();
  std::vector<double> crossings;
  double prev = line.positions()[node][0] - x_eq;
  for (int s = 1; s <= steps; ++s) {
    line.advance(h, fair, Vec3{});
    const double cur = line.positions()[node][0] - x_eq;
    if (prev < 0.0 && cur >= 0.0) crossings.push_back((s - 1 + prev / (prev - cur)) * h);
    prev = cur;
  }
  if (crossings.size() < 3) return 0.0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(MooringLine, AxialFrequencyOfOneInteriorNode) {
  TautLine t(2, 0.0);
  mr::Line line(t.cfg, t.env);
  set_mode(line, 1, 1e-4);
  const double omega = std::sqrt(2.0 * t.k() / t.m());  // two springs k on one mass m
  const double h = 0.02 / omega;
  const double period =
      measured_period(line, 1, h, static_cast<int>(20 * 2 * std::numbers::pi / 0.02));
  EXPECT_NEAR(period, 2.0 * std::numbers::pi / omega, 1e-3 * 2.0 * std::numbers::pi / omega);
}

TEST(MooringLine, AxialFrequencyOfTheFundamentalChainMode) {
  TautLine t(5, 0.0);
  mr::Line line(t.cfg, t.env);
  set_mode(line, 1, 1e-4);
  const double omega = 2.0 * std::sqrt(t.k() / t.m()) * std::sin(std::numbers::pi / 10.0);
  const double h = 0.01 / omega;
  const double period =
      measured_period(line, 2, h, static_cast<int>(10 * 2 * std::numbers::pi / 0.01));
  EXPECT_NEAR(period, 2.0 * std::numbers::pi / omega, 1e-3 * 2.0 * std::numbers::pi / omega);
}

TEST(MooringLine, InternalDampingDecaysTheModeEnergyAtTheTheoreticalRate) {
  const int n = 10, j = n - 1;
  const double zeta0 = 0.1;
  TautLine t(n, -zeta0);  // BA given as -zeta (MoorDyn's convention)
  mr::Line line(t.cfg, t.env);
  const double s = std::sin(j * std::numbers::pi / (2.0 * n));
  const double omega = 2.0 * std::sqrt(t.k() / t.m()) * s;
  const double zeta = zeta0 * s;
  const double td = 2.0 * std::numbers::pi / (omega * std::sqrt(1.0 - zeta * zeta));
  set_mode(line, j, 1e-5);
  const double l_eq = 1.01 / n;
  const double e0 = oscillation_energy(line, t.m(), t.k(), l_eq);
  const int steps_per_period = 4000;
  const double h = td / steps_per_period;
  const Vec3 fair = line.positions().back();
  for (int s2 = 0; s2 < 3 * steps_per_period; ++s2) line.advance(h, fair, Vec3{});
  const double e3 = oscillation_energy(line, t.m(), t.k(), l_eq);
  const double expected = -2.0 * zeta * omega * 3.0 * td;  // ln(E(3 T_d) / E(0))
  EXPECT_NEAR(std::log(e3 / e0), expected, 0.02 * std::abs(expected));
  // Without damping the same mode keeps its energy (the scheme adds none).
  TautLine t0(n, 0.0);
  mr::Line undamped(t0.cfg, t0.env);
  set_mode(undamped, j, 1e-5);
  const double u0 = oscillation_energy(undamped, t0.m(), t0.k(), l_eq);
  for (int s2 = 0; s2 < 3 * steps_per_period; ++s2) undamped.advance(h, fair, Vec3{});
  EXPECT_NEAR(oscillation_energy(undamped, t0.m(), t0.k(), l_eq) / u0, 1.0, 0.01);
}

TEST(MooringLine, LineOnTheSeabedRestsOnIt) {
  mr::MooringEnvironment env = deep_env();
  env.free_surface = 0.0;
  env.water_depth = 1.0;  // seabed at z = -1 m
  env.tmax_ic = 10.0;
  env.dt_ic = 0.5;
  env.thresh_ic = 1e-6;
  mr::LineProperties p;
  p.ea = 1e4;
  p.diameter = 0.01;
  p.mass_per_length = 1.0;
  p.length = 1.0;
  p.segments = 10;
  p.ba = -0.8;
  mr::MooringSystem sys(single_line(env, p, {0.0, 0.0, -1.0}, {1.0, 0.0, -1.0}));
  EXPECT_TRUE(sys.stability().lines[0].may_touch_seabed);
  sys.relax();
  const mr::Line& line = sys.line(0);
  const double area = std::numbers::pi / 4.0 * p.diameter * p.diameter;
  const double w = (p.mass_per_length - 1000.0 * area) * 9.81;
  double bed = 0.0, vz = 0.0;
  for (int i = 1; i < p.segments; ++i) {
    bed += line.seabed_force()[i][2];
    vz = std::max(vz, std::abs(line.velocities()[i][2]));
    // Each interior node sinks to where kBot d l delta carries its wet weight w l.
    EXPECT_NEAR(line.positions()[i][2], -1.0 - w / (env.k_bot * p.diameter), 1e-6);
  }
  EXPECT_NEAR(bed, w * (p.length - p.length / p.segments), 1e-3 * w * p.length);
  EXPECT_LT(vz, 1e-6);
}

TEST(MooringLine, SeabedFrictionSaturatesAtMuTimesTheNormalForce) {
  // One node pressed into the bed and sliding fast: the friction is mu |B_z| against the
  // motion (MoorDynPlus's saturated law), independent of the speed once saturated.
  mr::MooringEnvironment env = deep_env();
  env.free_surface = 0.0;
  env.water_depth = 1.0;
  env.friction_coefficient = 0.4;
  env.fric_damp = 200.0;
  mr::LineConfig cfg;
  cfg.name = "bed";
  cfg.props = neutral_line(1e3, 1.0, 2, 0.01);
  cfg.anchor = {0.0, 0.0, -1.0};
  cfg.fairlead = {1.0, 0.0, -1.0};
  mr::Line line(cfg, env);
  std::vector<Vec3> r = line.positions(), v(3, Vec3{});
  r[1][2] = -1.001;        // 1 mm into the bed
  v[1] = {0.0, 0.5, 0.0};  // sliding sideways at 0.5 m/s
  line.set_state(r, v);
  std::vector<Vec3> a;
  line.evaluate(a);
  const double normal = 1e-3 * env.k_bot * 0.01 * 0.5;  // kBot * depth * d * l
  EXPECT_NEAR(line.seabed_force()[1][2], normal, 1e-9 * normal);
  EXPECT_NEAR(line.seabed_force()[1][1], -0.4 * normal, 1e-9 * normal);
  EXPECT_NEAR(line.seabed_force()[1][0], 0.0, 1e-12);
  // Slow sliding: below saturation the force is mu fricDamp |v|.
  v[1] = {0.0, 1e-4, 0.0};
  line.set_state(r, v);
  line.evaluate(a);
  EXPECT_NEAR(line.seabed_force()[1][1], -0.4 * 200.0 * 1e-4, 1e-12);
}

// A sloped bed, z = -1 + 0.3 x - 0.2 y: a node below it is pushed along the plane's normal
// by kBot d len times its distance to the plane (computed here from the geometry), the
// friction acts along the plane against the sliding velocity, and at rest the node forces
// are minus the gradient of the line's potential energy (central differences: an independent
// code path through potential_energy()).
TEST(MooringLine, SlopedSeabedPushesAlongItsNormalAndIsTheEnergysGradient) {
  mr::MooringEnvironment env = deep_env();
  env.free_surface = 0.0;
  env.water_depth = 1.0;
  env.seabed_dzdx = 0.3;
  env.seabed_dzdy = -0.2;
  env.friction_coefficient = 0.4;
  env.fric_damp = 200.0;
  mr::LineConfig cfg;
  cfg.name = "slope";
  cfg.props = neutral_line(1e3, 1.2, 4, 0.01);
  cfg.props.mass_per_length *= 2.0;
  cfg.anchor = {0.0, 0.0, -0.9};
  cfg.fairlead = {1.0, 0.2, 0.0};
  mr::Line line(cfg, env);
  const double nn = std::sqrt(1.0 + 0.09 + 0.04);
  const Vec3 n{-0.3 / nn, 0.2 / nn, 1.0 / nn};
  auto below = [&](const Vec3& r) { return ((-1.0 + 0.3 * r[0] - 0.2 * r[1]) - r[2]) / nn; };
  std::vector<Vec3> r = line.positions(), v(5, Vec3{});
  r[1] = {0.25, 0.1, -0.95};  // 0.13 m below the bed's height there
  r[2] = {0.5, 0.0, -0.87};   // 0.02 m below
  r[3] = {0.8, 0.1, -0.6};    // above
  line.set_state(r, v);
  std::vector<Vec3> a;
  line.evaluate(a);
  const double l = 0.3;
  for (int i = 1; i <= 3; ++i) {
    const double pen = std::max(below(r[std::size_t(i)]), 0.0);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(line.seabed_force()[std::size_t(i)][c], env.k_bot * 0.01 * l * pen * n[c],
                  1e-9 * env.k_bot * 0.01 * l * 0.13)
          << "node " << i << " component " << c;
  }
  for (int i = 1; i <= 3; ++i)
    for (int c = 0; c < 3; ++c) {
      const double e = 1e-7;
      std::vector<Vec3> rp = r, rm = r;
      rp[std::size_t(i)][std::size_t(c)] += e;
      rm[std::size_t(i)][std::size_t(c)] -= e;
      mr::Line lp(cfg, env), lm(cfg, env);
      lp.set_state(rp, v);
      lm.set_state(rm, v);
      const double grad = (lp.potential_energy() - lm.potential_energy()) / (2.0 * e);
      EXPECT_NEAR(line.node_force()[std::size_t(i)][c], -grad, 1e-5 * std::max(1.0, std::abs(grad)))
          << "node " << i << " component " << c;
    }
  // Sliding along the bed at 0.5 m/s (the direction n x e_x lies in the plane): friction
  // mu |B_n| against the motion, nothing more along the normal.
  const Vec3 t0{0.0, n[2], -n[1]};  // n x (1, 0, 0)
  const Vec3 t{t0[0] / mag(t0), t0[1] / mag(t0), t0[2] / mag(t0)};
  v[1] = {0.5 * t[0], 0.5 * t[1], 0.5 * t[2]};
  line.set_state(r, v);
  line.evaluate(a);
  const double bn = env.k_bot * 0.01 * l * below(r[1]);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(line.seabed_force()[1][std::size_t(c)], bn * n[c] - 0.4 * bn * t[c], 1e-9 * bn);
}

}  // namespace
