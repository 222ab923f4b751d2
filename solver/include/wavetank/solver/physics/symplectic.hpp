// Symplectic position-Verlet predictor-corrector of DualSPHysics (Leimkuhler, Reich & Skeel
// 1996; DualSPHysics User Guide v5 eqs. 3.16-3.19), one definition for both backends:
//   predictor:  q^{n+1/2} = q^n + dt/2 dq^n  (rho, v, and x with v^n),
//   corrector:  eps = -(drho^{n+1/2} / rho^{n+1/2}) dt,  rho^{n+1} = rho^n (2 - eps)/(2 + eps),
//               v^{n+1} = v^n + dt a^{n+1/2},  x^{n+1} = x^n + dt/2 (v^n + v^{n+1}).
#pragma once

#include <cmath>

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver::physics {

/// Half step: q0 + (dt/2) rate.
template <typename T, typename R>
WAVETANK_HD inline T symplectic_half(T q0, R rate, double dt) {
  return T(q0 + 0.5 * dt * rate);
}
/// Corrector density [kg/m^3] from rho^n, the rate and density at n+1/2, dt [s].
WAVETANK_HD inline double symplectic_density(double rho_n, double drho_half, double rho_half,
                                             double dt) {
  const double eps = -(drho_half / rho_half) * dt;
  return rho_n * (2.0 - eps) / (2.0 + eps);
}
/// A boundary particle's integrated density [kg/m^3], never below rho0 (DualSPHysics
/// JSphCpu::ComputeSymplecticPre/Corr: a wall below rho0 would draw the fluid into it). NaN
/// gives rho0, as DualSPHysics's comparison does.
WAVETANK_HD inline double wall_density_floor(double rho, double rho0) {
  return rho > rho0 ? rho : rho0;
}
/// Periodic y (DualSPHysics's YPeriodicInc*): y [m] moved back into the period [lo, lo + period)
/// by whole periods when it left it.
WAVETANK_HD inline double wrap_into_period(double y, double lo, double period) {
  const double f = (y - lo) / period;
  return f < 0.0 || f >= 1.0 ? y - period * std::floor(f) : y;
}
/// Corrector position [m] from x^n, v^n and v^{n+1} [m/s].
WAVETANK_HD inline double symplectic_position(double x_n, double v_n, double v_new, double dt) {
  return x_n + 0.5 * dt * (v_n + v_new);
}

}  // namespace wavetank::solver::physics
