// The campaign reader: toml++ tables -> Campaign, with every key checked (type, range, unknown
// keys) and every error naming the file, line, column and key.
#include "wavetank/pipeline/campaign.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

namespace wavetank::pipeline {
namespace {

/// Reads one table of the campaign, knowing where it came from for messages.
class TableReader {
 public:
  TableReader(const toml::table& t, std::string file, std::string path, std::filesystem::path base)
      : t_(t), file_(std::move(file)), path_(std::move(path)), base_(std::move(base)) {}

  [[noreturn]] void fail(const toml::node* n, const std::string& key,
                         const std::string& what) const {
    const auto& src = n ? n->source() : t_.source();
    std::ostringstream os;
    os << file_ << ':' << src.begin.line << ':' << src.begin.column << ": key '" << full(key)
       << "': " << what;
    throw CampaignError(os.str());
  }

  /// Every key of the table must be one of `allowed`.
  void only(std::initializer_list<std::string_view> allowed) const {
    for (const auto& [k, v] : t_) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(&v, std::string(k.str()), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  const toml::node* get(const std::string& key) const { return t_.get(key); }
  bool has(const std::string& key) const { return t_.contains(key); }

  std::optional<double> opt_number(const std::string& key, double lo, double hi,
                                   const std::string& what) const {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    std::optional<double> v = n->value<double>();
    if (!n->is_number() || !v) fail(n, key, "expected a number (" + what + ")");
    if (!(*v >= lo && *v <= hi))
      fail(n, key, "expected " + what + " in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(*v));
    return v;
  }
  double number(const std::string& key, double lo, double hi, const std::string& what) const {
    auto v = opt_number(key, lo, hi, what);
    if (!v) fail(nullptr, key, "missing (expected " + what + ")");
    return *v;
  }
  std::optional<std::string> opt_string(const std::string& key, const std::string& what) const {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(n, key, "expected a string (" + what + ")");
    return n->value<std::string>();
  }
  std::string string(const std::string& key, const std::string& what) const {
    auto v = opt_string(key, what);
    if (!v) fail(nullptr, key, "missing (expected " + what + ")");
    return *v;
  }
  bool boolean(const std::string& key, bool fallback) const {
    const toml::node* n = get(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(n, key, "expected true or false");
    return *n->value<bool>();
  }
  int integer(const std::string& key, int lo, int hi, const std::string& what) const {
    const toml::node* n = get(key);
    if (!n) fail(nullptr, key, "missing (expected " + what + ")");
    if (!n->is_integer()) fail(n, key, "expected an integer (" + what + ")");
    const auto v = *n->value<std::int64_t>();
    if (v < lo || v > hi)
      fail(n, key,
           "expected " + what + " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(v);
  }
  /// A path that must exist (relative to the campaign's folder).
  std::filesystem::path existing_path(const std::string& key, const std::string& what) const {
    const std::string s = string(key, what);
    const std::filesystem::path p = resolve(s);
    if (!std::filesystem::exists(p))
      fail(get(key), key, "file not found: " + p.string() + " (expected " + what + ")");
    return p;
  }
  std::filesystem::path opt_existing_path(const std::string& key, const std::string& what) const {
    return has(key) ? existing_path(key, what) : std::filesystem::path{};
  }
  std::filesystem::path resolve(const std::string& s) const {
    std::filesystem::path p(s);
    return p.is_absolute() ? p : (base_ / p).lexically_normal();
  }
  std::vector<double> numbers(const std::string& key, const std::string& what) const {
    const toml::node* n = get(key);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a) fail(n, key, "expected an array of numbers (" + what + ")");
    std::vector<double> out;
    for (const auto& e : *a) {
      auto v = e.value<double>();
      if (!e.is_number() || !v) fail(&e, key, "expected numbers only (" + what + ")");
      out.push_back(*v);
    }
    return out;
  }
  std::vector<std::string> strings(const std::string& key, const std::string& what) const {
    const toml::node* n = get(key);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a) fail(n, key, "expected an array of strings (" + what + ")");
    std::vector<std::string> out;
    for (const auto& e : *a) {
      if (!e.is_string()) fail(&e, key, "expected strings only (" + what + ")");
      out.push_back(*e.value<std::string>());
    }
    return out;
  }
  std::optional<std::pair<double, double>> opt_window(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    auto v = numbers(key, "[t0, t1] in s");
    if (v.size() != 2 || !(v[0] < v[1])) fail(get(key), key, "expected [t0, t1] with t0 < t1 [s]");
    return std::make_pair(v[0], v[1]);
  }
  TableReader sub(const std::string& key, bool required) const {
    const toml::node* n = get(key);
    if (!n) {
      if (required) fail(nullptr, key, "missing table");
      static const toml::table empty;
      return TableReader(empty, file_, full(key), base_);
    }
    if (!n->is_table()) fail(n, key, "expected a table [" + full(key) + "]");
    return TableReader(*n->as_table(), file_, full(key), base_);
  }
  const std::string& file() const { return file_; }
  const std::filesystem::path& base() const { return base_; }
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const toml::table& table() const { return t_; }

  static std::string fmt(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

 private:
  const toml::table& t_;
  std::string file_, path_;
  std::filesystem::path base_;
};

}  // namespace

std::string to_string(WaveKind k) {
  switch (k) {
    case WaveKind::irregular:
      return "irregular";
    case WaveKind::solitary:
      return "solitary";
    case WaveKind::regular:
      break;
  }
  return "regular";
}

namespace {

SphSource read_sph(const TableReader& r) {
  r.only({"case", "outputs", "elevation", "velocity", "tmax"});
  SphSource s;
  if (r.has("case")) s.case_template = r.string("case", "an SPH case .xml (may hold {dp})");
  s.outputs = r.opt_existing_path("outputs", "a folder with gauges.csv/probes.csv");
  s.elevation = r.opt_existing_path("elevation", "a DualSPHysics MeasureTool -elevation CSV");
  s.velocity = r.opt_existing_path("velocity", "a DualSPHysics MeasureTool -vars:vel CSV");
  s.tmax = r.opt_number("tmax", 1e-3, 1e4, "the physical time to simulate [s]");
  if (s.case_template.empty() && s.outputs.empty() && s.elevation.empty())
    r.fail(nullptr, "case", "give a case to run, or existing outputs (outputs, elevation)");
  return s;
}

Experiment read_experiment(const TableReader& r) {
  r.only({"dat", "dat_columns", "paddle_column", "gauge_column", "reflection_columns", "dat_offset",
          "video", "trajectory", "video_offset", "video_rest", "synthetic"});
  Experiment e;
  e.dat = r.opt_existing_path("dat", "the wavemaker acquisition .dat");
  if (!e.dat.empty()) e.dat_columns = r.string("dat_columns", "the .dat column mapping");
  if (auto v = r.opt_string("paddle_column", "a channel of the .dat")) e.paddle_column = *v;
  if (auto v = r.opt_string("gauge_column", "a channel of the .dat")) e.gauge_column = *v;
  e.reflection_columns = r.strings("reflection_columns", "channels at flume.reflection_gauges");
  e.dat_offset = r.opt_number("dat_offset", -1e4, 1e4, "the .dat clock offset [s]");
  e.video = r.opt_existing_path("video", "a video of the buoy");
  e.trajectory = r.opt_existing_path("trajectory", "a tracked trajectory CSV");
  e.video_offset = r.opt_number("video_offset", -1e4, 1e4, "the video clock offset [s]");
  if (r.has("video_rest")) {
    auto w = r.opt_window("video_rest");
    e.video_rest = *w;
  }
  e.synthetic = r.boolean("synthetic", false);
  return e;
}

/// The range of a buoy record's particle spacing dp [m].
constexpr double kDpMin = 1e-5, kDpMax = 1.0;

/// [[wave.moored_buoy.sph_run]] / [[wave.free_buoy.sph_run]]: further SPH records of the buoy.
std::vector<BuoySphRun> read_buoy_sph_runs(const TableReader& r, bool moored) {
  std::vector<BuoySphRun> out;
  const toml::node* runs = r.get("sph_run");
  if (!runs) return out;
  const std::string tables = "[[" + r.full("sph_run") + "]] tables";
  const toml::array* a = runs->as_array();
  if (!a || a->empty()) r.fail(runs, "sph_run", "expected one or more " + tables);
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& n = *a->get(i);
    if (!n.is_table()) r.fail(&n, "sph_run", "expected " + tables);
    const TableReader rr(*n.as_table(), r.file(), r.full("sph_run[" + std::to_string(i) + "]"),
                         r.base());
    if (!moored && rr.has("sph_mooring"))
      rr.fail(rr.get("sph_mooring"), "sph_mooring",
              "a free buoy has no line (sph_mooring is the moored buoy's)");
    if (moored)
      rr.only({"label", "dp", "sph_bodies", "mk", "sph_mooring", "sph_gauges", "sph_about"});
    else
      rr.only({"label", "dp", "sph_bodies", "mk", "sph_gauges", "sph_about"});
    BuoySphRun s;
    s.label = rr.string("label", "the record's row and legend entry, e.g. \"dp 0.004\"");
    if (s.label.empty()) rr.fail(rr.get("label"), "label", "expected a non-empty label");
    s.dp = rr.opt_number("dp", kDpMin, kDpMax, "the run's particle spacing dp [m]");
    s.sph_bodies = rr.existing_path("sph_bodies", "bodies.csv or FloatingInfo CSV");
    s.mk = rr.integer("mk", 0, 1 << 20, "the buoy's mkbound");
    if (moored)
      s.sph_mooring = rr.opt_existing_path("sph_mooring", "mooring.csv or MoorDynPlus_tension.csv");
    s.sph_gauges = rr.opt_existing_path("sph_gauges", "the run's gauges.csv");
    if (auto v = rr.opt_string("sph_about", "a description of the SPH run")) s.sph_about = *v;
    out.push_back(std::move(s));
  }
  return out;
}

BuoyRun read_buoy_run(const TableReader& r, bool moored) {
  r.only({"sph_bodies", "mk", "sph_mooring", "experiment", "experiment_offset", "published",
          "published_peak", "published_excursion", "agreement_factor", "published_peak_below",
          "synthetic", "experiment_synthetic", "sph_about", "sph_gauges", "sph_dp", "sph_label",
          "sph_run"});
  BuoyRun b;
  b.sph_bodies = r.opt_existing_path("sph_bodies", "bodies.csv or FloatingInfo CSV");
  if (!b.sph_bodies.empty()) b.mk = r.integer("mk", 0, 1 << 20, "the buoy's mkbound");
  for (const char* k : {"sph_gauges", "sph_dp", "sph_label"})
    if (r.has(k) && b.sph_bodies.empty())
      r.fail(r.get(k), k, std::string(k) + " describes the SPH record: it needs sph_bodies");
  b.sph_gauges = r.opt_existing_path("sph_gauges", "the SPH run's gauges.csv");
  b.sph_dp = r.opt_number("sph_dp", kDpMin, kDpMax, "the SPH run's particle spacing dp [m]");
  b.sph_label = r.opt_string("sph_label", "the SPH record's row and legend entry").value_or("");
  if (r.has("sph_label") && b.sph_label.empty())
    r.fail(r.get("sph_label"), "sph_label", "expected a non-empty label");
  b.more_sph = read_buoy_sph_runs(r, moored);
  if (!b.more_sph.empty() && b.sph_bodies.empty())
    r.fail(r.get("sph_run"), "sph_run",
           "a further SPH record stands beside the first: give the first's sph_bodies and mk");
  // Each record is a row (and a summary entry) of its own, and the convergence change is
  // between two resolutions: labels and dp values are each given once.
  const toml::array* runs = r.has("sph_run") ? r.get("sph_run")->as_array() : nullptr;
  std::vector<std::pair<std::string, const toml::node*>> labels;
  std::vector<std::pair<double, const toml::node*>> dps;
  if (!b.sph_bodies.empty())
    labels.push_back({b.sph_label.empty() ? "SPH" : b.sph_label, r.get("sph_label")});
  if (b.sph_dp) dps.push_back({*b.sph_dp, r.get("sph_dp")});
  for (std::size_t i = 0; i < b.more_sph.size(); ++i) {
    const toml::table& t = *runs->get(i)->as_table();
    const std::string at = "sph_run[" + std::to_string(i) + "].";
    for (const auto& [l, n] : labels)
      if (l == b.more_sph[i].label)
        r.fail(t.get("label"), at + "label",
               "duplicate label '" + l + "' (each SPH record of the buoy is a row of its own" +
                   (n ? ")" : "; the first record's is \"SPH\" unless sph_label says)"));
    labels.push_back({b.more_sph[i].label, t.get("label")});
    if (!b.more_sph[i].dp) continue;
    for (const auto& [d, n] : dps)
      if (std::abs(d - *b.more_sph[i].dp) <= 1e-12 * d)
        r.fail(t.get("dp"), at + "dp",
               "a second record with dp = " + TableReader::fmt(d) +
                   " m: give dp to one record per resolution (the convergence change is "
                   "between the two finest)");
    dps.push_back({*b.more_sph[i].dp, t.get("dp")});
  }
  b.sph_mooring = r.opt_existing_path("sph_mooring", "mooring.csv or MoorDynPlus_tension.csv");
  b.experiment = r.opt_existing_path("experiment", "a trajectory CSV with surge and heave");
  b.experiment_offset = r.opt_number("experiment_offset", -1e4, 1e4, "clock offset [s]");
  b.published = r.opt_string("published", "the reference study's numbers").value_or("");
  b.published_peak =
      r.opt_number("published_peak", 0.0, 1e9, "the study's peak tension per period [N]")
          .value_or(0.0);
  b.published_excursion = r.opt_number("published_excursion", 0.0, 100.0,
                                       "the study's largest distance of the buoy from its rest [m]")
                              .value_or(0.0);
  b.agreement_factor =
      r.opt_number("agreement_factor", 1.0, 1e3,
                   "the factor within which a peak tension agrees with published_peak [-]")
          .value_or(1.5);
  b.published_peak_below = r.boolean("published_peak_below", false);
  b.synthetic = r.boolean("synthetic", false);
  b.experiment_synthetic = r.boolean("experiment_synthetic", false);
  if (auto v = r.opt_string("sph_about", "a description of the SPH run")) b.sph_about = *v;
  return b;
}

/// An irregular or solitary [[wave]]: its own keys; what only a regular wave has is refused.
Wave read_other_wave(const TableReader& r, Wave w) {
  for (const char* k : {"period", "stroke", "free_buoy", "moored_buoy", "sph3d_gauges"})
    if (r.has(k))
      r.fail(r.table().get(k), k,
             "a " + to_string(w.kind) + " wave has no " + k +
                 " (the period, stroke and buoy comparisons are those of a regular wave)");
  if (w.kind == WaveKind::irregular) {
    if (r.has("height") || r.has("theory"))
      r.fail(r.table().get(r.has("height") ? "height" : "theory"),
             r.has("height") ? "height" : "theory",
             "an irregular wave is given by spectrum, hm0, tp (and gamma)");
    SeaState sea;
    if (auto v = r.opt_string("spectrum", "jonswap or pierson-moskowitz")) sea.spectrum = *v;
    if (sea.spectrum != "jonswap" && sea.spectrum != "pierson-moskowitz")
      r.fail(r.table().get("spectrum"), "spectrum",
             "expected \"jonswap\" or \"pierson-moskowitz\"");
    sea.hm0 = r.number("hm0", 1e-5, 10.0, "the target significant height Hm0 [m]");
    sea.tp = r.number("tp", 0.1, 100.0, "the target peak period Tp [s]");
    if (r.has("gamma")) {
      if (sea.spectrum != "jonswap")
        r.fail(r.table().get("gamma"), "gamma",
               "gamma is the JONSWAP peak enhancement: set spectrum = \"jonswap\"");
      sea.gamma = r.number("gamma", 1.0, 20.0, "the JONSWAP peak enhancement gamma [-]");
    }
    if (r.has("band")) {
      const auto b = *r.opt_window("band");
      if (b.first <= 0.0 || b.second <= b.first)
        r.fail(r.table().get("band"), "band",
               "expected [f_min, f_max] in units of fp with 0 < f_min < f_max");
      sea.band = b;
    }
    w.period = sea.tp;
    w.sea = sea;
  } else {
    for (const char* k : {"spectrum", "hm0", "tp", "gamma", "band"})
      if (r.has(k)) r.fail(r.table().get(k), k, "a solitary wave is given by height (and theory)");
    w.height = r.number("height", 1e-5, 10.0, "the solitary wave's height H [m]");
    if (auto v = r.opt_string("theory", "rayleigh, boussinesq or kdv")) w.solitary_theory = *v;
    if (w.solitary_theory != "rayleigh" && w.solitary_theory != "boussinesq" &&
        w.solitary_theory != "kdv")
      r.fail(r.table().get("theory"), "theory", "expected \"rayleigh\", \"boussinesq\" or \"kdv\"");
  }
  w.window = r.opt_window("window");
  if (r.has("sph")) w.sph = read_sph(r.sub("sph", true));
  if (r.has("experiment")) w.experiment = read_experiment(r.sub("experiment", true));
  if (w.experiment && (!w.experiment->video.empty() || !w.experiment->trajectory.empty() ||
                       !w.experiment->reflection_columns.empty()))
    r.fail(r.table().get("experiment"), "experiment",
           "a " + to_string(w.kind) +
               " wave's experiment is its gauge record (dat, gauge_column, dat_offset); video, "
               "trajectory and reflection_columns are for regular waves");
  return w;
}

Wave read_wave(const TableReader& r) {
  r.only({"name", "kind", "period", "stroke", "height", "window", "sph", "experiment", "free_buoy",
          "moored_buoy", "sph3d_gauges", "sph3d_about", "spectrum", "hm0", "tp", "gamma", "band",
          "theory"});
  Wave w;
  w.name = r.string("name", "a short name, e.g. \"C\"");
  const std::string kind =
      r.opt_string("kind", "regular, irregular or solitary").value_or("regular");
  if (kind == "irregular" || kind == "solitary") {
    w.kind = kind == "irregular" ? WaveKind::irregular : WaveKind::solitary;
    return read_other_wave(r, std::move(w));
  }
  if (kind != "regular")
    r.fail(r.table().get("kind"), "kind", "expected \"regular\", \"irregular\" or \"solitary\"");
  for (const char* k : {"spectrum", "hm0", "tp", "gamma", "band", "theory"})
    if (r.has(k))
      r.fail(r.table().get(k), k,
             std::string("a regular wave has no ") + k +
                 " (set kind = \"irregular\" or \"solitary\")");
  w.period = r.number("period", 0.1, 100.0, "the wave period T [s]");
  w.stroke = r.opt_number("stroke", 1e-5, 10.0, "the paddle stroke S0 [m]");
  w.height = r.opt_number("height", 1e-5, 10.0, "the wave height H [m]");
  if (w.stroke.has_value() == w.height.has_value())
    r.fail(nullptr, "stroke", "give exactly one of stroke and height");
  w.window = r.opt_window("window");
  if (r.has("sph")) w.sph = read_sph(r.sub("sph", true));
  if (r.has("experiment")) w.experiment = read_experiment(r.sub("experiment", true));
  if (r.has("free_buoy")) w.free_buoy = read_buoy_run(r.sub("free_buoy", true), false);
  if (r.has("moored_buoy")) w.moored_buoy = read_buoy_run(r.sub("moored_buoy", true), true);
  w.sph3d_gauges = r.opt_existing_path("sph3d_gauges", "a 3D run's gauges.csv");
  if (auto v = r.opt_string("sph3d_about", "a description of the 3D SPH run")) {
    if (w.sph3d_gauges.empty())
      r.fail(r.table().get("sph3d_about"), "sph3d_about", "sph3d_about needs sph3d_gauges");
    w.sph3d_about = *v;
  }
  return w;
}

/// A swept value as text: strings as written, numbers by their shortest round-trip text.
std::string sweep_value(const TableReader& r, const std::string& key, const toml::node& e) {
  if (e.is_string()) return *e.value<std::string>();
  if (e.is_integer()) return std::to_string(*e.value<std::int64_t>());
  if (e.is_floating_point()) {
    std::ostringstream os;
    os.precision(17);
    const double v = *e.value<double>();
    for (int p = 1; p <= 17; ++p) {  // the shortest text that reads back as v
      os.str("");
      os.precision(p);
      os << v;
      if (std::stod(os.str()) == v) break;
    }
    return os.str();
  }
  r.fail(&e, key, "expected strings or numbers (the values the parameter takes)");
}

std::vector<SweepParameter> read_sweep(const TableReader& r, const Campaign& c) {
  std::vector<SweepParameter> out;
  for (const auto& [k, v] : r.table()) {
    const std::string key(k.str());
    const bool name_ok = !key.empty() && std::all_of(key.begin(), key.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
    if (!name_ok)
      r.fail(&v, key,
             "expected a parameter name of letters, digits, '_' or '-' ({NAME} in a case)");
    const toml::array* a = v.as_array();
    if (!a || a->empty()) r.fail(&v, key, "expected a non-empty array of values");
    SweepParameter p{key, {}, static_cast<int>(v.source().begin.line)};
    std::set<std::string> seen;
    for (const auto& e : *a) {
      std::string s = sweep_value(r, key, e);
      if (s.empty()) r.fail(&e, key, "expected non-empty values");
      if (!seen.insert(s).second) r.fail(&e, key, "duplicate value '" + s + "'");
      if (key == "wave" &&
          std::none_of(c.waves.begin(), c.waves.end(), [&](const Wave& w) { return w.name == s; }))
        r.fail(&e, key, "no [[wave]] named '" + s + "'");
      p.values.push_back(std::move(s));
    }
    out.push_back(std::move(p));
  }
  // toml++ keeps a table's keys sorted; the combinations follow the order written.
  std::stable_sort(out.begin(), out.end(), [](const SweepParameter& a, const SweepParameter& b) {
    return a.line < b.line;
  });
  return out;
}

SlurmSettings read_slurm(const TableReader& r) {
  r.only({"partition", "account", "time", "gpus_per_task", "cpus_per_task", "mem", "signal_seconds",
          "checkpoint_minutes", "extra"});
  SlurmSettings s;
  s.partition = r.opt_string("partition", "a Slurm partition").value_or("");
  s.account = r.opt_string("account", "a Slurm account").value_or("");
  s.time = r.opt_string("time", "a time limit per task, e.g. \"04:00:00\"").value_or("");
  if (r.has("gpus_per_task"))
    s.gpus_per_task = r.integer("gpus_per_task", 0, 64, "GPUs per array task");
  if (r.has("cpus_per_task"))
    s.cpus_per_task = r.integer("cpus_per_task", 1, 4096, "CPUs per array task");
  s.mem = r.opt_string("mem", "memory per task, e.g. \"8G\"").value_or("");
  if (r.has("signal_seconds"))
    s.signal_seconds =
        r.integer("signal_seconds", 1, 65535, "seconds before the time limit to checkpoint");
  s.checkpoint_minutes =
      r.opt_number("checkpoint_minutes", 0.0, 1e5, "wall-time minutes between checkpoints")
          .value_or(s.checkpoint_minutes);
  for (const auto& e : r.strings("extra", "#SBATCH options, e.g. \"--qos=long\""))
    if (e.rfind("--", 0) != 0 && e.rfind("-", 0) != 0)
      r.fail(r.get("extra"), "extra", "expected sbatch options starting with '-', got '" + e + "'");
    else
      s.extra.push_back(e);
  return s;
}

Campaign read_tables(const toml::table& root, const std::string& name,
                     const std::filesystem::path& base) {
  TableReader r(root, name, "", base);
  r.only({"title", "notes", "flume", "buoy", "profile", "wave", "decay", "sweep", "slurm"});
  Campaign c;
  c.title = r.string("title", "the report's title");
  c.notes = r.opt_string("notes", "free text for the report").value_or("");

  const TableReader f = r.sub("flume", true);
  f.only({"depth", "gauge_x", "probe_z", "reflection_gauges", "length", "numerical_length"});
  c.flume.depth = f.number("depth", 1e-3, 1e3, "the still-water depth [m]");
  c.flume.gauge_x = f.number("gauge_x", 0.0, 1e4, "the gauge's distance from the paddle [m]");
  c.flume.probe_z = f.number("probe_z", -c.flume.depth, 0.0, "the probe depth, <= 0 [m]");
  c.flume.reflection_gauges = f.numbers("reflection_gauges", "gauge positions [m]");
  if (!std::is_sorted(c.flume.reflection_gauges.begin(), c.flume.reflection_gauges.end()))
    f.fail(f.get("reflection_gauges"), "reflection_gauges", "expected increasing positions");
  c.flume.length = f.opt_number("length", 0.0, 1e4, "paddle to absorber [m]").value_or(0.0);
  c.flume.numerical_length =
      f.opt_number("numerical_length", 0.0, 1e4, "paddle to the SPH beach's shoreline [m]")
          .value_or(0.0);

  if (r.has("buoy")) {
    const TableReader b = r.sub("buoy", true);
    b.only({"radius", "mass", "x", "moored_x"});
    c.buoy.radius = b.number("radius", 1e-4, 100.0, "the sphere's radius [m]");
    c.buoy.mass = b.number("mass", 1e-6, 1e6, "the buoy's mass [kg]");
    c.buoy.x = b.number("x", 0.0, 1e4, "the free buoy's distance from the paddle [m]");
    c.buoy.moored_x =
        b.opt_number("moored_x", 0.0, 1e4, "the moored buoy's distance from the paddle [m]")
            .value_or(c.buoy.x);
  }

  if (r.has("profile")) {
    const TableReader ps = r.sub("profile", true);
    for (const auto& [k, v] : ps.table()) {
      if (!v.is_table()) ps.fail(&v, std::string(k.str()), "expected a table [profile.NAME]");
      const TableReader p = ps.sub(std::string(k.str()), true);
      p.only({"dp", "tmax", "about", "sph_waves"});
      Profile pr;
      pr.name = std::string(k.str());
      pr.dp = p.string("dp", "the particle spacing as in the case file names, e.g. \"0.01\"");
      pr.tmax = p.number("tmax", 1e-3, 1e4, "the physical time to simulate [s]");
      pr.about = p.opt_string("about", "what the profile is for").value_or("");
      pr.sph_waves = p.strings("sph_waves", "names of the waves whose SPH case runs");
      c.profiles.push_back(pr);
    }
  }

  const toml::node* waves = root.get("wave");
  if (!waves) r.fail(nullptr, "wave", "missing: at least one [[wave]] table");
  const toml::array* wa = waves->as_array();
  if (!wa || wa->empty()) r.fail(waves, "wave", "expected one or more [[wave]] tables");
  std::set<std::string> names;
  for (std::size_t i = 0; i < wa->size(); ++i) {
    const toml::node& n = *wa->get(i);
    if (!n.is_table()) r.fail(&n, "wave", "expected [[wave]] tables");
    TableReader wr(*n.as_table(), name, "wave[" + std::to_string(i) + "]", base);
    Wave w = read_wave(wr);
    if (!names.insert(w.name).second) wr.fail(wr.get("name"), "name", "duplicate wave name");
    if (w.experiment && !w.experiment->reflection_columns.empty() &&
        w.experiment->reflection_columns.size() != c.flume.reflection_gauges.size())
      wr.fail(nullptr, "experiment.reflection_columns",
              "expected one column per flume.reflection_gauges entry (" +
                  std::to_string(c.flume.reflection_gauges.size()) + ")");
    for (const auto& [kind, b] :
         {std::pair{"free_buoy", &w.free_buoy}, std::pair{"moored_buoy", &w.moored_buoy}}) {
      if (!*b || !c.flume.reflection_gauges.empty()) continue;
      bool gauges = !(*b)->sph_gauges.empty();
      for (const auto& m : (*b)->more_sph) gauges = gauges || !m.sph_gauges.empty();
      if (gauges)
        wr.fail(nullptr, std::string(kind) + ".sph_gauges",
                "a K_R from gauges needs their positions: give flume.reflection_gauges");
    }
    c.waves.push_back(std::move(w));
  }

  if (r.has("decay")) {
    const TableReader d = r.sub("decay", true);
    d.only({"sph_bodies", "mk", "experiment", "experiment_column", "experiment_period",
            "sph_period", "window", "synthetic", "experiment_synthetic", "sph_about", "release",
            "sph_run"});
    Decay dc;
    dc.sph_bodies = d.opt_existing_path("sph_bodies", "bodies.csv of the decay run");
    if (!dc.sph_bodies.empty()) dc.mk = d.integer("mk", 0, 1 << 20, "the buoy's mkbound");
    dc.experiment = d.opt_existing_path("experiment", "the tracked heave CSV");
    if (auto v = d.opt_string("experiment_column", "a column of the experiment CSV"))
      dc.experiment_column = *v;
    dc.experiment_period =
        d.opt_number("experiment_period", 0.0, 100.0, "the published damped period [s]")
            .value_or(0.0);
    dc.sph_period =
        d.opt_number("sph_period", 0.0, 100.0, "the published SPH damped period [s]").value_or(0.0);
    dc.window = d.opt_window("window");
    dc.synthetic = d.boolean("synthetic", false);
    dc.experiment_synthetic = d.boolean("experiment_synthetic", false);
    if (auto v = d.opt_string("sph_about", "a description of the SPH run")) dc.sph_about = *v;
    dc.release = d.opt_number("release", 1e-6, 1.0, "the release height above equilibrium [m]")
                     .value_or(0.0);
    if (const toml::node* runs = d.get("sph_run")) {
      const toml::array* a = runs->as_array();
      if (!a || a->empty())
        d.fail(runs, "sph_run", "expected one or more [[decay.sph_run]] tables");
      for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::node& n = *a->get(i);
        if (!n.is_table()) d.fail(&n, "sph_run", "expected [[decay.sph_run]] tables");
        const TableReader rr(*n.as_table(), d.file(), d.full("sph_run[" + std::to_string(i) + "]"),
                             d.base());
        rr.only({"bodies", "mk", "label", "about"});
        DecayRun run;
        run.bodies = rr.existing_path("bodies", "bodies.csv of the decay run");
        run.mk = rr.integer("mk", 0, 1 << 20, "the buoy's mkbound");
        run.label = rr.string("label", "the run's row and legend entry");
        if (auto v = rr.opt_string("about", "a description of the SPH run")) run.about = *v;
        dc.more_sph.push_back(std::move(run));
      }
    }
    c.decay = dc;
  }
  if (r.has("sweep")) c.sweep = read_sweep(r.sub("sweep", true), c);
  if (r.has("slurm")) c.slurm = read_slurm(r.sub("slurm", true));
  return c;
}

}  // namespace

Campaign read_campaign_text(const std::string& text, const std::string& name,
                            const std::filesystem::path& base) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << name << ':' << e.source().begin.line << ':' << e.source().begin.column
       << ": not valid TOML: " << e.description();
    throw CampaignError(os.str());
  }
  Campaign c = read_tables(root, name, base);
  c.base_dir = base;
  return c;
}

Campaign read_campaign(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the campaign file");
  std::ostringstream ss;
  ss << in.rdbuf();
  Campaign c = read_campaign_text(ss.str(), file.string(), file.parent_path());
  c.file = file;
  return c;
}

const Profile& find_profile(const Campaign& c, const std::string& name) {
  for (const auto& p : c.profiles)
    if (p.name == name) return p;
  std::string list;
  for (const auto& p : c.profiles) list += (list.empty() ? "" : ", ") + p.name;
  throw CampaignError(c.file.string() + ": no [profile." + name +
                      "] (profiles: " + (list.empty() ? "none" : list) + ")");
}

void resolve_profile(Campaign& c, const Profile& p) {
  const std::filesystem::path& base = c.base_dir;
  // A sweep point answers to its [[wave]]'s name.
  auto base_name = [](const Wave& w) -> const std::string& {
    return w.sweep_of.empty() ? w.name : w.sweep_of;
  };
  for (const auto& n : p.sph_waves)
    if (std::none_of(c.waves.begin(), c.waves.end(),
                     [&](const Wave& w) { return base_name(w) == n; }))
      throw CampaignError(c.file.string() + ": [profile." + p.name + "] sph_waves names wave '" +
                          n + "', which the campaign does not have");
  for (auto& w : c.waves) {
    if (!w.sph || w.sph->case_template.empty()) continue;
    if (!p.sph_waves.empty() &&
        std::find(p.sph_waves.begin(), p.sph_waves.end(), base_name(w)) == p.sph_waves.end()) {
      w.sph_skipped = "SPH not run in profile " + p.name + " (its sph_waves: only " + [&] {
        std::string l;
        for (const auto& n : p.sph_waves) l += (l.empty() ? "" : ", ") + n;
        return l;
      }() + ")";
      w.sph.reset();
      continue;
    }
    std::string s = w.sph->case_template;
    for (auto pos = s.find("{dp}"); pos != std::string::npos; pos = s.find("{dp}"))
      s.replace(pos, 4, p.dp);
    std::filesystem::path path(s);
    w.sph->case_file = path.is_absolute() ? path : (base / path).lexically_normal();
    if (!std::filesystem::exists(w.sph->case_file))
      throw CampaignError(c.file.string() + ": wave " + w.name + ": SPH case not found: " +
                          w.sph->case_file.string() + " (profile " + p.name + ", dp " + p.dp + ")");
    if (!w.sph->tmax) w.sph->tmax = p.tmax;
  }
}

}  // namespace wavetank::pipeline
