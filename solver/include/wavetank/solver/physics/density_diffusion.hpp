// Density diffusion terms added to the continuity equation (delta-SPH family), in
// DualSPHysics's form (drho_i/dt += sum_j D_ij, r_ij = x_i - x_j, eta^2 = 0.01 h^2):
//  - Molteni & Colagrossi (2009), Comput. Phys. Commun. 180:
//      D_ij = 2 delta h c0 (rho_i / rho_j - 1) (r_ij . grad W) / (r^2 + eta^2) m_j,
//  - Fourtakas, Dominguez, Vacondio & Rogers (2019), Comput. Fluids 190, with the hydrostatic
//    density difference removed:
//      D_ij = -2 delta h c0 ((rho_j - rho_i) - rho^H_ij) (r_ij . grad W) / (r^2 + eta^2) m_j /
//      rho_j, rho^H_ij = rho0 (1 + rho0 g z_ij / B)^(1/gamma) - rho0,  z_ij = z_i - z_j.
// DualSPHysics applies them as: Molteni with DBC and Fourtakas switch the term off for a fluid
// particle that has a boundary neighbour; Fourtakas "full" skips boundary neighbours only.
#pragma once

#include <cmath>

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver::physics {

template <typename Real = float>
struct DensityDiffusionEval {
  Real ddtkh;      ///< delta * 2h [m]
  Real c0;         ///< [m/s]
  Real eta2;       ///< (0.1 h)^2 [m^2]
  Real ddtgz;      ///< rho0 |g| / B [1/m]
  Real rho0;       ///< [kg/m^3]
  Real inv_gamma;  ///< 1/gamma [-]

  /// Molteni-Colagrossi pair term [kg/(m^3 s)].
  WAVETANK_HD Real molteni(Real rho_i, Real rho_j, Real m_j, Real r_dot_gradw, Real r2) const {
    return ddtkh * c0 * (rho_i / rho_j - Real(1)) / (r2 + eta2) * r_dot_gradw * m_j;
  }
  /// The largest |x| = |ddtgz dz| for which hydrostatic_series is exact to float precision.
  static constexpr double kSeriesLimit = 0.01;
  /// rho0 ((1 + x)^(1/gamma) - 1) by the binomial series to second order, x = ddtgz dz
  /// [kg/m^3]: for |x| < kSeriesLimit its remainder (< 0.04 |x|^3 < 4e-8 relative) is below
  /// float precision. Branch-free, so that a CPU pair loop vectorises (interaction.cpp).
  WAVETANK_HD Real hydrostatic_series(Real dz) const {
    const Real x = ddtgz * dz;
    return rho0 * x * inv_gamma * (Real(1) + Real(0.5) * (inv_gamma - Real(1)) * x);
  }
  /// rho0 ((1 + x)^(1/gamma) - 1), x = ddtgz dz [kg/m^3]: the series for |x| < kSeriesLimit
  /// (always, within a kernel support of a weakly compressible flow), pow otherwise.
  WAVETANK_HD Real hydrostatic_difference(Real dz) const {
    const Real x = ddtgz * dz;
    if (x < Real(kSeriesLimit) && x > Real(-kSeriesLimit)) return hydrostatic_series(dz);
    return rho0 * std::pow(Real(1) + x, inv_gamma) - rho0;
  }
  /// Fourtakas et al. (2019) pair term [kg/(m^3 s)] with the hydrostatic density difference
  /// drho_h [kg/m^3] of the pair already computed.
  WAVETANK_HD Real fourtakas_with(Real rho_i, Real rho_j, Real m_j, Real drho_h, Real r_dot_gradw,
                                  Real r2) const {
    return -ddtkh * c0 * ((rho_j - rho_i) - drho_h) / (r2 + eta2) * r_dot_gradw * m_j / rho_j;
  }
  /// Fourtakas et al. (2019) pair term [kg/(m^3 s)]; dz = z_i - z_j [m].
  WAVETANK_HD Real fourtakas(Real rho_i, Real rho_j, Real m_j, Real dz, Real r_dot_gradw,
                             Real r2) const {
    return fourtakas_with(rho_i, rho_j, m_j, hydrostatic_difference(dz), r_dot_gradw, r2);
  }
};

}  // namespace wavetank::solver::physics
