// Verlet time stepping of DualSPHysics (StepAlgorithm 1; Monaghan 1989, J. Comput. Phys. 82;
// DualSPHysics User Guide v5 eqs. 3.12-3.15; JSphCpu::ComputeVerlet), one definition for both
// backends. One interaction pass per step, at t^n, gives a^n and drho^n; then
//   x^{n+1}   = x^n + dt v^n + dt^2/2 a^n,
//   v^{n+1}   = v^{n-1} + 2 dt a^n,      rho^{n+1} = rho^{n-1} + 2 dt drho^n,
// except every VerletSteps-th step, an Euler step that decouples the two leapfrog sequences
// (the odd and even steps) so that they cannot drift apart:
//   v^{n+1}   = v^n + dt a^n,            rho^{n+1} = rho^n + dt drho^n.
// Boundary particles integrate only their density, with the same rule, never below rho0
// (symplectic.hpp's wall_density_floor). As DualSPHysics, the factor 2 dt uses the present
// step's dt even when dt varies, and the very first step is a leapfrog one with q^{-1} = q^0.
#pragma once

#include <cstdint>

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver::physics {

/// Which kind of Verlet step comes next, from the count of steps since the last Euler one
/// (DualSPHysics's VerletStep, before its increment) and VerletSteps (>= 1).
struct VerletStage {
  bool euler;     ///< this step is the periodic Euler step
  double factor;  ///< the rate's multiplier in units of dt: 2 (leapfrog) or 1 (Euler)
  /// The counter after this step (0 after an Euler step).
  std::uint64_t next_count;
};

WAVETANK_HD inline VerletStage verlet_stage(std::uint64_t count, std::uint64_t verlet_steps) {
  const std::uint64_t c = count + 1;
  const bool euler = c >= verlet_steps;
  return VerletStage{euler, euler ? 1.0 : 2.0, euler ? 0 : c};
}

/// x^{n+1} [m] from x^n [m], v^n [m/s], a^n [m/s^2] and dt [s].
WAVETANK_HD inline double verlet_position(double x, double v, double a, double dt) {
  return x + dt * v + 0.5 * dt * dt * a;
}

/// v^{n+1} or rho^{n+1}: `base` (q^{n-1} for a leapfrog step, q^n for an Euler step) plus
/// factor dt times the rate (a^n [m/s^2] or drho^n [kg/(m^3 s)]).
WAVETANK_HD inline double verlet_update(double base, double rate, double factor, double dt) {
  return base + factor * dt * rate;
}

}  // namespace wavetank::solver::physics
