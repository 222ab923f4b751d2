// physics/verlet.hpp: DualSPHysics's Verlet scheme (StepAlgorithm 1) on problems with known
// solutions: the Euler step comes every VerletSteps steps (DualSPHysics's VerletStep rule),
// a harmonic oscillator keeps its amplitude and phase, and the periodic Euler step is what
// keeps the two leapfrog sequences together.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "wavetank/solver/physics/verlet.hpp"

using namespace wavetank::solver::physics;

namespace {

/// x'' = -w^2 x from x = 1, v = 0 with the scheme (q^{-1} = q^0, as DualSPHysics starts);
/// returns x after `steps` steps of dt.
struct Oscillator {
  double x = 1.0, v = 0.0, vm1 = 0.0, w = 1.0;
  std::uint64_t count = 0;
  void step(double dt, std::uint64_t verlet_steps) {
    const VerletStage s = verlet_stage(count, verlet_steps);
    const double a = -w * w * x;
    const double vn = v;
    x = verlet_position(x, v, a, dt);
    v = verlet_update(s.euler ? v : vm1, a, s.factor, dt);
    vm1 = vn;
    count = s.next_count;
  }
};

}  // namespace

TEST(Verlet, EulerStepEveryVerletSteps) {
  // DualSPHysics: VerletStep++; Euler when VerletStep >= VerletSteps, then VerletStep = 0.
  std::uint64_t count = 0;
  std::vector<int> euler;
  for (int n = 1; n <= 12; ++n) {
    const VerletStage s = verlet_stage(count, 4);
    if (s.euler) euler.push_back(n);
    EXPECT_DOUBLE_EQ(s.factor, s.euler ? 1.0 : 2.0);
    count = s.next_count;
  }
  EXPECT_EQ(euler, (std::vector<int>{4, 8, 12}));
  EXPECT_TRUE(verlet_stage(0, 1).euler);  // VerletSteps 1: every step is an Euler step
  EXPECT_EQ(verlet_stage(0, 1).next_count, 0u);
}

namespace {
/// The oscillator (w = 1) over ten periods of P steps each: the largest |x - cos t| and the
/// largest second difference of v over the last period, |v^{n+1} - 2 v^n + v^{n-1}|.
std::pair<double, double> ten_periods(int P, std::uint64_t verlet_steps) {
  const double dt = 2.0 * M_PI / P;
  Oscillator o;
  std::vector<double> v;
  double err = 0.0;
  for (int n = 1; n <= 10 * P; ++n) {
    o.step(dt, verlet_steps);
    err = std::max(err, std::abs(o.x - std::cos(n * dt)));
    v.push_back(o.v);
  }
  double alt = 0.0;
  for (std::size_t i = v.size() - std::size_t(P); i + 1 < v.size(); ++i)
    alt = std::max(alt, std::abs(v[i + 1] - 2.0 * v[i] + v[i - 1]));
  return {err, alt};
}
}  // namespace

TEST(Verlet, HarmonicOscillatorConvergesToTheCosine) {
  // x'' = -x from x = 1 at rest, VerletSteps 40: x(t) = cos t. The start (q^{-1} = q^0, as
  // DualSPHysics) makes the first step's velocity change 2 dt a instead of dt a, an O(dt)
  // error: the scheme converges, at least at first order (each halving of dt divides the
  // error by at least 1/0.65).
  const double e100 = ten_periods(100, 40).first, e200 = ten_periods(200, 40).first,
               e400 = ten_periods(400, 40).first;
  EXPECT_LT(e100, 0.08);
  EXPECT_LT(e200, 0.65 * e100);
  EXPECT_LT(e400, 0.65 * e200);
}

TEST(Verlet, EulerStepRemovesTheComputationalMode) {
  // v^{n+1} = v^{n-1} + 2 dt a^n alone has a second, step-to-step alternating solution (the
  // leapfrog's computational mode), excited here by the start and never damped: the second
  // difference of v stays O(dt |a|). The Euler step every VerletSteps steps joins the two
  // sequences; the second difference is then the smooth motion's, |d3v/dt3| dt^2 <= dt^2.
  const int P = 400;
  const double dt = 2.0 * M_PI / P;
  const double with_euler = ten_periods(P, 40).second;
  const double without = ten_periods(P, std::uint64_t(1) << 40).second;
  EXPECT_LT(with_euler, 3.0 * dt * dt);
  EXPECT_GT(without, 10.0 * with_euler);
}
