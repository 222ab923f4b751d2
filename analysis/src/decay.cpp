// Free-decay analysis: extrema, crossings, periods, logarithmic decrement (Thomson & Dahleh
// 1998, "Theory of Vibration with Applications", sec. 2.6), damping with added mass.
#include "wavetank/analysis/decay.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/core.h>

namespace wavetank::analysis {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Least-squares parabola through the samples with |t - tc| <= hw; returns the vertex.
Extremum refine_extremum(const Signal& s, std::size_t ic, double hw, bool maximum) {
  Extremum e{s.t[ic], s.x[ic], maximum};
  std::size_t a = ic, b = ic;
  while (a > 0 && s.t[ic] - s.t[a - 1] <= hw) --a;
  while (b + 1 < s.t.size() && s.t[b + 1] - s.t[ic] <= hw) ++b;
  if (b - a < 2) return e;
  const auto n = static_cast<Eigen::Index>(b - a + 1);
  Eigen::MatrixXd m(n, 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    const double tau = s.t[a + static_cast<std::size_t>(r)] - s.t[ic];
    m(r, 0) = 1.0;
    m(r, 1) = tau;
    m(r, 2) = tau * tau;
    y(r) = s.x[a + static_cast<std::size_t>(r)];
  }
  const Eigen::Vector3d c = m.colPivHouseholderQr().solve(y);
  if ((maximum && c(2) >= 0.0) || (!maximum && c(2) <= 0.0)) return e;
  const double tv = -c(1) / (2.0 * c(2));
  if (std::abs(tv) > hw) return e;
  e.t = s.t[ic] + tv;
  e.x = c(0) + c(1) * tv + c(2) * tv * tv;
  return e;
}

/// Crossing of `level` near sample i (x[i-1] and x[i] on either side): a local least-squares
/// line through the samples within hw.
double refine_crossing(const Signal& s, std::size_t i, double level, double hw) {
  const double tc0 =
      s.t[i - 1] + (s.t[i] - s.t[i - 1]) * (level - s.x[i - 1]) / (s.x[i] - s.x[i - 1]);
  std::size_t a = i - 1, b = i;
  while (a > 0 && tc0 - s.t[a - 1] <= hw) --a;
  while (b + 1 < s.t.size() && s.t[b + 1] - tc0 <= hw) ++b;
  if (b - a < 2) return tc0;
  double st = 0, sx = 0, stt = 0, stx = 0;
  const auto n = static_cast<double>(b - a + 1);
  for (std::size_t j = a; j <= b; ++j) {
    const double tau = s.t[j] - tc0;
    st += tau;
    sx += s.x[j];
    stt += tau * tau;
    stx += tau * s.x[j];
  }
  const double slope = (n * stx - st * sx) / (n * stt - st * st);
  const double icpt = (sx - slope * st) / n;
  if (slope == 0.0) return tc0;
  const double tau = (level - icpt) / slope;
  return std::abs(tau) <= hw ? tc0 + tau : tc0;
}

/// Crossings of `level` with hysteresis `band`: a crossing counts once the signal has been
/// beyond +-band on both sides; returns the sample index after each crossing.
std::vector<std::size_t> hysteresis_crossings(const Signal& s, double level, double band) {
  std::vector<std::size_t> out;
  int state = 0;  // -1 below, +1 above
  std::size_t last_change = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double d = s.x[i] - level;
    const int now = d > band ? 1 : (d < -band ? -1 : 0);
    if (now == 0) continue;
    if (state != 0 && now != state) {
      // The sign change of (x - level) just before reaching the band.
      std::size_t j = i;
      while (j > last_change + 1 && (s.x[j - 1] - level) * now > 0.0) --j;
      out.push_back(std::max<std::size_t>(j, 1));
    }
    if (now != state) last_change = i;
    state = now;
  }
  return out;
}

/// Turning points by reversal (a zig-zag filter): a running maximum becomes a crest once the
/// signal has fallen `band` below it, a running minimum a trough once it has risen `band` above
/// it. Unlike crossings of a fixed level, this holds when the rest level drifts or the record
/// starts far from it (a release). Returns (sample index, is crest) in time order; a turning
/// point on the record's first or last sample is not one (the record starts or ends there).
std::vector<std::pair<std::size_t, bool>> turning_points(const Signal& s, double band) {
  std::vector<std::pair<std::size_t, bool>> out;
  std::size_t imax = 0, imin = 0;
  int dir = 0;  // +1 rising (tracking a crest), -1 falling (tracking a trough), 0 unknown
  for (std::size_t i = 1; i < s.x.size(); ++i) {
    if (s.x[i] > s.x[imax]) imax = i;
    if (s.x[i] < s.x[imin]) imin = i;
    if (dir >= 0 && s.x[i] < s.x[imax] - band) {  // fell from a crest
      if (dir > 0 || imax > imin) out.emplace_back(imax, true);
      dir = -1;
      imin = i;
    } else if (dir <= 0 && s.x[i] > s.x[imin] + band) {  // rose from a trough
      if (dir < 0 || imin > imax) out.emplace_back(imin, false);
      dir = 1;
      imax = i;
    }
  }
  std::erase_if(out, [&](const auto& e) { return e.first == 0 || e.first + 1 >= s.x.size(); });
  return out;
}

/// Equally spaced events: the slope of a line through (index, time) [s per index].
double spacing(const std::vector<double>& t) {
  const auto n = static_cast<double>(t.size());
  double si = 0, st = 0, sii = 0, sit = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto x = static_cast<double>(i);
    si += x;
    st += t[i];
    sii += x * x;
    sit += x * t[i];
  }
  return (n * sit - si * st) / (n * sii - si * si);
}
}  // namespace

DecayResult analyse_decay(const Signal& s, const DecayOptions& o) {
  if (s.t.size() < 16) throw std::invalid_argument("decay: at least 16 samples are needed");
  DecayResult r;
  const auto [mn, mx] = std::minmax_element(s.x.begin(), s.x.end());
  const double range = *mx - *mn;
  if (!(range > 0.0)) throw std::invalid_argument("decay: the record is constant");
  // 1. Turning points that reverse by more than 10 % of the range (above the noise of a
  //    tracked video; a fixed level's crossings failed when the rest level drifted), rough
  //    period from their spacing.
  const double level = mean(s.x);
  const auto turns = turning_points(s, 0.1 * range);
  if (turns.size() < 3) {
    throw std::invalid_argument(
        fmt::format("decay: {} turning point(s) reversing by more than 10 % of the range: not an "
                    "oscillation (at least 3 crests and troughs are needed)",
                    turns.size()));
  }
  std::vector<double> rough;
  for (const auto& [i, crest] : turns) rough.push_back(s.t[i]);
  const double t_rough = 2.0 * spacing(rough);
  // 2. Each turning point refined by a local parabola.
  for (const auto& [i, crest] : turns)
    r.extrema.push_back(refine_extremum(s, i, t_rough / 10.0, crest));
  // Keep the leading run of alternating extrema about half a period apart: once the amplitude
  // sinks into the hysteresis band, crossings merge and the segments no longer hold one extremum.
  for (std::size_t i = 1; i < r.extrema.size(); ++i) {
    const double gap = r.extrema[i].t - r.extrema[i - 1].t;
    if (r.extrema[i].maximum == r.extrema[i - 1].maximum ||
        std::abs(gap - 0.5 * t_rough) > 0.25 * t_rough) {
      r.warnings.push_back(
          fmt::format("decay: extrema after t = {:.4f} s left out (amplitude within "
                      "the noise band or irregular spacing)",
                      r.extrema[i - 1].t));
      r.extrema.resize(i);
      break;
    }
  }
  if (r.extrema.size() < 3) throw std::invalid_argument("decay: fewer than 3 extrema found");
  // 3. Equilibrium from alternating extrema decaying geometrically: (e1-q)^2 = (e0-q)(e2-q)
  //    gives q = (e0 e2 - e1^2) / (e0 + e2 - 2 e1) (Aitken's delta-squared form).
  std::vector<double> q;
  for (std::size_t i = 0; i + 2 < r.extrema.size(); ++i) {
    const double e0 = r.extrema[i].x, e1 = r.extrema[i + 1].x, e2 = r.extrema[i + 2].x;
    const double den = e0 + e2 - 2.0 * e1;
    if (std::abs(den) > 1e-12 * range) q.push_back((e0 * e2 - e1 * e1) / den);
  }
  std::sort(q.begin(), q.end());
  r.equilibrium = q.empty() ? level : q[q.size() / 2];
  // 4. Crossings of the equilibrium.
  const auto idx = hysteresis_crossings(s, r.equilibrium, 0.02 * range);
  for (auto i : idx) r.crossings.push_back(refine_crossing(s, i, r.equilibrium, t_rough / 16.0));
  // 5. Periods (crests and troughs are each T_d/2 apart, so are the crossings).
  std::vector<double> te;
  for (const auto& e : r.extrema) te.push_back(e.t);
  r.period_peaks = 2.0 * spacing(te);
  r.period_crossings = r.crossings.size() >= 2 ? 2.0 * spacing(r.crossings) : 0.0;
  // 6. Logarithmic decrement: slope of ln|e_i - q| per half cycle, times 2.
  std::vector<double> la;
  for (const auto& e : r.extrema) {
    const double a = std::abs(e.x - r.equilibrium);
    if (a > 0.0) la.push_back(std::log(a));
  }
  r.log_decrement = -2.0 * spacing(la);
  r.damping_ratio_logdec =
      r.log_decrement / std::sqrt(kTwoPi * kTwoPi + r.log_decrement * r.log_decrement);
  // 7. Damped-sine fit from the first extremum on.
  DampedSineGuess g;
  g.t0 = r.extrema.front().t;
  g.amplitude = r.extrema.front().x - r.equilibrium;
  g.omega_d = kTwoPi / r.period_peaks;
  g.decay_rate = r.log_decrement / r.period_peaks;
  g.offset = r.equilibrium;
  Signal tail;
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t[i] >= g.t0 - 1e-12) {
      tail.t.push_back(s.t[i]);
      tail.x.push_back(s.x[i]);
    }
  r.fit = fit_damped_sine(tail, g);
  r.period_fit = r.fit.damped_period.value;
  if (r.fit.converged) {
    r.damped_period = r.fit.damped_period.value;
    r.damping_ratio = r.fit.damping_ratio.value;
  } else {
    r.warnings.push_back(
        "decay: the damped-sine fit did not converge; peak-to-peak and log-decrement values used");
    r.damped_period = r.period_peaks;
    r.damping_ratio = r.damping_ratio_logdec;
  }
  r.natural_period = r.damped_period * std::sqrt(1.0 - r.damping_ratio * r.damping_ratio);
  if (r.extrema.size() < 6)
    r.warnings.push_back(fmt::format("decay: only {} extrema", r.extrema.size()));
  // 8. With the mass: critical damping with added mass (REFERENCE: the seed's eq. 6.2 omits m_a).
  if (o.mass) {
    if (!(*o.mass > 0.0)) throw std::invalid_argument("decay: mass must be > 0 kg");
    const double ma = o.added_mass.value_or(0.0);
    if (ma < 0.0) throw std::invalid_argument("decay: added mass must be >= 0 kg");
    if (!o.added_mass)
      r.warnings.push_back("decay: no added mass given: critical damping uses the body mass alone");
    const double wn = kTwoPi / r.natural_period;
    r.total_mass = *o.mass + ma;
    r.critical_damping = 2.0 * *r.total_mass * wn;
    r.damping_coefficient = r.damping_ratio * *r.critical_damping;
    r.stiffness = *r.total_mass * wn * wn;
  }
  return r;
}

}  // namespace wavetank::analysis
