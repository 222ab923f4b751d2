// A line hanging between two suspended points, relaxed by the lumped-mass model, against an
// independent solution of the elastic catenary (Irvine 1981, "Cable Structures", eqs. 2.4-2.5
// with the elastic terms; the parametric form with the unstretched arc length s from the
// lower end A):
//   x(s) = (H/w) [asinh((V_A + w s)/H) - asinh(V_A/H)] + H s / EA
//   z(s) = (H/w) [sqrt(1 + ((V_A + w s)/H)^2) - sqrt(1 + (V_A/H)^2)] + (V_A s + w s^2/2) / EA
//   T(s) = sqrt(H^2 + (V_A + w s)^2)
// solved here for H and V_A by Newton's method on x(L) = X, z(L) = Z.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "helpers.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"

namespace {

using namespace mooring_test;

struct Catenary {
  double w, ea, length;  // wet weight [N/m], EA [N], unstretched length [m]
  double h = 0.0, va = 0.0;
  std::array<double, 2> at(double s) const {
    const double a = va / h, b = (va + w * s) / h;
    return {
        h / w * (std::asinh(b) - std::asinh(a)) + h * s / ea,
        h / w * (std::sqrt(1 + b * b) - std::sqrt(1 + a * a)) + (va * s + 0.5 * w * s * s) / ea};
  }
  double tension(double s) const { return std::hypot(h, va + w * s); }
  // Newton on (H, V_A) with a numerical Jacobian; the start is the inextensible estimate of
  // Jonkman's catenary routine (lambda0 = sqrt(3 ((L^2 - Z^2)/X^2 - 1))).
  bool solve(double x, double z) {
    const double lam = std::sqrt(3.0 * ((length * length - z * z) / (x * x) - 1.0));
    h = std::abs(w * x / (2.0 * lam));
    va = 0.5 * w * (z / std::tanh(lam) + length) - w * length;
    for (int it = 0; it < 100; ++it) {
      const auto f = at(length);
      const double r0 = f[0] - x, r1 = f[1] - z;
      if (std::hypot(r0, r1) < 1e-13) return true;
      const double eh = 1e-7 * h, ev = 1e-7 * std::max(1.0, std::abs(va));
      Catenary c1 = *this, c2 = *this;
      c1.h += eh;
      c2.va += ev;
      const auto f1 = c1.at(length), f2 = c2.at(length);
      const double j00 = (f1[0] - f[0]) / eh, j10 = (f1[1] - f[1]) / eh;
      const double j01 = (f2[0] - f[0]) / ev, j11 = (f2[1] - f[1]) / ev;
      const double det = j00 * j11 - j01 * j10;
      double dh = -(j11 * r0 - j01 * r1) / det, dv = -(-j10 * r0 + j00 * r1) / det;
      while (h + dh <= 0.0) dh *= 0.5, dv *= 0.5;  // keep H > 0
      h += dh;
      va += dv;
    }
    return false;
  }
};

// The hanging line of 40 segments, at rest from the static solve and, separately, from
// MoorDyn's dynamic relaxation alone (the fallback when the static solve fails).
void check_hanging_line(bool dynamic) {
  mr::MooringEnvironment env = deep_env();
  env.tmax_ic = 60.0;
  env.dt_ic = 1.0;
  env.thresh_ic = 1e-3;  // MoorDyn's default; the residual swing is below 1e-3 of T
  env.cd_scale_ic = 5.0;
  mr::LineProperties p;
  p.ea = 500.0;
  p.diameter = 0.005;
  p.mass_per_length = 0.3;
  p.length = 1.0;
  p.segments = 40;
  p.ba = -0.8;
  const Vec3 anchor{0.0, 0.0, 0.0}, fairlead{0.8, 0.0, 0.3};
  mr::MooringOptions opt;
  if (dynamic) opt.static_solve.max_iterations = 0;
  mr::MooringSystem sys(single_line(env, p, anchor, fairlead), opt);
  const mr::RelaxationReport rep = sys.relax();
  std::string history;
  for (const auto& h : rep.history) {
    history += ' ';
    history += std::to_string(h[1]);
  }
  if (dynamic) {
    ASSERT_TRUE(rep.ran);
    ASSERT_TRUE(rep.converged) << "fairlead tension after each dtIC:" << history;
  } else {
    ASSERT_TRUE(rep.static_converged);
    EXPECT_FALSE(rep.ran);
    EXPECT_LE(rep.static_residual, 1e-9 * rep.static_lines[0].scale);
  }

  Catenary cat{sys.line(0).wet_weight_per_length(), p.ea, p.length};
  ASSERT_TRUE(cat.solve(0.8, 0.3));
  const double l = p.length / p.segments;
  const auto t = sys.tensions()[0];
  // The net forces on the end nodes are the continuous cable's end tensions; MoorDyn's end
  // tensions, those of the end segments, are its tensions half a segment inside. Within 1 %
  // (0.1 % for the static solve, whose residual is 1e-9).
  const double tol = dynamic ? 0.01 : 0.001;
  EXPECT_NEAR(mag(t.fairlead_force), cat.tension(p.length), tol * cat.tension(p.length));
  EXPECT_NEAR(mag(t.anchor_force), cat.tension(0.0), tol * cat.tension(0.0));
  EXPECT_NEAR(t.fairlead, cat.tension(p.length - 0.5 * l), tol * cat.tension(p.length));
  EXPECT_NEAR(t.anchor, cat.tension(0.5 * l), tol * cat.tension(0.0));
  // The shape: every node within 1.2 mm of the elastic catenary at its arc length (the
  // inextensible catenary is 2.5 mm away: the stretch of the line is resolved).
  const auto& r = sys.line(0).positions();
  double worst = 0.0;
  for (int i = 0; i <= p.segments; ++i) {
    const auto c = cat.at(i * l);
    worst = std::max(worst, std::hypot(r[i][0] - c[0], r[i][2] - c[1]));
    EXPECT_NEAR(r[i][1], 0.0, 1e-9);
  }
  EXPECT_LT(worst, 1.2e-3);
}

TEST(MooringCatenary, StaticHangingLineMatchesElasticCatenary) { check_hanging_line(false); }

TEST(MooringCatenary, DynamicallyRelaxedHangingLineMatchesElasticCatenary) {
  check_hanging_line(true);
}

}  // namespace
