// Numerical faults of a step: a non-finite state, fluid particles excluded (out of
// the domain or of [RhopOutMin, RhopOutMax]) and recorded, too many excluded (PartsOutMax), and
// a collapsing time step. Each stop is a SimulationError that names the time, the step, the
// particle and the reason; run_case then writes the outputs, a checkpoint and run_status.json.
// The rules are numerical_faults.hpp's and the messages are written here, once, for both
// backends (the CUDA backend, cuda/cuda_simulation.cu, calls the same functions).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "wavetank/solver/numerical_faults.hpp"
#include "wavetank/solver/simulation.hpp"

namespace wavetank::solver {

namespace {

std::string g6(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

/// "x=0.5 z=0.12" (y too in 3D), as the gauge columns name points.
std::string at(double x, double y, double z, bool two_d) {
  return "x=" + g6(x) + (two_d ? "" : " y=" + g6(y)) + " z=" + g6(z) + " m";
}

}  // namespace

const char* to_string(ExclusionReason r) {
  return r == ExclusionReason::density ? "density" : "position";
}

std::vector<ExcludedParticle> Simulation::take_excluded() {
  std::vector<ExcludedParticle> out;
  out.swap(excluded_);
  return out;
}

void Simulation::check_finite(const PassExtrema& e, const char* stage) const {
  if (!std::isfinite(e.ace_max) || !std::isfinite(e.visc_dt_max) || !std::isfinite(e.vel_max))
    throw SimulationError(nan_pass_message(stage, t_, diag_.steps + 1));
}

void Simulation::check_state_finite() {
  for (std::size_t i = 0; i < s_.size(); ++i) {
    const bool finite = std::isfinite(s_.x[i]) && std::isfinite(s_.y[i]) &&
                        std::isfinite(s_.z[i]) && std::isfinite(s_.vx[i]) &&
                        std::isfinite(s_.vy[i]) && std::isfinite(s_.vz[i]) &&
                        std::isfinite(s_.rho[i]);
    if (!finite) {
      const std::uint32_t id = s_.id[i];
      restore_step_start();
      throw SimulationError(nan_particle_message(id, t_, diag_.steps + 1));
    }
  }
}

void Simulation::exclude_particles() {
  // DualSPHysics's exclusion (JCellDivCpu, JSph::AddParticlesOut: a fluid particle outside the
  // domain or with a density outside [RhopOutMin, RhopOutMax] leaves the run), with its PartOut
  // record.
  const auto& p = case_.parameters;
  const ExclusionLimits& lim = sc_.excl;
  const std::size_t n = s_.size();
  std::vector<std::uint8_t> keep(n, 1);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != ParticleKind::fluid) continue;
    // Non-finite states stopped the step before (check_state_finite): position or density.
    const ExclusionCheck why =
        exclusion_check(lim, s_.x[i], s_.y[i], s_.z[i], s_.vx[i], s_.vy[i], s_.vz[i], s_.rho[i]);
    if (why == ExclusionCheck::keep) continue;
    const bool out = why != ExclusionCheck::density;
    keep[i] = 0;
    ++removed;
    ++(out ? diag_.excluded_position : diag_.excluded_density);
    excluded_.push_back({t_,
                         diag_.steps,
                         s_.id[i],
                         out ? ExclusionReason::position : ExclusionReason::density,
                         {s_.x[i], s_.y[i], s_.z[i]},
                         {s_.vx[i], s_.vy[i], s_.vz[i]},
                         s_.rho[i]});
  }
  if (removed) {
    s_.compact(keep);
    cells_stale_ = true;
    sort_into_cells();
  }
  if (!parts_out_exceeded(diag_.excluded(), diag_.initial_fluid, p.parts_out_max)) return;
  throw SimulationError(parts_out_max_message(
      diag_, t_, p.parts_out_max, excluded_.empty() ? nullptr : &excluded_.back(), case_.two_d));
}

void Simulation::check_dt_collapse(double estimate, const PassExtrema& e) {
  const auto& k = case_.constants;
  const DtLimits lim{dt_min_, case_.parameters.dt_fixed, k.cflnumber, k.h, k.c0};
  const DtCollapse rule = dt_collapse_step(estimate, lim, diag_.dt_min_hits, diag_.dt_min_streak);
  if (rule == DtCollapse::none) return;
  throw SimulationError(dt_collapse_message(rule, estimate, e, s_, case_, dt_min_,
                                            diag_.dt_min_streak, t_, diag_.steps));
}

std::string parts_out_max_message(const Diagnostics& d, double t, double parts_out_max,
                                  const ExcludedParticle* last, bool two_d) {
  const double allowed = parts_out_max * double(d.initial_fluid);
  std::string named;
  if (last)
    named = "; the last: particle " + std::to_string(last->id) + " (" + to_string(last->reason) +
            ") at " + at(last->x[0], last->x[1], last->x[2], two_d) + ", rho = " + g6(last->rho) +
            " kg/m^3";
  return "PartsOutMax: " + std::to_string(d.excluded()) + " of " + std::to_string(d.initial_fluid) +
         " fluid particles excluded (" + std::to_string(d.excluded_position) +
         " out of the domain, " + std::to_string(d.excluded_density) +
         " out of [RhopOutMin, RhopOutMax]) by t = " + g6(t) + " s (step " +
         std::to_string(d.steps) + "), more than PartsOutMax = " + g6(parts_out_max) + " allows (" +
         g6(allowed) + ")" + named + "; every excluded particle is in excluded.csv";
}

std::string nan_particle_message(std::uint32_t id, double t_start, std::uint64_t step) {
  return "instability: particle " + std::to_string(id) +
         " has a non-finite state (NaN) after the step from t = " + g6(t_start) + " s (step " +
         std::to_string(step) + ")";
}

std::string nan_pass_message(const char* stage, double t_start, std::uint64_t step) {
  return "instability: non-finite acceleration or velocity in the " + std::string(stage) +
         " pass at t = " + g6(t_start) + " s (step " + std::to_string(step) + ")";
}

std::string dt_collapse_message(DtCollapse rule, double estimate, const PassExtrema& e,
                                const ParticleState& s, const Case& c, double dt_min,
                                std::uint64_t streak, double t, std::uint64_t step) {
  const auto& k = c.constants;
  const double span = kDtCollapseSpan * k.h / k.c0;
  const double streak_time = double(streak) * dt_min;
  // Which term of the estimate set it (physics::variable_dt), and the particle behind it: the
  // largest |a| of the fluid (its accelerations of the last pass are in the state), or the
  // fastest fluid particle for the Courant and viscous terms (the pass keeps no pair index).
  const double dt_f = e.ace_max > 0.0 ? std::sqrt(k.h / e.ace_max) : 1e300;
  const double dt_cv = k.h / (std::max(k.c0, 10.0 * e.vel_max) + k.h * e.visc_dt_max);
  const bool by_ace = dt_f < dt_cv;
  std::size_t who = s.size();
  double best = -1.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != ParticleKind::fluid) continue;
    const double q = by_ace ? s.ax[i] * s.ax[i] + s.ay[i] * s.ay[i] + s.az[i] * s.az[i]
                            : s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
    if (q > best) {
      best = q;
      who = i;
    }
  }
  std::string term;
  if (by_ace)
    term = "the acceleration term sqrt(h/|a|max) with |a|max = " + g6(e.ace_max) + " m/s^2";
  else if (10.0 * e.vel_max > k.c0 && 10.0 * e.vel_max > k.h * e.visc_dt_max)
    term = "the Courant term with 10 |v|max = " + g6(10.0 * e.vel_max) +
           " m/s above c0 = " + g6(k.c0) + " m/s";
  else
    term = "the viscous term h max(v_ij.r_ij/(r^2+eta^2)) = " + g6(k.h * e.visc_dt_max) + " m/s";
  std::string particle = "no fluid particle left";
  if (who < s.size())
    particle =
        std::string(by_ace ? "largest |a|: " : "fastest: ") + "particle " +
        std::to_string(s.id[who]) + " at " + at(s.x[who], s.y[who], s.z[who], c.two_d) +
        ", |a| = " +
        g6(std::sqrt(s.ax[who] * s.ax[who] + s.ay[who] * s.ay[who] + s.az[who] * s.az[who])) +
        " m/s^2, |v| = " +
        g6(std::sqrt(s.vx[who] * s.vx[who] + s.vy[who] * s.vy[who] + s.vz[who] * s.vz[who])) +
        " m/s";
  const std::string why = rule == DtCollapse::unstable
                              ? "below CFLnumber x DtMin = " + g6(k.cflnumber * dt_min) +
                                    " s (DtMin would step past the stability limit)"
                              : "below DtMin = " + g6(dt_min) + " s on " + std::to_string(streak) +
                                    " steps in a row (" + g6(streak_time) + " s, more than " +
                                    g6(kDtCollapseSpan) + " h/c0 = " + g6(span) + " s)";
  return "dt collapse: the time step estimate " + g6(estimate) + " s fell " + why +
         " at t = " + g6(t) + " s (step " + std::to_string(step) + "); set by " + term + "; " +
         particle;
}

}  // namespace wavetank::solver
