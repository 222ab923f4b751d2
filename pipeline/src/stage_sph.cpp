// Stage "sph": run the wave's SPH case (skipped when its inputs are unchanged) or read SPH
// outputs that exist (ours: gauges.csv, probes.csv; DualSPHysics: MeasureTool CSVs).
#include <fmt/core.h>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "context.hpp"
#include "wavetank/analysis/readers.hpp"
#include "wavetank/pipeline/stamp.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/run.hpp"

namespace wavetank::pipeline {
namespace {

/// "eta(x=1.035)" -> 1.035; "u(x=1.035,z=-0.05)" -> (x, z); false when not of that form.
bool parse_position(const std::string& name, const std::string& prefix, double& x, double& z) {
  if (name.rfind(prefix + "(x=", 0) != 0) return false;
  const char* p = name.c_str() + prefix.size() + 3;
  char* end = nullptr;
  x = std::strtod(p, &end);
  if (end == p) return false;
  z = 0.0;
  const auto zp = name.find("z=");
  if (zp != std::string::npos) z = std::strtod(name.c_str() + zp + 2, nullptr);
  return true;
}

/// The still-water datum: the gauge's first sample (the SPH surface sits a fraction of dp
/// above z = 0 by the swl gauge's mass threshold), subtracted from the record.
analysis::Signal relative_to_first(const std::vector<double>& t, std::vector<double> v,
                                   double& datum) {
  datum = v.front();
  for (double& x : v) x -= datum;
  return {t, std::move(v)};
}

/// Our probes.csv: its header cells hold commas inside parentheses ("u(x=1.035,z=-0.05)
/// [m/s]"), which the analysis CSV reader splits; read here with commas inside () kept.
struct ProbeTable {
  std::vector<std::string> names;  ///< without the unit
  std::vector<double> time;
  std::vector<std::vector<double>> values;
};

std::vector<std::string> split_outside_parens(const std::string& line) {
  std::vector<std::string> out(1);
  int depth = 0;
  for (char ch : line) {
    if (ch == '(') ++depth;
    if (ch == ')') --depth;
    if (ch == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    if (ch != '\r') out.back() += ch;
  }
  return out;
}

ProbeTable read_probes(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ":1: empty file");
  ProbeTable t;
  const auto head = split_outside_parens(line);
  for (std::size_t i = 1; i < head.size(); ++i) {
    const auto u = head[i].find(" [");
    t.names.push_back(u == std::string::npos ? head[i] : head[i].substr(0, u));
  }
  t.values.resize(t.names.size());
  unsigned n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line == "\r") continue;
    const auto f = split_outside_parens(line);
    if (f.size() != head.size())
      throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": " +
                               std::to_string(f.size()) + " fields where the header has " +
                               std::to_string(head.size()));
    std::vector<double> v(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
      char* end = nullptr;
      v[i] = std::strtod(f[i].c_str(), &end);
      if (f[i].empty() || *end != '\0' || !std::isfinite(v[i]))
        throw std::runtime_error(file.string() + ":" + std::to_string(n) + ":" +
                                 std::to_string(i + 1) + ": '" + f[i] + "' is not a finite number");
    }
    if (!t.time.empty() && !(v[0] > t.time.back()))
      throw std::runtime_error(file.string() + ":" + std::to_string(n) +
                               ": time does not increase");
    t.time.push_back(v[0]);
    for (std::size_t i = 1; i < v.size(); ++i) t.values[i - 1].push_back(v[i]);
  }
  if (t.time.size() < 2) throw std::runtime_error(file.string() + ": fewer than 2 rows");
  return t;
}

void load_ours(const Context& ctx, WaveSph& s, const std::filesystem::path& dir) {
  const auto g = analysis::read_series((dir / "gauges.csv").string());
  for (const auto& c : g.channels) {
    double x = 0, z = 0;
    if (!parse_position(c.name, "eta", x, z)) continue;
    s.eta[x] = relative_to_first(g.time, c.values, s.datum);
  }
  if (s.eta.empty())
    throw std::runtime_error((dir / "gauges.csv").string() + ": no eta(x=..) columns");
  const auto probes = dir / "probes.csv";
  if (!std::filesystem::exists(probes)) return;
  const ProbeTable p = read_probes(probes);
  const auto& f = ctx.campaign->flume;
  double best = 1e300;
  for (std::size_t i = 0; i < p.names.size(); ++i) {
    double x = 0, z = 0;
    if (!parse_position(p.names[i], "u", x, z)) continue;
    const double dist = std::hypot(x - f.gauge_x, z - f.probe_z);
    if (dist >= best) continue;
    std::string wname = p.names[i];  // "u(...)" -> "w(...)" (in place: GCC 12 -Wrestrict)
    wname[0] = 'w';
    for (std::size_t j = 0; j < p.names.size(); ++j)
      if (p.names[j] == wname) {
        best = dist;
        s.u = analysis::Signal{p.time, p.values[i]};
        s.w = analysis::Signal{p.time, p.values[j]};
      }
  }
}

void load_dualsphysics(const Context& ctx, WaveSph& s, const SphSource& src) {
  if (!src.elevation.empty()) {
    const auto e = analysis::read_dualsphysics(src.elevation.string());
    for (const auto& c : e.channels)
      if (!c.position.empty()) s.eta[c.position[0]] = relative_to_first(e.time, c.values, s.datum);
  }
  if (!src.velocity.empty()) {
    const auto v = analysis::read_dualsphysics(src.velocity.string());
    const auto& f = ctx.campaign->flume;
    double best = 1e300;
    for (std::size_t i = 0; i + 2 < v.channels.size(); ++i) {
      const auto& c = v.channels[i];
      if (c.position.size() < 3 || c.name.size() < 2 || c.name.substr(c.name.size() - 2) != ".x")
        continue;
      const double dist = std::hypot(c.position[0] - f.gauge_x, c.position[2] - f.probe_z);
      if (dist >= best) continue;
      best = dist;
      s.u = analysis::Signal{v.time, c.values};
      s.w = analysis::Signal{v.time, v.channels[i + 2].values};  // .x, .y, .z in order
    }
  }
}

}  // namespace

std::string stage_sph(Context& ctx, WaveState& w,
                      const std::function<void(const std::string&)>& progress) {
  const SphSource& src = *w.wave->sph;
  WaveSph s;
  std::string state;
  if (!src.case_file.empty()) {
    const auto dir = ctx.out / "sph" / ("wave_" + w.wave->name);
    const double tmax = src.tmax.value_or(ctx.profile ? ctx.profile->tmax : -1.0);
    const std::string inputs = hex(fnv1a(
        ctx.hash_input("SPH case, wave " + w.wave->name, src.case_file) + "|tmax=" + num(tmax, 12) +
        "|device=" + ctx.options->device + "|" + ctx.options->tool_version));
    const auto stamp_file = ctx.out / "stamps" / ("sph_" + w.wave->name + ".stamp");
    const auto stamp = read_stamp(stamp_file);
    if (!ctx.options->force && stamp && stamp->inputs == inputs &&
        std::filesystem::exists(dir / "gauges.csv")) {
      state = "up to date";
      s.particles = std::stoul(stamp->values.at("particles"));
      s.wall_seconds = std::stod(stamp->values.at("wall_seconds"));
      s.t_end = std::stod(stamp->values.at("t_end"));
      s.steps = std::stoull(stamp->values.at("steps"));
    } else {
      std::filesystem::remove(stamp_file);
      const solver::Case c = solver::read_case(src.case_file);
      solver::RunOptions ro;
      ro.out = dir;
      ro.t_max = tmax;
      ro.threads = ctx.options->threads;
      ro.device = solver::parse_device(ctx.options->device);
      ro.snapshots = false;
      ro.progress_seconds = 5.0;
      ro.on_progress = [&](const solver::RunProgress& p) {
        const auto eta = static_cast<long>(p.eta_seconds);
        progress(fmt::format("t = {:.2f} / {:.2f} s, {:.0f} steps/s, ETA {}:{:02d}, {} particles",
                             p.t, p.t_end, p.steps_per_second, eta / 60, eta % 60, p.particles));
      };
      // The GPU backend takes the same options (threads aside); a case it refuses fails this
      // stage with its message, as any run error does.
      const solver::RunResult r = solver::run_case(c, ro);
      s.particles = r.particles;
      s.wall_seconds = r.wall_seconds;
      s.t_end = r.t_end;
      s.steps = r.steps;
      s.ran = true;
      write_stamp(stamp_file, {inputs,
                               {{"particles", std::to_string(r.particles)},
                                {"wall_seconds", num(r.wall_seconds, 8)},
                                {"t_end", num(r.t_end, 10)},
                                {"steps", std::to_string(r.steps)}}});
    }
    s.source = dir.string();
    load_ours(ctx, s, dir);
  } else if (!src.outputs.empty()) {
    ctx.hash_input("SPH outputs, wave " + w.wave->name, src.outputs / "gauges.csv");
    s.source = src.outputs.string() + " (existing outputs)";
    load_ours(ctx, s, src.outputs);
    state = "existing outputs";
  } else {
    if (!src.elevation.empty())
      ctx.hash_input("MeasureTool elevation, wave " + w.wave->name, src.elevation);
    if (!src.velocity.empty())
      ctx.hash_input("MeasureTool velocity, wave " + w.wave->name, src.velocity);
    s.source = src.elevation.string() + " (DualSPHysics outputs)";
    load_dualsphysics(ctx, s, src);
    state = "existing outputs";
  }
  w.sph = std::move(s);
  return state;
}

}  // namespace wavetank::pipeline
