#include "wavetank/tracking/consistency.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace wavetank::tracking {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Before a scatter is learnt (fewer than this many trusted frames), the defaults below hold.
constexpr int kMinLearnt = 10;
/// Defaults before learning [px]: an outline fit, a template on a plain sphere (about 0.3 px,
/// docs/tracking.md), a one-frame extrapolation of wave motion at 30 fps.
constexpr double kOutline0 = 0.10, kTemplate0 = 0.30, kPredict0 = 0.50;
/// Frames of the running median of the template's offset from the outline, used until the
/// offset's own cubic extrapolation (ConsistencyJudge::template_bias) has enough points.
constexpr int kBiasFrames = 9;
/// No learnt scatter is taken below these [px]: H.264 and the pixel grid limit any estimate,
/// and a clip that starts still would otherwise teach a template and a motion model a scatter
/// they do not keep once the buoy moves (the key template on a plain sphere is good to about
/// 0.3 px, docs/tracking.md; the cubic's own error on a 30 fps wave record is about 0.3 px,
/// MotionModel::predict).
constexpr double kFloorOutline = 0.03, kFloorTemplate = 0.30, kFloorModel = 0.30;

/// A learnt difference further than this many of its standard deviations (2-D) from the median,
/// and more than kGrossPx, is left out of the scatter [-], [px].
constexpr double kGrossSigmas = 5.0, kGrossPx = 1.0;

double median_of(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

std::string fmt2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}
}  // namespace

void MotionModel::add(double tick, cv::Point2d c) {
  // A cubic across a gap longer than it can bridge would predict nonsense: start again.
  if (!hist_.empty() && tick - hist_.back().first > 5.0) hist_.clear();
  hist_.emplace_back(tick, c);
  while (static_cast<int>(hist_.size()) > frames_) hist_.pop_front();
}

std::optional<cv::Point2d> MotionModel::predict(double tick) const {
  if (hist_.size() < 5 || tick - hist_.back().first > 5.0) return std::nullopt;
  // Least squares a + b s + c s^2 + d s^3 with s = tick - the newest tick (well conditioned).
  // A cubic over six frames extrapolates a wave of 27 frames a period and 32 px amplitude to
  // 0.3 px, with a noise gain of 3.6 (a quadratic: 1.6 px, its lag).
  const double t0 = hist_.back().first;
  cv::Matx44d A = cv::Matx44d::zeros();
  cv::Vec4d bx(0, 0, 0, 0), bz(0, 0, 0, 0);
  for (const auto& [f, c] : hist_) {
    const double s = f - t0;
    const double p[4] = {1.0, s, s * s, s * s * s};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) A(i, j) += p[i] * p[j];
      bx[i] += p[i] * c.x;
      bz[i] += p[i] * c.y;
    }
  }
  cv::Vec4d cx, cz;
  if (!cv::solve(A, bx, cx, cv::DECOMP_LU) || !cv::solve(A, bz, cz, cv::DECOMP_LU))
    return std::nullopt;
  const double s = tick - t0;
  auto at = [s](const cv::Vec4d& c) { return c[0] + s * (c[1] + s * (c[2] + s * c[3])); };
  return cv::Point2d(at(cx), at(cz));
}

void RollingScatter::add(cv::Point2d d) {
  v_.push_back(d);
  while (static_cast<int>(v_.size()) > window_) v_.pop_front();
}

double RollingScatter::variance() const {
  if (v_.empty()) return kNaN;
  std::vector<double> x, z;
  for (const auto& d : v_) {
    x.push_back(d.x);
    z.push_back(d.y);
  }
  // The mean square about the median: the frames learnt from are healthy ones, and the
  // extrapolated estimates have heavier tails than a Gaussian, which the MAD would hide.
  auto ms = [](const std::vector<double>& a) {
    const double m = median_of(a);
    double s = 0.0;
    for (double v : a) s += (v - m) * (v - m);
    return s / static_cast<double>(a.size());
  };
  return 0.5 * (ms(x) + ms(z));
}

cv::Point2d RollingScatter::median() const {
  if (v_.empty()) return {0.0, 0.0};
  std::vector<double> x, z;
  for (const auto& d : v_) {
    x.push_back(d.x);
    z.push_back(d.y);
  }
  return {median_of(x), median_of(z)};
}

void RollingMedian::add(double v) {
  v_.push_back(v);
  while (static_cast<int>(v_.size()) > window_) v_.pop_front();
}

double RollingMedian::value() const { return median_of({v_.begin(), v_.end()}); }

ConsistencyJudge::ConsistencyJudge(const ConsistencyParams& p)
    : p_(p),
      ot_(p.window),
      op_(p.window),
      tp_(p.window),
      recent_ot_(kBiasFrames),
      offset_(p.model_frames),
      coverage_(p.window),
      residual_(p.window),
      loss_(p.window) {}

void ConsistencyJudge::split(double& so2, double& st2, double& sp2) const {
  so2 = kOutline0 * kOutline0;
  st2 = kTemplate0 * kTemplate0;
  sp2 = kPredict0 * kPredict0;
  const bool ot = ot_.count() >= kMinLearnt, op = op_.count() >= kMinLearnt,
             tp = tp_.count() >= kMinLearnt;
  const double fo = kFloorOutline * kFloorOutline, ft = kFloorTemplate * kFloorTemplate,
               fp = kFloorModel * kFloorModel;
  if (ot && op && tp) {
    const double a = ot_.variance(), b = op_.variance(), c = tp_.variance();
    // The hat assumes independent errors; a template whose error follows the motion (a turning
    // buoy) breaks that, so the outline never gets more than its difference from the model
    // leaves after the model's floor.
    so2 = std::clamp(0.5 * (a + b - c), fo, std::max(fo, b - fp));
    st2 = std::max(ft, 0.5 * (a + c - b));
    sp2 = std::max(fp, 0.5 * (b + c - a));
  } else if (op) {
    // Two estimates only: the outline keeps its default, the model takes the rest.
    sp2 = std::max(fp, op_.variance() - so2);
  }
}

cv::Point2d ConsistencyJudge::template_bias(double tick) const {
  if (const auto b = offset_.predict(tick)) return *b;
  return recent_ot_.count() >= 3 ? recent_ot_.median() : cv::Point2d(0.0, 0.0);
}

double ConsistencyJudge::sigma_outline() const {
  double a, b, c;
  split(a, b, c);
  return std::sqrt(a);
}
double ConsistencyJudge::sigma_template() const {
  double a, b, c;
  split(a, b, c);
  return std::sqrt(b);
}
double ConsistencyJudge::sigma_prediction() const {
  double a, b, c;
  split(a, b, c);
  return std::sqrt(c);
}

FrameVerdict ConsistencyJudge::judge(const FrameEvidence& e) const {
  double so2, st2, sp2;
  split(so2, st2, sp2);
  FrameVerdict v;
  const double own = e.method == "template" ? st2 : so2;
  const double u = std::max(e.fit_sigma, std::sqrt(own));
  v.uncertainty_px = u;
  double worst = 0.0;  // the largest disagreement [px]
  auto fail = [&](const std::string& why) {
    if (v.why.empty()) v.why = why;
  };
  // Fit health against the clip's typical trusted frame.
  if (e.coverage >= 0.0 && coverage_.count() >= 5 &&
      e.coverage < coverage_.value() - p_.coverage_drop)
    fail("outline coverage " + fmt2(e.coverage) + " below the typical " + fmt2(coverage_.value()));
  if (e.residual >= 0.0 && residual_.count() >= 5 &&
      e.residual > p_.residual_factor * residual_.value() + 0.15)
    fail("outline residual " + fmt2(e.residual) + " px above the typical " +
         fmt2(residual_.value()) + " px");
  // The template as the primary (auto's fallback) must match as well as it typically does; as
  // the independent check of an outline, a template that matches worse than usual (the buoy
  // turned, a droplet in front of it) is left out rather than held against the outline, whose
  // own health checks see what hides the outline.
  const bool templ_ok = template_healthy(e.score);
  if (e.method == "template" && !templ_ok)
    fail("template score " + fmt2(e.score) + " below the typical " + fmt2(1.0 - loss_.value()) +
         " (something in front of the buoy?)");
  v.healthy = v.why.empty();
  // Agreement with the independent estimates.
  const double age = std::max(1.0, e.prediction_age);
  const double sp2_age = sp2 * age * age * age * age;  // the extrapolation's, over `age` frames
  bool model_agrees = true;
  if (e.predict) {
    const double d = cv::norm(e.centre - *e.predict);
    worst = std::max(worst, d);
    model_agrees = d <= p_.k * std::sqrt(u * u + sp2_age);
  }
  if (e.templ && e.method != "template" && templ_ok) {
    const cv::Point2d t = *e.templ + template_bias(e.tick);
    const double d = cv::norm(e.centre - t);
    v.template_agrees = d <= p_.k * std::sqrt(u * u + st2);
    // Two against one: a template that disagrees with both the outline and the motion model,
    // which agree with each other, is the odd one out (a glitch of the correlation peak), not
    // a reason to distrust the outline.
    const bool template_odd =
        e.predict && model_agrees && cv::norm(t - *e.predict) > p_.k * std::sqrt(st2 + sp2_age);
    if (!v.template_agrees && !template_odd) {
      worst = std::max(worst, d);
      fail("disagrees with the template by " + fmt2(d) + " px");
    }
  }
  if (e.predict) {
    if (!model_agrees)
      fail("disagrees with the motion model by " + fmt2(cv::norm(e.centre - *e.predict)) + " px");
  } else if (e.fallback) {
    fail("a fallback detector with no motion model to check it");
  }
  if (u > p_.max_uncertainty_px) fail("uncertainty " + fmt2(u) + " px");
  v.ok = v.why.empty();
  // A flagged frame is no better than its largest disagreement (one coordinate's share).
  if (!v.ok) v.uncertainty_px = std::max(u, worst / std::sqrt(2.0));
  return v;
}

bool ConsistencyJudge::template_healthy(double score) const {
  if (score < 0.0) return false;
  return loss_.count() < 5 || 1.0 - score <= p_.score_loss_factor * loss_.value() + 0.01;
}

void ConsistencyJudge::learn(const FrameEvidence& e) {
  const bool templ_ok = template_healthy(e.score);
  if (e.method != "template") {
    const cv::Point2d bias = template_bias(e.tick);
    // The model's scatter is learnt over one interval (or less: a faster stretch of a
    // variable-rate clip); longer extrapolations are scaled in judge().
    const bool one_step = e.prediction_age <= 1.25;
    // A gross difference (a correlation peak on the wrong place just after a gap) is no
    // sample of the estimates' scatter: the mean square would keep it for 60 frames and
    // inflate the outline's share beyond what an ok frame may have.
    auto add = [](RollingScatter& s, cv::Point2d d) {
      if (s.count() >= kMinLearnt &&
          cv::norm(d - s.median()) >
              std::max(kGrossPx, kGrossSigmas * std::sqrt(2.0 * s.variance())))
        return;
      s.add(d);
    };
    if (e.templ && templ_ok) add(ot_, e.centre - (*e.templ + bias));
    if (e.predict && one_step) add(op_, e.centre - *e.predict);
    if (e.templ && templ_ok && e.predict && one_step) add(tp_, *e.templ + bias - *e.predict);
    if (e.templ && templ_ok) {
      recent_ot_.add(e.centre - *e.templ);
      offset_.add(e.tick, e.centre - *e.templ);
    }
  }
  if (e.coverage >= 0.0) coverage_.add(e.coverage);
  if (e.residual >= 0.0) residual_.add(e.residual);
  if (templ_ok) loss_.add(1.0 - e.score);
}

}  // namespace wavetank::tracking
