// physics::MdbcFloatSums, the CUDA mDBC kernel's float sums (one per distinct entry, the
// right-hand side relative to rest density), against independent expectations:
//  - layout and signs: over an irregular cloud of neighbours, to_sums() equals the double
//    MdbcSums::add of the same terms (a brute-force oracle written once in MdbcSums, with its
//    own sign conventions) to float's accuracy;
//  - the first-order ghost value: a density field linear in x, z (and y) on a lattice beside a
//    wall, extrapolated to the boundary particle, is the field there (the correction is exact
//    for linear fields, English et al. 2022) to 1e-4 kg/m^3 with the sums in float;
//  - SlipMode 3's pressure clone of still water: the wall particle gets the hydrostatic
//    density of its own depth, to 1e-4 kg/m^3, 1/1600 of the clone's own step (0.16 kg/m^3).
// Float's 24 bits carry each sum to ~1e-6 of its size (a few hundred terms of one sign); the
// density's departure from rho0 is ~10 kg/m^3 here, so ~1e-5 kg/m^3 is the expected error:
// 1e-4 holds it with a margin of ten. A right-hand side summed as m_j W (not relative to
// rho0) errs by ~1e-6 of 1000 kg/m^3, 1e-3: the bound catches that too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "wavetank/solver/physics/kernels.hpp"
#include "wavetank/solver/physics/mdbc.hpp"

namespace ph = wavetank::solver::physics;

namespace {
constexpr double kRho0 = 1000.0;  // [kg/m^3]
constexpr double kDp = 0.0065;    // [m], the 3D buoy cases' spacing
constexpr double kC0 = 20.0;      // [m/s]
constexpr double kG = 9.81;       // [m/s^2]
constexpr double kTol = 1e-4;     // [kg/m^3], see the file comment

/// rho(x, y, z) = 1010 + 30 x - 400 z + 20 y [kg/m^3].
double field(double x, double y, double z) { return 1010.0 + 30.0 * x - 400.0 * z + 20.0 * y; }

/// The float and the double sums of a ghost node at g over fluid on the lattice x = (i +
/// 1/2) dp, y = j dp (3D), z = (k + 1/2) dp, k = 0 .. 11, above the wall z = 0, of density
/// rho(x, y, z), each of mass rho0 dp^D (the GPU's one fluid mass): the terms in float as
/// the kernel forms them, the double sums from the same float terms.
template <int D, class Rho>
void lattice(const double g[3], Rho rho, ph::MdbcFloatSums<D>& fs, ph::MdbcSums<D>& ds) {
  const ph::WendlandC2<D, float> k(float(1.5 * std::sqrt(double(D)) * kDp));
  const float mass = float(kRho0 * std::pow(kDp, D));
  const int ny = D == 3 ? 9 : 0;
  for (int ix = -9; ix <= 9; ++ix)
    for (int iy = -ny; iy <= ny; ++iy)
      for (int iz = 0; iz < 12; ++iz) {
        const double x = (ix + 0.5) * kDp, y = D == 3 ? iy * kDp : 0.0, z = (iz + 0.5) * kDp;
        const float rx = float(g[0] - x), ry = D == 3 ? float(g[1] - y) : 0.f;
        const float rz = float(g[2] - z);
        const float r2 = rx * rx + ry * ry + rz * rz;
        if (r2 >= 4.f * k.h * k.h) continue;
        const float r = std::sqrt(r2);
        const float rhoj = float(rho(x, y, z));
        const float vol = mass / rhoj, w = k.w_inside(r), f = k.f_inside(r);
        fs.add(rx, ry, rz, w, f, vol, rhoj - float(kRho0));
        ds.add(rx, ry, rz, w, f, vol, double(vol) * double(rhoj));
      }
}

template <int D>
void check_layout() {
  // An irregular cloud: a lattice with a deterministic jitter of up to 0.3 dp per particle.
  const ph::WendlandC2<D, float> k(float(1.5 * std::sqrt(double(D)) * kDp));
  ph::MdbcFloatSums<D> fs;
  ph::MdbcSums<D> ds, mag;  // mag: the sums of the terms' magnitudes, each entry's scale
  std::uint32_t seed = 12345u;
  auto jitter = [&] {
    seed = seed * 1664525u + 1013904223u;
    return 0.3 * kDp * (double(seed >> 8) / double(1u << 24) - 0.5) * 2.0;
  };
  int n = 0;
  for (int ix = -6; ix <= 6; ++ix)
    for (int iy = D == 3 ? -6 : 0; iy <= (D == 3 ? 6 : 0); ++iy)
      for (int iz = -1; iz <= 6; ++iz) {
        const float rx = float(ix * kDp + jitter()), rz = float(iz * kDp + jitter());
        const float ry = D == 3 ? float(iy * kDp + jitter()) : 0.f;
        const float r = std::sqrt(rx * rx + ry * ry + rz * rz);
        if (r >= 2.f * k.h || r == 0.f) continue;
        const float rhoj = float(1000.0 + 5.0 * jitter() / kDp);
        const float vol = float(kRho0 * std::pow(kDp, D)) / rhoj;
        const float vw = vol * k.w_inside(r);
        const float vx = float(jitter() / kDp), vy = float(jitter() / kDp);
        const float vz = float(jitter() / kDp);
        fs.add(rx, ry, rz, k.w_inside(r), k.f_inside(r), vol, rhoj - float(kRho0));
        fs.add_velocity(vw, vx, vy, vz);
        ds.add(rx, ry, rz, k.w_inside(r), k.f_inside(r), vol, double(vol) * double(rhoj));
        ds.add_velocity(double(vw), vx, vy, vz);
        mag.add(std::fabs(rx), std::fabs(ry), std::fabs(rz), k.w_inside(r),
                std::fabs(k.f_inside(r)), vol, double(vol) * double(rhoj));
        mag.add_velocity(double(vw), std::fabs(vx), std::fabs(vy), std::fabs(vz));
        ++n;
      }
  ASSERT_GT(n, D == 2 ? 30 : 200);
  const ph::MdbcSums<D> got = fs.to_sums(kRho0);
  // Each entry against the double sum, to 1e-5 of the sum of its terms' magnitudes (float's
  // rounding of a few hundred terms: about 1e-6 of it, 3e-5 at the worst).
  for (int r = 0; r <= D; ++r) {
    for (int c = 0; c <= D; ++c)
      EXPECT_NEAR(got.a[r][c], ds.a[r][c], 1e-5 * std::fabs(mag.a[r][c]))
          << "a[" << r << "][" << c << "]";
    EXPECT_NEAR(got.b[r], ds.b[r], 1e-5 * std::fabs(mag.b[r])) << "b[" << r << "]";
  }
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(got.v[c], ds.v[c], 1e-5 * std::fabs(mag.v[c])) << "v[" << c << "]";
}

template <int D>
void check_linear_field() {
  for (double zb : {-0.5 * kDp, -1.5 * kDp}) {
    for (double xb : {0.0, 0.37 * kDp}) {
      const double n[3] = {0.0, 0.0, -2.0 * zb};
      const double g[3] = {xb, D == 3 ? 0.21 * kDp : 0.0, zb + n[2]};
      ph::MdbcFloatSums<D> fs;
      ph::MdbcSums<D> ds;
      lattice<D>(g, field, fs, ds);
      double rho = 0.0;
      ASSERT_TRUE(fs.to_sums(kRho0).density(n[0], n[1], n[2], kRho0, rho));
      EXPECT_NEAR(rho, field(g[0], g[1], zb), kTol) << "zb = " << zb << ", xb = " << xb;
    }
  }
}

double hydrostatic(double, double, double z) {
  const double top = 12 * kDp;
  return kRho0 + kRho0 * kG * (top - z) / (kC0 * kC0);
}

template <int D>
void check_hydrostatic_clone() {
  for (double xb : {0.0, 0.37 * kDp}) {
    const double n[3] = {0.0, 0.0, kDp};
    const double g[3] = {xb, 0.0, 0.5 * kDp};
    ph::MdbcFloatSums<D> fs;
    ph::MdbcSums<D> ds;
    lattice<D>(g, hydrostatic, fs, ds);
    const ph::WallSlipState st = fs.to_sums(kRho0).slip_state(
        ph::MdbcSlip::free_slip, n[0], n[1], n[2], 0.0, 0.0, 0.0, 0.0, 0.0, -kG, kRho0, kC0, kDp);
    EXPECT_TRUE(st.wet);
    EXPECT_NEAR(st.rho, hydrostatic(0, 0, -0.5 * kDp), kTol) << "xb = " << xb;
  }
}
}  // namespace

TEST(MdbcFloatSums, EqualTheDoubleSumsOfTheSameTerms2D) { check_layout<2>(); }
TEST(MdbcFloatSums, EqualTheDoubleSumsOfTheSameTerms3D) { check_layout<3>(); }
TEST(MdbcFloatSums, LinearFieldIsExtrapolated2D) { check_linear_field<2>(); }
TEST(MdbcFloatSums, LinearFieldIsExtrapolated3D) { check_linear_field<3>(); }
TEST(MdbcFloatSums, HydrostaticCloneOfStillWater2D) { check_hydrostatic_clone<2>(); }
TEST(MdbcFloatSums, HydrostaticCloneOfStillWater3D) { check_hydrostatic_clone<3>(); }
