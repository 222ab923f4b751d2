// Symplectic position-Verlet predictor-corrector (DESIGN.md step 7), DualSPHysics's form
// (Leimkuhler, Reich & Skeel 1996; DualSPHysics User Guide v5 eqs. 3.16-3.19):
//   predictor:  rho^{n+1/2} = rho^n + dt/2 drho^n,  v^{n+1/2} = v^n + dt/2 a^n,
//               x^{n+1/2} = x^n + dt/2 v^n;
//   corrector:  eps = -(drho^{n+1/2} / rho^{n+1/2}) dt,  rho^{n+1} = rho^n (2 - eps)/(2 + eps),
//               v^{n+1} = v^n + dt a^{n+1/2},  x^{n+1} = x^n + dt/2 (v^n + v^{n+1}).
// Boundary particles integrate only their density and never fall below rho0 (DBC; mDBC with
// SlipMode 1), except walls under SlipMode 2 and 3, which keep the density mDBC gave them
// (DualSPHysics v5.4: its pressure clone may go below rho0). Moving boundaries follow their
// imposed law (move_boundaries), fixed ones stay. NoPenetration replaces, component by
// component, the corrector's new velocity of a corrected fluid particle by v^n plus that
// component's mean correction and its displacement by that velocity times dt; the components
// nothing corrected keep the symplectic update (DualSPHysics v5.4, ComputeSymplecticCorr with
// nopenshift; physics::no_penetration_update). Floating particles with a normal keep their
// mDBC density under SlipMode 2 and 3 as walls do (physics::mdbc_slip_applies). Shifting
// (physics/shifting.hpp) adds to the corrector's new position of a fluid particle the shift
// from the corrector pass's sums and v^{n+1/2}, after NoPenetration's update, as
// DualSPHysics's ComputeSymplecticCorr does (its predictor applies none).
#include <algorithm>

#include "wavetank/solver/bodies/motion.hpp"
#include "wavetank/solver/physics/imposed_motion.hpp"
#include "wavetank/solver/physics/mdbc.hpp"
#include "wavetank/solver/physics/shifting.hpp"
#include "wavetank/solver/physics/symplectic.hpp"
#include "wavetank/solver/simulation.hpp"

namespace wavetank::solver {

namespace {
/// Whether boundary particle i keeps its mDBC density as it is (SlipMode 2 and 3 walls, and
/// floating particles with a normal).
bool keeps_mdbc_density(const Case& c, const ParticleState& s, std::size_t i) {
  return physics::mdbc_slip_applies(
      c.parameters.boundary == BoundaryMethod::mdbc && c.parameters.slip != SlipMode::vel0,
      s.kind[i] == ParticleKind::floating, s.nx[i], s.ny[i], s.nz[i]);
}
}  // namespace

void Simulation::predictor(const StepContext& ctx) {
  const double rho0 = case_.constants.rho0;
  const long n = long(s_.size());
  ParticleState& s = s_;
#pragma omp parallel for schedule(static) num_threads(options_.threads)
  for (long ii = 0; ii < n; ++ii) {
    const std::size_t i = std::size_t(ii);
    s.save_step_start(i);
    if (s.kind[i] == ParticleKind::fluid) {
      s.rho[i] = physics::symplectic_half(s.rho0[i], s.ar[i], ctx.dt);
      s.x[i] = physics::symplectic_half(s.x0[i], s.vx0[i], ctx.dt);
      s.y[i] = physics::symplectic_half(s.y0[i], s.vy0[i], ctx.dt);
      s.z[i] = physics::symplectic_half(s.z0[i], s.vz0[i], ctx.dt);
      s.vx[i] = physics::symplectic_half(s.vx0[i], s.ax[i], ctx.dt);
      s.vy[i] = physics::symplectic_half(s.vy0[i], s.ay[i], ctx.dt);
      s.vz[i] = physics::symplectic_half(s.vz0[i], s.az[i], ctx.dt);
    } else if (!keeps_mdbc_density(case_, s, i)) {
      s.rho[i] =
          physics::wall_density_floor(physics::symplectic_half(s.rho0[i], s.ar[i], ctx.dt), rho0);
    }
  }
}

void Simulation::corrector(const StepContext& ctx) {
  const double dt = ctx.dt;
  const double rho0 = case_.constants.rho0;
  const long n = long(s_.size());
  ParticleState& s = s_;
  const physics::NoPenetrationSum* np =
      case_.parameters.no_penetration && nopen_.size() == s.size() ? nopen_.data() : nullptr;
  const physics::ShiftSum* sh = shift_.size() == s.size() ? shift_.data() : nullptr;
  const physics::ShiftConstants shk = sc_.shift;
#pragma omp parallel for schedule(static) num_threads(options_.threads)
  for (long ii = 0; ii < n; ++ii) {
    const std::size_t i = std::size_t(ii);
    const double rho_new = physics::symplectic_density(s.rho0[i], s.ar[i], s.rho[i], dt);
    if (s.kind[i] == ParticleKind::fluid) {
      // The shift from v^{n+1/2}, the velocity before this update (DualSPHysics's RunShifting).
      const physics::ShiftDisplacement d =
          sh ? physics::shift_displacement(shk, sh[i], s.vx[i], s.vy[i], s.vz[i], dt)
             : physics::ShiftDisplacement{0.0, 0.0, 0.0};
      s.rho[i] = rho_new;
      const double vx = s.vx0[i] + dt * s.ax[i];
      const double vy = s.vy0[i] + dt * s.ay[i];
      const double vz = s.vz0[i] + dt * s.az[i];
      if (np) {
        const physics::NoPenetrationSum& q = np[i];
        physics::no_penetration_update(
            s.vx0[i], vx, s.x0[i], physics::no_penetration_shift(q.sx, q.cx), dt, s.vx[i], s.x[i]);
        physics::no_penetration_update(
            s.vy0[i], vy, s.y0[i], physics::no_penetration_shift(q.sy, q.cy), dt, s.vy[i], s.y[i]);
        physics::no_penetration_update(
            s.vz0[i], vz, s.z0[i], physics::no_penetration_shift(q.sz, q.cz), dt, s.vz[i], s.z[i]);
      } else {
        s.x[i] = physics::symplectic_position(s.x0[i], s.vx0[i], vx, dt);
        s.y[i] = physics::symplectic_position(s.y0[i], s.vy0[i], vy, dt);
        s.z[i] = physics::symplectic_position(s.z0[i], s.vz0[i], vz, dt);
        s.vx[i] = vx;
        s.vy[i] = vy;
        s.vz[i] = vz;
      }
      s.x[i] += d.x;
      s.y[i] += d.y;
      s.z[i] += d.z;
    } else if (!keeps_mdbc_density(case_, s, i)) {
      s.rho[i] = physics::wall_density_floor(rho_new, rho0);
    }
  }
}

void Simulation::move_boundaries(const StepContext& ctx) {
  if (case_.motions.empty()) return;
  std::vector<MotionSample> m(case_.motions.size());
  for (std::size_t k = 0; k < m.size(); ++k)
    m[k] = corrections_.empty() ? sample_motion(case_.motions[k], ctx.t)
                                : sample_motion(case_.motions[k], ctx.t, corrections_[k]);
  ParticleState& s = s_;
  const auto& normals = case_.particles.normal;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::int32_t k = s.motion[i];
    if (k < 0) continue;
    const MotionSample& ms = m[std::size_t(k)];
    const Motion& mo = case_.motions[std::size_t(k)];
    if (mo.turns) {
      // A turning motion (physics/imposed_motion.hpp, the CUDA move's formula); its mDBC
      // normal turns with it.
      const physics::RigidMotion rm = rigid_motion(ms, mo.axis_point);
      const double p[3] = {s.x_ref[i], s.y_ref[i], s.z_ref[i]};
      double x[3], u[3];
      physics::place_rigid(rm, p, x, u);
      s.x[i] = x[0];
      s.y[i] = x[1];
      s.z[i] = x[2];
      s.vx[i] = u[0];
      s.vy[i] = u[1];
      s.vz[i] = u[2];
      if (s.id[i] < normals.size()) {
        double n[3];
        physics::turn_normal(rm, normals[s.id[i]].data(), n);
        s.nx[i] = n[0];
        s.ny[i] = n[1];
        s.nz[i] = n[2];
      }
      continue;
    }
    s.x[i] = s.x_ref[i] + ms.displacement[0];
    s.y[i] = s.y_ref[i] + ms.displacement[1];
    s.z[i] = s.z_ref[i] + ms.displacement[2];
    s.vx[i] = ms.velocity[0];
    s.vy[i] = ms.velocity[1];
    s.vz[i] = ms.velocity[2];
  }
}

}  // namespace wavetank::solver
