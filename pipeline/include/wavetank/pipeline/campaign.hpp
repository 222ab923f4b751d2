// The campaign: one TOML file naming the flume, the buoy, the waves and, per wave, what exists
// (a wavemaker .dat, a video or its tracked trajectory, an SPH case to run or its outputs) and
// what to compare. Read with toml++; every error names the file, line, key and what was
// expected (docs/pipeline.md has the schema). Relative paths resolve against the file's folder.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wavetank::pipeline {

/// A campaign file that does not follow the schema: "FILE:LINE:COL: key 'K': expected ...".
struct CampaignError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The flume every wave runs in.
struct Flume {
  double depth = 0.0;    ///< still-water depth d [m]
  double gauge_x = 0.0;  ///< the free-surface gauge, distance from the paddle [m]
  double probe_z = 0.0;  ///< velocity probe below still water (negative) [m]
  /// Gauges along the flume for the reflection analysis [m from the paddle].
  std::vector<double> reflection_gauges;
  double length = 0.0;  ///< physical flume: paddle to absorber [m] (0: not given)
  /// Numerical flume: paddle to where its beach reflects (the shoreline) [m] (0: not given).
  double numerical_length = 0.0;
};

/// The floating sphere (nanoCIEM buoy).
struct Buoy {
  double radius = 0.0;  ///< R [m]
  double mass = 0.0;    ///< M [kg]
  double x = 0.0;       ///< rest position of the free buoy, from the paddle [m]
  double moored_x =
      0.0;  ///< rest position of the moored buoy (over its anchor) [m]; x if not given
};

/// A named resolution: `{dp}` in an SPH case path is replaced by `dp`.
struct Profile {
  std::string name;
  std::string dp;     ///< particle spacing as written in the case file names [m]
  double tmax = 0.0;  ///< physical time to simulate [s]
  std::string about;  ///< what the profile is for (printed in the report)
  /// Waves whose SPH case runs in this profile; empty: every wave. The others keep their
  /// theory and experiment sections, and the report says their SPH was not run.
  std::vector<std::string> sph_waves;
};

/// SPH results of one wave: a case to run or outputs that exist.
struct SphSource {
  std::string case_template;        ///< the case path as written, may hold `{dp}`
  std::filesystem::path case_file;  ///< XML case (after `{dp}` substitution); empty: none
  /// Existing outputs: our run folder (gauges.csv, probes.csv) or DualSPHysics MeasureTool
  /// files; empty: none.
  std::filesystem::path outputs;
  std::filesystem::path elevation;  ///< a DualSPHysics MeasureTool -elevation CSV (optional)
  std::filesystem::path velocity;   ///< a DualSPHysics MeasureTool -vars:vel CSV (optional)
  std::optional<double> tmax;       ///< overrides the profile's tmax [s]
  /// A sweep point's parameters ([sweep], sweep.hpp) that replace `{NAME}` in the case
  /// file's text (those of the case path are already in case_template).
  std::vector<std::pair<std::string, std::string>> case_values;
};

/// The experiment of one wave.
struct Experiment {
  std::filesystem::path dat;  ///< wavemaker acquisition .dat; empty: none
  std::string dat_columns;    ///< the analysis reader's mapping ("time=0,paddle=1:m,...")
  std::string paddle_column = "paddle";
  std::string gauge_column = "eta";  ///< free surface at Flume::gauge_x
  /// Channels of the .dat at Flume::reflection_gauges (same order); empty: no physical
  /// reflection analysis.
  std::vector<std::string> reflection_columns;
  std::optional<double> dat_offset;    ///< manual offset of the .dat clock [s] (fallback)
  std::filesystem::path video;         ///< buoy video; empty: none
  std::filesystem::path trajectory;    ///< tracked trajectory CSV (instead of / besides video)
  std::optional<double> video_offset;  ///< manual offset of the video clock [s] (fallback)
  std::pair<double, double> video_rest{0.0, 0.0};  ///< still segment of the video [s]
  bool synthetic = false;  ///< the files are synthetic, not measured (said in the report)
};

/// A further SPH record of a buoy ([[wave.moored_buoy.sph_run]], [[wave.free_buoy.sph_run]]):
/// the same buoy at another resolution or with another boundary, a row of the buoy's table of
/// SPH records beside the first one.
struct BuoySphRun {
  std::string label;                  ///< its row and legend entry
  std::optional<double> dp;           ///< particle spacing [m]; with it, part of the convergence
  std::filesystem::path sph_bodies;   ///< bodies.csv (ours) or FloatingInfo (DualSPHysics)
  int mk = 0;                         ///< mkbound of the buoy in sph_bodies
  std::filesystem::path sph_mooring;  ///< moored buoy: mooring.csv or MoorDynPlus; empty: none
  /// Its run's gauges.csv (eta(x=..) at flume.reflection_gauges), for its K_R; empty: none.
  std::filesystem::path sph_gauges;
  std::string sph_about;  ///< what the run is, for the report
};

/// One floating-body comparison: SPH bodies.csv (+ mooring.csv) against a tracked trajectory.
struct BuoyRun {
  std::filesystem::path sph_bodies;         ///< bodies.csv (ours) or FloatingInfo (DualSPHysics)
  int mk = 0;                               ///< mkbound of the buoy in bodies.csv
  std::filesystem::path sph_mooring;        ///< mooring.csv (ours) or MoorDynPlus_tension.csv
  std::filesystem::path experiment;         ///< trajectory CSV (surge, heave columns)
  std::optional<double> experiment_offset;  ///< experiment clock offset [s] (manual)
  std::string published;  ///< what the reference study reports (free text, for the report)
  /// The study's peak fairlead tension per wave period [N] (0: none): compared with the SPH
  /// line's peaks per period.
  double published_peak = 0.0;
  /// The study's largest distance of the buoy from its rest [m] (0: none): "never moves more
  /// than 4 cm" for the moored buoy; each record's largest distance is judged against it.
  double published_excursion = 0.0;
  /// Our peak tension agrees with published_peak when their ratio lies within
  /// [1 / agreement_factor, agreement_factor] [-].
  double agreement_factor = 1.5;
  /// published_peak is an upper bound ("below 0.2 N"): any ratio up to agreement_factor agrees.
  bool published_peak_below = false;
  bool synthetic = false;             ///< both records are synthetic stand-ins
  bool experiment_synthetic = false;  ///< only the experiment's record is synthetic
  std::string sph_about;  ///< what the SPH run is (resolution, backend, caveats), for the report
  /// The SPH run's gauges.csv (eta(x=..) at flume.reflection_gauges), for its K_R in the table
  /// of SPH records; empty: none.
  std::filesystem::path sph_gauges;
  std::optional<double> sph_dp;  ///< the SPH run's particle spacing [m]: part of the convergence
  std::string sph_label;         ///< the SPH record's row and legend entry; empty: "SPH"
  std::vector<BuoySphRun> more_sph;  ///< [[wave.*_buoy.sph_run]]: further SPH records
};

/// What a wave of the campaign is: a regular wave (Madsen's piston, the study's), an
/// irregular sea state from a spectrum, or a solitary wave.
enum class WaveKind { regular, irregular, solitary };
/// "regular", "irregular", "solitary".
std::string to_string(WaveKind k);

/// The target sea state of an irregular wave (the spectrum its paddle was driven by).
struct SeaState {
  std::string spectrum = "jonswap";  ///< "jonswap" or "pierson-moskowitz"
  double hm0 = 0.0;                  ///< significant height Hm0 [m]
  double tp = 0.0;                   ///< peak period Tp [s]
  double gamma = 3.3;                ///< JONSWAP peak enhancement [-]
  /// The band the paddle made [f_min, f_max] in units of fp [-] (DualSPHysics's default 0.5-4):
  /// the target's Hm0 and the records' are taken over it.
  std::pair<double, double> band{0.5, 4.0};
};

struct Wave {
  std::string name;
  WaveKind kind = WaveKind::regular;
  std::optional<SeaState> sea;                 ///< irregular: the target sea state
  std::string solitary_theory = "boussinesq";  ///< solitary: rayleigh, boussinesq or kdv
  /// A sweep point (sweep.hpp): the [[wave]] it was made from, and its parameters; empty
  /// otherwise.
  std::string sweep_of;
  std::vector<std::pair<std::string, std::string>> sweep_values;
  double period = 0.0;                              ///< T [s] (irregular: Tp; solitary: 0)
  std::optional<double> stroke;                     ///< S0 [m] (height from Biesel)
  std::optional<double> height;                     ///< H [m] (stroke from Biesel; solitary: H)
  std::optional<std::pair<double, double>> window;  ///< comparison window, SPH clock [s]
  std::optional<SphSource> sph;
  std::string sph_skipped;  ///< why the SPH case is not run (set by resolve_profile)
  std::optional<Experiment> experiment;
  std::optional<BuoyRun> free_buoy;
  std::optional<BuoyRun> moored_buoy;
  /// A 3D SPH run's gauges.csv (our `wavetank run` of the 3D flume: eta(x=.. y=..) columns at
  /// flume.reflection_gauges), for the 3D flume's reflection beside the 2D one; empty: none.
  std::filesystem::path sph3d_gauges;
  std::string sph3d_about;  ///< what that run is (resolution, backend), for the report
};

/// A further SPH record of the decay test (another geometry or resolution), shown beside the
/// first one in the decay table and figure.
struct DecayRun {
  std::filesystem::path bodies;  ///< its bodies.csv
  int mk = 0;                    ///< the buoy's mkbound in it
  std::string label;             ///< its row and legend entry
  std::string about;             ///< what the run is, for the report's text
};

/// The heave decay test (seed sec. 6.3).
struct Decay {
  std::filesystem::path sph_bodies;  ///< bodies.csv of the decay run
  int mk = 0;
  std::filesystem::path experiment;  ///< tracked heave of the physical test
  std::string experiment_column = "heave";
  double experiment_period = 0.0;  ///< the published experimental damped period [s]
  double sph_period = 0.0;         ///< the published SPH damped period [s] (0: none)
  std::optional<std::pair<double, double>> window;  ///< analysis window [s]
  bool synthetic = false;                           ///< both records are synthetic stand-ins
  bool experiment_synthetic = false;                ///< only the experiment's record is synthetic
  std::string sph_about;  ///< what the SPH run is (resolution, backend), for the report
  /// Release height above equilibrium [m] (0: not given): adds the large-amplitude sphere
  /// model (analysis::analyse_sphere_release) over the first record's window.
  double release = 0.0;
  std::vector<DecayRun> more_sph;  ///< [[decay.sph_run]]: further SPH records
};

/// One swept parameter of [sweep]: its name and the values it takes, as text (a number as
/// written in the campaign, e.g. "0.02"). `wave` names waves; any other name K replaces `{K}`
/// in the SPH case paths and in the case files' text (sweep.hpp).
struct SweepParameter {
  std::string name;
  std::vector<std::string> values;
  int line = 0;  ///< where it was written (messages)
};

/// The [slurm] table: what the Slurm executor writes into the array job's #SBATCH header
/// (slurm.hpp); each one can be given (or overridden) by a flag of `wavetank pipeline`.
struct SlurmSettings {
  std::string partition;             ///< --partition; empty: the cluster's default
  std::string account;               ///< --account; empty: the user's default
  std::string time;                  ///< --time per task ("HH:MM:SS", "D-HH:MM:SS"); empty: default
  int gpus_per_task = -1;            ///< --gpus-per-task; -1: 1 with the cuda backend, else none
  int cpus_per_task = 0;             ///< --cpus-per-task; 0: the pipeline's --threads
  std::string mem;                   ///< --mem per task ("8G"); empty: the cluster's default
  int signal_seconds = 120;          ///< SIGUSR1 this long before the time limit [s]
  double checkpoint_minutes = 10.0;  ///< wall-time minutes between checkpoints [min]
  std::vector<std::string> extra;    ///< more #SBATCH lines, as written ("--qos=long")
};

struct Campaign {
  std::filesystem::path file;      ///< the campaign file
  std::filesystem::path base_dir;  ///< relative paths resolve against this folder
  std::string title;
  std::string notes;  ///< free text printed at the top of the report
  Flume flume;
  Buoy buoy;
  std::vector<Profile> profiles;
  std::vector<Wave> waves;
  std::optional<Decay> decay;
  std::vector<SweepParameter> sweep;  ///< [sweep]: empty when the campaign has none
  SlurmSettings slurm;                ///< [slurm]
};

/// Reads and checks a campaign file. Throws CampaignError (schema) or std::runtime_error (I/O).
Campaign read_campaign(const std::filesystem::path& file);
/// The same from text; `name` is the file name in messages, `base` resolves relative paths.
Campaign read_campaign_text(const std::string& text, const std::string& name,
                            const std::filesystem::path& base);

/// The profile named `name` (CampaignError listing the profiles when absent).
const Profile& find_profile(const Campaign& c, const std::string& name);
/// Puts the profile's dp into every SPH case path and its tmax where the wave gives none.
void resolve_profile(Campaign& c, const Profile& p);

}  // namespace wavetank::pipeline
