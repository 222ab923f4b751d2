#include "wavetank/wavetheory/sphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace wavetank::wavetheory {
namespace {

// Hulme (1982), table 1 (heave), as transcribed in the test suite of MarineHydro.jl
// (github.com/symbiotic-engineering/MarineHydro.jl, test/consistency_with_analytical_
// solutions.jl, doi 10.1017/S0022112082001980), with Hulme's K R = 0 limits in front:
// K R, mu/(rho 2/3 pi R^3), lambda/(rho 2/3 pi R^3 w).
constexpr std::array<double, 26> kKR{0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7,
                                     0.8, 0.9,  1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.5,
                                     3.0, 4.0,  5.0, 6.0, 7.0, 8.0, 9.0, 10.0};
constexpr std::array<double, 26> kMu{kHemisphereAddedMassLow,
                                     0.8764,
                                     0.8627,
                                     0.7938,
                                     0.7157,
                                     0.6452,
                                     0.5861,
                                     0.5381,
                                     0.4999,
                                     0.4698,
                                     0.4464,
                                     0.4284,
                                     0.4047,
                                     0.3924,
                                     0.3871,
                                     0.3864,
                                     0.3884,
                                     0.3988,
                                     0.4111,
                                     0.4322,
                                     0.4471,
                                     0.4574,
                                     0.4647,
                                     0.4700,
                                     0.4740,
                                     0.4771};
constexpr std::array<double, 26> kLambda{0.0,    0.1036, 0.1816, 0.2793, 0.3254, 0.3410, 0.3391,
                                         0.3271, 0.3098, 0.2899, 0.2691, 0.2484, 0.2096, 0.1756,
                                         0.1469, 0.1229, 0.1031, 0.0674, 0.0452, 0.0219, 0.0116,
                                         0.0066, 0.0040, 0.0026, 0.0017, 0.0012};

// Monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson 1980, SIAM J. Numer.
// Anal. 17(2)): no overshoot between table points.
double pchip(const std::array<double, 26>& x, const std::array<double, 26>& y, double xq) {
  const std::size_t n = x.size();
  std::size_t i = 0;
  while (i + 2 < n && x[i + 1] < xq) ++i;
  auto secant = [&](std::size_t k) { return (y[k + 1] - y[k]) / (x[k + 1] - x[k]); };
  auto slope = [&](std::size_t k) {
    if (k == 0) return secant(0);
    if (k == n - 1) return secant(n - 2);
    const double a = secant(k - 1), b = secant(k);
    if (a * b <= 0.0) return 0.0;
    const double ha = x[k] - x[k - 1], hb = x[k + 1] - x[k];
    const double wa = 2.0 * hb + ha, wb = hb + 2.0 * ha;  // weighted harmonic mean
    return (wa + wb) / (wa / a + wb / b);
  };
  const double h = x[i + 1] - x[i], t = (xq - x[i]) / h;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
  const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
  return h00 * y[i] + h10 * h * slope(i) + h01 * y[i + 1] + h11 * h * slope(i + 1);
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5g", v);
  return buf;
}

void positive(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0.0))
    throw std::domain_error(std::string("floating sphere: ") + what +
                            " must be a positive finite number, got " + num(v));
}

}  // namespace

double spherical_cap_volume(double radius, double s) {
  if (!(s >= 0.0 && s <= 2.0 * radius))
    throw std::domain_error("spherical_cap_volume: need 0 <= s <= 2R");
  return kPi * s * s * (3.0 * radius - s) / 3.0;
}

double sphere_draft(double radius, double mass, double rho) {
  positive(radius, "radius R [m]");
  positive(mass, "mass M [kg]");
  positive(rho, "water density rho [kg/m^3]");
  const double full = rho * 4.0 / 3.0 * kPi * radius * radius * radius;
  if (mass >= full)
    throw std::domain_error("floating sphere: mass " + num(mass) + " kg is not below the " +
                            "buoyancy of the fully submerged sphere, " + num(full) + " kg (R = " +
                            num(radius) + " m, rho = " + num(rho) + " kg/m^3): it sinks");
  // V(s) increases monotonically on [0, 2R]: bisection.
  double lo = 0.0, hi = 2.0 * radius;
  while (hi - lo > 1e-14 * radius) {
    const double mid = 0.5 * (lo + hi);
    (rho * spherical_cap_volume(radius, mid) < mass ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

HemisphereHeave hulme_hemisphere_heave(double kr) {
  if (!(kr >= 0.0 && std::isfinite(kr)))
    throw std::domain_error("hulme_hemisphere_heave: K R must be >= 0, got " + num(kr));
  const double last = kKR.back();
  if (kr <= last) return {pchip(kKR, kMu, kr), std::max(0.0, pchip(kKR, kLambda, kr))};
  // Beyond the table: mu -> 0.5 linearly in 1/(KR); lambda ~ (KR)^p, p from the last two rows.
  const double mu = kHemisphereAddedMassHigh + (kMu.back() - kHemisphereAddedMassHigh) * last / kr;
  const double p = std::log(kLambda[24] / kLambda[25]) / std::log(kKR[24] / kKR[25]);
  return {mu, kLambda.back() * std::pow(kr / last, p)};
}

FloatingSphere floating_sphere_heave(double radius, double mass, double rho, double gravity) {
  positive(gravity, "gravity g [m/s^2]");
  FloatingSphere f{};
  f.radius = radius;
  f.mass = mass;
  f.rho = rho;
  f.gravity = gravity;
  f.draft = sphere_draft(radius, mass, rho);
  const double s = f.draft;
  f.submerged_volume = spherical_cap_volume(radius, s);
  f.waterplane_area = kPi * (2.0 * radius * s - s * s);
  f.stiffness = rho * gravity * f.waterplane_area;  // C = rho g A_w = d(rho g V)/ds
  const double scale = rho * f.submerged_volume;    // rho 2/3 pi R^3 at s = R
  f.added_mass_low_freq = kHemisphereAddedMassLow * scale;
  f.added_mass_high_freq = kHemisphereAddedMassHigh * scale;
  if (std::abs(s / radius - 1.0) > 0.2)
    f.warnings.push_back("draft s/R = " + num(s / radius) +
                         " is far from a half-submerged sphere: the hemisphere's added mass "
                         "and damping scaled by the submerged volume are only a rough guide");

  // w^2 (M + a(w)) = C. K A(K) grows with K over Hulme's table, so the left side is
  // monotone in w: bisection between the bounds set by the largest and no added mass.
  auto added = [&](double w) {
    return hulme_hemisphere_heave(w * w * radius / gravity).added_mass * scale;
  };
  double lo = std::sqrt(f.stiffness / (mass + 0.9 * scale)), hi = std::sqrt(f.stiffness / mass);
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mid * mid * (mass + added(mid)) < f.stiffness ? lo : hi) = mid;
  }
  const double w = 0.5 * (lo + hi);
  f.natural_frequency = w;
  f.natural_period = 2.0 * kPi / w;
  f.kr = w * w * radius / gravity;
  const HemisphereHeave c = hulme_hemisphere_heave(f.kr);
  f.added_mass = c.added_mass * scale;
  f.radiation_damping = c.damping * scale * w;
  f.damping_ratio = f.radiation_damping / (2.0 * (mass + f.added_mass) * w);
  if (f.damping_ratio >= 1.0)
    throw std::domain_error("floating sphere: radiation damping ratio " + num(f.damping_ratio) +
                            " >= 1 (overdamped): no damped period");
  f.damped_frequency = w * std::sqrt(1.0 - f.damping_ratio * f.damping_ratio);
  f.damped_period = 2.0 * kPi / f.damped_frequency;
  return f;
}

HeaveSeries sphere_release_heave(const FloatingSphere& f, double release, double t_end, double dt,
                                 bool with_damping) {
  positive(dt, "time step dt [s]");
  positive(t_end, "duration t_end [s]");
  if (!std::isfinite(release))
    throw std::domain_error("floating sphere: release height must be finite, got " + num(release));
  const double m_eff = f.mass + f.added_mass;
  const double b = with_damping ? f.radiation_damping : 0.0;
  const double full = 4.0 / 3.0 * kPi * f.radius * f.radius * f.radius;
  auto accel = [&](double z, double v) {
    const double s = f.draft - z;  // the cap's height below the free surface
    const double vol =
        s <= 0.0 ? 0.0 : (s >= 2.0 * f.radius ? full : spherical_cap_volume(f.radius, s));
    return (f.rho * f.gravity * vol - f.mass * f.gravity - b * v) / m_eff;
  };
  HeaveSeries h;
  const auto n = static_cast<std::size_t>(std::ceil(t_end / dt - 1e-9));
  h.t.reserve(n + 1);
  h.z.reserve(n + 1);
  double z = release, v = 0.0;
  h.t.push_back(0.0);
  h.z.push_back(z);
  for (std::size_t i = 1; i <= n; ++i) {
    const double k1z = v, k1v = accel(z, v);
    const double k2z = v + 0.5 * dt * k1v, k2v = accel(z + 0.5 * dt * k1z, k2z);
    const double k3z = v + 0.5 * dt * k2v, k3v = accel(z + 0.5 * dt * k2z, k3z);
    const double k4z = v + dt * k3v, k4v = accel(z + dt * k3z, k4z);
    z += dt / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
    v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    h.t.push_back(static_cast<double>(i) * dt);
    h.z.push_back(z);
  }
  return h;
}

}  // namespace wavetank::wavetheory
