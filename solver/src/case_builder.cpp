// Cases built in code: the still-water tank and the seed's 2D flume.
#include "wavetank/solver/case_builder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "case/constants.hpp"
#include "wavetank/solver/physics/eos.hpp"

namespace wavetank::solver {

// The XML reader's resolution (case/constants.cpp) with nothing given.
void resolve_constants(Case& c) { detail::resolve_constants(c, {}); }

namespace {
void add(Case& c, const Vec3& p, ParticleKind kind, std::uint32_t mk, const Vec3& normal,
         double rho) {
  auto& q = c.particles;
  q.position.push_back(p);
  q.velocity.push_back({0.0, 0.0, 0.0});
  q.density.push_back(rho);
  q.kind.push_back(kind);
  q.mk.push_back(mk);
  q.normal.push_back(normal);
}

/// Hydrostatic density [kg/m^3] at depth [m] below the surface from the Tait EOS.
double hydro_rho(const Constants& k, double depth) {
  const double p = k.rho0 * std::abs(k.gravity[2]) * std::max(depth, 0.0);
  return physics::TaitEos<double>(k.rho0, k.c0, k.gamma, k.b).density(p);
}
}  // namespace

Case make_tank_case(const TankSpec& s) {
  if (!(s.dp > 0.0) || s.layers < 1) throw std::invalid_argument("tank: dp > 0, layers >= 1");
  Case c;
  c.name = s.two_d ? "tank2d" : "tank3d";
  c.two_d = s.two_d;
  c.dp = s.dp;
  c.constants.coefh = s.coefh;
  c.constants.coefsound = s.coefsound;
  c.constants.hswl = s.fluid[2];
  resolve_constants(c);
  c.parameters.boundary = s.boundary;
  c.parameters.density_dt = s.ddt;
  c.parameters.kernel = s.kernel;
  const double dp = s.dp;
  const int L = s.layers;
  const int nx = int(std::lround(s.tank[0] / dp));
  const int ny = s.two_d ? 1 : int(std::lround(s.tank[1] / dp));
  const int nz = int(std::lround(s.tank[2] / dp));
  const int fx = int(std::lround(s.fluid[0] / dp));
  const int fy = s.two_d ? 1 : int(std::lround(s.fluid[1] / dp));
  const int fz = int(std::lround(s.fluid[2] / dp));
  const std::uint32_t mk_fluid = c.mk_fluid_first, mk_bound = c.mk_bound_first;
  const int y0 = s.two_d ? 0 : -L, y1 = s.two_d ? 1 : ny + L;
  for (int iz = -L; iz < nz; ++iz)
    for (int iy = y0; iy < y1; ++iy)
      for (int ix = -L; ix < nx + L; ++ix) {
        const Vec3 p{(ix + 0.5) * dp, s.two_d ? 0.0 : (iy + 0.5) * dp, (iz + 0.5) * dp};
        const bool inside_x = ix >= 0 && ix < nx;
        const bool inside_y = s.two_d || (iy >= 0 && iy < ny);
        const bool inside_z = iz >= 0;
        if (inside_x && inside_y && inside_z) {
          if (ix < fx && (s.two_d || iy < fy) && iz < fz) {
            const double rho =
                s.hydrostatic_init ? hydro_rho(c.constants, s.fluid[2] - p[2]) : 1000.0;
            add(c, p, ParticleKind::fluid, mk_fluid, {0.0, 0.0, 0.0}, rho);
          }
          continue;
        }
        // Boundary: the normal goes to the mirror image through the nearest inner-box point.
        const Vec3 q{std::clamp(p[0], 0.0, s.tank[0]),
                     s.two_d ? 0.0 : std::clamp(p[1], 0.0, s.tank[1]),
                     std::clamp(p[2], 0.0, s.tank[2] + 10.0 * dp)};
        const Vec3 n{2.0 * (q[0] - p[0]), 2.0 * (q[1] - p[1]), 2.0 * (q[2] - p[2])};
        // DBC: a wall particle holds the water back by its own pressure, so it starts at the
        // hydrostatic density of its depth, as the water beside it does; at rho0 under a
        // hydrostatic column the water first sinks into the walls and the column takes
        // about 2 s to settle (the pressure 5-10 % short of the weight above during it).
        // mDBC overwrites these densities from the ghost nodes at the first step.
        const double rho_b =
            s.hydrostatic_init ? hydro_rho(c.constants, s.fluid[2] - p[2]) : c.constants.rho0;
        add(c, p, ParticleKind::fixed, mk_bound, n, rho_b);
      }
  c.point_min = {-L * dp, s.two_d ? 0.0 : -L * dp, -L * dp};
  c.point_max = {(nx + L) * dp, s.two_d ? 0.0 : (ny + L) * dp, nz * dp};
  c.parameters.domain_min = {c.point_min[0], c.point_min[1], c.point_min[2]};
  c.parameters.domain_max = {c.point_max[0], c.point_max[1], c.point_max[2] + 0.5 * s.tank[2]};
  return c;
}

Case make_flume_case(const FlumeSpec& s) {
  Case c;
  c.name = "flume2d";
  c.two_d = true;
  c.dp = s.dp;
  c.constants.coefh = s.coefh;
  c.constants.hswl = s.depth;
  resolve_constants(c);
  c.parameters.boundary = s.boundary;
  c.parameters.density_dt = s.ddt;
  c.parameters.time_max = s.time_max;
  c.parameters.time_out = s.time_out;
  const double dp = s.dp;
  const double zb = -s.depth;
  // Bottom polyline (x, z): flat to x = 1.2, beach to (2.8, 0.03) (the seed's appendix).
  const double xa = -0.2, xb = 1.2, xc = 2.8, zc = 0.03;
  const double slope = (zc - zb) / (xc - xb);
  auto bottom = [&](double x) { return x <= xb ? zb : zb + slope * (x - xb); };
  const std::uint32_t mk_fluid = c.mk_fluid_first;
  const std::uint32_t mk_tank = c.mk_bound_first + 0, mk_piston = c.mk_bound_first + 10;
  // Lattice of the definition: multiples of dp.
  const int ix0 = int(std::floor(xa / dp)), ix1 = int(std::ceil(xc / dp));
  const int iz0 = int(std::floor((zb - 5.0 * dp) / dp)) - 1;
  const int iz1 = int(std::ceil((zb + 0.3) / dp));
  const double cos_b = 1.0 / std::sqrt(1.0 + slope * slope);
  for (int ix = ix0; ix <= ix1; ++ix)
    for (int iz = iz0; iz <= iz1; ++iz) {
      const double x = ix * dp, z = iz * dp;
      const double zbot = bottom(x);
      const double below = zbot - z;  // >= 0 under the bottom line
      // Piston: 5 layers at x in [-5 dp, 0), from the bottom to 0.3 m above it.
      if (x >= -5.0 * dp + 1e-9 && x <= 1e-9 && z >= zb - 1e-9 && z <= zb + 0.3 + 1e-9) {
        const double nxp = 2.0 * (dp * 0.5 - x);  // mirror through x = dp/2
        add(c, {x, 0.0, z}, ParticleKind::moving, mk_piston, {nxp, 0.0, 0.0}, c.constants.rho0);
        continue;
      }
      // Tank bottom: the line and 4 layers below it (vertical distance < 5 dp).
      if (below >= -1e-9 && below * cos_b < 4.5 * dp + 1e-9 && below < 5.0 * dp - 1e-9) {
        // Normal: perpendicular to the bottom, to the mirror through the interface dp/2 above.
        const double d = below * cos_b + 0.5 * dp;  // distance to the interface
        const double nxv = x <= xb ? 0.0 : -slope * cos_b, nzv = x <= xb ? 1.0 : cos_b;
        add(c, {x, 0.0, z}, ParticleKind::fixed, mk_tank, {2.0 * d * nxv, 0.0, 2.0 * d * nzv},
            c.constants.rho0);
        continue;
      }
      // Fluid: between the piston and the beach, above the bottom, z <= 0.
      if (x > 1e-9 && z > zbot + 0.5 * dp && z <= 1e-9) {
        const double rho = hydro_rho(c.constants, -z);
        add(c, {x, 0.0, z}, ParticleKind::fluid, mk_fluid, {0.0, 0.0, 0.0}, rho);
      }
    }
  Motion m;
  m.type = Motion::Type::piston_wave;
  m.mkbound = 10;
  m.wave_order = s.wave_order;
  m.depth = s.depth;
  m.wave_height = s.wave_height;
  m.wave_period = s.wave_period;
  m.ramp = s.ramp_periods;
  c.motions.push_back(m);
  Gauge g;
  g.type = Gauge::Type::swl;
  g.name = "gauge_1035";
  g.point0 = {1.035, 0.0, zb + dp};
  g.point2 = {1.035, 0.0, 0.1};
  g.dp_search = dp / 2.0;
  c.gauges.push_back(g);
  Gauge v;
  v.type = Gauge::Type::velocity;
  v.name = "probe_1035";
  v.point0 = {1.035, 0.0, -0.05};
  c.gauges.push_back(v);
  c.point_min = {-1.0, 0.0, -1.0};
  c.point_max = {4.0, 0.0, 2.0};
  return c;
}

}  // namespace wavetank::solver
