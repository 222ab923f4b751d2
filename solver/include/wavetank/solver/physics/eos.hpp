// Tait equation of state of weakly compressible SPH:
//   p = B ((rho / rho0)^gamma - 1),  B = c0^2 rho0 / gamma,
// with the speed of sound c(rho) = c0 (rho / rho0)^((gamma - 1) / 2).
// Source: Batchelor (1967), Monaghan (1994) "Simulating free surface flows with SPH",
// J. Comput. Phys. 110; DualSPHysics User Guide v5, eq. (3.8).
#pragma once

#include <cmath>

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver::physics {

template <typename Real = float>
struct TaitEos {
  Real b;         ///< B [Pa]
  Real inv_rho0;  ///< 1/rho0 [m^3/kg]
  Real gamma;     ///< polytropic exponent [-]
  Real c0;        ///< speed of sound at rho0 [m/s]
  Real rho0;      ///< reference density [kg/m^3]

  /// rho0 [kg/m^3], c0 [m/s], gamma [-]; B = c0^2 rho0 / gamma.
  WAVETANK_HD TaitEos(Real rho0_, Real c0_, Real gamma_)
      : TaitEos(rho0_, c0_, gamma_, c0_ * c0_ * rho0_ / gamma_) {}
  /// With B [Pa] as given: a case may set <b> instead of having it derived from c0.
  WAVETANK_HD TaitEos(Real rho0_, Real c0_, Real gamma_, Real b_)
      : b(b_), inv_rho0(Real(1) / rho0_), gamma(gamma_), c0(c0_), rho0(rho0_) {}

  /// Pressure [Pa] at density rho [kg/m^3]. gamma = 7 (water) takes a multiply-only path.
  WAVETANK_HD Real pressure(Real rho) const {
    const Real x = rho * inv_rho0;
    if (gamma == Real(7)) {
      const Real x2 = x * x;
      const Real x4 = x2 * x2;
      return b * (x4 * x2 * x - Real(1));
    }
    return b * (std::pow(x, gamma) - Real(1));
  }
  /// Density [kg/m^3] for a pressure p [Pa], the inverse of pressure():
  /// rho = rho0 (1 + p / B)^(1 / gamma). The initial hydrostatic densities of a case come from it.
  WAVETANK_HD Real density(Real p) const {
    return rho0 * std::pow(p / b + Real(1), Real(1) / gamma);
  }
  /// Local speed of sound [m/s].
  WAVETANK_HD Real sound_speed(Real rho) const {
    return c0 * std::pow(rho * inv_rho0, (gamma - Real(1)) / Real(2));
  }
};

}  // namespace wavetank::solver::physics
