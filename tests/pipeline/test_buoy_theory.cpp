// The free buoy's theory curves (pipeline/src/buoy_theory.hpp) against a brute-force oracle: a
// water particle at the surface carried by the linear (Airy, wavetheory/airy.hpp) velocity
// field and the closed flume's return current, integrated in time (RK4, T/400), switched on as
// the report's theory is (the paddle's ramp at the front's arrival: velocity r, return current
// r^2). The particle's mean drift is then the Lagrangian consequence of the field, which the
// theory's Stokes drift is to second order: they agree up to relative terms of order ka (the
// particle's mean level above z = 0, the excursions' own phase errors). So the check takes a
// gentle wave (the study's wave A period and depth, a quarter of its stroke: ka = 0.045) for
// long enough that it drifts half a wavelength (200 s), where heave drawn at the start's x
// alone would be out of phase with the particle (that curve is checked to fail): the drift
// within 5 %, the heave's correlation over the last three periods at least 0.98 and its range
// within 5 % (the particle's heave is eta at its own position, which the excursion moves by
// ka of the amplitude about the mean position).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "buoy_theory.hpp"
#include "wavetank/wavetheory/airy.hpp"
#include "wavetank/wavetheory/madsen.hpp"
#include "wavetank/wavetheory/stokes2.hpp"

namespace pl = wavetank::pipeline;
namespace wt = wavetank::wavetheory;

namespace {

pl::WaveTheory wave(double period, double stroke, double depth) {
  pl::WaveTheory th;
  th.stroke = stroke;
  th.paddle = wt::madsen_from_stroke(stroke, period, depth, 0.0, 1.0);  // one period's ramp
  th.height = th.paddle.height;
  th.stokes = wt::make_stokes2(th.height, period, depth);
  return th;
}

struct Path {
  std::vector<double> t, x, z;
};

/// The oracle: a particle from (x0, 0), dx/dt = r u + r^2 U_r, dz/dt = r w (Airy u, w).
Path particle(const pl::WaveTheory& th, double x0, double t1) {
  const double T = th.paddle.period, dt = T / 400.0;
  const double ur = th.stokes.return_current();
  const wt::Airy airy = wt::make_airy(th.height, T, th.stokes.wave.depth);
  auto vel = [&](double t, double x, double z, double& u, double& w) {
    const double r = pl::switch_on(th, x0, t);
    u = r * airy.u(x, z, t) + r * r * ur;
    w = r * airy.w(x, z, t);
  };
  Path p;
  double t = 0.0, x = x0, z = 0.0;
  while (t <= t1) {
    p.t.push_back(t);
    p.x.push_back(x);
    p.z.push_back(z);
    double u1, w1, u2, w2, u3, w3, u4, w4;
    vel(t, x, z, u1, w1);
    vel(t + dt / 2, x + dt / 2 * u1, z + dt / 2 * w1, u2, w2);
    vel(t + dt / 2, x + dt / 2 * u2, z + dt / 2 * w2, u3, w3);
    vel(t + dt, x + dt * u3, z + dt * w3, u4, w4);
    x += dt / 6 * (u1 + 2 * u2 + 2 * u3 + u4);
    z += dt / 6 * (w1 + 2 * w2 + 2 * w3 + w4);
    t += dt;
  }
  return p;
}

/// Linear interpolation of (t, v) at s.
double at(const std::vector<double>& t, const std::vector<double>& v, double s) {
  const auto it = std::upper_bound(t.begin(), t.end(), s);
  const std::size_t k = std::size_t(std::clamp<long>(it - t.begin(), 1, long(t.size()) - 1));
  const double f = (s - t[k - 1]) / (t[k] - t[k - 1]);
  return v[k - 1] + f * (v[k] - v[k - 1]);
}

void check(const pl::WaveTheory& th, double x0, double t1) {
  const auto [surge, heave] = pl::theory_buoy(th, x0, t1);
  const Path p = particle(th, x0, t1);
  const double T = th.paddle.period, L = th.stokes.wave.wavelength;
  // The last three periods, sampled at T/100.
  std::vector<double> a, b, fixed;
  double mean_theory = 0.0, mean_particle = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double s = t1 - 3.0 * T + i * T / 100.0;
    a.push_back(at(heave.t, heave.x, s));
    b.push_back(at(p.t, p.z, s));
    fixed.push_back(pl::switch_on(th, x0, s) * th.stokes.eta(x0, s));
    mean_theory += at(surge.t, surge.x, s) / 300.0;
    mean_particle += (at(p.t, p.x, s) - x0) / 300.0;
  }
  auto corr = [](const std::vector<double>& u, const std::vector<double>& v) {
    const double mu = std::accumulate(u.begin(), u.end(), 0.0) / double(u.size());
    const double mv = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
    double suv = 0, suu = 0, svv = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
      suv += (u[i] - mu) * (v[i] - mv);
      suu += (u[i] - mu) * (u[i] - mu);
      svv += (v[i] - mv) * (v[i] - mv);
    }
    return suv / std::sqrt(suu * svv);
  };
  auto range = [](const std::vector<double>& v) {
    return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
  };
  // The drift is a fair part of a wavelength: the test means something.
  ASSERT_GT(mean_particle, 0.4 * L) << "drift " << mean_particle << " m of L = " << L << " m";
  EXPECT_NEAR(mean_theory, mean_particle, 0.05 * mean_particle);
  EXPECT_GT(corr(a, b), 0.98);
  EXPECT_NEAR(range(a) / range(b), 1.0, 0.05);
  // And the curve at the start's x does not follow the particle (so the check can fail).
  EXPECT_LT(corr(fixed, b), 0.9);
}

}  // namespace

TEST(BuoyTheory, HeaveAndSurgeFollowADriftingSurfaceParticle) {
  check(wave(0.7, 0.035 / 4.0, 0.13), 0.976, 200.0);
}
