// Private to the CUDA backend: the host side of the mooring lines of a CudaSimulation. The lines
// are the host mirror's own MooringSystem (FloatingBodies::moorings(), the CPU's line model and
// code, no second copy); once per step a host node of the step's graph (cuda/moorings.cu)
// calls step(), which does what FloatingBodies::corrector does with the lines (bodies/
// floating.cpp): the lines from t to t + dt, the fairleads from the step-start pose moving at
// the half-step (predictor) velocity, and the loads for the corrector as the mean of those at
// t and t + dt. It reads and writes only pinned host memory and calls no CUDA function (a host
// node may not). No CUDA types here: compiled by the host compiler with the project's warnings.
#pragma once

#include <cstddef>
#include <exception>
#include <vector>

#include "cuda/moorings_data.hpp"
#include "wavetank/solver/bodies/floating.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"

namespace wavetank::solver::cuda {

class MooringHost {
 public:
  /// Binds to the lines of `bodies` (left unbound when it has none) and to the exchange records
  /// in pinned memory, for n = bodies.size() bodies: `in`, `states` (2n: the step-start and the
  /// half-step state of body b at 2b and 2b + 1), `loads` (n) and the stop flag. Writes the
  /// initial loads: the lines' force on the bodies at their present centres, as the
  /// FloatingBodies constructor computes them. The bodies must outlive this object.
  void bind(FloatingBodies& bodies, MooringStepIn* in, physics::RigidState* states,
            MooringLoad* loads, int* stop);
  bool bound() const { return sys_ != nullptr; }

  /// The host node (cudaHostFn_t; `self` is the MooringHost): step() when the step runs.
  static void node(void* self);

  /// Rethrows, with its own type and message, what the lines threw in a host node (say, dtM
  /// above the stability limit on seabed contact). Call after a synchronisation.
  void rethrow_failure() const {
    if (failure_) std::rethrow_exception(failure_);
  }
  /// The loads of body b (zero without lines).
  const MooringLoad& load(std::size_t b) const { return loads_[b]; }

  /// The loads (per body 12 numbers) and the lines' state (MooringSystem::state()), for the
  /// checkpoint; empty when unbound. restore() sets them exactly and clears a failure; it
  /// throws std::runtime_error for a checkpoint of another mooring configuration.
  std::vector<double> checkpoint() const;
  void restore(const std::vector<double>& v);
  /// A new peak interval of the end tensions (MooringSystem::reset_peaks).
  void reset_peaks();

 private:
  mooring::MooringSystem* sys_ = nullptr;
  std::size_t n_ = 0;               ///< floating bodies
  std::vector<std::size_t> which_;  ///< the body of each moored body (config().bodies order)
  std::vector<mooring::BodyPose> poses_;
  MooringStepIn* in_ = nullptr;
  physics::RigidState* states_ = nullptr;
  MooringLoad* loads_ = nullptr;
  int* stop_ = nullptr;
  std::exception_ptr failure_;

  void step() noexcept;
};

}  // namespace wavetank::solver::cuda
