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
//
// SlipMode 2 (no-slip) and 3 (free-slip), DualSPHysics v5.4's mDBC (JSphCpu_mdbc.cpp,
// InteractionMdbc2CorrectionT2 and Mdbc2PressClone, as read in its source), slip_state below: the
// ghost density without the gradient's extrapolation, the wall's pressure cloned from the ghost's
// along the normal, p_b = p_g + rho0 (g . (x_b - x_g)) with p = c0^2 (rho - rho0); a wall
// velocity from the ghost's Shepard velocity; a dry wall (no fluid near its ghost) switched
// off. And the no-penetration correction of fluid particles (no_penetration_add).
#pragma once

#include <cmath>

#include "wavetank/solver/physics/hostdevice.hpp"
#include "wavetank/solver/physics/symplectic.hpp"

namespace wavetank::solver::physics {

/// Partial pivoting: the row r >= c with the largest |a[r][c]|.
template <int N>
WAVETANK_HD int mdbc_pivot(const double a[N][N], int c) {
  int piv = c;
  for (int r = c + 1; r < N; ++r) {
    const double ar = a[r][c] < 0.0 ? -a[r][c] : a[r][c];
    const double ap = a[piv][c] < 0.0 ? -a[piv][c] : a[piv][c];
    if (ar > ap) piv = r;
  }
  return piv;
}

/// Swaps rows r1 and r2 of an n x n matrix.
template <int N>
WAVETANK_HD void mdbc_swap_rows(double a[N][N], int r1, int r2) {
  for (int k = 0; k < N; ++k) {
    const double t = a[r1][k];
    a[r1][k] = a[r2][k];
    a[r2][k] = t;
  }
}

/// Solves the n x n system a x = b in place (Gaussian elimination with partial pivoting);
/// returns the determinant (0 when singular).
template <int N>
WAVETANK_HD double mdbc_solve(double a[N][N], double b[N]) {
  double det = 1.0;
  for (int c = 0; c < N; ++c) {
    const int piv = mdbc_pivot<N>(a, c);
    if (a[piv][c] == 0.0) return 0.0;
    if (piv != c) {
      mdbc_swap_rows<N>(a, c, piv);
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

/// Inverts the n x n matrix a into inv (Gauss-Jordan with partial pivoting); returns the
/// determinant (0 when singular, inv then undefined).
template <int N>
WAVETANK_HD double mdbc_invert(const double a[N][N], double inv[N][N]) {
  double m[N][N];
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) {
      m[r][c] = a[r][c];
      inv[r][c] = r == c ? 1.0 : 0.0;
    }
  double det = 1.0;
  for (int c = 0; c < N; ++c) {
    const int piv = mdbc_pivot<N>(m, c);
    if (m[piv][c] == 0.0) return 0.0;
    if (piv != c) {
      mdbc_swap_rows<N>(m, c, piv);
      mdbc_swap_rows<N>(inv, c, piv);
      det = -det;
    }
    const double d = m[c][c];
    det *= d;
    for (int k = 0; k < N; ++k) {
      m[c][k] /= d;
      inv[c][k] /= d;
    }
    for (int r = 0; r < N; ++r) {
      if (r == c) continue;
      const double f = m[r][c];
      for (int k = 0; k < N; ++k) {
        m[r][k] -= f * m[c][k];
        inv[r][k] -= f * inv[c][k];
      }
    }
  }
  return det;
}

/// The infinity norm (largest row sum of |a_rc|) of an n x n matrix.
template <int N>
WAVETANK_HD double mdbc_inf_norm(const double a[N][N]) {
  double best = 0.0;
  for (int r = 0; r < N; ++r) {
    double row = 0.0;
    for (int c = 0; c < N; ++c) row += a[r][c] < 0.0 ? -a[r][c] : a[r][c];
    best = row > best ? row : best;
  }
  return best;
}

/// DualSPHysics's SlipMode: the velocity a wall shows the fluid under mDBC.
enum class MdbcSlip : unsigned char {
  vel0 = 1,      ///< the wall's own motion (English et al. 2022; the seed's)
  no_slip = 2,   ///< 2 v_wall - v_ghost: the fluid's velocity mirrored to zero at the wall
  free_slip = 3  ///< v_ghost: the fluid slides along the wall
};

/// What slip_state gives a wall particle for the step.
struct WallSlipState {
  double rho;         ///< density [kg/m^3]
  double tx, ty, tz;  ///< tangential velocity the fluid's viscosity sees [m/s]
  bool wet;           ///< false: no fluid near the ghost node, the particle is switched off
};

/// What a fluid particle's pair terms see of a boundary neighbour under SlipMode 2 and 3
/// (DualSPHysics v5.4): a wall shows its slip velocity (tx, ty, tz) [m/s] to the viscosity and,
/// when dry, no mass (BMODE_MDBC2OFF, massp2 = 0); a floating body's particle keeps its own
/// velocity and mass (InteractionForcesFluid's mDBC2 terms skip floating neighbours, ftp2),
/// whatever its density (mdbc_slip_applies). `mass` [kg] and `v` [m/s] are the neighbour's own.
struct SlipNeighbour {
  float vx, vy, vz;  ///< the velocity the viscosity sees [m/s]
  float mass;        ///< [kg]
};
WAVETANK_HD inline SlipNeighbour slip_neighbour(bool floating, float vx, float vy, float vz,
                                                float mass, float tx, float ty, float tz,
                                                bool wet) {
  if (floating) return {vx, vy, vz, mass};
  return {tx, ty, tz, wet ? mass : 0.f};
}

/// The sums of the ghost-node system of one boundary particle, D = 2 or 3.
template <int D>
struct MdbcSums {
  static constexpr int N = D + 1;
  double a[N][N] = {};
  double b[N] = {};
  double v[3] = {};  ///< sum V_j W v_j, SlipMode 2 and 3 only [m^4/s] (x, y, z order)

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

  /// Adds fluid particle j's velocity (vx, vy, vz) [m/s] with weight vol * w [-].
  WAVETANK_HD void add_velocity(double vw, double vx, double vy, double vz) {
    v[0] += vw * vx;
    v[1] += vw * vy;
    v[2] += vw * vz;
  }

  /// SlipMode 2 or 3 (see the file comment; DualSPHysics v5.4, InteractionMdbc2CorrectionT2):
  /// the state of a wall particle of normal (nx, ny, nz) [m], moving at (mx, my, mz) [m/s],
  /// under gravity (gx, gy, gz) [m/s^2], for rho0 [kg/m^3], c0 [m/s] and dp [m]. The ghost
  /// density is the first-order one where the system is invertible (|det| >= 1e-3) and well
  /// conditioned (dp^2 |A|_inf |A^-1|_inf <= 50), else Shepard's, and Shepard's raised to rho0
  /// where the kernel sum is below 0.1 (a ghost at the free surface); the wall's density is
  /// then NOT raised to rho0 (v5.4's improved pressure). The wall's own acceleration, which
  /// DualSPHysics subtracts from g, is neglected (a paddle's is below 1 % of g).
  WAVETANK_HD WallSlipState slip_state(MdbcSlip slip, double nx, double ny, double nz, double mx,
                                       double my, double mz, double gx, double gy, double gz,
                                       double rho0, double c0, double dp) const {
    WallSlipState out{rho0, mx, my, mz, false};
    const double sumw = a[0][0];
    if (!(sumw > 0.0)) return out;  // dry: switched off, at rest density
    const double shepard = b[0] / sumw;
    double rho_g = shepard;
    if (sumw < 0.1) {
      rho_g = shepard > rho0 ? shepard : rho0;
    } else {
      double inv[N][N];
      const double det = mdbc_invert<N>(a, inv);
      if (det >= 1e-3 || det <= -1e-3) {
        const double cond = dp * dp * mdbc_inf_norm<N>(a) * mdbc_inf_norm<N>(inv);
        if (cond <= 50.0) {
          rho_g = 0.0;
          for (int c = 0; c < N; ++c) rho_g += inv[0][c] * b[c];
        }
      }
    }
    // Pressure clone: p_b = p_g + rho0 g . (x_b - x_g), x_b - x_g = -n.
    const double rho_b = rho_g - rho0 * (gx * nx + gy * ny + gz * nz) / (c0 * c0);
    const double vgx = v[0] / sumw, vgy = v[1] / sumw, vgz = v[2] / sumw;
    double wx = vgx, wy = vgy, wz = vgz;  // free slip
    if (slip == MdbcSlip::no_slip) {
      wx = 2.0 * mx - vgx;
      wy = 2.0 * my - vgy;
      wz = 2.0 * mz - vgz;
    }
    const double nn = nx * nx + ny * ny + nz * nz;
    const double wn = nn > 0.0 ? (wx * nx + wy * ny + wz * nz) / nn : 0.0;
    out.tx = wx - wn * nx;
    out.ty = wy - wn * ny;
    out.tz = wz - wn * nz;
    if (!(rho_b - rho_b == 0.0) || !(out.tx - out.tx == 0.0) || !(out.ty - out.ty == 0.0) ||
        !(out.tz - out.tz == 0.0))
      return WallSlipState{rho0, mx, my, mz, false};
    out.rho = rho_b;
    out.wet = true;
    return out;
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

/// The sums of MdbcSums<D> accumulated in float, each distinct sum once: the CUDA kernel's
/// form (cuda/interaction.cu, mdbc_sums_kernel). The 3D block sum V_j (x_j - x_g) gradW_j =
/// -sum V_j F r r^T is symmetric, so it takes 6 sums instead of 9 (2D: 3 instead of 4), 17 in
/// all in 3D (2D: 11) against MdbcSums's 20 doubles. The terms are relative to the ghost node
/// (|r| < 2h), so float holds each to 6e-8 of its size, and the sums of a few hundred terms to
/// about 1e-6. The right-hand side is summed as its departure from rest density: with m_j =
/// V_j rho_j, b = rho0 (first column of a) + sum V_j (rho_j - rho0) (W, gradW), and rho_j -
/// rho0 (a few kg/m^3 in a flume) is exact in float, so the density's error is about 1e-6 of
/// rho - rho0 instead of 1e-6 of rho (1e-3 kg/m^3, where a layer's hydrostatic step rho0 g dp /
/// c0^2 is a few tenths of a kg/m^3). to_sums() rebuilds b in double and the system is solved in
/// double (tests: MdbcFloatSums.*, against the exact extrapolation of linear fields).
template <int D>
struct MdbcFloatSums {
  static constexpr int kBlock = D * (D + 1) / 2;  ///< distinct entries of the symmetric block
  /// The layout of s: sum V W, sum V r W (D), sum V F r (D), sum V F r_c r_k (c <= k,
  /// kBlock), sum V (rho - rho0) W, sum V (rho - rho0) F r (D); then sum V W v (3), summed
  /// only where the wall slips. Vectors in (x, z[, y]) order.
  static constexpr int kSums = 2 + 3 * D + kBlock;
  static constexpr int kWithVelocity = kSums + 3;
  float s[kWithVelocity] = {};

  /// Adds fluid particle j: r = x_g - x_j [m], w = W(r) [1/m^D], f = F(r) [1/m^(D+2)], vol =
  /// m_j / rho_j [m^3], drho = rho_j - rho0 [kg/m^3].
  WAVETANK_HD void add(float rx, float ry, float rz, float w, float f, float vol, float drho) {
    const float r[3] = {rx, rz, ry};  // (x, z[, y]) order
    const float vw = vol * w, vf = vol * f, df = vol * drho * f;
    s[0] += vw;
    int k = 1 + 2 * D;
    for (int c = 0; c < D; ++c) {
      s[1 + c] += vw * r[c];
      s[1 + D + c] += vf * r[c];
      for (int d = c; d < D; ++d) s[k++] += vf * r[c] * r[d];
      s[2 + 2 * D + kBlock + c] += df * r[c];
    }
    s[1 + 2 * D + kBlock] += vw * drho;
  }

  /// Adds fluid particle j's velocity (vx, vy, vz) [m/s] with weight vol * w [m^3/m^D].
  WAVETANK_HD void add_velocity(float vw, float vx, float vy, float vz) {
    s[kSums] += vw * vx;
    s[kSums + 1] += vw * vy;
    s[kSums + 2] += vw * vz;
  }

  /// The sums as MdbcSums<D> (double) for its solve, with rest density rho0 [kg/m^3]: a[0][0]
  /// = sum V W, a[0][c] = -sum V r_c W (x_j - x_g = -r), a[c][0] = sum V F r_c, a[c][k] = -sum
  /// V F r_c r_k, b[r] = rho0 a[r][0] + sum V (rho - rho0) (W, F r).
  WAVETANK_HD MdbcSums<D> to_sums(double rho0) const {
    MdbcSums<D> out;
    out.a[0][0] = double(s[0]);
    int k = 1 + 2 * D;
    for (int c = 0; c < D; ++c) {
      out.a[0][c + 1] = -double(s[1 + c]);
      out.a[c + 1][0] = double(s[1 + D + c]);
      for (int d = c; d < D; ++d) {
        out.a[c + 1][d + 1] = -double(s[k]);
        out.a[d + 1][c + 1] = -double(s[k]);
        ++k;
      }
      out.b[c + 1] = rho0 * out.a[c + 1][0] + double(s[2 + 2 * D + kBlock + c]);
    }
    out.b[0] = rho0 * out.a[0][0] + double(s[1 + 2 * D + kBlock]);
    for (int c = 0; c < 3; ++c) out.v[c] = double(s[kSums + c]);
    return out;
  }
};

/// The no-penetration correction's running sums for one fluid particle (NoPenetration), one
/// per Cartesian component, each with its own count (DualSPHysics v5.4's nopenshiftp1 and
/// nopencount, JSphCpu::InteractionForcesFluid).
struct NoPenetrationSum {
  float sx = 0.f, sy = 0.f, sz = 0.f;  ///< sums of the components' corrections [m/s]
  float cx = 0.f, cy = 0.f, cz = 0.f;  ///< wall particles that corrected each component [-]
};

/// One component of NoPenetration's correction (DualSPHysics v5.4, ComputeNoPenVel in
/// JSphCpu.cpp and JSphGpu_ker.cu): dv = v_fluid - v_wall [m/s], u = that component of the
/// wall's unit normal [-], dr = that component of x_fluid - x_wall [m]. Moving towards the
/// wall (dv u < 0), the component gets -f dv u^2 with f = 3 - 4 max(|dr / u|, 0.25). As
/// DualSPHysics writes it, |dr / u| is a length in metres set against the plain 0.25: within
/// the 1.25 dp window it stays below 0.25 m for a wall component of any size at every
/// laboratory dp, so f = 2 there, the approach reflected (v^n - 2 v^{n+1/2} in the corrector).
WAVETANK_HD inline void no_penetration_component(float dv, float u, float dr, float& sum,
                                                 float& count) {
  if (!(dv * u < 0.f)) return;
  const float q = dr / u < 0.f ? -dr / u : dr / u;
  const float ratio = q > 0.25f ? q : 0.25f;
  const float f = 3.f - 4.f * ratio;
  sum -= f * dv * u * u;
  count += 1.f;
}

/// NoPenetration (DualSPHysics v5.4, JSphCpu::InteractionForcesFluid and
/// KerInteractionForcesFluidBox, "No Penetration Correction", followed here): a fluid particle
/// closer than 1.25 dp to a fixed or moving first-layer wall particle (|n| < 1.75 dp), less
/// than 0.75 |n| from it along the wall's unit normal n^ (within a quarter dp of the wall's
/// surface, or through it), is corrected component by component: each Cartesian component c
/// with |n^_c| > 0.001 dp and dr_c n^_c < 0.75 (both as DualSPHysics writes them, a unit
/// vector's component against a length and a length against a plain number: the first drops
/// only components of a nearly parallel wall, the second holds within the window at any dp
/// below 0.6 m) adds no_penetration_component to its own sum and count. A particle sliding
/// along a floor (n^ = z) so keeps its x and y velocity and acceleration. (dx, dy, dz) =
/// x_fluid - x_wall [m], r2 its square [m^2]; (nx, ny, nz) the wall's normal [m]; dv =
/// v_fluid - v_wall (the wall's own motion) [m/s]; dp [m].
WAVETANK_HD inline void no_penetration_add(float dx, float dy, float dz, float r2, float nx,
                                           float ny, float nz, float dvx, float dvy, float dvz,
                                           float dp, NoPenetrationSum& s) {
  if (!(r2 < 1.5625f * dp * dp)) return;
  const float norm2 = nx * nx + ny * ny + nz * nz;
  if (!(norm2 > 0.f) || !(norm2 < 3.0625f * dp * dp)) return;  // first layer only
  const float norm = std::sqrt(norm2);
  const float ux = nx / norm, uy = ny / norm, uz = nz / norm;
  if (!(ux * dx + uy * dy + uz * dz < 0.75f * norm)) return;
  const float tiny = 0.001f * dp;
  if (dx * ux < 0.75f && (ux < 0.f ? -ux : ux) > tiny)
    no_penetration_component(dvx, ux, dx, s.sx, s.cx);
  if (dy * uy < 0.75f && (uy < 0.f ? -uy : uy) > tiny)
    no_penetration_component(dvy, uy, dy, s.sy, s.cy);
  if (dz * uz < 0.75f && (uz < 0.f ? -uz : uz) > tiny)
    no_penetration_component(dvz, uz, dz, s.sz, s.cz);
}

/// The mean correction of one component [m/s]: its sum over its own count, 0 where nothing
/// corrected it (DualSPHysics v5.4: nopenshift[p1] = nopenshiftp1 / nopencount per component).
WAVETANK_HD inline float no_penetration_shift(float sum, float count) {
  return count > 0.f ? sum / count : 0.f;
}

/// The corrector's update of one velocity component of a fluid particle under NoPenetration
/// (DualSPHysics v5.4, ComputeSymplecticCorr; CPU: Simulation::corrector, CUDA:
/// corrector_kernel): where the component's mean correction `shift` [m/s] is not 0, its new
/// velocity is v^n + shift and its displacement dt times that; otherwise the symplectic
/// update, v^n + dt a (given as `v_new`), x^n + dt (v^n + v^{n+1}) / 2. v_n, v_new [m/s],
/// x_n [m], dt [s]; writes v and x.
WAVETANK_HD inline void no_penetration_update(double v_n, double v_new, double x_n, float shift,
                                              double dt, double& v, double& x) {
  if (shift != 0.f) {
    v = v_n + double(shift);
    x = x_n + dt * v;
    return;
  }
  v = v_new;
  x = symplectic_position(x_n, v_n, v_new, dt);
}

/// Whether a boundary particle gets SlipMode 2 and 3's state (slip_state) and keeps that
/// density through the integrator (no continuity, no rho0 floor): under SlipMode 2 or 3
/// (`slip`), every fixed and moving wall, and a floating body's particle that has a normal
/// (DualSPHysics v5.4: InteractionMdbc2CorrectionT2 runs over all particles with a non-zero
/// normal, the floating ones included when the case gives them normals, UseNormalsFt, and
/// ComputeSymplecticPre/Corr keep the density of every particle it marked BMODE_MDBC2 or
/// BMODE_MDBC2OFF; a floating particle keeps its own velocity and mass in the fluid's sums).
WAVETANK_HD inline bool mdbc_slip_applies(bool slip, bool floating, double nx, double ny,
                                          double nz) {
  return slip && (!floating || nx != 0.0 || ny != 0.0 || nz != 0.0);
}

}  // namespace wavetank::solver::physics
