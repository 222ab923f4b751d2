// Numerical faults of a run, one definition for both backends: the rules that
// exclude a fluid particle and that stop a run on a collapsing time step or on PartsOutMax
// (host and device: the CPU's Simulation and the CUDA kernels call the same functions), and
// the stop messages (host: solver/src/numerical_faults.cpp). Every message names the time,
// the step, the particle and the reason.
#pragma once

#include <cstdint>
#include <string>

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver {

struct Case;
struct Diagnostics;
struct ExcludedParticle;
struct PassExtrema;
struct ParticleState;

/// The dt-collapse stop (dt_collapse_step). DualSPHysics (JSphCpu::DtVariable) raises a dt
/// estimate below DtMin to DtMin, counts it (DtModif) and warns at the 1st, 10th, 100th ...
/// such step, but never stops on it; it stops only on a NaN or infinite dt. We keep that
/// clamping, and stop where a clamped run can no longer be trusted, on either of two rules:
///  1. The estimate stays below DtMin over consecutive steps spanning more than
///     kDtCollapseSpan * h / c0 of simulated time. A transient that clamps dt (two particles
///     meeting, a slam on a wall) is a pressure pulse that leaves the kernel support (2h) at
///     the speed of sound, i.e. within 2 h / c0; an estimate still below DtMin after that is a
///     state, not a transient: the run is being integrated by DtMin instead of its CFL limit.
///     (At DualSPHysics's default DtMin = 0.05 h / c0 that is 40 clamped steps in a row.)
///  2. The estimate falls below CFLnumber * DtMin: the clamped step DtMin is then longer than
///     the stability bound min(dt_f, dt_cv) itself (the estimate without its safety factor
///     CFLnumber), so the step about to be taken is outside the scheme's stability limit. At
///     DtMin = 0.05 h / c0 that needs |a| > 400 c0^2 / h or a speed above 2 c0: a blow-up.
/// Neither applies to DtFixed (the dt is the user's, not the flow's).
inline constexpr double kDtCollapseSpan = 2.0;  ///< rule 1, in units of h / c0 [-]

/// Which rule stopped the run (none: it goes on).
enum class DtCollapse : std::uint8_t { none = 0, streak = 1, unstable = 2 };

/// The constants the dt rules read.
struct DtLimits {
  double dt_min;    ///< DtMin [s]
  double dt_fixed;  ///< DtFixed [s] (0: variable dt)
  double cfl;       ///< CFLnumber [-]
  double h;         ///< smoothing length [m]
  double c0;        ///< speed of sound [m/s]
};

/// One step's bookkeeping of the next dt's estimate [s]: an estimate below DtMin counts in
/// `hits` and `streak` (consecutive such steps), any other resets `streak`; returns the rule
/// that stops the run, if any. Count: std::uint64_t (CPU) or unsigned long long (device).
template <typename Count>
WAVETANK_HD inline DtCollapse dt_collapse_step(double estimate, const DtLimits& l, Count& hits,
                                               Count& streak) {
  if (!(estimate < l.dt_min)) {
    streak = 0;
    return DtCollapse::none;
  }
  ++hits;
  ++streak;
  if (l.dt_fixed > 0.0) return DtCollapse::none;  // DtFixed: the user's dt, clamped as DualSPHysics
  if (estimate < l.cfl * l.dt_min) return DtCollapse::unstable;
  if (double(streak) * l.dt_min > kDtCollapseSpan * l.h / l.c0) return DtCollapse::streak;
  return DtCollapse::none;
}

/// Why a fluid particle leaves the run (DualSPHysics's exclusion, JCellDivCpu and
/// JSph::AddParticlesOut): out of the domain, or a density outside [RhopOutMin, RhopOutMax];
/// non_finite: its state is NaN or infinite (the run stops on it).
enum class ExclusionCheck : std::uint8_t { keep = 0, position = 1, density = 2, non_finite = 3 };

/// The bounds a fluid particle must stay within.
struct ExclusionLimits {
  double lo[3], hi[3];  ///< the simulation domain [m]
  bool check_y;         ///< false in 2D and along a periodic y
  double rho_min;       ///< RhopOutMin [kg/m^3]
  double rho_max;       ///< RhopOutMax [kg/m^3]
};

/// The exclusion rule for one fluid particle at x [m], v [m/s], rho [kg/m^3].
WAVETANK_HD inline ExclusionCheck exclusion_check(const ExclusionLimits& l, double x, double y,
                                                  double z, double vx, double vy, double vz,
                                                  double rho) {
  // v - v is 0 for a finite v and NaN otherwise (no <cmath> classification on the device).
  const bool finite = x - x == 0.0 && y - y == 0.0 && z - z == 0.0 && vx - vx == 0.0 &&
                      vy - vy == 0.0 && vz - vz == 0.0 && rho - rho == 0.0;
  if (!finite) return ExclusionCheck::non_finite;
  bool out = x < l.lo[0] || x > l.hi[0] || z < l.lo[2] || z > l.hi[2];
  if (l.check_y) out = out || y < l.lo[1] || y > l.hi[1];
  if (out) return ExclusionCheck::position;
  if (rho < l.rho_min || rho > l.rho_max) return ExclusionCheck::density;
  return ExclusionCheck::keep;
}

/// PartsOutMax: more than parts_out_max [-] of the initial fluid particles excluded.
WAVETANK_HD inline bool parts_out_exceeded(std::uint64_t excluded, std::uint64_t initial_fluid,
                                           double parts_out_max) {
  return double(excluded) > parts_out_max * double(initial_fluid);
}

/// MinFluidStop (DualSPHysics's NpfMinimum): the fewest fluid particles a run continues with,
/// unsigned(MinFluidStop x the initial fluid count) (JSph::ConfigDomain); 0: never stops.
WAVETANK_HD inline std::uint64_t min_fluid_count(double min_fluid_stop,
                                                 std::uint64_t initial_fluid) {
  return std::uint64_t(min_fluid_stop * double(initial_fluid));
}
/// MinFluidStop reached: fewer fluid particles left than `minimum` (min_fluid_count). The run
/// ends there, as DualSPHysics's does (JSphCpuSingle::Run: TimeMax = the time reached).
WAVETANK_HD inline bool min_fluid_reached(std::uint64_t excluded, std::uint64_t initial_fluid,
                                          std::uint64_t minimum) {
  return initial_fluid - excluded < minimum;
}

/// The PartsOutMax stop: the counts of `d` (steps, excluded by reason, initial fluid), the
/// time t [s], the limit, and the last particle excluded (null: none to name).
std::string parts_out_max_message(const Diagnostics& d, double t, double parts_out_max,
                                  const ExcludedParticle* last, bool two_d);

/// The dt-collapse stop (`rule` not none): the estimate [s] and the reductions `e` of the pass
/// that set it, the streak of clamped steps, t [s] and the step after which it stopped; the
/// term of the estimate that set it, and the fluid particle of `s` behind it (largest |a| of
/// s.ax..az, or the fastest).
std::string dt_collapse_message(DtCollapse rule, double estimate, const PassExtrema& e,
                                const ParticleState& s, const Case& c, double dt_min,
                                std::uint64_t streak, double t, std::uint64_t step);

/// A particle whose state became non-finite in the step that started at t_start [s].
std::string nan_particle_message(std::uint32_t id, double t_start, std::uint64_t step);

/// A non-finite reduction (|a|, |v| or the viscous term) of one pass ("predictor" or
/// "corrector") of the step that started at t_start [s].
std::string nan_pass_message(const char* stage, double t_start, std::uint64_t step);

}  // namespace wavetank::solver
