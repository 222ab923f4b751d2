// Boundary state (DESIGN.md step 3). DBC (Crespo et al. 2007, CMC 5(3)): boundary particles
// carry a density integrated from the continuity equation, nothing to do here. mDBC (English,
// Dominguez, Vacondio, Crespo, Stansby, Lind, Chiapponi & Gomez-Gesteira 2022, "Modified
// dynamic boundary conditions (mDBC) for general-purpose smoothed particle hydrodynamics
// (SPH): application to tank sloshing, dam break and fish pass problems", Comp. Part. Mech.
// 9): each boundary particle gets the density of its ghost node x_g = x_b + n_b (n_b the
// normal from the case, pointing through the wall into the fluid, twice the distance to the
// interface), found by a first-order (linearly corrected) SPH interpolation of the fluid,
//   [ sum V_j W       sum V_j (x_j-x_g) W     ] [rho_g     ]   [ sum m_j W     ]
//   [ sum V_j gradW   sum V_j (x_j-x_g) gradW ] [grad rho_g] = [ sum m_j gradW ],
// then extrapolated: rho_b = rho_g + grad rho_g . (x_b - x_g). Where the matrix is singular
// (|det| < 1e-3, few fluid neighbours) the Shepard value sum m_j W / sum V_j W is used; with
// no fluid near the ghost the density is left unchanged. Densities below rho0 are raised to
// rho0, as DualSPHysics does for boundaries, so that walls never attract the fluid.
#include <algorithm>
#include <cmath>

#include "wavetank/solver/physics/kernels.hpp"
#include "wavetank/solver/physics/mdbc.hpp"
#include "wavetank/solver/simulation.hpp"

namespace wavetank::solver {

namespace {

template <int D, class Kernel>
void mdbc_pass(ParticleState& s, const CellList& cl, const Kernel& kernel, double mass_fluid,
               double rho0, int threads) {
  const long n = long(s.size());
  const double support2 = 4.0 * kernel.h * kernel.h;
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
  for (long ii = 0; ii < n; ++ii) {
    const std::size_t i = std::size_t(ii);
    if (s.kind[i] == ParticleKind::fluid) continue;
    const double gx = s.x[i] + s.nx[i], gy = s.y[i] + s.ny[i], gz = s.z[i] + s.nz[i];
    physics::MdbcSums<D> sums;  // physics/mdbc.hpp: the system, its solution, the fallbacks
    cl.for_each_range(gx, gy, gz, [&](std::uint32_t beg, std::uint32_t end, double sy) {
      for (std::uint32_t j = beg; j < end; ++j) {
        if (s.kind[j] != ParticleKind::fluid) continue;
        // r = x_g - x_j, so grad_g W = F(r) r and x_j - x_g = -r.
        const double rx = gx - s.x[j], rz = gz - s.z[j];
        const double ry = D == 3 ? gy - (s.y[j] + sy) : 0.0;
        const double r2 = rx * rx + ry * ry + rz * rz;
        if (r2 >= support2) continue;
        const double r = std::sqrt(r2);
        const double w = double(kernel.w(float(r)));
        const double f = double(kernel.f(float(r)));
        sums.add(rx, ry, rz, w, f, mass_fluid / s.rho[j], mass_fluid);
      }
    });
    double rho_b = 0.0;
    if (sums.density(s.nx[i], s.ny[i], s.nz[i], rho0, rho_b)) s.rho[i] = rho_b;
  }
}

}  // namespace

void Simulation::boundary_state(const StepContext& /*ctx*/) {
  if (case_.parameters.boundary != BoundaryMethod::mdbc) return;
  const CellList& cl = cells();
  const double h = case_.constants.h;
  const double mf = case_.constants.massfluid, rho0 = case_.constants.rho0;
  const int th = options_.threads;
  const bool wend = case_.parameters.kernel == KernelType::wendland;
  if (case_.two_d) {
    if (wend)
      mdbc_pass<2>(s_, cl, physics::WendlandC2<2, float>(float(h)), mf, rho0, th);
    else
      mdbc_pass<2>(s_, cl, physics::CubicSpline<2, float>(float(h)), mf, rho0, th);
  } else {
    if (wend)
      mdbc_pass<3>(s_, cl, physics::WendlandC2<3, float>(float(h)), mf, rho0, th);
    else
      mdbc_pass<3>(s_, cl, physics::CubicSpline<3, float>(float(h)), mf, rho0, th);
  }
}

}  // namespace wavetank::solver
