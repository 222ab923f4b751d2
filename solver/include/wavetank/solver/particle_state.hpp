// The particle state of a simulation: structure of arrays, one entry per particle, kept in
// cell order (the cell list re-sorts it every step). Positions are double (integration);
// the interaction pass reads float copies (cpu/interaction).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "wavetank/solver/case/case.hpp"
#include "wavetank/solver/physics/viscosity.hpp"

namespace wavetank::solver {

struct ParticleState {
  // Integrated fields.
  std::vector<double> x, y, z;     ///< position [m]
  std::vector<double> vx, vy, vz;  ///< velocity [m/s]
  std::vector<double> rho;         ///< density [kg/m^3]
  // Identity.
  std::vector<ParticleKind> kind;
  std::vector<std::uint32_t> mk;
  std::vector<std::uint32_t> id;            ///< index in the case's InitialParticles
  std::vector<std::int32_t> motion;         ///< index into the case's motions (-1: none)
  std::vector<double> x_ref, y_ref, z_ref;  ///< moving boundaries: position at zero motion [m]
  std::vector<double> nx, ny, nz;           ///< mDBC normal, particle -> ghost node [m] (0: none)
  // Symplectic: the values at the start of the step.
  std::vector<double> x0, y0, z0, vx0, vy0, vz0, rho0;
  // Rates from the interaction pass.
  std::vector<double> ax, ay, az;  ///< acceleration [m/s^2]
  std::vector<double> ar;          ///< density rate [kg/(m^3 s)]
  /// ViscoTreatment 2: each particle's strain rate from the last interaction pass, from which
  /// the next pass takes its SPS stress (physics/viscosity.hpp, LaminarSps) [1/s]; zero for
  /// non-fluid particles. Empty under artificial viscosity. Checkpointed with the state.
  std::vector<physics::SymTensor> sps_strain;
  /// StepAlgorithm 1 (Verlet, physics/verlet.hpp): velocity [m/s] and density [kg/m^3] of the
  /// step before the last, q^{n-1}. Empty under the symplectic scheme. Checkpointed.
  std::vector<double> vxm1, vym1, vzm1, rhom1;

  std::size_t size() const { return x.size(); }
  /// Keeps particle i's position, velocity and density as the step's start (x0 ... rho0):
  /// the symplectic base, and for both schemes the displacement since the sort and the state
  /// restored after a numerical fault.
  void save_step_start(std::size_t i) {
    x0[i] = x[i];
    y0[i] = y[i];
    z0[i] = z[i];
    vx0[i] = vx[i];
    vy0[i] = vy[i];
    vz0[i] = vz[i];
    rho0[i] = rho[i];
  }
  void resize(std::size_t n);
  /// Applies a permutation: new[i] = old[perm[i]] for every array.
  void permute(const std::vector<std::uint32_t>& perm);
  /// Keeps the particles whose keep[i] is non-zero, in order.
  void compact(const std::vector<std::uint8_t>& keep);
  /// Number of fluid particles.
  std::size_t fluid_count() const;
};

/// Calls f(array) for every array that defines the state between steps (integrated fields,
/// identity, motion references, mDBC normals): what a checkpoint must save. S may be const.
template <typename S, typename F>
void for_each_persistent_array(S& s, F&& f) {
  f(s.x);
  f(s.y);
  f(s.z);
  f(s.vx);
  f(s.vy);
  f(s.vz);
  f(s.rho);
  f(s.kind);
  f(s.mk);
  f(s.id);
  f(s.motion);
  f(s.x_ref);
  f(s.y_ref);
  f(s.z_ref);
  f(s.nx);
  f(s.ny);
  f(s.nz);
}

/// The state of a case at t = 0 (in case order; the first sort reorders it).
ParticleState make_state(const Case& c);

}  // namespace wavetank::solver
