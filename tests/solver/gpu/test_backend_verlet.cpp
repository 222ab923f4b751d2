// Verlet time stepping (StepAlgorithm 1, physics/verlet.hpp) on both backends:
//  - a 2D dam break (a column 0.1 m wide and 0.2 m high, dp = a/25) follows Martin & Moyce's
//    (1952) measured surge front; one test body per backend (label gpu: the CPU instance runs
//    everywhere, the CUDA one skips without a device);
//  - CPU against GPU: five Verlet steps of a sloshing tank (VerletSteps 3, so that the
//    periodic Euler step and the counter's reset are in them) agree particle by particle.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "backend.hpp"
#include "wavetank/solver/case_builder.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;

namespace {

constexpr double kColumn = 0.1;  ///< the column's width a [m]; its height is 2a

/// Martin & Moyce's (T, Z) pairs (tests/data/solver/validation/).
std::vector<std::pair<double, double>> martin_moyce() {
  std::ifstream f(std::string(WAVETANK_TEST_DATA) +
                  "/solver/validation/martin_moyce_1952_n2_2.csv");
  std::vector<std::pair<double, double>> v;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
    std::istringstream ss(line);
    double t = 0.0, z = 0.0;
    char comma = 0;
    if (ss >> t >> comma >> z) v.emplace_back(t, z);
  }
  return v;
}

/// The column against the left wall of a 5a long tank, Verlet (DualSPHysics's defaults:
/// VerletSteps 40, artificial viscosity 0.01 is make_tank_case's).
Case dam_break(double dp) {
  TankSpec t;
  t.dp = dp;
  t.tank = {5.0 * kColumn, 0.0, 3.0 * kColumn};
  t.fluid = {kColumn, 0.0, 2.0 * kColumn};
  Case c = make_tank_case(t);
  c.parameters.step = StepAlgorithm::verlet;
  c.parameters.verlet_steps = 40;
  c.parameters.time_out = 0.01;
  return c;
}

/// The surge front [m]: the furthest fluid particle's centre plus half a spacing, among the
/// particles within 3 dp of the floor (spray above the front is not the front).
double front(const ParticleState& s, double dp) {
  double x = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == ParticleKind::fluid && s.z[i] < 3.0 * dp) x = std::max(x, s.x[i]);
  return x + 0.5 * dp;
}

class VerletDamBreak : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "cuda") WT_REQUIRE_CUDA();
  }
};

}  // namespace

// Martin & Moyce's front from T = 1.4 to the end of their record, T = 3.3. The release here
// is ideal (no gate): the measured front starts late, so the simulated one leads it (by 0.2
// in Z at T = 1.4, 13 %) and the comparison allows a start delay. Checked: the front's mean
// speed dZ/dT (least squares) within 6 % of the measured one, and the simulated curve, delayed
// by the best dT in [0, 0.4], within 5 % of every measured Z (measured on the CPU: speed
// +2.0 %, dT 0.20, worst 2.6 %).
TEST_P(VerletDamBreak, FrontFollowsMartinMoyce) {
  const double dp = kColumn / 25.0;
  const Case c = dam_break(dp);
  const std::unique_ptr<TestBackend> tb = make_backend(GetParam(), c);
  Backend& b = tb->backend();
  const double tscale = std::sqrt(2.0 * 9.81 / kColumn);  // T = t tscale
  const auto mm = martin_moyce();
  ASSERT_EQ(mm.size(), 15u);
  // The simulated front every 0.05 in T, for the delayed comparison.
  std::vector<double> ts, zs;
  for (double T = 0.5; T < 3.4; T += 0.05) {
    b.advance(1000000, T / tscale);
    ts.push_back(b.time() * tscale);
    zs.push_back(front(b.state(), dp) / kColumn);
  }
  EXPECT_EQ(b.diagnostics().excluded(), 0u);
  auto z_at = [&](double T) {
    const auto it = std::lower_bound(ts.begin(), ts.end(), T);
    if (it == ts.begin() || it == ts.end()) return std::nan("");
    const std::size_t k = std::size_t(it - ts.begin());
    return zs[k - 1] + (zs[k] - zs[k - 1]) * (T - ts[k - 1]) / (ts[k] - ts[k - 1]);
  };
  std::vector<std::pair<double, double>> late;
  for (const auto& tz : mm)
    if (tz.first >= 1.4) late.push_back(tz);
  // Mean speeds: least-squares slopes over the same times.
  auto slope = [&](auto z) {
    double mt = 0.0, mz = 0.0;
    for (const auto& [T, Z] : late) {
      mt += T;
      mz += z(T, Z);
    }
    mt /= double(late.size());
    mz /= double(late.size());
    double num = 0.0, den = 0.0;
    for (const auto& [T, Z] : late) {
      num += (T - mt) * (z(T, Z) - mz);
      den += (T - mt) * (T - mt);
    }
    return num / den;
  };
  const double s_sph = slope([&](double T, double) { return z_at(T); });
  const double s_mm = slope([](double, double Z) { return Z; });
  double best = 1e300, best_dt = 0.0;
  for (int k = 0; k <= 40; ++k) {
    const double dT = 0.01 * k;
    double worst = 0.0;
    for (const auto& [T, Z] : late) worst = std::max(worst, std::abs(z_at(T - dT) / Z - 1.0));
    if (worst < best) {
      best = worst;
      best_dt = dT;
    }
  }
  for (const auto& [T, Z] : mm)
    std::printf("[verlet dam break] %s: T %.2f  Z %.3f (Martin & Moyce %.2f)\n", GetParam().c_str(),
                T, z_at(T), Z);
  std::printf(
      "[verlet dam break] %s: speed dZ/dT %.3f (Martin & Moyce %.3f); delayed by dT "
      "%.2f: worst |Z/Z_mm - 1| %.3f\n",
      GetParam().c_str(), s_sph, s_mm, best_dt, best);
  EXPECT_NEAR(s_sph / s_mm, 1.0, 0.06);
  EXPECT_LT(best, 0.05) << "delay " << best_dt;
}

// Cases built in code (not read from XML) meet the same limits in the backends' constructors:
// Verlet with NoPenetration, and a VerletSteps that is not a whole number in [1, 1e9].
TEST_P(VerletDamBreak, UnsupportedSettingsAreRefusedNamingTheParameter) {
  struct Bad {
    void (*set)(Case&);
    const char* says;
  } bad[] = {
      {[](Case& c) {
         c.parameters.boundary = BoundaryMethod::mdbc;
         c.parameters.slip = SlipMode::free_slip;
         c.parameters.no_penetration = true;
       },
       "NoPenetration"},
      {[](Case& c) { c.parameters.verlet_steps = 0.0; }, "VerletSteps"},
      {[](Case& c) { c.parameters.verlet_steps = 2.5; }, "VerletSteps"},
      {[](Case& c) { c.parameters.verlet_steps = 1e30; }, "VerletSteps"},
  };
  for (const Bad& b : bad) {
    Case c = dam_break(kColumn / 10.0);
    b.set(c);
    try {
      (void)make_backend(GetParam(), c);
      ADD_FAILURE() << "accepted: " << b.says;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(b.says), std::string::npos) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, VerletDamBreak, ::testing::Values("cpu", "cuda"),
                         [](const auto& p) { return p.param; });

namespace {

std::map<std::uint32_t, std::size_t> by_id(const ParticleState& s) {
  std::map<std::uint32_t, std::size_t> m;
  for (std::size_t i = 0; i < s.size(); ++i) m[s.id[i]] = i;
  return m;
}

}  // namespace

// Five Verlet steps on both backends from the same float inputs (a sloshing tank, DBC and
// mDBC): the GPU keeps velocities and densities in float and sums the pairs in another order,
// so after five steps positions agree within 1e-5 dp, fluid velocities within 1e-3 of their
// RMS, densities within 1e-5 rho0, and each step's dt within 1e-6. A wrong Euler step (step
// 3) or q^{n-1} changes the velocities by dt |a| ~ 1e-3 m/s, far above these.
TEST(CpuVsGpu, VerletStepsAgree) {
  WT_REQUIRE_CUDA();
  for (BoundaryMethod bnd : {BoundaryMethod::dbc, BoundaryMethod::mdbc}) {
    SCOPED_TRACE(bnd == BoundaryMethod::mdbc ? "mDBC" : "DBC");
    TankSpec t;
    t.dp = 0.01;
    t.tank = {0.4, 0.0, 0.3};
    t.fluid = {0.4, 0.0, 0.2};
    t.boundary = bnd;
    Case c = make_tank_case(t);
    c.parameters.step = StepAlgorithm::verlet;
    c.parameters.verlet_steps = 3;
    auto& p = c.particles;
    p.velocity.resize(p.size(), Vec3{0.0, 0.0, 0.0});
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == ParticleKind::fluid)
        p.velocity[i][0] = double(float(0.2 * std::cos(3.14159 * p.position[i][0] / 0.4)));
      p.density[i] = double(float(p.density[i]));
    }
    CpuBackend cpu(c);
    CudaBackend gpu(c);
    for (int k = 0; k < 5; ++k) {
      const double dc = cpu.step(), dg = gpu.step();
      EXPECT_NEAR(dg, dc, 1e-6 * dc) << "step " << k + 1;
    }
    const ParticleState a = cpu.state(), g = gpu.state();
    ASSERT_EQ(a.size(), g.size());
    const auto ig = by_id(g);
    double dx = 0.0, dv = 0.0, nv = 0.0, dr = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::size_t j = ig.at(a.id[i]);
      dx = std::max({dx, std::abs(a.x[i] - g.x[j]), std::abs(a.z[i] - g.z[j])});
      dr = std::max(dr, std::abs(a.rho[i] - g.rho[j]));
      if (a.kind[i] != ParticleKind::fluid) continue;
      dv += (a.vx[i] - g.vx[j]) * (a.vx[i] - g.vx[j]) + (a.vz[i] - g.vz[j]) * (a.vz[i] - g.vz[j]);
      nv += a.vx[i] * a.vx[i] + a.vz[i] * a.vz[i];
    }
    std::printf(
        "[cpu-vs-gpu] Verlet, 5 steps: max |dx| %.3g dp, v RMS rel. %.3g, max |drho| "
        "%.3g rho0\n",
        dx / c.dp, std::sqrt(dv / nv), dr / c.constants.rho0);
    EXPECT_LT(dx, 1e-5 * c.dp);
    EXPECT_LT(std::sqrt(dv / nv), 1e-3);
    EXPECT_LT(dr, 1e-5 * c.constants.rho0);
  }
}
