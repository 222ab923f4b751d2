// The pair terms of the fused interaction pass, one definition for the CPU loop and the CUDA
// kernel (STYLE.md item 1). For particle i and a neighbour j within the support, with
// r_ij = x_i - x_j, grad_i W_ij = F(r) r_ij (kernels.hpp) and v_ij = v_i - v_j:
//   dv_i/dt += -m_j [(p_i + p_j) / (rho_i rho_j) + Pi_ij] grad_i W_ij,
//   drho_i/dt += m_j (v_ij . grad_i W_ij) rho_i / rho_j + D_ij,
// and the viscous time-step reduction max_j v_ij . r_ij / (r^2 + eta^2).
// Sources: DualSPHysics User Guide v5, eqs. 3.1-3.9; Dominguez et al. (2022), Comp. Part.
// Mech. 9 (the fused form); Monaghan (1992) for Pi_ij (viscosity.hpp), Molteni & Colagrossi
// (2009) and Fourtakas et al. (2019) for D_ij (density_diffusion.hpp).
// DualSPHysics's switches of D_ij: Molteni with DBC and Fourtakas switch the term off for a
// fluid particle that has a boundary neighbour; Fourtakas "full" skips boundary neighbours.
#pragma once

#include "wavetank/solver/physics/density_diffusion.hpp"
#include "wavetank/solver/physics/hostdevice.hpp"
#include "wavetank/solver/physics/viscosity.hpp"

namespace wavetank::solver::physics {

/// Density diffusion variant (the case's DensityDiffusion, without its header).
enum class DiffusionMode : unsigned char { none, molteni, fourtakas, fourtakas_full };

/// The constants of the pair terms of one pass.
struct PairConstants {
  float eta2;                           ///< (0.1 h)^2 [m^2]
  MonaghanViscosity<float> visc_fluid;  ///< fluid-fluid pairs
  MonaghanViscosity<float> visc_bound;  ///< fluid-boundary pairs (ViscoBoundFactor)
  DensityDiffusionEval<float> diff;
  DiffusionMode ddt;
  bool mdbc;
  /// ViscoTreatment 2: the laminar + SPS terms (laminar_sps_terms) replace Monaghan's, whose
  /// alpha is then 0 in visc_fluid and visc_bound.
  bool laminar_sps;
  LaminarSps lam;
  /// DtAllParticles 1: the pass's largest speed (the time step's max |v|) over every particle,
  /// walls included; 0 (DualSPHysics's default): over the fluid and floating particles only
  /// (JSphCpu::PreInteraction_Forces, VelMax from Npb or 0).
  bool dt_all_particles;
};

/// What one particle accumulates over its neighbours.
struct PairSums {
  float acx = 0.f, acy = 0.f, acz = 0.f;  ///< sum of pair accelerations [m/s^2]
  float arc = 0.f;                        ///< continuity [kg/(m^3 s)]
  float ddt_sum = 0.f;                    ///< density diffusion [kg/(m^3 s)]
  float vmax = 0.f;                       ///< max v_ij.r_ij/(r^2+eta^2) [1/s]
  bool ddt_on = true;                     ///< false once a boundary neighbour switched it off
  /// The density rate of the particle [kg/(m^3 s)].
  WAVETANK_HD float density_rate() const { return arc + (ddt_on ? ddt_sum : 0.f); }
};

/// The geometry and fields of one pair, i the particle, j the neighbour.
struct PairView {
  float dx, dy, dz;     ///< x_i - x_j [m]
  float r2;             ///< |x_i - x_j|^2 [m^2]
  float fac;            ///< F(r) = W'(r)/r [1/m^(D+2)]
  float dvx, dvy, dvz;  ///< v_i - v_j [m/s] (continuity)
  /// v_i - v_j as the viscosity sees it [m/s]: dv, except for a wall neighbour under mDBC's
  /// SlipMode 2 or 3, whose tangential velocity stands for v_j (DualSPHysics v5.4, tangenvel)
  float tvx, tvy, tvz;
  float rhoi, rhoj;    ///< [kg/m^3]
  float irhoi, irhoj;  ///< 1/rho [m^3/kg]
  float pi, pj;        ///< pressure [Pa]
  float mj;            ///< neighbour mass [kg]
  bool bj;             ///< the neighbour is a boundary particle
};

/// The contributions of one neighbour j to fluid particle i.
struct FluidPairTerms {
  float ax, ay, az;  ///< pair acceleration [m/s^2]
  float arc;         ///< continuity [kg/(m^3 s)]
  float ddt;         ///< density diffusion [kg/(m^3 s)]; 0 where `cuts`
  float vdt;         ///< v_ij.r_ij/(r^2+eta^2) [1/s], for the viscous time step
  bool cuts;         ///< this neighbour switches the particle's density diffusion off
};

/// The terms of neighbour j for fluid particle i (momentum, continuity, diffusion, viscous dt)
/// under diffusion mode M, free of branches so that the CPU's loop over a neighbour list
/// vectorises. With SeriesOnly the hydrostatic difference of Fourtakas's term is the series
/// form, which the caller may choose only where every neighbour has |ddtgz dz| below
/// DensityDiffusionEval::kSeriesLimit (there it is what hydrostatic_difference returns).
/// Mdbc must equal k.mdbc (a template argument, as a run-time flag keeps GCC from
/// vectorising Molteni's switch).
template <DiffusionMode M, bool Mdbc, bool SeriesOnly = false>
WAVETANK_HD_INLINE FluidPairTerms fluid_pair_terms(const PairConstants& k, const PairView& q) {
  FluidPairTerms t;
  const float frx = q.fac * q.dx, fry = q.fac * q.dy, frz = q.fac * q.dz;
  // Momentum: pressure gradient (DualSPHysics eq. 3.2), symmetric in i, j.
  const float prs = (q.pi + q.pj) * (q.irhoi * q.irhoj);
  // Viscosity (Monaghan 1992).
  const float dot = q.tvx * q.dx + q.tvy * q.dy + q.tvz * q.dz;
  const float dot_rr2 = dot / (q.r2 + k.eta2);
  t.vdt = dot_rr2;
  MonaghanViscosity<float> visc = k.visc_fluid;  // same h and c0; ViscoBoundFactor in alpha
  visc.alpha = q.bj ? k.visc_bound.alpha : k.visc_fluid.alpha;
  const float piv = visc.pi(dot, dot_rr2, q.rhoi, q.rhoj);
  const float coef = -(prs + piv) * q.mj;
  t.ax = coef * frx;
  t.ay = coef * fry;
  t.az = coef * frz;
  // Continuity.
  t.arc = q.mj * (q.dvx * frx + q.dvy * fry + q.dvz * frz) * (q.rhoi * q.irhoj);
  // Density diffusion, with DualSPHysics's switches (see the file comment).
  const float rdotw = q.dx * frx + q.dy * fry + q.dz * frz;
  t.cuts = false;
  t.ddt = 0.f;
  if constexpr (M == DiffusionMode::molteni) {
    t.cuts = Mdbc ? false : q.bj;
    const float d = k.diff.molteni(q.rhoi, q.rhoj, q.mj, rdotw, q.r2);
    t.ddt = t.cuts ? 0.f : d;
  } else if constexpr (M == DiffusionMode::fourtakas || M == DiffusionMode::fourtakas_full) {
    if constexpr (M == DiffusionMode::fourtakas) t.cuts = q.bj;
    const float drho_h =
        SeriesOnly ? k.diff.hydrostatic_series(q.dz) : k.diff.hydrostatic_difference(q.dz);
    const float d = k.diff.fourtakas_with(q.rhoi, q.rhoj, q.mj, drho_h, rdotw, q.r2);
    t.ddt = q.bj ? 0.f : d;
  }
  return t;
}

/// Sums terms t of one neighbour into s.
WAVETANK_HD inline void accumulate(const FluidPairTerms& t, PairSums& s) {
  s.acx += t.ax;
  s.acy += t.ay;
  s.acz += t.az;
  s.arc += t.arc;
  s.ddt_sum += t.ddt;
  s.vmax = t.vdt > s.vmax ? t.vdt : s.vmax;
  s.ddt_on = s.ddt_on && !t.cuts;
}

/// Adds neighbour j to fluid particle i (momentum, continuity, diffusion, viscous dt).
WAVETANK_HD inline void add_fluid_pair(const PairConstants& k, const PairView& q, PairSums& s) {
  switch (k.ddt) {
    case DiffusionMode::none:
      accumulate(fluid_pair_terms<DiffusionMode::none, false>(k, q), s);
      break;
    case DiffusionMode::molteni:
      if (k.mdbc)
        accumulate(fluid_pair_terms<DiffusionMode::molteni, true>(k, q), s);
      else
        accumulate(fluid_pair_terms<DiffusionMode::molteni, false>(k, q), s);
      break;
    case DiffusionMode::fourtakas:
      accumulate(fluid_pair_terms<DiffusionMode::fourtakas, false>(k, q), s);
      break;
    case DiffusionMode::fourtakas_full:
      accumulate(fluid_pair_terms<DiffusionMode::fourtakas_full, false>(k, q), s);
      break;
  }
}

/// The laminar + SPS terms of neighbour j for particle i (viscosity.hpp, LaminarSps), with the
/// velocity the viscosity sees (q.tv*, as Monaghan's), and the pair's part of i's strain rate.
/// tau_i, tau_j: tau/rho^2 of i and j, zero for a boundary or floating-body particle (as in
/// DualSPHysics's JSphCpu::InteractionForcesFluid).
struct LaminarSpsTerms {
  float ax, ay, az;  ///< pair acceleration [m/s^2]
  SymTensor strain;  ///< sum_j (m_j / rho_j) (v_j - v_i) (x) grad_i W_ij, sps2strain layout [1/s]
};
WAVETANK_HD_INLINE LaminarSpsTerms laminar_sps_terms(const PairConstants& k, const PairView& q,
                                                     const SymTensor& tau_i,
                                                     const SymTensor& tau_j) {
  const float frx = q.fac * q.dx, fry = q.fac * q.dy, frz = q.fac * q.dz;
  const float nu = q.bj ? k.lam.nu_bound : k.lam.nu_fluid;
  const float rdotw = q.dx * frx + q.dy * fry + q.dz * frz;
  // Lo & Shao (2002): 4 nu / ((rho_i + rho_j)(r^2 + eta^2)) = 2 nu / (rho_bar (r^2 + eta^2)).
  const float lam = q.mj * 4.f * nu * rdotw / ((q.r2 + k.eta2) * (q.rhoi + q.rhoj));
  const float sxx = tau_i.xx + tau_j.xx, sxy = tau_i.xy + tau_j.xy, sxz = tau_i.xz + tau_j.xz;
  const float syy = tau_i.yy + tau_j.yy, syz = tau_i.yz + tau_j.yz, szz = tau_i.zz + tau_j.zz;
  LaminarSpsTerms t;
  t.ax = lam * q.tvx + q.mj * (sxx * frx + sxy * fry + sxz * frz);
  t.ay = lam * q.tvy + q.mj * (sxy * frx + syy * fry + syz * frz);
  t.az = lam * q.tvz + q.mj * (sxz * frx + syz * fry + szz * frz);
  const float vol = -q.mj * q.irhoj;  // -V_j: v_j - v_i = -v_ij
  float d = q.tvx * vol;
  t.strain.xx = d * frx;
  t.strain.xy = d * fry;
  t.strain.xz = d * frz;
  d = q.tvy * vol;
  t.strain.xy += d * frx;
  t.strain.yy = d * fry;
  t.strain.yz = d * frz;
  d = q.tvz * vol;
  t.strain.xz += d * frx;
  t.strain.yz += d * fry;
  t.strain.zz = d * frz;
  return t;
}

/// Sums the strain rates of two sums.
WAVETANK_HD inline void add_strain(SymTensor& s, const SymTensor& t) {
  s.xx += t.xx;
  s.xy += t.xy;
  s.xz += t.xz;
  s.yy += t.yy;
  s.yz += t.yz;
  s.zz += t.zz;
}

/// The terms of fluid neighbour j for floating-body particle i: the momentum terms of
/// add_fluid_pair with the fluid-boundary viscosity, which is what fluid particle j computes for
/// this pair seen from its side (with m_i), so that m_i a_i is exactly minus the force i exerts on
/// j and the body's total force is the reaction of the fluid (Newton's third law).
struct BodyPairTerms {
  float ax, ay, az;  ///< pair acceleration [m/s^2]
};
WAVETANK_HD_INLINE BodyPairTerms body_pair_terms(const PairConstants& k, const PairView& q) {
  const float prs = (q.pi + q.pj) * (q.irhoi * q.irhoj);
  const float dot = q.dvx * q.dx + q.dvy * q.dy + q.dvz * q.dz;
  const float dot_rr2 = dot / (q.r2 + k.eta2);
  const float piv = k.visc_bound.pi(dot, dot_rr2, q.rhoi, q.rhoj);
  const float coef = -(prs + piv) * q.mj * q.fac;
  return {coef * q.dx, coef * q.dy, coef * q.dz};
}
/// Laminar + SPS: what fluid neighbour j's laminar_sps_terms take from body particle i, seen
/// from i (q.bj is false: the neighbour is fluid, but the pair is a fluid-boundary one, so
/// nu_bound; tau_i = 0, tau_j the fluid's).
WAVETANK_HD_INLINE BodyPairTerms body_laminar_sps_terms(const PairConstants& k, const PairView& q,
                                                        const SymTensor& tau_j) {
  PairView b = q;
  b.bj = true;  // nu_bound
  const LaminarSpsTerms t = laminar_sps_terms(k, b, SymTensor{}, tau_j);
  return {t.ax, t.ay, t.az};
}
WAVETANK_HD inline void add_body_pair(const PairConstants& k, const PairView& q, PairSums& s) {
  const BodyPairTerms t = body_pair_terms(k, q);
  s.acx += t.ax;
  s.acy += t.ay;
  s.acz += t.az;
}

/// The terms of fluid neighbour j for boundary particle i (DBC continuity, viscous dt). Only
/// DBC boundaries integrate a density; with mDBC the ghost-node density replaces it.
struct BoundaryPairTerms {
  float arc;  ///< continuity [kg/(m^3 s)]
  float vdt;  ///< v_ij.r_ij/(r^2+eta^2) [1/s], for the viscous time step
};
WAVETANK_HD_INLINE BoundaryPairTerms boundary_pair_terms(const PairConstants& k,
                                                         const PairView& q) {
  const float dot = q.dvx * q.dx + q.dvy * q.dy + q.dvz * q.dz;
  return {q.mj * dot * q.fac * (q.rhoi * q.irhoj), dot / (q.r2 + k.eta2)};
}
WAVETANK_HD inline void add_boundary_pair(const PairConstants& k, const PairView& q, PairSums& s) {
  const BoundaryPairTerms t = boundary_pair_terms(k, q);
  s.arc += t.arc;
  s.vmax = t.vdt > s.vmax ? t.vdt : s.vmax;
}

}  // namespace wavetank::solver::physics
