// The static initial state (static_solve.hpp) against independent statics: the elastic
// catenary with a grounded part on a frictionless seabed, a taut line, and the convergence
// on slack, taut and grounded lines.
//
// Elastic catenary with touchdown (no seabed friction), anchor on the bed, fairlead at
// horizontal distance X and height Z above the anchor, wet weight w per length, horizontal
// tension H and fairlead vertical force V_F (grounded length L_B = L - V_F / w > 0):
//   X = L - V_F/w + (H/w) asinh(V_F/H) + H L / EA
//   Z = (H/w) [sqrt(1 + (V_F/H)^2) - 1] + V_F^2 / (2 EA w)
// (Jonkman 2007, "Dynamics modeling and loads analysis of an offshore floating wind turbine",
// NREL/TP-500-41958, sec. 4.2, the quasi-static mooring model with seabed contact; the same
// equations are MAP++'s "Theory" chapter and MoorDyn's Catenary routine, QSlines.hpp, with the
// friction coefficient CB = 0). The tension at unstretched arc length s from the anchor is
// H on the grounded part and sqrt(H^2 + (w (s - L_B))^2) above it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "helpers.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"
#include "wavetank/solver/mooring/static_solve.hpp"

namespace {

using namespace mooring_test;

struct Touchdown {
  double w, ea, length;  // wet weight [N/m], EA [N], unstretched length [m]
  double h = 0.0, vf = 0.0;
  std::array<double, 2> ends() const {
    const double r = vf / h;
    return {length - vf / w + h / w * std::asinh(r) + h * length / ea,
            h / w * (std::sqrt(1.0 + r * r) - 1.0) + vf * vf / (2.0 * ea * w)};
  }
  double grounded() const { return length - vf / w; }
  double tension(double s) const {
    return s <= grounded() ? h : std::hypot(h, w * (s - grounded()));
  }
  // Newton with a central-difference Jacobian, from the inextensible estimate.
  bool solve(double x, double z) {
    h = 0.5 * w * x;
    vf = 0.5 * w * length;
    for (int it = 0; it < 200; ++it) {
      const auto f = ends();
      const double r0 = f[0] - x, r1 = f[1] - z;
      if (std::hypot(r0, r1) < 1e-11 * length) return grounded() > 0.0;
      double j[2][2];
      for (int k = 0; k < 2; ++k) {
        Touchdown p = *this, m = *this;
        const double e = 1e-6 * (k == 0 ? h : vf);
        (k == 0 ? p.h : p.vf) += e;
        (k == 0 ? m.h : m.vf) -= e;
        const auto fp = p.ends(), fm = m.ends();
        j[0][k] = (fp[0] - fm[0]) / (2 * e);
        j[1][k] = (fp[1] - fm[1]) / (2 * e);
      }
      const double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
      double dh = -(j[1][1] * r0 - j[0][1] * r1) / det, dv = -(-j[1][0] * r0 + j[0][0] * r1) / det;
      while (h + dh <= 0.0 || vf + dv <= 0.0) dh *= 0.5, dv *= 0.5;
      h += dh;
      vf += dv;
    }
    return false;
  }
};

// The grounded chain of the MoorDyn-C reference (helpers.hpp), refined.
// (dtM auto: the refined line's stability limit is below the reference's 1e-4 s.)
mr::MooringConfig grounded_chain(int segments) {
  mr::MooringConfig c = reference_chain(segments);
  c.env.dt_m_auto = true;
  return c;
}

TEST(MooringStatic, GroundedChainMatchesTheElasticCatenaryWithTouchdown) {
  const mr::MooringConfig c = grounded_chain(200);
  mr::MooringSystem sys(c);
  const mr::RelaxationReport rep = sys.relax();
  ASSERT_TRUE(rep.static_converged)
      << rep.static_lines[0].iterations << " iterations, residual " << rep.static_residual << " N";
  EXPECT_FALSE(rep.ran);
  const mr::Line& line = sys.line(0);
  Touchdown cat{line.wet_weight_per_length(), c.lines[0].props.ea, c.lines[0].props.length};
  ASSERT_TRUE(cat.solve(55.0, 15.0)) << cat.w << " " << cat.h << " " << cat.vf;
  const double l = c.lines[0].props.length / 200;
  const mr::EndTensions t = sys.tensions()[0];
  // Fairlead: the net force on the end node is the cable's end tension sqrt(H^2 + V_F^2);
  // MoorDyn's fairlead tension (the end segment's) is the cable's tension half a segment in.
  const double tf = cat.tension(cat.length);
  EXPECT_NEAR(mag(t.fairlead_force), tf, 0.005 * tf);
  EXPECT_NEAR(t.fairlead, cat.tension(cat.length - 0.5 * l), 0.005 * tf);
  // Its components: horizontal H (towards the anchor), vertical V_F (down).
  EXPECT_NEAR(-t.fairlead_force[0], cat.h, 0.005 * cat.h);
  EXPECT_NEAR(-t.fairlead_force[2], cat.vf, 0.005 * cat.vf);
  // On the frictionless bed the grounded part carries H up to the anchor.
  EXPECT_NEAR(t.anchor, cat.h, 0.005 * cat.h);
  // Touchdown: the last node on the bed (within the seabed spring's sag) is within two
  // segments of L_B.
  int last_grounded = 0;
  for (int i = 0; i <= 200; ++i)
    if (line.positions()[std::size_t(i)][2] < -20.0 + 0.01) last_grounded = i;
  EXPECT_NEAR(last_grounded * l, cat.grounded(), 2.0 * l);
}

TEST(MooringStatic, TautLineIsStretchedUniformly) {
  // Neutrally buoyant, 1 m long between points 1.02 m apart: every segment at strain 0.02.
  mr::MooringEnvironment env = deep_env();
  mr::MooringSystem sys(single_line(env, neutral_line(300.0, 1.0, 8), {0, 0, 0}, {0.6, 0, 0.816}));
  const mr::RelaxationReport rep = sys.relax();
  ASSERT_TRUE(rep.static_converged);
  const double strain = std::hypot(0.6, 0.816) - 1.0;
  const mr::EndTensions t = sys.tensions()[0];
  EXPECT_NEAR(t.fairlead, 300.0 * strain, 1e-9 * 300.0);
  EXPECT_NEAR(t.anchor, 300.0 * strain, 1e-9 * 300.0);
  for (double s : sys.line(0).segment_force()) EXPECT_NEAR(s, 300.0 * strain, 1e-9 * 300.0);
}

TEST(MooringStatic, ConvergesOnSlackTautAndGroundedLinesAndReportsTheResidual) {
  // Slack: a heavy line twice as long as its span hanging in deep water; grounded: the chain
  // with 20 segments; taut: the chain pulled 2 m beyond its length.
  mr::MooringConfig slack =
      single_line(deep_env(), neutral_line(1e4, 2.0, 30), {0, 0, 0}, {1.0, 0.0, 0.0});
  slack.lines[0].props.mass_per_length *= 3.0;
  mr::MooringConfig grounded = grounded_chain(20);
  mr::MooringConfig taut = grounded_chain(20);
  taut.lines[0].fairlead = {0.0, 0.0, -5.0};
  taut.lines[0].anchor = {-std::sqrt(62.0 * 62.0 - 15.0 * 15.0), 0.0, -20.0};
  taut.bodies[0].centre = taut.lines[0].fairlead;
  for (const mr::MooringConfig* c : {&slack, &grounded, &taut}) {
    mr::MooringSystem sys(*c);
    const mr::RelaxationReport rep = sys.relax();
    ASSERT_TRUE(rep.static_converged);
    const mr::StaticResult& s = rep.static_lines[0];
    EXPECT_LT(s.iterations, 200);
    // The reported residual is the largest interior node force of the state left behind.
    double worst = 0.0;
    const auto& f = sys.line(0).node_force();
    for (std::size_t i = 1; i + 1 < f.size(); ++i) worst = std::max(worst, mag(f[i]));
    EXPECT_NEAR(s.residual, worst, 1e-12 * s.scale + 1e-300);
    EXPECT_LE(s.residual, 1e-9 * s.scale + 1e-9);
  }
}

TEST(MooringStatic, AFailedSolveFallsBackToTheDynamicRelaxationAndSaysSo) {
  mr::MooringConfig c = grounded_chain(20);
  c.env.tmax_ic = 2.0;
  c.env.dt_ic = 1.0;
  mr::MooringOptions opt;
  opt.static_solve.max_iterations = 1;  // cannot converge from the straight line in one step
  mr::MooringSystem sys(c, opt);
  const mr::RelaxationReport rep = sys.relax();
  EXPECT_FALSE(rep.static_converged);
  EXPECT_TRUE(rep.ran);
  EXPECT_NEAR(rep.time, 2.0, 1e-12);
  ASSERT_FALSE(sys.warnings().empty());
  EXPECT_NE(sys.warnings().back().find("static solve did not converge"), std::string::npos);
  EXPECT_NE(sys.warnings().back().find("dynamic relaxation follows"), std::string::npos);
}

TEST(MooringStatic, WeightHangingOnAFreePointBetweenTwoLines) {
  // Two neutrally buoyant lines from fixed points at x = -1 and x = +1 m (L0 = 1 m, EA = 500
  // N) meet at a free point carrying W = 20 N (mass minus buoyancy). By symmetry it hangs at
  // x = 0, depth z below the supports, where 2 T z / l_s = W with l_s = sqrt(1 + z^2) and
  // T = EA (l_s - L0) / L0: solved here by bisection.
  const double ea = 500.0, w = 20.0;
  mr::MooringConfig c = single_line(deep_env(), neutral_line(ea, 1.0, 10), {0, 0, 0}, {1, 0, 0});
  c.points.push_back({"left", {-1.0, 0.0, 0.0}, true, 0.0, 0.0, 0.0, 0.0});
  c.points.push_back({"right", {1.0, 0.0, 0.0}, true, 0.0, 0.0, 0.0, 0.0});
  c.points.push_back({"weight", {0.0, 0.0, -0.1}, false, w / 9.81 + 1e-3, 1e-6, 0.0, 0.0});
  mr::LineConfig a = c.lines[0], b = c.lines[0];
  a.name = "line 0";
  a.anchor_point = 0;
  a.fairlead_point = 2;
  b.name = "line 1";
  b.anchor_point = 1;
  b.fairlead_point = 2;
  c.lines = {a, b};
  mr::MooringSystem sys(c);
  const mr::RelaxationReport rep = sys.relax();
  ASSERT_TRUE(rep.static_converged) << rep.static_residual;
  const double weight = ((w / 9.81 + 1e-3) - 1000.0 * 1e-6) * 9.81;
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 200; ++k) {
    const double z = 0.5 * (lo + hi), ls = std::hypot(1.0, z);
    (2.0 * ea * (ls - 1.0) * z / ls > weight ? hi : lo) = z;
  }
  const Vec3 p = sys.point_position(2);
  EXPECT_NEAR(p[0], 0.0, 1e-9);
  EXPECT_NEAR(p[2], -0.5 * (lo + hi), 1e-9);
  const double t = ea * (std::hypot(1.0, p[2]) - 1.0);
  EXPECT_NEAR(sys.tensions()[0].fairlead, t, 1e-6 * t);
  EXPECT_NEAR(sys.tensions()[1].fairlead, t, 1e-6 * t);
  // The state with the point round-trips (checkpoints), and at rest the point stays.
  mr::MooringSystem copy(c);
  copy.set_state(sys.state());
  EXPECT_NEAR(copy.point_position(2)[2], p[2], 0.0);
  mr::BodyPose none;
  sys.step(0.0, 0.01, {none});
  EXPECT_NEAR(sys.point_position(2)[2], p[2], 1e-7);
}

// The same grounded chain on a bed rising along x with slope s = dz/dx (angle theta), the
// anchor downhill on the bed: the frictionless grounded part lies along the slope with its
// tension growing uphill by the weight's component w sin(theta) per unit length, and leaves
// the bed tangentially; above it the elastic catenary starts with the vertical force
// V_0 = H tan(theta) (Irvine 1981, "Cable Structures", sec. 2.2, an elastic catenary between
// end forces):
//   x = H/w [asinh(V_F/H) - asinh(V_0/H)] + H L_S / EA
//   z = H/w [sqrt(1 + (V_F/H)^2) - sqrt(1 + (V_0/H)^2)] + (V_F^2 - V_0^2) / (2 EA w)
// with L_S = L - L_B and V_F = V_0 + w L_S. Unknowns H and L_B from the fairlead's position.
struct SlopeTouchdown {
  double w, ea, length, theta;
  double h = 0.0, lb = 0.0;
  double anchor_tension() const { return h / std::cos(theta) - w * std::sin(theta) * lb; }
  std::array<double, 2> fairlead_from_anchor() const {
    const double ta = anchor_tension();
    const double g = lb + (ta * lb + 0.5 * w * std::sin(theta) * lb * lb) / ea;  // stretched
    const double ls = length - lb, v0 = h * std::tan(theta), vf = v0 + w * ls;
    return {g * std::cos(theta) + h / w * (std::asinh(vf / h) - std::asinh(v0 / h)) + h * ls / ea,
            g * std::sin(theta) +
                h / w * (std::sqrt(1.0 + vf * vf / (h * h)) - std::sqrt(1.0 + v0 * v0 / (h * h))) +
                (vf * vf - v0 * v0) / (2.0 * ea * w)};
  }
  double tension(double s) const {  // at unstretched arc length s from the anchor
    if (s <= lb) return anchor_tension() + w * std::sin(theta) * s;
    return std::hypot(h, h * std::tan(theta) + w * (s - lb));
  }
  bool solve(double x, double z) {
    h = 0.5 * w * x;
    lb = 0.3 * length;
    for (int it = 0; it < 200; ++it) {
      const auto f = fairlead_from_anchor();
      const double r0 = f[0] - x, r1 = f[1] - z;
      if (std::hypot(r0, r1) < 1e-11 * length) return lb > 0.0 && anchor_tension() > 0.0;
      double j[2][2];
      for (int k = 0; k < 2; ++k) {
        SlopeTouchdown p = *this, m = *this;
        const double e = 1e-6 * (k == 0 ? h : length);
        (k == 0 ? p.h : p.lb) += e;
        (k == 0 ? m.h : m.lb) -= e;
        const auto fp = p.fairlead_from_anchor(), fm = m.fairlead_from_anchor();
        j[0][k] = (fp[0] - fm[0]) / (2 * e);
        j[1][k] = (fp[1] - fm[1]) / (2 * e);
      }
      const double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
      double dh = -(j[1][1] * r0 - j[0][1] * r1) / det, dl = -(-j[1][0] * r0 + j[0][0] * r1) / det;
      while (h + dh <= 0.0 || lb + dl <= 0.0 || lb + dl >= length) dh *= 0.5, dl *= 0.5;
      h += dh;
      lb += dl;
    }
    return false;
  }
};

TEST(MooringStatic, GroundedChainOnASlopeMatchesTheElasticCatenaryWithTouchdown) {
  const double slope = 0.05;
  mr::MooringConfig c = grounded_chain(200);
  c.env.seabed_dzdx = slope;
  c.env.friction_coefficient = 0.0;
  c.lines[0].anchor = {-55.0, 0.0, -20.0 - 55.0 * slope};  // on the bed, downhill
  mr::MooringSystem sys(c);
  const mr::RelaxationReport rep = sys.relax();
  ASSERT_TRUE(rep.static_converged)
      << rep.static_lines[0].iterations << " iterations, residual " << rep.static_residual << " N";
  const mr::Line& line = sys.line(0);
  SlopeTouchdown cat{line.wet_weight_per_length(), c.lines[0].props.ea, c.lines[0].props.length,
                     std::atan(slope)};
  ASSERT_TRUE(cat.solve(55.0, 15.0 + 55.0 * slope)) << cat.h << " " << cat.lb;
  const double l = c.lines[0].props.length / 200;
  const mr::EndTensions t = sys.tensions()[0];
  const double tf = cat.tension(cat.length);
  EXPECT_NEAR(mag(t.fairlead_force), tf, 0.005 * tf);
  EXPECT_NEAR(t.fairlead, cat.tension(cat.length - 0.5 * l), 0.005 * tf);
  EXPECT_NEAR(-t.fairlead_force[0], cat.h, 0.005 * cat.h);
  // Up the slope the grounded part loses w sin(theta) per metre towards the anchor: the
  // anchor's end segment carries the tension half a segment up from it.
  const double ta = cat.tension(0.5 * l);
  EXPECT_NEAR(t.anchor, ta, 0.005 * ta);
  EXPECT_LT(ta, 0.97 * cat.h / std::cos(cat.theta));  // the slope's effect is resolved
  // Touchdown: the last node pressed into the bed (the line leaves it tangentially, so a
  // distance threshold would find it late) within two segments of L_B.
  int last_grounded = 0;
  for (int i = 0; i <= 200; ++i)
    if (line.seabed_penetration(line.positions()[std::size_t(i)]) > 0.0) last_grounded = i;
  EXPECT_NEAR(last_grounded * l, cat.lb, 2.0 * l);
  // The stability analysis sees the sloped bed under the line.
  EXPECT_TRUE(sys.stability().lines[0].may_touch_seabed);
}

}  // namespace
