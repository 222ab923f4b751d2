// Checkpoints: the state of a simulation between two steps, the same for both backends, so
// that a run checkpointed on the GPU resumes on the CPU and the reverse. The file is
//   "WTCKPT02" | u32 version | u64 payload bytes | payload | u64 FNV-1a 64 (payload)
// and the payload holds the case's fingerprint (case_fingerprint), the time, the next dt,
// the counters, the live particles in the writer's order (id, position, velocity, density),
// the floating bodies (FloatingBodies::checkpoint's numbers: rigid state and the mooring
// loads at the present pose), their particles' mDBC normals by id, and the mooring lines'
// state, then the laminar + SPS strain rates and Verlet's previous step. The writer's order is kept
// so that a run resumed on the backend and build that wrote it continues bitwise; another backend
// re-sorts it at its first step. Values are written as double; the CUDA backend's float velocities
// and densities round-trip exactly.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <vector>

#include "wavetank/solver/case/case.hpp"
#include "wavetank/solver/simulation_types.hpp"

namespace wavetank::solver {

struct CheckpointState {
  double t = 0.0;        ///< [s]
  double next_dt = 0.0;  ///< [s]
  Diagnostics diagnostics;
  // The particles not excluded, in the writer's order.
  std::vector<std::uint32_t> id;   ///< index in the case's particles
  std::vector<double> x, y, z;     ///< position [m]
  std::vector<double> vx, vy, vz;  ///< velocity [m/s]
  std::vector<double> rho;         ///< density [kg/m^3]
  /// FloatingBodies::checkpoint() without the lines: the body count, then per body centre
  /// [m], velocity [m/s], angular velocity [rad/s], orientation quaternion, and the mooring
  /// lines' force [N] and moment [N m] on it at the present pose (19 numbers).
  std::vector<double> bodies;
  /// The mDBC normals [m] of the floating bodies' particles (they turn with the bodies):
  /// ids and one normal each.
  std::vector<std::uint32_t> body_normal_id;
  std::vector<double> body_nx, body_ny, body_nz;
  /// MooringSystem::state() (empty without lines).
  std::vector<double> lines;
  /// ViscoTreatment 2: the strain rates of the particles above, six each in
  /// physics::SymTensor's order [1/s] (empty under artificial viscosity).
  std::vector<float> sps_strain;
  /// StepAlgorithm 1 (Verlet): the particles' velocity [m/s] and density [kg/m^3] of the step
  /// before, q^{n-1}, four each (vx, vy, vz, rho) in the order above (empty under the
  /// symplectic scheme), and the steps since the last Euler step.
  std::vector<double> verlet_prev;
  std::uint64_t verlet_count = 0;
};

/// FNV-1a 64 of what a checkpoint must match: particle count, dp, h, c0, the particles'
/// initial positions, kinds and mk, and the floating bodies' and lines' count.
std::uint64_t case_fingerprint(const Case& c);

/// Writes `s` as a checkpoint block of case `c`; throws std::runtime_error on a write error.
void write_checkpoint(std::ostream& out, const Case& c, const CheckpointState& s);
/// Reads a checkpoint block; throws std::runtime_error for another format or version,
/// another case (its fingerprint), a truncated or corrupt block.
CheckpointState read_checkpoint(std::istream& in, const Case& c);

/// The checks an import makes of `s` against case `c`: each id once, within the case, every
/// boundary particle present (they are never excluded), arrays of one length. Throws
/// std::runtime_error naming the first failure.
void check_checkpoint(const CheckpointState& s, const Case& c);

}  // namespace wavetank::solver
