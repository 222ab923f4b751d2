// Floating sphere in heave: cap volume and stiffness against calculus, Hulme's coefficients
// against their asymptotic limits and Haskind's low-frequency damping, the self-consistent
// natural frequency, and the nanoCIEM buoy against the thesis (REFERENCE.md).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "wavetank/wavetheory/sphere.hpp"

namespace wt = wavetank::wavetheory;

TEST(Sphere, CapVolumeLimits) {
  const double R = 0.1;
  EXPECT_NEAR(wt::spherical_cap_volume(R, 0.0), 0.0, 1e-18);
  EXPECT_NEAR(wt::spherical_cap_volume(R, R), 2.0 / 3.0 * wt::kPi * R * R * R, 1e-15);
  EXPECT_NEAR(wt::spherical_cap_volume(R, 2 * R), 4.0 / 3.0 * wt::kPi * R * R * R, 1e-15);
  // Integral of the circle area pi (2 R z - z^2) dz from 0 to s, by the midpoint rule.
  const double s = 0.037;
  double v = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = (i + 0.5) * s / n;
    v += wt::kPi * (2 * R * z - z * z) * s / n;
  }
  EXPECT_NEAR(wt::spherical_cap_volume(R, s), v, 1e-9 * v);
}

TEST(Sphere, DraftFromArchimedesAndStiffnessFromItsDerivative) {
  const double R = 0.05, rho = 1000.0, g = 9.81;
  // Half the full sphere's buoyancy: exactly half submerged.
  const double half = rho * 2.0 / 3.0 * wt::kPi * R * R * R;
  EXPECT_NEAR(wt::sphere_draft(R, half, rho), R, 1e-12);
  const double M = 0.3 * half;
  const wt::FloatingSphere f = wt::floating_sphere_heave(R, M, rho, g);
  EXPECT_NEAR(rho * wt::spherical_cap_volume(R, f.draft), M, 1e-12 * M);
  // C = d(rho g V)/ds by central difference.
  const double h = 1e-6;
  const double dvds =
      (wt::spherical_cap_volume(R, f.draft + h) - wt::spherical_cap_volume(R, f.draft - h)) /
      (2 * h);
  EXPECT_NEAR(f.stiffness, rho * g * dvds, 1e-6 * f.stiffness);
  EXPECT_FALSE(f.warnings.empty());  // s/R far from 1
}

TEST(Sphere, HulmeLimits) {
  // K R -> 0: 0.8310 (Hulme 1982; Storti & D'Elia 2004); K R -> inf: 0.5 (analytic, see
  // sphere.hpp); damping -> 0 at both ends.
  EXPECT_NEAR(wt::hulme_hemisphere_heave(0.0).added_mass, 0.8310, 1e-12);
  EXPECT_NEAR(wt::hulme_hemisphere_heave(0.0).damping, 0.0, 1e-12);
  EXPECT_NEAR(wt::hulme_hemisphere_heave(1e6).added_mass, 0.5, 1e-4);
  EXPECT_LT(wt::hulme_hemisphere_heave(100.0).damping, 1e-5);
  // Minimum of the added mass near K R = 1.8 (Hulme's table: 0.3864), none below it.
  for (double kr = 0.0; kr < 30.0; kr += 0.01)
    EXPECT_GE(wt::hulme_hemisphere_heave(kr).added_mass, 0.3864 - 1e-4) << kr;
}

TEST(Sphere, HulmeDampingMatchesHaskindAtLowFrequency) {
  // Haskind-Newman (Newman 1977, "Marine Hydrodynamics", eq. 6.171), axisymmetric body in
  // deep water: b = k |X|^2 / (4 rho g c_g), c_g = g/(2w), X -> rho g A_w at low frequency.
  // For the hemisphere A_w = pi R^2, so lambda/(rho 2/3 pi R^3 w) -> (3/4) pi K R. The ratio
  // to Hulme's values extrapolated linearly from K R = 0.05 and 0.1 to 0 must approach 1.
  auto ratio = [](double kr) {
    return wt::hulme_hemisphere_heave(kr).damping / (0.75 * wt::kPi * kr);
  };
  const double r0 = 2.0 * ratio(0.05) - ratio(0.1);
  EXPECT_NEAR(r0, 1.0, 0.03);
}

TEST(Sphere, NaturalFrequencyIsSelfConsistent) {
  const wt::FloatingSphere f = wt::floating_sphere_heave(0.1, 1.5);
  const double w = f.natural_frequency;
  const double a =
      wt::hulme_hemisphere_heave(w * w * 0.1 / 9.81).added_mass * 1000.0 * f.submerged_volume;
  EXPECT_NEAR(w * w * (1.5 + a), f.stiffness, 1e-9 * f.stiffness);
  EXPECT_NEAR(f.damping_ratio, f.radiation_damping / (2.0 * (1.5 + a) * w), 1e-12);
  EXPECT_NEAR(f.damped_period, f.natural_period / std::sqrt(1 - f.damping_ratio * f.damping_ratio),
              1e-12);
  EXPECT_GT(f.added_mass, f.added_mass_high_freq * 0.7);
  EXPECT_LT(f.added_mass, f.added_mass_low_freq * 1.1);
}

TEST(Sphere, NanoCiemBuoy) {
  // REFERENCE.md: R = 3.0795 cm, M = 60.78 g (about half submerged); theoretical T_n 0.3399 s
  // (thesis, hemisphere added mass of Storti & D'Elia 2004), experiment (damped) 0.334 s.
  const wt::FloatingSphere f = wt::floating_sphere_heave(0.030795, 0.06078);
  EXPECT_NEAR(f.draft / f.radius, 1.0, 0.01);
  EXPECT_NEAR(f.natural_period, 0.3399, 0.03 * 0.3399);
  EXPECT_NEAR(f.damped_period, 0.334, 0.03 * 0.334);
  EXPECT_GT(f.damping_ratio, 0.0);
  EXPECT_LT(f.damping_ratio, 0.2);
  EXPECT_TRUE(f.warnings.empty());
}

TEST(Sphere, Rejections) {
  EXPECT_THROW(wt::floating_sphere_heave(-0.03, 0.05), std::domain_error);
  EXPECT_THROW(wt::floating_sphere_heave(0.03, 0.2), std::domain_error);  // sinks
  EXPECT_THROW(wt::floating_sphere_heave(0.03, 0.0), std::domain_error);
  EXPECT_THROW(wt::hulme_hemisphere_heave(-1.0), std::domain_error);
}

namespace {
/// Times where z crosses zero going down or up (linear interpolation between samples).
std::vector<double> zero_crossings(const wt::HeaveSeries& h) {
  std::vector<double> c;
  for (std::size_t i = 1; i < h.z.size(); ++i)
    if ((h.z[i - 1] > 0.0) != (h.z[i] > 0.0))
      c.push_back(h.t[i - 1] + (h.t[i] - h.t[i - 1]) * h.z[i - 1] / (h.z[i - 1] - h.z[i]));
  return c;
}
/// Times of the crests (parabola through the sample and its neighbours).
std::vector<double> crests(const wt::HeaveSeries& h) {
  std::vector<double> c;
  for (std::size_t i = 1; i + 1 < h.z.size(); ++i)
    if (h.z[i] > h.z[i - 1] && h.z[i] >= h.z[i + 1]) {
      const double dt = h.t[i] - h.t[i - 1];
      const double a = h.z[i - 1], b = h.z[i], d = h.z[i + 1];
      c.push_back(h.t[i] + 0.5 * dt * (a - d) / (a - 2 * b + d));
    }
  return c;
}
}  // namespace

// At a release of 1e-4 R the cap's force is linear in z: the series' crossings are T_d/2
// apart, T_d = 2 pi / (w_n sqrt(1 - zeta^2)) of the linear theory.
TEST(SphereRelease, SmallReleaseHasTheLinearDampedPeriod) {
  const wt::FloatingSphere f = wt::floating_sphere_heave(0.0308, 0.06078);
  const wt::HeaveSeries h = wt::sphere_release_heave(f, 1e-4 * f.radius, 1.2, 1e-5);
  const std::vector<double> c = zero_crossings(h);
  ASSERT_GE(c.size(), 6u);
  const double td = 2.0 * (c[5] - c[1]) / 4.0;
  EXPECT_NEAR(td, f.damped_period, 1e-4 * f.damped_period);
  // The release is a crest at t = 0: its crests decay by exp(-zeta w_n T_d) per period.
  const std::vector<double> cr = crests(h);
  ASSERT_GE(cr.size(), 1u);
  const auto k = static_cast<std::size_t>(std::lround(cr[0] / 1e-5));
  EXPECT_NEAR(h.z[k] / h.z[0], std::exp(-f.damping_ratio * f.natural_frequency * cr[0]), 1e-3);
}

// Undamped at the seed's release of 2 cm: the period of the oscillator in the cap's potential
// U(z) = M g z - rho g (W(s) - W(s - z)), W(s) = pi (R s^3 / 3 - s^4 / 12) (the integral of the
// cap volume), from the energy integral T = 2 int dz / sqrt(2 (U(A) - U(z)) / (M + a)), by
// quadrature, against the crests of the Runge-Kutta series.
TEST(SphereRelease, UndampedPeriodIsTheEnergyIntegral) {
  const wt::FloatingSphere f = wt::floating_sphere_heave(0.0308, 0.06078);
  const double R = f.radius, s0 = f.draft, g = f.gravity, rho = f.rho, A = 0.02;
  const double m_eff = f.mass + f.added_mass;
  auto W = [&](double s) { return wt::kPi * (R * s * s * s / 3.0 - s * s * s * s / 12.0); };
  auto U = [&](double z) { return f.mass * g * z - rho * g * (W(s0) - W(s0 - z)); };
  // The lower turning point: U(zmin) = U(A), zmin < 0 (bisection).
  double lo = -s0 + 1e-9, hi = -1e-9;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (U(mid) > U(A) ? lo : hi) = mid;
  }
  const double zmin = 0.5 * (lo + hi);
  ASSERT_LT(s0 - zmin, 2.0 * R);  // the buoy stays partly out of the water
  // z = zmin + (A - zmin)(1 - cos phi)/2 removes the inverse-square-root end singularities.
  const int n = 200000;
  double T = 0.0;
  for (int i = 0; i < n; ++i) {
    const double phi = (i + 0.5) * wt::kPi / n;
    const double z = zmin + (A - zmin) * 0.5 * (1.0 - std::cos(phi));
    const double dz = (A - zmin) * 0.5 * std::sin(phi) * wt::kPi / n;
    T += 2.0 * dz / std::sqrt(2.0 * (U(A) - U(z)) / m_eff);
  }
  const wt::HeaveSeries h = wt::sphere_release_heave(f, A, 3.0 * T, 1e-5, false);
  const std::vector<double> cr = crests(h);
  ASSERT_GE(cr.size(), 2u);
  EXPECT_NEAR(cr[1] - cr[0], T, 1e-5 * T);
  // The softening cap: longer than the linear natural period (by about 5 % at 2 cm).
  EXPECT_GT(T, 1.03 * f.natural_period);
}

TEST(SphereRelease, RejectsANonPositiveStep) {
  const wt::FloatingSphere f = wt::floating_sphere_heave(0.0308, 0.06078);
  EXPECT_THROW(wt::sphere_release_heave(f, 0.02, 1.0, 0.0), std::domain_error);
  EXPECT_THROW(wt::sphere_release_heave(f, 0.02, -1.0, 1e-4), std::domain_error);
}
