// Numerical faults of a step (issue 8): a non-finite state, fluid particles excluded (out of
// the domain or of [RhopOutMin, RhopOutMax]) and recorded, too many excluded (PartsOutMax), and
// a collapsing time step. Each stop is a SimulationError that names the time, the step, the
// particle and the reason; run_case then writes the outputs, a checkpoint and run_status.json.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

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

void Simulation::check_state_finite() {
  for (std::size_t i = 0; i < s_.size(); ++i) {
    const bool finite = std::isfinite(s_.x[i]) && std::isfinite(s_.y[i]) &&
                        std::isfinite(s_.z[i]) && std::isfinite(s_.vx[i]) &&
                        std::isfinite(s_.vy[i]) && std::isfinite(s_.vz[i]) &&
                        std::isfinite(s_.rho[i]);
    if (!finite) {
      const std::uint32_t id = s_.id[i];
      restore_step_start();
      throw SimulationError("instability: particle " + std::to_string(id) +
                            " has a non-finite state (NaN) after the step from t = " + g6(t_) +
                            " s (step " + std::to_string(diag_.steps + 1) + ")");
    }
  }
}

void Simulation::exclude_particles() {
  // DualSPHysics's exclusion (JCellDivCpu, JSph::AddParticlesOut: a fluid particle outside the
  // domain or with a density outside [RhopOutMin, RhopOutMax] leaves the run), with its PartOut
  // record.
  const auto& p = case_.parameters;
  const std::size_t n = s_.size();
  std::vector<std::uint8_t> keep(n, 1);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s_.kind[i] != ParticleKind::fluid) continue;
    bool out = s_.x[i] < dom_lo_[0] || s_.x[i] > dom_hi_[0] || s_.z[i] < dom_lo_[2] ||
               s_.z[i] > dom_hi_[2];
    if (!case_.two_d && !(period_y_ > 0.0))
      out = out || s_.y[i] < dom_lo_[1] || s_.y[i] > dom_hi_[1];
    const bool dense = !out && (s_.rho[i] < p.rho_out_min || s_.rho[i] > p.rho_out_max);
    if (!out && !dense) continue;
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
  const double allowed = p.parts_out_max * double(diag_.initial_fluid);
  if (double(diag_.excluded()) <= allowed) return;
  std::string last;
  if (!excluded_.empty()) {
    const ExcludedParticle& e = excluded_.back();
    last = "; the last: particle " + std::to_string(e.id) + " (" + to_string(e.reason) + ") at " +
           at(e.x[0], e.x[1], e.x[2], case_.two_d) + ", rho = " + g6(e.rho) + " kg/m^3";
  }
  throw SimulationError("PartsOutMax: " + std::to_string(diag_.excluded()) + " of " +
                        std::to_string(diag_.initial_fluid) + " fluid particles excluded (" +
                        std::to_string(diag_.excluded_position) + " out of the domain, " +
                        std::to_string(diag_.excluded_density) +
                        " out of [RhopOutMin, RhopOutMax]) by t = " + g6(t_) + " s (step " +
                        std::to_string(diag_.steps) +
                        "), more than PartsOutMax = " + g6(p.parts_out_max) + " allows (" +
                        g6(allowed) + ")" + last + "; every excluded particle is in excluded.csv");
}

void Simulation::check_dt_collapse(double estimate, const PassExtrema& e) {
  if (!(estimate < dt_min_)) {
    diag_.dt_min_streak = 0;
    return;
  }
  ++diag_.dt_min_hits;
  ++diag_.dt_min_streak;
  const auto& k = case_.constants;
  const auto& p = case_.parameters;
  if (p.dt_fixed > 0.0) return;  // DtFixed: the user's dt, clamped as DualSPHysics does
  // The rules and their reasons: kDtCollapseSpan in simulation.hpp.
  const double span = kDtCollapseSpan * k.h / k.c0;
  const double streak_time = double(diag_.dt_min_streak) * dt_min_;
  const bool unstable = estimate < k.cflnumber * dt_min_;
  if (!unstable && !(streak_time > span)) return;

  // Which term of the estimate set it (physics::variable_dt), and the particle behind it: the
  // largest |a| of the fluid (its accelerations of the last pass are in the state), or the
  // fastest fluid particle for the Courant and viscous terms (the pass keeps no pair index).
  const double dt_f = e.ace_max > 0.0 ? std::sqrt(k.h / e.ace_max) : 1e300;
  const double dt_cv = k.h / (std::max(k.c0, 10.0 * e.vel_max) + k.h * e.visc_dt_max);
  const bool by_ace = dt_f < dt_cv;
  std::size_t who = s_.size();
  double best = -1.0;
  for (std::size_t i = 0; i < s_.size(); ++i) {
    if (s_.kind[i] != ParticleKind::fluid) continue;
    const double q = by_ace ? s_.ax[i] * s_.ax[i] + s_.ay[i] * s_.ay[i] + s_.az[i] * s_.az[i]
                            : s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i] + s_.vz[i] * s_.vz[i];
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
  if (who < s_.size())
    particle =
        std::string(by_ace ? "largest |a|: " : "fastest: ") + "particle " +
        std::to_string(s_.id[who]) + " at " + at(s_.x[who], s_.y[who], s_.z[who], case_.two_d) +
        ", |a| = " +
        g6(std::sqrt(s_.ax[who] * s_.ax[who] + s_.ay[who] * s_.ay[who] + s_.az[who] * s_.az[who])) +
        " m/s^2, |v| = " +
        g6(std::sqrt(s_.vx[who] * s_.vx[who] + s_.vy[who] * s_.vy[who] + s_.vz[who] * s_.vz[who])) +
        " m/s";
  const std::string rule = unstable ? "below CFLnumber x DtMin = " + g6(k.cflnumber * dt_min_) +
                                          " s (DtMin would step past the stability limit)"
                                    : "below DtMin = " + g6(dt_min_) + " s on " +
                                          std::to_string(diag_.dt_min_streak) +
                                          " steps in a row (" + g6(streak_time) + " s, more than " +
                                          g6(kDtCollapseSpan) + " h/c0 = " + g6(span) + " s)";
  throw SimulationError("dt collapse: the time step estimate " + g6(estimate) + " s fell " + rule +
                        " at t = " + g6(t_) + " s (step " + std::to_string(diag_.steps) +
                        "); set by " + term + "; " + particle);
}

}  // namespace wavetank::solver
