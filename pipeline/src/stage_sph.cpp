// Stage "sph": run the wave's SPH case (skipped when its inputs are unchanged) or read SPH
// outputs that exist (ours: gauges.csv, probes.csv; DualSPHysics: MeasureTool CSVs).
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "context.hpp"
#include "wavetank/analysis/readers.hpp"
#include "wavetank/pipeline/stamp.hpp"
#include "wavetank/pipeline/sweep.hpp"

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

std::map<double, analysis::Signal> read_eta_gauges(const std::filesystem::path& gauges_csv) {
  const auto g = analysis::read_series(gauges_csv.string());
  std::map<double, analysis::Signal> eta;
  for (const auto& c : g.channels) {
    double x = 0, z = 0, datum = 0;
    if (parse_position(c.name, "eta", x, z)) eta[x] = relative_to_first(g.time, c.values, datum);
  }
  if (eta.empty()) throw std::runtime_error(gauges_csv.string() + ": no eta(x=..) columns");
  return eta;
}

std::vector<SphTask> plan_sph_tasks(Context& ctx) {
  std::vector<SphTask> tasks;
  for (const auto& ws : ctx.waves) {
    const Wave& w = *ws.wave;
    if (!w.sph || w.sph->case_file.empty()) continue;
    const SphSource& src = *w.sph;
    SphTask t;
    t.wave = w.name;
    t.dir = ctx.out / "sph" / ("wave_" + w.name);
    t.tmax = src.tmax.value_or(ctx.profile ? ctx.profile->tmax : -1.0);
    t.case_file = src.case_file;
    std::string case_hash;
    if (!src.case_values.empty()) {
      // A templated case: its expanded text is what runs, and what the hash is of.
      const std::string text = sweep_case_text(*ctx.campaign, w);
      t.case_file = ctx.out / "cases" / (w.name + ".xml");
      std::filesystem::create_directories(t.case_file.parent_path());
      std::ofstream(t.case_file, std::ios::binary) << text;
      case_hash = hex(fnv1a(text));
      ctx.inputs.push_back(
          {"SPH case, wave " + w.name + " (" + src.case_file.string() + " with its sweep values)",
           t.case_file.string(), case_hash});
    } else {
      case_hash = ctx.hash_input("SPH case, wave " + w.name, src.case_file);
    }
    t.inputs = hex(fnv1a(case_hash + "|tmax=" + num(t.tmax, 12) + "|device=" + ctx.options->device +
                         "|" + ctx.options->tool_version));
    t.stamp = ctx.out / "stamps" / ("sph_" + w.name + ".stamp");
    const auto stamp = read_stamp(t.stamp);
    t.up_to_date = !ctx.options->force && stamp && stamp->inputs == t.inputs &&
                   std::filesystem::exists(t.dir / "gauges.csv");
    SphRun r;
    r.task = t;
    if (t.up_to_date) {
      r.particles = std::stoul(stamp->values.at("particles"));
      r.wall_seconds = std::stod(stamp->values.at("wall_seconds"));
      r.t_end = std::stod(stamp->values.at("t_end"));
      r.steps = std::stoull(stamp->values.at("steps"));
    } else {
      std::filesystem::remove(t.stamp);
      r.error = "not run";
    }
    ctx.sph_runs[w.name] = r;
    tasks.push_back(t);
  }
  return tasks;
}

void write_sph_stamp(const SphRun& r) {
  write_stamp(r.task.stamp, {r.task.inputs,
                             {{"particles", std::to_string(r.particles)},
                              {"wall_seconds", num(r.wall_seconds, 8)},
                              {"t_end", num(r.t_end, 10)},
                              {"steps", std::to_string(r.steps)}}});
}

std::string stage_sph(Context& ctx, WaveState& w,
                      const std::function<void(const std::string&)>& /*progress*/) {
  const SphSource& src = *w.wave->sph;
  WaveSph s;
  std::string state;
  if (!src.case_file.empty()) {
    const SphRun& r = ctx.sph_runs.at(w.wave->name);
    if (!r.error.empty()) throw std::runtime_error(r.error);
    const auto& dir = r.task.dir;
    if (r.task.up_to_date) state = "up to date";
    s.particles = r.particles;
    s.wall_seconds = r.wall_seconds;
    s.t_end = r.t_end;
    s.steps = r.steps;
    s.ran = r.ran;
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
