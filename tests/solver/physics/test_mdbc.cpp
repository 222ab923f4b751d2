// The mDBC ghost-node density (physics/mdbc.hpp) against what its first-order correction must
// reproduce: a density field linear in x and z (3D: and y) sampled by fluid particles on any
// lattice is extrapolated from the ghost node to the boundary particle exactly (English et
// al. 2022: the linearly corrected interpolation is exact for linear fields); a ghost node
// with no fluid in its support leaves the density as it is, and a value below rho0 is raised
// to rho0.
#include <gtest/gtest.h>

#include <cmath>

#include "wavetank/solver/physics/kernels.hpp"
#include "wavetank/solver/physics/mdbc.hpp"

namespace ph = wavetank::solver::physics;

namespace {
constexpr double kRho0 = 1000.0, kDp = 0.005, kMass = kRho0 * kDp * kDp;

/// rho(x, y, z) = 1010 + 30 x - 400 z + 20 y [kg/m^3] (heavier downwards, like still water).
double field(double x, double y, double z) { return 1010.0 + 30.0 * x - 400.0 * z + 20.0 * y; }

/// Sums of a ghost node at g over fluid on a lattice above z = 0 (offset by half a spacing
/// in x, so the lattice is not symmetric about the ghost), each particle of mass kMass with
/// the field's density; `drop` removes every particle (a dry wall).
template <int D>
ph::MdbcSums<D> ghost_sums(const double g[3], bool drop = false) {
  const ph::WendlandC2<D, double> k(1.5 * std::sqrt(double(D)) * kDp);
  ph::MdbcSums<D> s;
  if (drop) return s;
  const int ny = D == 3 ? 12 : 0;
  for (int ix = -12; ix <= 12; ++ix)
    for (int iy = -ny; iy <= ny; ++iy)
      for (int iz = 0; iz <= 12; ++iz) {
        const double x = (ix + 0.5) * kDp, y = D == 3 ? iy * kDp : 0.0, z = (iz + 0.5) * kDp;
        const double rx = g[0] - x, ry = D == 3 ? g[1] - y : 0.0, rz = g[2] - z;
        const double r = std::sqrt(rx * rx + ry * ry + rz * rz);
        if (r >= 2.0 * k.h || r == 0.0) continue;
        const double rho = field(x, y, z);
        s.add(rx, ry, rz, k.w(r), k.f(r), kMass / rho, kMass);
      }
  return s;
}
}  // namespace

TEST(MdbcGhostNode, LinearFieldIsExtrapolatedExactly2D) {
  // Boundary particle half a spacing below the wall z = 0, another deeper, each mirrored.
  for (double zb : {-0.5 * kDp, -2.5 * kDp}) {
    const double n[3] = {0.0, 0.0, -2.0 * zb};  // to the ghost node (full distance)
    const double g[3] = {0.001, 0.0, zb + n[2]};
    double rho = 0.0;
    ASSERT_TRUE(ghost_sums<2>(g).density(n[0], n[1], n[2], kRho0, rho));
    EXPECT_NEAR(rho, field(0.001, 0.0, zb), 1e-9 * kRho0) << "zb = " << zb;
  }
}

TEST(MdbcGhostNode, LinearFieldIsExtrapolatedExactly3D) {
  const double zb = -1.5 * kDp;
  const double n[3] = {0.0, 0.0, -2.0 * zb};
  const double g[3] = {-0.002, 0.003, zb + n[2]};
  double rho = 0.0;
  ASSERT_TRUE(ghost_sums<3>(g).density(n[0], n[1], n[2], kRho0, rho));
  EXPECT_NEAR(rho, field(-0.002, 0.003, zb), 1e-9 * kRho0);
}

TEST(MdbcGhostNode, DryWallKeepsItsDensity) {
  const double g[3] = {0.0, 0.0, 0.5 * kDp};
  double rho = 1234.0;
  EXPECT_FALSE(ghost_sums<2>(g, true).density(0.0, 0.0, kDp, kRho0, rho));
  EXPECT_NEAR(rho, 1234.0, 1e-12);
}

TEST(MdbcGhostNode, ValueBelowRho0IsRaisedToRho0) {
  // A ghost high above the lattice's top (z = 0.0625 m) where the field is below rho0
  // (1010 - 400 z < 1000 for z > 0.025 m): the extrapolated density would be below rho0.
  const double zb = 0.06;
  const double n[3] = {0.0, 0.0, -0.5 * kDp};  // the ghost just below the particle
  const double g[3] = {0.0, 0.0, zb + n[2]};
  double rho = 0.0;
  ASSERT_TRUE(ghost_sums<2>(g).density(n[0], n[1], n[2], kRho0, rho));
  EXPECT_NEAR(rho, kRho0, 1e-12);
}
