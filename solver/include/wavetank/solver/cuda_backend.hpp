// The CUDA backend of the SPH solver: the same step recipe as Simulation (simulation.hpp),
// run by kernels in solver/cuda/ that call the same physics evaluators (physics/*.hpp). The
// particle state stays on the device between outputs; state() copies it back on request.
// This header has no CUDA types: it is included by host code compiled without nvcc.
//
// Precision: positions are double on the device (integration, x0, moving-boundary reference
// positions), so that a 5 m flume keeps 1e-15 relative accuracy; the interaction pass reads
// float positions relative to the cell grid's origin (as the CPU pass does), velocity and
// density are float, sums are float (mDBC's ghost-node system in double, as on the CPU).
//
// In a build without CUDA (WAVETANK_HAVE_CUDA undefined) cuda_device_count() returns 0 and
// constructing a CudaSimulation throws std::runtime_error saying so.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "wavetank/solver/backend.hpp"
#include "wavetank/solver/case/case.hpp"
#include "wavetank/solver/particle_state.hpp"
#include "wavetank/solver/simulation_types.hpp"

namespace wavetank::solver {

/// Number of CUDA devices (0 without a device, a driver or a CUDA build); `why` (optional)
/// receives the reason when it is 0.
int cuda_device_count(std::string* why = nullptr);

/// True when this library was built with the CUDA backend.
bool cuda_backend_built();

struct CudaOptions {
  int device = 0;         ///< CUDA device ordinal
  int block_size = 128;   ///< threads per block of the interaction kernel (32..1024)
  bool use_graph = true;  ///< capture one step in a CUDA Graph and replay it
  int batch_max = 64;     ///< at most this many steps launched between host reads
  /// Neighbour cells per search radius 2.2h: 0 = automatic (4 in 3D, 3 in 2D, unless a
  /// periodic y holds fewer than 2 reach + 1 such cells: then the CPU's), 1 = cells of 2.2h
  /// (3x3(x3) block), 2 = cells of 1.1h (5x5(x5) block: fewer candidates outside the
  /// support, more ranges), 3 = cells of 0.73h, 4 = cells of 0.55h (with trim_ranges, the
  /// candidates per particle in 3D: 91, 68 and 58 h^3 for reach 2, 3, 4 against the
  /// support's 33.5 h^3; 19, 35 and 57 ranges: a host estimate over random positions).
  int cell_reach = 0;
  // The defaults below are the fastest configuration measured on an H100 (bench/RESULTS.md),
  // the CPU-vs-GPU tests passing with each.
  /// Threads per particle in the interaction pass (power of two <= 32); 0: automatic (more
  /// lanes for small cases, up to 8, so that about 2^18 threads run: 4 for the 80k-particle
  /// 2D flume, 1 from 262k particles on).
  int lanes = 0;
  /// Threads per boundary particle in the mDBC ghost-node pass (power of two <= 32); 0:
  /// automatic (the lanes rule over the boundary particles alone: about 2^17 threads, at
  /// most 8: 8 for the 2D flume's ~10,000, 1 for the 3D flume's 750,000).
  int mdbc_lanes = 0;
  /// Threads per gauge point in the gauges' kernel sums (4, 8, 16 or 32); 0: automatic (32).
  int gauge_lanes = 0;
  /// The interaction pass compiled with --use_fast_math (approximate division and square
  /// root in the pair loop, as DualSPHysics builds its GPU code); false: IEEE float division
  /// and square root.
  bool fast_math = true;
  /// Skip the candidate rows and cells that lie entirely outside the support of a particle
  /// in the interaction pass, and of a ghost node in the mDBC pass (the same neighbours, the
  /// same sums; on random particles 43 % fewer candidates in 3D, 24 % in 2D, with no neighbour
  /// missed: a host emulation against brute force).
  bool trim_ranges = true;
  /// The cell sort as a stable counting sort (cuda/sort.cu: atomic counts per cell, a scan
  /// that is the start array, scatter, each cell's slots in ascending old index); false:
  /// CUB's radix sort over the key bits in use. Both give the same order, so the same run;
  /// kept to compare them (bench_solver_gpu --phases).
  bool counting_sort = true;
  /// Floating bodies (<floatings>) on the device (cuda/bodies.cu), with their mooring lines
  /// (<moorings>: the CPU's line model on the host, stepped by a host node of the step's
  /// graph, cuda/moorings.cuh); false: a case with <floatings> is refused, naming this
  /// option.
  bool floating_bodies = true;
  /// Exclusion records the device holds between two host reads (0: the initial fluid
  /// particles, at most 65,536; 64 bytes each). A batch of steps that excludes more ends
  /// early and the host recovers the rest from the particle arrays: nothing is lost, so this
  /// sets only memory and how often a mass exclusion costs a host scan.
  std::uint64_t excluded_capacity = 0;
};

/// One operator group of a step and its GPU time (CudaSimulation::profile_phases).
struct CudaPhaseTime {
  std::string name;
  double ms_per_step = 0.0;  ///< [ms] mean over the profiled steps
};

class CudaSimulation final : public Backend {
 public:
  /// The same checks as Simulation (throws std::invalid_argument naming the parameter), and
  /// std::runtime_error when no CUDA device can be used.
  explicit CudaSimulation(const Case& c, CudaOptions options = {});
  ~CudaSimulation() override;
  CudaSimulation(const CudaSimulation&) = delete;
  CudaSimulation& operator=(const CudaSimulation&) = delete;

  /// One symplectic step; returns the dt used [s]. Throws SimulationError.
  double step() override;
  /// Up to `n` steps, stopping after the first step that reaches t >= t_stop [s]; returns
  /// the steps done. Launches in batches, reads the device's time between batches only.
  /// Throws SimulationError with Simulation's messages (numerical_faults.hpp) after the step
  /// that went non-finite, excluded more than PartsOutMax allows or collapsed dt: the
  /// device runs no step after it.
  std::uint64_t advance(std::uint64_t n, double t_stop = 1e300) override;
  /// CudaOptions::batch_max.
  std::uint64_t batch_steps() const override;

  /// Runs `steps` steps without the CUDA Graph, with a CUDA event after each operator group
  /// (sort, mDBC, packing, each interaction pass, integration, gauges), and returns each
  /// group's GPU time per step in recipe order [ms]. The times include the launch gaps of an
  /// ungraphed step: compare their sum with advance()'s step time. Advances the run (fewer
  /// steps if a stop ends it); throws SimulationError as advance().
  std::vector<CudaPhaseTime> profile_phases(int steps);

  /// The operators before the first pass of a step at the current time (move boundaries,
  /// sort, mDBC, interaction): rates land in state().ax..ar; returns the pass's reductions.
  PassExtrema interact();

  double time() const override;     ///< [s]
  double next_dt() const override;  ///< [s]
  /// The particles (cell order, excluded particles left out), copied from the device into
  /// a host copy that the next call replaces.
  const ParticleState& state() const override;
  Diagnostics diagnostics() const override;
  /// The fluid particles excluded since the last call, in the order excluded (steps in
  /// order; within one step in the device's order), as Simulation::take_excluded: the
  /// device records each one (numerical_faults.hpp's rule) and the host copies the records
  /// after every batch of steps. Clears the list.
  std::vector<ExcludedParticle> take_excluded() override;
  void record_steps(bool on) override;
  std::vector<StepRecord> take_step_records() override;
  /// True when the run stopped on a non-finite value: the device state is then that of the
  /// failed step, not a good one to checkpoint (the CPU restores the step's start instead).
  /// The other stops (PartsOutMax, dt collapse) leave the state of the complete step that
  /// triggered them, as on the CPU.
  bool stopped_on_nan() const override;
  const Case& case_def() const override;
  /// The floating bodies (definitions, and their state and fluid loads after the last
  /// stage, copied from the device; FloatingBodies's accessors, for io/body_series.hpp).
  /// Cases with <floatings> run on the device; their mooring lines (moorings()) are the
  /// host's, stepped once per step from the device's body states as on the CPU.
  const FloatingBodies& bodies() const override;
  std::string device_name() const override;

  /// Checkpoint state (io/checkpoint.hpp, the format of both backends): the particle arrays
  /// in their current order, so that a restored run continues bitwise on the same device and
  /// build; a state of the CPU backend is re-sorted at the first step. import_state throws
  /// std::runtime_error for another case or a state that does not fit.
  CheckpointState export_state() const override;
  void import_state(const CheckpointState& s) override;

  /// Gauges measured on the device after every step (swl, maxz and velocity, the
  /// definitions of gauges.hpp).
  void set_gauges(const std::vector<Gauge>& gauges) override;
  void measure_gauges() override;
  std::vector<GaugeReading> readings() const override;
  void reset_peaks() override;
  void set_peaks(const std::vector<double>& peaks) override;
  /// A new peak interval of the mooring lines' end tensions. No-op without lines.
  void reset_mooring_peaks() override;
  /// Shepard velocity [m/s] at points, from the current state (gauges.hpp's definition).
  std::vector<Vec3> velocities(const std::vector<Vec3>& points) const;
  std::vector<double> measure_surfaces(const std::vector<Gauge>& lines) override;
  /// The kernel sums at points (gauges.cu's sums kernel) and the force gauges' forces
  /// (its force kernel), on the device's current particles.
  std::vector<PointSums> point_sums(const std::vector<Vec3>& points) const override;
  std::vector<Vec3> boundary_forces(const std::vector<std::uint32_t>& mkbounds) const override;
  /// Applied when the motion tables of the next batch are written (on the host, by
  /// sample_motion with the correction).
  void set_motion_corrections(const std::vector<MotionCorrection>& c) override;

 private:
  /// `gauges` measured once on the current particles, 3 values each (GaugeReading::value).
  std::vector<double> measure_once(const std::vector<Gauge>& gauges) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wavetank::solver
