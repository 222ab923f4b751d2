// Monaghan's artificial viscosity, in DualSPHysics's form:
//   Pi_ij = -alpha cbar mu_ij / rho_bar  when v_ij . r_ij < 0 (0 otherwise),
//   mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2),  eta^2 = 0.01 h^2,  rho_bar = (rho_i + rho_j)/2,
// and the acceleration a_i += -m_j Pi_ij grad_i W_ij.
// Source: Monaghan, J.J. (1992), "Smoothed particle hydrodynamics", Annu. Rev. Astron.
// Astrophys. 30; DualSPHysics User Guide v5, eq. (3.5); cbar = c0 as in DualSPHysics v5.
#pragma once

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver::physics {

template <typename Real = float>
struct MonaghanViscosity {
  Real alpha;  ///< alpha [-] (already multiplied by ViscoBoundFactor for boundary pairs)
  Real h;      ///< smoothing length [m]
  Real cbar;   ///< mean speed of sound [m/s]

  /// Pi_ij [m^5/(kg s^2)] from dot = v_ij . r_ij [m^2/s], dot_rr2 = dot / (r^2 + eta^2) [1/s]
  /// and the densities [kg/m^3]; 0 for separating pairs.
  WAVETANK_HD Real pi(Real dot, Real dot_rr2, Real rho_i, Real rho_j) const {
    // A select rather than an early return, so that pair loops vectorise.
    const Real mu = h * dot_rr2;
    const Real v = -alpha * cbar * mu / (Real(0.5) * (rho_i + rho_j));
    return dot < Real(0) ? v : Real(0);
  }
};

}  // namespace wavetank::solver::physics
