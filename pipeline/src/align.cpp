// Cross-correlation offsets and resampling (see align.hpp for the method and its sources).
#include "wavetank/pipeline/align.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wavetank::pipeline {
namespace {

/// Normalised correlation of reference (on its uniform grid) with signal(t + d), over the
/// reference samples in [t0, t1] where the shifted signal exists; 0 with fewer than `min_n`.
double correlation_at(const analysis::Signal& ref, const analysis::Signal& sig, double d, double t0,
                      double t1, std::size_t min_n) {
  double sr = 0, ss = 0, srr = 0, sss = 0, srs = 0;
  std::size_t n = 0, j = 0;
  for (std::size_t i = 0; i < ref.t.size(); ++i) {
    const double t = ref.t[i];
    if (t < t0 || t > t1) continue;
    const double ts = t + d;
    if (ts < sig.t.front() || ts > sig.t.back()) continue;
    while (j + 1 < sig.t.size() && sig.t[j + 1] < ts) ++j;
    if (j + 1 >= sig.t.size()) break;
    const double a = (ts - sig.t[j]) / (sig.t[j + 1] - sig.t[j]);
    const double v = sig.x[j] + a * (sig.x[j + 1] - sig.x[j]);
    const double r = ref.x[i];
    sr += r, ss += v, srr += r * r, sss += v * v, srs += r * v;
    ++n;
  }
  if (n < min_n) return 0.0;
  const double nn = static_cast<double>(n);
  const double cov = srs - sr * ss / nn, vr = srr - sr * sr / nn, vs = sss - ss * ss / nn;
  if (vr <= 0.0 || vs <= 0.0) return 0.0;
  return cov / std::sqrt(vr * vs);
}

struct Peak {
  double d = 0.0, c = -2.0;
};

/// Best lag in [lo, hi] on the grid dt, parabola-refined; also the correlation curve.
Peak best_lag(const analysis::Signal& ref, const analysis::Signal& sig, double lo, double hi,
              double dt, double t0, double t1, std::size_t min_n, std::vector<double>* lags,
              std::vector<double>* cors) {
  const auto n = static_cast<std::size_t>(std::floor((hi - lo) / dt)) + 1;
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i)
    c[i] = correlation_at(ref, sig, lo + static_cast<double>(i) * dt, t0, t1, min_n);
  const auto it = std::max_element(c.begin(), c.end());
  const auto k = static_cast<std::size_t>(it - c.begin());
  Peak p{lo + static_cast<double>(k) * dt, *it};
  if (k > 0 && k + 1 < n) {
    const double a = c[k - 1], b = c[k], e = c[k + 1], den = a - 2 * b + e;
    if (den < 0.0) {
      const double off = 0.5 * (a - e) / den;
      p.d += off * dt;
      p.c = b - 0.25 * (a - e) * off;
    }
  }
  if (lags) {
    lags->resize(n);
    for (std::size_t i = 0; i < n; ++i) (*lags)[i] = lo + static_cast<double>(i) * dt;
  }
  if (cors) *cors = c;
  return p;
}

}  // namespace

OffsetEstimate estimate_offset(const analysis::Signal& reference, const analysis::Signal& signal,
                               const AlignOptions& o) {
  if (reference.t.size() < 4 || signal.t.size() < 4)
    throw std::invalid_argument("offset: fewer than 4 samples in a record");
  if (!(o.max_offset > o.min_offset))
    throw std::invalid_argument("offset: max_offset must exceed min_offset");
  double dt = o.dt;
  if (dt <= 0.0) {
    dt = std::min(analysis::median_dt(reference.t), analysis::median_dt(signal.t));
    if (o.period > 0.0) dt = std::min(dt, o.period / 40.0);
  }
  const analysis::Signal ref = analysis::resample_uniform(reference, dt);
  const double span_needed = o.period > 0.0 ? 2.0 * o.period : 10.0 * dt;
  const auto min_n = static_cast<std::size_t>(std::max(4.0, span_needed / dt));

  OffsetEstimate e;
  e.method = "cross-correlation";
  std::vector<double> lags, cors;
  const Peak p = best_lag(ref, signal, o.min_offset, o.max_offset, dt, ref.t.front(), ref.t.back(),
                          min_n, &lags, &cors);
  if (p.c <= -1.5 || p.c == 0.0)
    throw std::invalid_argument(
        "offset: the records do not overlap over two periods at any offset in the range");
  e.offset = p.d;
  e.correlation = p.c;
  // The best other peak at least T/2 away: a regular wave repeats every period.
  const double sep = o.period > 0.0 ? 0.5 * o.period : 10.0 * dt;
  for (std::size_t i = 1; i + 1 < cors.size(); ++i)
    if (std::abs(lags[i] - p.d) >= sep && cors[i] >= cors[i - 1] && cors[i] >= cors[i + 1])
      e.runner_up = std::max(e.runner_up, cors[i]);
  if (e.runner_up > 0.97 * e.correlation)
    e.warnings.push_back("a second correlation peak reaches " + std::to_string(e.runner_up) +
                         " against " + std::to_string(e.correlation) +
                         ": the offset may be off by whole periods (regular waves repeat)");

  // Sub-window scatter: the overlap at the found offset, cut into segments, each searched
  // within a quarter period of the global answer.
  const double a0 = std::max(ref.t.front(), signal.t.front() - e.offset);
  const double a1 = std::min(ref.t.back(), signal.t.back() - e.offset);
  const int ns = std::max(2, o.segments);
  const double seg = (a1 - a0) / ns;
  const double half = o.period > 0.0 ? 0.25 * o.period : 5.0 * dt;
  std::vector<double> found;
  for (int s = 0; s < ns; ++s) {
    const double s0 = a0 + s * seg, s1 = s0 + seg;
    const auto seg_min = static_cast<std::size_t>(std::max(4.0, 0.5 * seg / dt));
    const Peak q = best_lag(ref, signal, e.offset - half, e.offset + half, dt, s0, s1, seg_min,
                            nullptr, nullptr);
    if (q.c > 0.5) found.push_back(q.d);
  }
  double scatter = 0.0;
  if (found.size() >= 2) {
    scatter = analysis::stddev(found) / std::sqrt(static_cast<double>(found.size()));
  } else {
    e.warnings.push_back("too few sub-windows correlate (r > 0.5) to estimate the scatter");
  }
  e.uncertainty = std::sqrt(dt * dt / 12.0 + scatter * scatter);
  return e;
}

analysis::Signal shift(analysis::Signal s, double offset) {
  for (double& t : s.t) t -= offset;
  return s;
}

std::vector<double> time_base(double t0, double t1, double dt) {
  if (!(dt > 0.0) || !(t1 > t0)) throw std::invalid_argument("time base: need dt > 0, t1 > t0");
  std::vector<double> b;
  const auto n = static_cast<std::size_t>(std::floor((t1 - t0) / dt + 1e-9)) + 1;
  b.reserve(n);
  for (std::size_t i = 0; i < n; ++i) b.push_back(t0 + static_cast<double>(i) * dt);
  return b;
}

analysis::Signal resample(const analysis::Signal& s, const std::vector<double>& base) {
  return {base, analysis::interpolate(s.t, s.x, base)};
}

std::pair<double, double> overlap(const std::vector<const analysis::Signal*>& records) {
  double t0 = -1e300, t1 = 1e300;
  for (const auto* r : records) {
    if (r->t.empty()) return {0.0, 0.0};
    t0 = std::max(t0, r->t.front());
    t1 = std::min(t1, r->t.back());
  }
  return {t0, t1};
}

}  // namespace wavetank::pipeline
