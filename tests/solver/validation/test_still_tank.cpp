// Still water in a tank (2D, DBC and mDBC): after 1 s the pressure in horizontal layers,
// averaged away from the walls, is within 5 % of the hydrostatic rho0 g (z_s - z) below the
// top layers (z_s the free surface measured by the swl gauge), and the water is at rest
// (max fluid speed below 3 % of sqrt(g H), the celerity scale of the tank).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/gauges.hpp"
#include "wavetank/solver/physics/eos.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;

namespace {
void still_tank(BoundaryMethod bnd, bool mdbc_corrector = false, SlipMode slip = SlipMode::vel0,
                bool no_penetration = false) {
  TankSpec t;
  t.dp = 0.02;
  t.tank = {1.0, 0.0, 0.6};
  t.fluid = {1.0, 0.0, 0.4};
  t.boundary = bnd;
  Case c = make_tank_case(t);
  c.parameters.mdbc_corrector = mdbc_corrector;
  c.parameters.slip = slip;
  c.parameters.no_penetration = no_penetration;
  Simulation sim(c, SimulationOptions{2});
  while (sim.time() < 1.0) sim.step();
  EXPECT_EQ(sim.diagnostics().excluded(), 0u);
  const double g = 9.81, depth = 0.4;
  EXPECT_LT(sim.diagnostics().max_fluid_speed, 0.03 * std::sqrt(g * depth));

  Gauge swl;
  swl.point0 = {0.5, 0.0, 0.0};
  swl.point2 = {0.5, 0.0, 0.6};
  swl.dp_search = 0.005;
  const double zs = measure_swl(sim, swl)[2];
  EXPECT_NEAR(zs, depth, 0.05 * depth);  // the column settles a little, it does not drain

  const auto& k = c.constants;
  const physics::TaitEos<double> eos(k.rho0, k.c0, k.gamma, k.b);
  std::map<int, std::pair<double, int>> layers;  // layer -> (sum p, count)
  const ParticleState& s = sim.state();
  const double wall = 3.0 * k.h;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != ParticleKind::fluid) continue;
    if (s.x[i] < wall || s.x[i] > 1.0 - wall) continue;
    auto& l = layers[int(std::floor(s.z[i] / (2.0 * t.dp)))];
    l.first += eos.pressure(s.rho[i]);
    l.second += 1;
  }
  int checked = 0;
  for (const auto& [layer, sum] : layers) {
    const double z = (layer + 0.5) * 2.0 * t.dp;
    const double d = zs - z;
    if (d < 3.0 * t.dp * 2.0) continue;  // the top layers (kernel truncation at the surface)
    const double p = sum.first / sum.second, ph = k.rho0 * g * d;
    EXPECT_NEAR(p, ph, 0.05 * ph) << "layer at z = " << z << " m";
    ++checked;
  }
  EXPECT_GE(checked, 5);
}
}  // namespace

// mDBC (the seed's boundary condition) and DBC (its wall particles starting at the hydrostatic
// density of their depth, case_builder.hpp) meet the 5 % hydrostatic criterion at dp = 0.02.
TEST(StillTank, HydrostaticAndAtRestAfterOneSecondMDBC) { still_tank(BoundaryMethod::mdbc); }
TEST(StillTank, HydrostaticAndAtRestAfterOneSecondDBC) { still_tank(BoundaryMethod::dbc); }
// MDBCCorrector 1: the ghost-node pass before both interaction passes; the same criteria.
TEST(StillTank, HydrostaticAndAtRestAfterOneSecondMDBCInBothStages) {
  still_tank(BoundaryMethod::mdbc, true);
}
// DualSPHysics v5.4's mDBC (SlipMode 2 and 3, the pressure clone, NoPenetration): the same
// criteria.
TEST(StillTank, HydrostaticAndAtRestAfterOneSecondMDBCFreeSlipNoPenetration) {
  still_tank(BoundaryMethod::mdbc, false, SlipMode::free_slip, true);
}
TEST(StillTank, HydrostaticAndAtRestAfterOneSecondMDBCNoSlip) {
  still_tank(BoundaryMethod::mdbc, false, SlipMode::no_slip, false);
}
// The option takes effect: 20 steps of the tank with and without the corrector's mDBC pass
// give different fluid velocities (the corrector's pass reads other boundary densities).
TEST(StillTank, MdbcCorrectorChangesTheRun) {
  TankSpec t;
  t.dp = 0.02;
  t.tank = {1.0, 0.0, 0.6};
  t.fluid = {1.0, 0.0, 0.4};
  t.boundary = BoundaryMethod::mdbc;
  Case c = make_tank_case(t);
  Simulation off(c, SimulationOptions{2});
  c.parameters.mdbc_corrector = true;
  Simulation on(c, SimulationOptions{2});
  for (int k = 0; k < 20; ++k) {
    off.step();
    on.step();
  }
  const ParticleState &a = off.state(), &b = on.state();
  ASSERT_EQ(a.size(), b.size());
  std::vector<std::size_t> slot_b(b.size());  // by id (the two runs may sort differently)
  for (std::size_t i = 0; i < b.size(); ++i) slot_b[b.id[i]] = i;
  double dv = 0.0, vscale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.kind[i] != ParticleKind::fluid) continue;
    dv = std::max(dv, std::abs(a.vz[i] - b.vz[slot_b[a.id[i]]]));
    vscale = std::max(vscale, std::abs(a.vz[i]));
  }
  EXPECT_GT(dv, 1e-6 * vscale) << "MDBCCorrector had no effect on the fluid";
}
