#include "wavetank/tracking/gap_fill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "wavetank/tracking/tracker.hpp"

namespace wavetank::tracking {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool trusted(const Sample& s) { return s.status == "ok" || s.status == "reacquired"; }

/// Derivative at t of the quadratic through three points (Lagrange form).
double quadratic_slope(const std::array<double, 3>& ts, const std::array<double, 3>& fs, double t) {
  double d = 0.0;
  for (int j = 0; j < 3; ++j) {
    double den = 1.0, num = 0.0;
    for (int l = 0; l < 3; ++l)
      if (l != j) den *= ts[j] - ts[l];
    for (int m = 0; m < 3; ++m) {
      if (m == j) continue;
      double p = 1.0;
      for (int l = 0; l < 3; ++l)
        if (l != j && l != m) p *= t - ts[l];
      num += p;
    }
    d += fs[j] * num / den;
  }
  return d;
}

/// The value of one field on a gap [a, b] (both trusted) at sample i, linear and cubic.
struct Interp {
  double linear = kNaN, cubic = kNaN;
};

Interp interpolate(const std::vector<Sample>& s, long a, long b, long i, double Sample::*f) {
  Interp r;
  const double fa = s[a].*f, fb = s[b].*f;
  if (!std::isfinite(fa) || !std::isfinite(fb)) return r;
  const double ta = s[a].t, tb = s[b].t, h = tb - ta, x = (s[i].t - ta) / h;
  r.linear = fa + (fb - fa) * x;
  const double secant = (fb - fa) / h;
  const long n = static_cast<long>(s.size());
  auto slope = [&](long k, long dir) {
    // Three trusted samples k, k+dir, k+2 dir on the outside of the gap.
    const long k1 = k + dir, k2 = k + 2 * dir;
    if (k2 < 0 || k2 >= n || !trusted(s[k1]) || !trusted(s[k2])) return secant;
    const double f1 = s[k1].*f, f2 = s[k2].*f;
    if (!std::isfinite(f1) || !std::isfinite(f2)) return secant;
    return quadratic_slope({s[k2].t, s[k1].t, s[k].t}, {f2, f1, s[k].*f}, s[k].t);
  };
  const double ma = slope(a, -1), mb = slope(b, +1);
  // Cubic Hermite basis on [0, 1].
  const double x2 = x * x, x3 = x2 * x;
  r.cubic = (2 * x3 - 3 * x2 + 1) * fa + (x3 - 2 * x2 + x) * h * ma + (-2 * x3 + 3 * x2) * fb +
            (x3 - x2) * h * mb;
  return r;
}
}  // namespace

Fill parse_fill(const std::string& name) {
  if (name == "none") return Fill::none;
  if (name == "linear") return Fill::linear;
  if (name == "cubic") return Fill::cubic;
  throw std::invalid_argument("fill '" + name + "': expected none, linear or cubic");
}

std::string fill_name(Fill f) {
  switch (f) {
    case Fill::none:
      return "none";
    case Fill::linear:
      return "linear";
    case Fill::cubic:
      return "cubic";
  }
  return "none";
}

long fill_gaps(std::vector<Sample>& s, Fill method, double max_gap) {
  if (method == Fill::none) return 0;
  const long n = static_cast<long>(s.size());
  long filled = 0;
  for (long a = 0; a < n; ++a) {
    if (!trusted(s[a]) || a + 1 >= n || trusted(s[a + 1])) continue;
    long b = a + 1;
    while (b < n && !trusted(s[b])) ++b;
    if (b >= n) break;  // no trusted sample after the gap: nothing to interpolate towards
    if (s[b].t - s[a].t > max_gap) {
      a = b - 1;
      continue;
    }
    const double ue = std::max(s[a].uncertainty, s[b].uncertainty);
    const bool metres = std::isfinite(s[a].x) && std::isfinite(s[b].x);
    for (long i = a + 1; i < b; ++i) {
      Sample v = s[i];
      auto put = [&](double Sample::*f, double* lin = nullptr) {
        const Interp r = interpolate(s, a, b, i, f);
        v.*f = method == Fill::linear ? r.linear : r.cubic;
        if (lin) *lin = r.cubic - r.linear;
      };
      double ex = 0.0, ez = 0.0, epx = 0.0, epz = 0.0;
      put(&Sample::x_px, &epx);
      put(&Sample::z_px, &epz);
      put(&Sample::x, &ex);
      put(&Sample::z, &ez);
      put(&Sample::surge);
      put(&Sample::heave);
      put(&Sample::pitch);
      const double e = metres ? std::hypot(ex, ez) : std::hypot(epx, epz);
      v.radius_px = v.quality = v.residual = kNaN;
      v.uncertainty = std::sqrt(ue * ue + 0.5 * e * e);
      v.status = "filled";
      v.method = "fill-" + fill_name(method);
      s[i] = v;
      ++filled;
    }
    a = b - 1;
  }
  return filled;
}

}  // namespace wavetank::tracking
