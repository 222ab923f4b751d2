// Private to the CUDA backend: the mooring lines in the captured step (cuda/moorings.cu). The
// lines stay on the host (MooringHost, the CPU's MooringSystem); each step, inside the one
// graph of the step and without a host synchronisation:
//   fork (after the predictor's body update, on the step's stream; Verlet: after the step's
//     one pass): a one-block kernel packs
//     t, dt, the step-start and the half-step state of every body; a side stream copies them
//     to pinned memory, runs the host node (MooringHost::node: the lines from t to t + dt,
//     CPU-side, while the device runs the corrector's interaction pass), copies the new loads
//     back, and, if the lines failed, lowers the batch's step limit so that no further step
//     starts;
//   join (before the corrector's body update): the step's stream waits for the side stream,
//     and bodies.cu adds the loads (the mean of t and t + dt) to the fluid's.
// Without <moorings> both are no-ops and nothing is allocated.
#pragma once

#include <cstddef>
#include <vector>

#include "cuda/device_data.cuh"
#include "cuda/moorings_host.hpp"

namespace wavetank::solver::cuda {

class MooringLink {
 public:
  MooringLink() = default;
  MooringLink(const MooringLink&) = delete;
  MooringLink& operator=(const MooringLink&) = delete;
  ~MooringLink();

  /// Buffers, side stream and the host binding for the lines of `mirror` (CudaSimulation's
  /// host mirror of its bodies; it must outlive this object). Returns the device loads for
  /// BodyData::moor, null without lines.
  const MooringLoad* init(FloatingBodies& mirror);
  bool on() const { return host_.bound(); }

  /// The step's mooring work, captured with it (see above). bounds: the batch's (the step
  /// limit is lowered on a failure). verlet: a Verlet step, forked after its one pass, before
  /// its bodies move (the lines from the step-start pose, as FloatingBodies::verlet_step).
  void fork(const BodyData& bd, const Control* ctl, Bounds* bounds, bool verlet, cudaStream_t s);
  void join(cudaStream_t s);

  /// After a synchronisation: rethrows the lines' failure in a host node, if any.
  void check() const { host_.rethrow_failure(); }
  /// The corrector's mooring load of body b into l (as FloatingBodies keeps it).
  void mirror(std::size_t b, BodyLoads& l) const;
  std::vector<double> checkpoint() const { return host_.checkpoint(); }
  /// Restores loads and lines (MooringHost::restore) and uploads the loads; synchronous.
  void restore(const std::vector<double>& v);
  void reset_peaks() { host_.reset_peaks(); }

 private:
  MooringHost host_;
  int nb_ = 0;
  MooringStepIn *d_in_ = nullptr, *h_in_ = nullptr;
  physics::RigidState *d_states_ = nullptr, *h_states_ = nullptr;
  MooringLoad *d_loads_ = nullptr, *h_loads_ = nullptr;
  int *d_stop_ = nullptr, *h_stop_ = nullptr;
  cudaStream_t side_ = nullptr;
  cudaEvent_t forked_ = nullptr, joined_ = nullptr;
};

}  // namespace wavetank::solver::cuda
