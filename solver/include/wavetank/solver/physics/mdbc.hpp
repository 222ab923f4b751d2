// mDBC ghost-node density (English et al. 2022, Comp. Part. Mech. 9, "Modified dynamic
// boundary conditions (mDBC) for general-purpose SPH"), one definition for the CPU pass and
// the CUDA kernel. A boundary particle at x_b with normal n (to its ghost node x_g = x_b + n)
// gets the first-order (linearly corrected) SPH interpolation of the fluid at x_g,
//   [ sum V_j W       sum V_j (x_j-x_g) W     ] [rho_g     ]   [ sum m_j W     ]
//   [ sum V_j gradW   sum V_j (x_j-x_g) gradW ] [grad rho_g] = [ sum m_j gradW ],
// extrapolated back: rho_b = rho_g + grad rho_g . (x_b - x_g). Where |det| < 1e-3 the Shepard
// value sum m_j W / sum V_j W is used; with no fluid near the ghost the density is unchanged;
// below rho0 it is raised to rho0 (as DualSPHysics does, so that walls never attract).
// Components are ordered (x, z[, y]) so that the 2D system is the leading 3 x 3 block.
#pragma once

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver::physics {

/// Solves the n x n system a x = b in place (Gaussian elimination with partial pivoting);
/// returns the determinant (0 when singular).
template <int N>
WAVETANK_HD double mdbc_solve(double a[N][N], double b[N]) {
  double det = 1.0;
  for (int c = 0; c < N; ++c) {
    int piv = c;
    for (int r = c + 1; r < N; ++r) {
      const double ar = a[r][c] < 0.0 ? -a[r][c] : a[r][c];
      const double ap = a[piv][c] < 0.0 ? -a[piv][c] : a[piv][c];
      if (ar > ap) piv = r;
    }
    if (a[piv][c] == 0.0) return 0.0;
    if (piv != c) {
      for (int k = 0; k < N; ++k) {
        const double t = a[c][k];
        a[c][k] = a[piv][k];
        a[piv][k] = t;
      }
      const double t = b[c];
      b[c] = b[piv];
      b[piv] = t;
      det = -det;
    }
    det *= a[c][c];
    for (int r = c + 1; r < N; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k < N; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = N - 1; r >= 0; --r) {
    double v = b[r];
    for (int k = r + 1; k < N; ++k) v -= a[r][k] * b[k];
    b[r] = v / a[r][r];
  }
  return det;
}

/// The sums of the ghost-node system of one boundary particle, D = 2 or 3.
template <int D>
struct MdbcSums {
  static constexpr int N = D + 1;
  double a[N][N] = {};
  double b[N] = {};

  /// Adds fluid particle j: r = x_g - x_j [m], w = W(r) [1/m^D], f = F(r) [1/m^(D+2)],
  /// vol = m_j / rho_j [m^3], mass = m_j [kg].
  WAVETANK_HD void add(double rx, double ry, double rz, double w, double f, double vol,
                       double mass) {
    const double dxj[3] = {-rx, -rz, -ry};          // x_j - x_g in (x, z[, y]) order
    const double gw[3] = {f * rx, f * rz, f * ry};  // grad W in the same order
    a[0][0] += vol * w;
    for (int c = 0; c < D; ++c) {
      a[0][c + 1] += vol * dxj[c] * w;
      a[c + 1][0] += vol * gw[c];
      for (int k = 0; k < D; ++k) a[c + 1][k + 1] += vol * dxj[k] * gw[c];
      b[c + 1] += mass * gw[c];
    }
    b[0] += mass * w;
  }

  /// The boundary density [kg/m^3] for normal (nx, ny, nz) [m]; false (leave it) when no
  /// fluid is near the ghost node or the result is not finite. DualSPHysics sets such a dry
  /// wall to rho0 (JSphCpu::InteractionMdbcCorrectionT2, rhopfinal = RhopZero): doing so
  /// moved the wave height at the gauge of the undamped test flume (Flume2D.*, dp 0.01, 2.7
  /// particles per wave height) from 2.52 to 2.21 cm through its beach's run-up and
  /// reflection, so it waits for a comparison at a resolution that resolves the wave
  /// (docs/solver.md, "mDBC").
  WAVETANK_HD bool density(double nx, double ny, double nz, double rho0, double& rho) const {
    if (!(a[0][0] > 0.0)) return false;
    const double shepard = b[0] / a[0][0];
    double m[N][N];
    double x[N];
    for (int r = 0; r < N; ++r) {
      x[r] = b[r];
      for (int c = 0; c < N; ++c) m[r][c] = a[r][c];
    }
    double rho_b = shepard;
    const double det = mdbc_solve<N>(m, x);
    if (det >= 1e-3 || det <= -1e-3) {
      // x = (rho_g, d rho/dx, d rho/dz[, d rho/dy]); x_b - x_g = -n.
      const double dn[3] = {-nx, -nz, -ny};
      rho_b = x[0];
      for (int c = 0; c < D; ++c) rho_b += x[c + 1] * dn[c];
    }
    if (!(rho_b - rho_b == 0.0)) return false;  // NaN or infinite
    rho = rho_b > rho0 ? rho_b : rho0;
    return true;
  }
};

}  // namespace wavetank::solver::physics
