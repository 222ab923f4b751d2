// The table of a buoy's SPH records and the change between the two finest resolutions
// (buoy_records.hpp).
#include "buoy_records.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include "wavetank/analysis/waves.hpp"

namespace wavetank::pipeline {
namespace {

/// A number of the table: its summary.json key (SI, or the unit its name says), the column it
/// is shown in (two metrics in one column read "a .. b"), the shown unit and scale, and the
/// |value| of the finer record below which its change between resolutions is given as a
/// difference (in the shown unit) rather than relative to it: a relative change of a value
/// near zero (a surge minimum at the rest position, a slack line) says nothing.
struct Metric {
  const char* key;
  int column;
  const char* unit;   ///< shown unit
  double scale;       ///< shown = scale * value
  double near_zero;   ///< [key's unit]
  bool moored, free;  ///< which buoy's table has it
};

constexpr std::array<Metric, 9> kMetrics{{
    {"surge_min", 0, "cm", 100.0, 1e-3, true, true},  // 1 mm
    {"surge_max", 0, "cm", 100.0, 1e-3, true, true},
    {"heave_amplitude", 1, "cm", 100.0, 1e-3, true, true},
    {"pitch_amplitude_deg", 2, "deg", 1.0, 0.5, true, true},
    {"tilt_max_deg", 7, "deg", 1.0, 0.5, true, true},
    {"drift", 3, "cm", 100.0, 1e-3, false, true},
    {"tension_peak", 4, "N", 1.0, 0.01, true, false},
    {"tension_peak_sampled", 5, "N", 1.0, 0.01, true, false},
    {"kr", 6, "-", 1.0, 0.01, true, true},
}};
const char* const kColumns[] = {"surge min .. max [cm]",
                                "heave amplitude [cm]",
                                "pitch amplitude [deg]",
                                "drift [cm]",
                                "peak tension per period [N]",
                                "as sampled [N]",
                                "K_R [-]",
                                "largest tilt [deg]"};

using Values = std::array<std::optional<double>, kMetrics.size()>;

std::size_t index_of(const char* key) {
  for (std::size_t i = 0; i < kMetrics.size(); ++i)
    if (std::string_view(kMetrics[i].key) == key) return i;
  throw std::logic_error(std::string("no metric ") + key);
}

/// First-harmonic amplitude at 1/T over [a0, a1] (analysis::harmonic_fit with three orders,
/// as analysis::compare's amplitude ratio), of a record covering at least two periods of it.
std::optional<double> amplitude(const analysis::Signal& s, const BuoyWindow& win) {
  if (s.t.empty()) return std::nullopt;
  const double a1 = std::min(win.a1, s.t.back());
  const double a0 = std::max(win.a0, s.t.front());
  if (!(a1 > a0 + 2.0 * win.period)) return std::nullopt;
  return analysis::harmonic_fit(clip(s, a0, a1), 1.0 / win.period, 3).harmonics[0].amplitude;
}

Values measure(const Context& ctx, const WaveState& w, const BuoyRecord& r, bool moored,
               const BuoyWindow& win, std::vector<std::string>& notes) {
  Values v;
  const auto set = [&](const char* key, std::optional<double> x) { v[index_of(key)] = x; };
  const auto& surge = r.motion.surge.x;
  if (!surge.empty()) {
    const auto [lo, hi] = std::minmax_element(surge.begin(), surge.end());
    set("surge_min", *lo);
    set("surge_max", *hi);
    if (!moored) set("drift", surge.back() - surge.front());
  }
  set("heave_amplitude", amplitude(r.motion.heave, win));
  if (r.motion.pitch.t.empty()) {
    notes.push_back(r.label + ": " + r.motion.source +
                    " has no orientation (qw..qz) columns: no pitch");
  } else {
    if (auto a = amplitude(r.motion.pitch, win))
      set("pitch_amplitude_deg", *a * 180.0 / std::numbers::pi);
    // The largest tilt over the same window: a buoy that turns about more than the flume's y
    // axis (a yaw, a roll) shows it here and not in the pitch.
    const analysis::Signal& tl = r.motion.tilt;
    std::optional<double> top;
    for (std::size_t i = 0; i < tl.t.size(); ++i)
      if (tl.t[i] >= win.a0 && tl.t[i] <= win.a1) top = std::max(top.value_or(0.0), tl.x[i]);
    if (top) set("tilt_max_deg", *top * 180.0 / std::numbers::pi);
  }
  if (!v[index_of("heave_amplitude")])
    notes.push_back(r.label + ": the record covers less than two periods of t = " + num(win.a0, 3) +
                    " to " + num(win.a1, 3) + " s: no amplitudes");
  if (r.tension) {
    // The fairlead's, as the study quotes it (the first line's when there are several); its
    // peaks per period as the tension table takes them.
    const MooringTension& mt = *r.tension;
    std::size_t f = mt.names.size();
    for (std::size_t i = 0; i < mt.names.size() && f == mt.names.size(); ++i)
      if (mt.names[i].find("fairlead") != std::string::npos ||
          mt.names[i].find("Fairlead") != std::string::npos)
        f = i;
    if (f == mt.names.size()) {
      notes.push_back(r.label + ": " + mt.source + " has no fairlead tension");
    } else {
      const auto& pv = mt.peak[f].x.empty() ? mt.tension[f] : mt.peak[f];
      const auto per = peaks_per_period(pv, win.a0, win.period);
      const auto per_s = peaks_per_period(mt.tension[f], win.a0, win.period);
      if (!per.empty()) set("tension_peak", analysis::mean(per));
      if (!per_s.empty()) set("tension_peak_sampled", analysis::mean(per_s));
    }
  }
  if (!r.gauges.empty()) {
    // As the reflection section's row of a 3D run (sph3d_gauges): from the comparison
    // window's start to the record's end.
    const HealyOverWindow h =
        healy_over_window(ctx, w, r.label, read_eta_gauges(r.gauges), 0.0, true);
    notes.insert(notes.end(), h.notes.begin(), h.notes.end());
    if (h.result) set("kr", h.result->kr);
  }
  return v;
}

std::string signed_num(double x, int digits) {
  std::string s = x > 0 ? "+" : "";  // built piecewise: GCC 12 -Wrestrict false positive on "+" + s
  s += num(x, digits);
  return s;
}

}  // namespace

void buoy_records_table(Context& ctx, const WaveState& w, bool moored, bool synthetic,
                        const std::vector<BuoyRecord>& recs, const BuoyWindow& win,
                        nlohmann::json& js) {
  if (recs.empty()) return;
  std::vector<std::string> notes;
  std::vector<Values> values;
  for (const auto& r : recs) values.push_back(measure(ctx, w, r, moored, win, notes));
  // The columns this buoy's table has: K_R only where a record has gauges.
  const bool any_gauges =
      std::any_of(recs.begin(), recs.end(), [](const BuoyRecord& r) { return !r.gauges.empty(); });
  auto has = [&](const Metric& m) {
    if (std::string_view(m.key) == "kr" && !any_gauges) return false;
    return moored ? m.moored : m.free;
  };
  std::vector<int> columns;
  for (const auto& m : kMetrics)
    if (has(m) && std::find(columns.begin(), columns.end(), m.column) == columns.end())
      columns.push_back(m.column);
  analysis::Table t;
  t.caption =
      std::string(moored ? "Moored" : "Free") + " buoy, wave " + w.wave->name +
      ": its SPH records. Surge: the least and largest x - x(0) over the record; heave and "
      "pitch (the z-y-x Tait-Bryan pitch of the body's orientation): the first-harmonic "
      "amplitude at 1/T over t = " +
      num(win.a0, 3) + " to " + num(win.a1, 3) +
      " s (as the metrics' amplitude ratio); largest tilt: of the body's z axis from the "
      "vertical over the same window, whatever its axis (a turning buoy's pitch is only the "
      "part of its turn about y)" +
      (moored ? "; peak tension: the mean of the fairlead's peak of each period from t = " +
                    num(win.a0, 3) +
                    " s, of the interval peaks and of the samples alone (as the tension table)"
              : std::string("; drift: x at the record's end less x at its start")) +
      (any_gauges ? "; K_R: Healy's envelope fit of the run's gauges, from the comparison "
                    "window's start to the record's end (as the reflection section)"
                  : "") +
      ". Change: finer less coarser, in % of the finer's value (in the column's unit where "
      "that is below 1 mm, 0.5 deg, 0.01 N or 0.01)";
  t.header = {"SPH record", "dp [m]"};
  for (int c : columns) t.header.push_back(kColumns[c]);
  auto cells = [&](auto&& text_of) {
    std::vector<std::string> row;
    for (int c : columns) {
      std::string cell;
      for (std::size_t k = 0; k < kMetrics.size(); ++k)
        if (kMetrics[k].column == c) cell += (cell.empty() ? "" : " .. ") + text_of(k);
      row.push_back(cell);
    }
    return row;
  };
  auto& runs = js["sph_runs"];
  runs = nlohmann::json::array();
  for (std::size_t i = 0; i < recs.size(); ++i) {
    const auto& v = values[i];
    std::vector<std::string> row{recs[i].label, recs[i].dp ? num(*recs[i].dp, 3) : "-"};
    const auto rest = cells([&](std::size_t k) {
      return v[k] ? num(kMetrics[k].scale * *v[k], 3) : std::string("n/a");
    });
    row.insert(row.end(), rest.begin(), rest.end());
    t.rows.push_back(row);
    nlohmann::json j = {{"label", recs[i].label},
                        {"synthetic", synthetic},
                        {"dp", recs[i].dp ? nlohmann::json(*recs[i].dp) : nlohmann::json()},
                        {"window", {win.a0, win.a1}}};
    for (std::size_t k = 0; k < kMetrics.size(); ++k)
      if (has(kMetrics[k])) j[kMetrics[k].key] = v[k] ? nlohmann::json(*v[k]) : nlohmann::json();
    runs.push_back(j);
  }
  // The change between the two finest resolutions: the records with a dp, finest first.
  std::vector<std::size_t> by_dp;
  for (std::size_t i = 0; i < recs.size(); ++i)
    if (recs[i].dp) by_dp.push_back(i);
  std::sort(by_dp.begin(), by_dp.end(),
            [&](std::size_t a, std::size_t b) { return *recs[a].dp < *recs[b].dp; });
  if (by_dp.size() >= 2) {
    const std::size_t f = by_dp[0], c = by_dp[1];
    auto& jc = js["convergence"];
    jc = {{"finer", recs[f].label},
          {"coarser", recs[c].label},
          {"dp_finer", *recs[f].dp},
          {"dp_coarser", *recs[c].dp}};
    std::vector<std::string> row{
        "change, dp " + num(*recs[c].dp, 3) + " to " + num(*recs[f].dp, 3) + " m", ""};
    const auto rest = cells([&](std::size_t k) {
      const auto& vf = values[f][k];
      const auto& vc = values[c][k];
      if (!vf || !vc) return std::string("n/a");
      const Metric& m = kMetrics[k];
      const double d = *vf - *vc;
      const bool relative = std::abs(*vf) >= m.near_zero;
      jc[m.key] = {
          {"change", d},
          {"relative_change", relative ? nlohmann::json(d / std::abs(*vf)) : nlohmann::json()}};
      return relative ? signed_num(100.0 * d / std::abs(*vf), 3) + " %"
                      : signed_num(m.scale * d, 3) + " " + m.unit;
    });
    row.insert(row.end(), rest.begin(), rest.end());
    t.rows.push_back(row);
  } else {
    const std::string kind = moored ? "moored_buoy" : "free_buoy";
    if (by_dp.size() == 1)
      notes.push_back("one record with a dp (" + recs[by_dp[0]].label + ", " +
                      num(*recs[by_dp[0]].dp, 3) +
                      " m): the change between resolutions needs a second, a "
                      "[[wave." +
                      kind + ".sph_run]] with its dp");
    else if (recs.size() >= 2)
      notes.push_back("no record has a dp (sph_dp, or dp in [[wave." + kind +
                      ".sph_run]]): no change between resolutions");
  }
  ctx.report.add_table(t);
  if (!notes.empty()) ctx.report.add_list(notes);
}

}  // namespace wavetank::pipeline
