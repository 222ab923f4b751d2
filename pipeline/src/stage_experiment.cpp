// Stages "experiment" (the wavemaker .dat, put on the master clock by correlating its paddle
// record with the paddle motion that drives the SPH piston) and "tracking" (the buoy's video
// or its tracked trajectory, put on the master clock by correlating its heave with the gauge
// record shifted by the wave's travel time from the gauge to the buoy).
#include <fmt/core.h>
#include <cmath>

#include "context.hpp"
#include "wavetank/analysis/readers.hpp"
#include "wavetank/pipeline/stamp.hpp"
#if WAVETANK_HAVE_TRACKING
#include "wavetank/tracking/tracker.hpp"
#endif

namespace wavetank::pipeline {
namespace {

/// The automatic offset, or the campaign's manual one when the correlation fails or is weak.
OffsetEstimate offset_or_manual(const std::string& source, const std::string& against,
                                const analysis::Signal& ref, const analysis::Signal& sig,
                                const AlignOptions& ao, std::optional<double> manual) {
  OffsetEstimate e;
  std::string why;
  try {
    e = estimate_offset(ref, sig, ao);
    if (e.correlation < 0.7) why = "peak correlation " + num(e.correlation, 3) + " < 0.7";
  } catch (const std::exception& ex) {
    why = ex.what();
  }
  e.source = source;
  e.against = against;
  if (why.empty()) {
    if (manual && std::abs(*manual - e.offset) > 3.0 * e.uncertainty + 0.05)
      e.warnings.push_back("the campaign's manual offset " + num(*manual) +
                           " s differs from the estimate; the estimate is used");
    return e;
  }
  if (!manual)
    throw std::runtime_error(source + ": automatic alignment failed (" + why +
                             ") and the campaign gives no manual offset");
  OffsetEstimate m;
  m.source = source;
  m.against = against;
  m.method = "manual";
  m.offset = *manual;
  m.uncertainty = std::nan("");
  m.warnings.push_back("automatic alignment failed (" + why + "); manual offset used");
  return m;
}

}  // namespace

void stage_experiment(Context& ctx, WaveState& w) {
  const Experiment& e = *w.wave->experiment;
  if (e.dat.empty()) return;
  ctx.hash_input("wavemaker .dat, wave " + w.wave->name, e.dat);
  const auto ts =
      analysis::read_wavemaker_dat(e.dat.string(), analysis::parse_dat_mapping(e.dat_columns));
  if (w.wave->kind != WaveKind::regular) {
    // An irregular sea's statistics and spectrum need no common clock; a solitary wave's record
    // is compared crest to crest. The .dat stays on its own clock, moved by dat_offset if given.
    const double off = e.dat_offset.value_or(0.0);
    w.exp.eta = shift({ts.time, ts.channel(e.gauge_column).values}, off);
    OffsetEstimate m;
    m.source = "wave " + w.wave->name + " wavemaker .dat";
    m.against = "nothing (" + to_string(w.wave->kind) + " wave: clock-free comparison)";
    m.method = e.dat_offset ? "manual" : "none";
    m.offset = off;
    m.uncertainty = std::nan("");
    ctx.offsets.push_back(m);
    w.exp.dat_offset = m;
    return;
  }
  const analysis::Signal paddle{ts.time, ts.channel(e.paddle_column).values};
  const WaveTheory& th = *w.theory;
  const double T = th.paddle.period;
  // Reference: the piston motion on the master clock (t = 0: the paddle starts, as in SPH),
  // from two periods of rest through the ramp to eight periods: the onset fixes the period.
  analysis::Signal ref;
  for (double t = -2.0 * T; t <= 8.0 * T; t += T / 100.0) {
    ref.t.push_back(t);
    ref.x.push_back(wavetheory::madsen_displacement(th.paddle, t));
  }
  AlignOptions ao;
  ao.period = T;
  ao.min_offset = ts.time.front() - 8.0 * T;
  ao.max_offset = ts.time.back();
  const OffsetEstimate off =
      offset_or_manual("wave " + w.wave->name + " wavemaker .dat", "the SPH piston's Madsen motion",
                       ref, paddle, ao, e.dat_offset);
  ctx.offsets.push_back(off);
  w.exp.dat_offset = off;
  w.exp.paddle = shift(paddle, off.offset);
  w.exp.eta = shift({ts.time, ts.channel(e.gauge_column).values}, off.offset);
  for (std::size_t i = 0; i < e.reflection_columns.size(); ++i)
    w.exp.eta_array[ctx.campaign->flume.reflection_gauges[i]] =
        shift({ts.time, ts.channel(e.reflection_columns[i]).values}, off.offset);
}

std::string stage_tracking(
    Context& ctx, WaveState& w,
    [[maybe_unused]] const std::function<void(const std::string&)>& progress) {
  const Experiment& e = *w.wave->experiment;
  const Buoy& buoy = ctx.campaign->buoy;
  std::string state;
  BodyMotion m;
  if (!e.video.empty()) {
#if WAVETANK_HAVE_TRACKING
    const auto csv = ctx.out / "tracking" / ("wave_" + w.wave->name + ".csv");
    const std::string inputs =
        hex(fnv1a(ctx.hash_input("video, wave " + w.wave->name, e.video) +
                  "|D=" + num(2 * buoy.radius, 12) + "|rest=" + num(e.video_rest.first, 6) + "," +
                  num(e.video_rest.second, 6) + "|" + ctx.options->tool_version));
    const auto stamp_file = ctx.out / "stamps" / ("tracking_" + w.wave->name + ".stamp");
    const auto stamp = read_stamp(stamp_file);
    if (!ctx.options->force && stamp && stamp->inputs == inputs && std::filesystem::exists(csv)) {
      state = "up to date";
      w.exp.track_summary = stamp->values.count("summary") ? stamp->values.at("summary") : "";
    } else {
      std::filesystem::remove(stamp_file);
      tracking::TrackOptions to;
      to.method = tracking::Method::outline;
      to.diameter = 2.0 * buoy.radius;
      if (e.video_rest.second > e.video_rest.first) to.rest_window = e.video_rest;
      const auto r = tracking::track_video(e.video, to, [&](long done, long total) {
        if (done % 30 == 0) progress(fmt::format("frame {} / {}", done, total));
      });
      std::filesystem::create_directories(csv.parent_path());
      tracking::write_trajectory_csv(csv, r);
      w.exp.track_summary = fmt::format(
          "{} frames, {} tracked, {} lost, scale from {} ({:.4g} m/px), {:.1f} s", r.frames,
          r.tracked, r.lost, r.scale_source, r.diameter_scale.value_or(r.metres_per_px), r.seconds);
      write_stamp(stamp_file, {inputs, {{"summary", w.exp.track_summary}}});
    }
    m = read_trajectory(csv);
#else
    throw std::runtime_error("wavetank was built without tracking (OpenCV): the video " +
                             e.video.string() + " cannot be tracked; give a tracked trajectory");
#endif
  } else if (!e.trajectory.empty()) {
    ctx.hash_input("trajectory, wave " + w.wave->name, e.trajectory);
    m = read_trajectory(e.trajectory);
    state = "existing trajectory";
  } else {
    return "no video";
  }
  // The buoy heaves with the surface at its position: the gauge record (or theory) moved by
  // the phase travel time (x_buoy - x_gauge) / c of linear dispersion.
  const WaveTheory& th = *w.theory;
  const double T = th.paddle.period;
  const double travel = (buoy.x - ctx.campaign->flume.gauge_x) / th.stokes.wave.celerity;
  analysis::Signal ref;
  std::string against;
  if (w.exp.eta) {
    ref = shift(*w.exp.eta, -travel);
    against = "the gauge record moved by the travel time " + num(travel, 3) + " s";
  } else {
    std::vector<double> t;
    for (double s = 0.0; s <= 12.0 * T; s += T / 100.0) t.push_back(s);
    ref = theory_eta(th, buoy.x, t);
    against = "the theory surface at the buoy";
  }
  AlignOptions ao;
  ao.period = T;
  ao.min_offset = m.heave.t.front() - ref.t.back();
  ao.max_offset = m.heave.t.back() - ref.t.front();
  const OffsetEstimate off = offset_or_manual("wave " + w.wave->name + " video", against, ref,
                                              m.heave, ao, e.video_offset);
  ctx.offsets.push_back(off);
  w.exp.video_offset = off;
  m.surge = shift(m.surge, off.offset);
  m.heave = shift(m.heave, off.offset);
  w.exp.buoy = m;
  return state;
}

}  // namespace wavetank::pipeline
