// What the stages of one pipeline run share: per-wave theory, SPH, experiment and tracking
// records, the report being built and the summary numbers. Internal to the pipeline library.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavetank/analysis/reflection.hpp"
#include "wavetank/analysis/report.hpp"
#include "wavetank/analysis/series.hpp"
#include "wavetank/pipeline/align.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/pipeline.hpp"
#include "wavetank/pipeline/records.hpp"
#include "wavetank/pipeline/tasks.hpp"
#include "wavetank/wavetheory/madsen.hpp"
#include "wavetank/wavetheory/paddle_law.hpp"
#include "wavetank/wavetheory/regime.hpp"
#include "wavetank/wavetheory/stokes2.hpp"
#include "wavetank/wavetheory/stream_function.hpp"

namespace wavetank::pipeline {

/// The solitary wave of a `kind = "solitary"` wave: the profile, and where its crest leaves the
/// paddle (Goring's paddle law, wavetheory/paddle_law.hpp).
struct SolitaryPrediction {
  wavetheory::SolitaryWave wave{};
  double crest_time = 0.0;      ///< the crest leaves the paddle [s from the paddle's start]
  double crest_position = 0.0;  ///< the paddle's position then [m]
  /// eta [m] at x [m], t [s]: the profile travelling at its celerity from the paddle.
  double eta(double x, double t) const {
    return wave.eta(x - crest_position - wave.celerity * (t - crest_time));
  }
  /// When the crest reaches x [m] [s].
  double arrival(double x) const { return crest_time + (x - crest_position) / wave.celerity; }
};

/// Theory of one wave (stage "theory"). A regular wave fills the Madsen/Stokes fields; an
/// irregular one `spectrum`; a solitary one `solitary`.
struct WaveTheory {
  WaveKind kind = WaveKind::regular;
  std::optional<wavetheory::Spectrum> spectrum;  ///< irregular: the target
  std::optional<SolitaryPrediction> solitary;
  double height = 0.0;  ///< H [m] (from the stroke by Biesel, or given)
  double stroke = 0.0;  ///< S0 [m]
  wavetheory::MadsenPiston paddle{};
  wavetheory::Stokes2 stokes{};
  wavetheory::Regime regime{};
  /// The stream-function wave (Fenton 1988) of the same H and T when the regime recommends a
  /// theory above Stokes 2 (a closed flume: no mass transport); empty otherwise.
  std::optional<wavetheory::StreamFunctionWave> stream;
  std::string stream_error;  ///< why `stream` is empty though recommended
  double max_stroke = 0.0;   ///< S0_max of the nanoCIEM machine limit [m] (REFERENCE.md)
};

/// SPH records of one wave (stage "sph").
struct WaveSph {
  std::string source;                      ///< run folder or files read
  std::map<double, analysis::Signal> eta;  ///< free surface per gauge x [m] vs t [s]
  std::optional<analysis::Signal> u, w;    ///< at the probe [m/s]
  double datum = 0.0;  ///< still-water level the gauge reads at t = 0 (subtracted) [m]
  std::size_t particles = 0;
  double wall_seconds = 0.0, t_end = 0.0;
  std::uint64_t steps = 0;
  bool ran = false;  ///< run in this invocation (false: up to date or existing outputs)
};

/// Experiment records of one wave on the master (SPH/paddle) clock (stages "experiment",
/// "tracking").
struct WaveExperiment {
  std::optional<analysis::Signal> paddle, eta;   ///< [m]
  std::map<double, analysis::Signal> eta_array;  ///< per reflection gauge x [m]
  std::optional<OffsetEstimate> dat_offset, video_offset;
  std::optional<BodyMotion> buoy;  ///< tracked free buoy (master clock)
  std::string track_summary;
};

struct WaveState {
  const Wave* wave = nullptr;
  std::optional<WaveTheory> theory;
  std::optional<WaveSph> sph;
  WaveExperiment exp;
};

/// Inputs hashed for the provenance table.
struct InputHash {
  std::string role, path, hash;
};

/// A wave's SPH task in this invocation: planned (plan_sph_tasks), then run by an executor or
/// gathered from its folder (collect_sph_tasks).
struct SphRun {
  SphTask task;
  bool ran = false;   ///< run (or, collected, completed) in this invocation
  std::string error;  ///< why it did not complete ("" : it did, or it is up to date)
  std::size_t particles = 0;
  double wall_seconds = 0.0, t_end = 0.0;
  std::uint64_t steps = 0;
};

struct Context {
  const Campaign* campaign = nullptr;
  const PipelineOptions* options = nullptr;
  const Profile* profile = nullptr;
  std::vector<WaveState> waves;
  analysis::Report report{"wavetank pipeline"};
  nlohmann::json summary;
  std::vector<InputHash> inputs;
  std::vector<OffsetEstimate> offsets;
  std::filesystem::path out;
  std::map<std::string, SphRun> sph_runs;  ///< by wave (or sweep point) name
  /// Hashes `file` once (for the provenance table) and returns the hex hash.
  std::string hash_input(const std::string& role, const std::filesystem::path& file);
};

// SPH tasks and their executors (tasks.hpp).
/// One task per wave that runs a case (the expanded copy of a templated one written to
/// OUT/cases/NAME.xml), with its input hash and whether its stamp says it is up to date; fills
/// ctx.sph_runs. Throws CampaignError for a sweep parameter that is in no case.
std::vector<SphTask> plan_sph_tasks(Context& ctx);
/// The local executor: the tasks not up to date, `jobs` at a time in this process (each on its
/// own OpenMP team of options.threads; with the cuda backend, run k on GPU k mod the GPUs),
/// each resumed when its folder holds an interrupted run of the same inputs. Records each
/// outcome in ctx.sph_runs and writes the stamps of those that completed. Returns a summary.
std::string run_sph_local(Context& ctx, int jobs,
                          const std::function<void(const std::string&)>& progress);
/// --collect: the outcome of every task not up to date from its folder (run_status.json,
/// run.json); stamps for those that completed. Returns a summary.
std::string collect_sph_tasks(Context& ctx);
/// Writes a completed task's stamp (OUT/stamps/sph_NAME.stamp).
void write_sph_stamp(const SphRun& r);
/// The free surface of each eta(x=..) column of our gauges.csv (2D or 3D names), by x [m],
/// each relative to its first sample (the still water); throws naming the file when it has
/// none.
std::map<double, analysis::Signal> read_eta_gauges(const std::filesystem::path& gauges_csv);

// Stages (each throws on failure; the runner records it).
void stage_theory(Context& ctx, WaveState& w);
/// Returns "up to date" or "" (ran).
std::string stage_sph(Context& ctx, WaveState& w,
                      const std::function<void(const std::string&)>& progress);
void stage_experiment(Context& ctx, WaveState& w);
std::string stage_tracking(Context& ctx, WaveState& w,
                           const std::function<void(const std::string&)>& progress);

// Report sections (each throws on failure; the runner adds the failure to the report).
void section_wave_table(Context& ctx);
void section_alignment(Context& ctx);
void section_free_surface(Context& ctx, WaveState& w);
void section_orbital(Context& ctx, WaveState& w);
void section_reflection(Context& ctx, WaveState& w);
void section_decay(Context& ctx);
void section_free_buoy(Context& ctx, WaveState& w);
void section_moored_buoy(Context& ctx, WaveState& w);
/// The waves of kind irregular and solitary (theory table) (sections_irregular.cpp).
void section_other_wave_table(Context& ctx);
/// An irregular wave: the gauge spectra against the target, Hm0, Tp, Tm01, Tm02 and the
/// zero-crossing statistics of every record.
void section_sea_state(Context& ctx, WaveState& w);
/// A solitary wave: the crest's height and arrival at every gauge, the celerity, the profile.
void section_solitary(Context& ctx, WaveState& w);

// Helpers shared by the sections.
/// Theory free surface at x [m] on the times t [s]: the Stokes 2nd-order surface with the
/// paddle's phase, switched on with the paddle's linear ramp when the front (group velocity)
/// arrives.
analysis::Signal theory_eta(const WaveTheory& th, double x, const std::vector<double>& t);
/// As theory_eta, from the stream-function wave (th.stream must hold one).
analysis::Signal stream_eta(const WaveTheory& th, double x, const std::vector<double>& t);
/// The paddle's switch-on factor [-] at x [m], t [s]: 0 before the front (group velocity),
/// then a linear ramp over the paddle's ramp, then 1.
double switch_on(const WaveTheory& th, double x, double t);
/// The comparison window of a wave [s]: the campaign's, else from the front's arrival at the
/// farthest gauge plus the ramp and one period to the end of the SPH record.
std::pair<double, double> comparison_window(const Context& ctx, const WaveState& w);
/// Formats a number with `digits` significant digits.
std::string num(double v, int digits = 4);
/// The records as curves on one figure (no role: gnuplot's colours).
analysis::Curve curve(const std::string& label, const analysis::Signal& s);
/// Who made a record. Each role has one colour and one dash in every figure of the report
/// (docs/pipeline.md, "Figures"), and one identifier in summary.json.
enum class Role {
  theory,       ///< Stokes 2nd order (the study's theory)
  recommended,  ///< the theory the regime recommends, when it is not Stokes 2
  sph,          ///< an SPH run
  experiment,   ///< a measured (or synthetic stand-in) record from a file
  tracked       ///< the buoy tracked in a video by this run
};
/// The colour "#rrggbb" and gnuplot dash type of a role (Okabe & Ito 2008's colour-blind
/// safe palette).
analysis::Curve styled(Role role, analysis::Curve c);
/// A record with its role, whether it is synthetic, its legend label and its summary key.
struct Named {
  Role role;
  analysis::Signal s;
  bool synthetic = false;
  std::string label;  ///< legend and table entry; ends in " (synthetic)" when synthetic
  std::string key;    ///< summary.json identifier: theory, stream_function, sph, experiment...
};
/// A record of `role`; `name` replaces the role's default legend name (e.g. "theory (stream
/// function)"), `key` its default identifier.
Named named(Role role, analysis::Signal s, bool synthetic = false, std::string name = "",
            std::string key = "");
/// The record as a curve in its role's colour.
analysis::Curve curve(const Named& r, double t0 = -1e300, double t1 = 1e300);
/// A wave's name in a figure's name (letters, digits, '_' and '-'): a sweep point's '.' and
/// other characters as '-' ("C_dp0.02" -> "C_dp0-02").
std::string figure_id(const std::string& wave);
/// `text` as a summary.json key: lower case, runs of other characters as one '_'.
std::string identifier(const std::string& text);
/// Common time base of the comparisons [s].
inline constexpr double kCompareDt = 0.005;
/// Whether the record covers [t0, t1].
bool covers(const analysis::Signal& s, double t0, double t1);
/// Metrics (analysis::compare) of every later record against every earlier one, all resampled
/// onto one uniform time base over [t0, t1]; adds a table (and warnings) to the report and the
/// numbers to `js`. Records that do not cover the window are left out, with a note.
void compare_all(Context& ctx, const std::string& section, const std::string& unit,
                 const std::vector<Named>& recs, double t0, double t1, double period,
                 nlohmann::json& js);
/// Signal restricted to [t0, t1].
analysis::Signal clip(const analysis::Signal& s, double t0, double t1);
/// Healy's K_R of gauge records (by x [m]) as the reflection section computes it: the gauges of
/// flume.reflection_gauges that cover the window, over the comparison window (to the records'
/// own end when `to_record_end`, unless the campaign gives the window), from one period after
/// a wave reflected at x = `length` [m] is back at the first gauge when the records allow
/// (length 0: no such wait).
struct HealyOverWindow {
  double t0 = 0.0, t1 = 0.0;                         ///< the window [s]
  std::vector<analysis::Gauge> gauges;               ///< the records used, clipped to it
  std::optional<analysis::ReflectionResult> result;  ///< empty: fewer than 3 gauges cover it
  std::vector<std::string> notes;                    ///< "LABEL: why", for the report
};
HealyOverWindow healy_over_window(const Context& ctx, const WaveState& w, const std::string& label,
                                  const std::map<double, analysis::Signal>& recs, double length,
                                  bool to_record_end);
/// The largest value of `r` in each wave period [p0, p0 + period) from p0 = t0 [s] on, for the
/// periods that end within the record (the study's peak tension per period) [unit of r].
std::vector<double> peaks_per_period(const analysis::Signal& r, double t0, double period);

}  // namespace wavetank::pipeline
