// Running a case to its end: the time loop with gauges, probes, snapshots and checkpoints on
// their own schedules (DESIGN.md step 8). Outputs in the folder `out`:
//   gauges.csv   t [s], then per elevation gauge its surface z and the interval's maximum [m]
//   probes.csv   t [s], then per velocity probe u, (v,) w and the interval's peak speed [m/s]
//   bodies.csv   floating bodies (io/body_series.hpp), when the case has floatings
//   mooring.csv  mooring line end tensions and their peaks per interval, with moorings
//   excluded.csv every fluid particle excluded (out of the domain or density range): when,
//                which, why, and its state (io/excluded_series.hpp); rows flushed at once
//   snapshots/part_NNNN.vtu   the particles every TimeOut (ParaView; DualSPHysics's field
//                             names Idp, Vel, Rhop, Press, Type, Mk; TimeValue = t [s])
//   snapshots.pvd             ParaView collection of the snapshots with their physical times
//                             (io/pvd_collection.hpp), each listed once after a resume
//   checkpoint.bin            restart file (every `checkpoint_minutes` of wall time, at exit
//                             and before stopping on an error): io/checkpoint.hpp's block of
//                             the backend's state, then the run's own block (the output
//                             schedule and the gauges' interval peaks). Either backend
//                             resumes from it.
//   run_status.json           how the run stands (io/run_files.hpp)
// One driver for both backends (backend.hpp): the backend advances a batch of steps
// (Backend::batch_steps) and measures the gauges after each step; the driver writes the rows
// at output times and checks signals, checkpoints and progress between batches.
// The library prints nothing: progress goes to the callback.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "wavetank/solver/backend.hpp"
#include "wavetank/solver/case/case.hpp"

namespace wavetank::solver {

struct RunProgress {
  double t = 0.0;      ///< simulated time [s]
  double t_end = 0.0;  ///< [s]
  std::uint64_t steps = 0;
  double steps_per_second = 0.0;  ///< over the last progress interval [1/s]
  double eta_seconds = 0.0;       ///< wall time left, estimated [s]
  std::size_t particles = 0;
  std::uint64_t excluded = 0;
};

struct RunOptions {
  std::filesystem::path out;  ///< output folder
  double t_max = -1.0;        ///< [s] (< 0: the case's TimeMax)
  /// The backend run_case(c, options) builds (run_case(c, options, backend) ignores it).
  BackendOptions::Device device = BackendOptions::Device::cpu;
  int threads = 2;                   ///< CPU backend: OpenMP threads
  bool resume = false;               ///< continue from out/checkpoint.bin
  std::vector<Vec3> extra_gauges;    ///< --gauge: a vertical swl line at (x, y)
  std::vector<Vec3> extra_probes;    ///< --probe: a velocity probe at the point
  bool snapshots = true;             ///< write .vtu every TimeOut
  double checkpoint_minutes = 10.0;  ///< wall-time interval between checkpoints [min]
  double progress_seconds = 2.0;     ///< wall-time interval between progress calls [s]
  std::function<void(const RunProgress&)> on_progress;
};

struct RunResult {
  double t_end = 0.0;  ///< [s]
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;
  std::size_t particles = 0;
  Diagnostics diagnostics;
  std::size_t outputs = 0;  ///< rows written to gauges.csv/probes.csv in this run
  std::vector<std::string> warnings;
  std::vector<std::string> notes;  ///< facts a user may want, e.g. the lines' initial state
};

/// Runs the case on `backend` (built for `c`, at t = 0 unless options.resume); throws
/// SimulationError (message names the cause and the last checkpoint) after writing every
/// output and a final checkpoint (none of a state that went non-finite:
/// Backend::stopped_on_nan), RunInterrupted after a stop request (stop.hpp), and
/// std::runtime_error for I/O failures and a checkpoint that does not fit.
RunResult run_case(const Case& c, const RunOptions& options, Backend& backend);

/// Checks the output folder, builds the backend of options.device (make_backend) and runs.
RunResult run_case(const Case& c, const RunOptions& options);

}  // namespace wavetank::solver
