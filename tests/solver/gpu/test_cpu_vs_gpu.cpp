// CPU-vs-GPU comparisons of the CUDA backend (label gpu):
//  - one step of a random block of water in a tank (2D and 3D, DBC and mDBC): the rates of
//    the first pass and the state after one symplectic step, per-particle RMS differences
//    against the CPU, matched by particle id. The case's densities and velocities are
//    rounded to float first, so both backends start from the same float inputs and differ
//    only by the order of the pair sums (and nvcc's FMA contraction): rates within 1e-4 of
//    their RMS; after the step, positions within 1e-6 dp, velocities within 1e-4 of their RMS
//    (the GPU stores them in float), densities within 1e-6 rho0;
//  - the 2D flume (dp = 0.01, wave C): the free-surface series of the gauge at 1.035 m over
//    3 s, RMS difference under 0.1 dp (1 mm, 4 % of the wave height) while the series itself
//    moves by more than 3 mm;
//  - the piston follows sample_motion exactly (within 1e-9 m) on the device;
//  - the graph replay is bitwise the plain launch sequence;
//  - a particle shot out of the domain is excluded on both backends;
//  - the same one-step comparison with mDBC's SlipMode 2 and 3 and NoPenetration.
// (The flume and exclusion cases use the default options; the random block runs lanes 1 and 8,
// each with the exact pass over the whole cell block and with the fast-math pass over the
// trimmed ranges: --use_fast_math's division and square root are within a few ulp, far
// under the tolerances above.)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "backend.hpp"
#include "wavetank/solver/bodies/motion.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/cell_list.hpp"
#include "wavetank/solver/gauges.hpp"
#include "wavetank/solver/physics/imposed_motion.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;
using namespace wavetank::solver::testing;

namespace {

Case random_block(bool two_d, BoundaryMethod bnd, unsigned seed) {
  TankSpec t;
  t.two_d = two_d;
  t.dp = two_d ? 0.01 : 0.02;
  t.tank = two_d ? Vec3{0.4, 0.0, 0.3} : Vec3{0.3, 0.2, 0.3};
  t.fluid = two_d ? Vec3{0.4, 0.0, 0.2} : Vec3{0.3, 0.2, 0.2};
  t.boundary = bnd;
  Case c = make_tank_case(t);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jit(-0.1 * t.dp, 0.1 * t.dp), vel(-0.05, 0.05),
      drho(-3.0, 3.0);
  auto& p = c.particles;
  p.velocity.resize(p.size(), Vec3{0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    for (int a = 0; a < 3; ++a) {
      if (two_d && a == 1) continue;
      p.position[i][a] += jit(rng);
      p.velocity[i][a] = double(float(vel(rng)));
    }
    p.density[i] = double(float(p.density[i] + drho(rng)));
  }
  for (std::size_t i = 0; i < p.size(); ++i) p.density[i] = double(float(p.density[i]));
  return c;
}

std::map<std::uint32_t, std::size_t> by_id(const ParticleState& s) {
  std::map<std::uint32_t, std::size_t> m;
  for (std::size_t i = 0; i < s.size(); ++i) m[s.id[i]] = i;
  return m;
}

/// RMS over particles of |a - b| and of |a| for the 3-vector fields given by f.
template <typename F>
std::pair<double, double> rms_diff(const ParticleState& a, const ParticleState& b, F f) {
  const auto ib = by_id(b);
  double d2 = 0.0, n2 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto it = ib.find(a.id[i]);
    EXPECT_NE(it, ib.end());
    if (it == ib.end()) continue;
    const auto va = f(a, i), vb = f(b, it->second);
    for (int k = 0; k < 3; ++k) {
      d2 += (va[k] - vb[k]) * (va[k] - vb[k]);
      n2 += va[k] * va[k];
    }
    ++n;
  }
  return {std::sqrt(d2 / double(n)), std::sqrt(n2 / double(n))};
}

auto fluid_only(const ParticleState& s, std::size_t i, std::array<double, 3> v) {
  return s.kind[i] == ParticleKind::fluid ? v : std::array<double, 3>{0.0, 0.0, 0.0};
}

void compare_one_step(bool two_d, BoundaryMethod bnd, unsigned seed, int lanes, bool fast,
                      bool mdbc_corrector = false, int cell_reach = 0,
                      SlipMode slip = SlipMode::vel0, bool no_penetration = false,
                      ViscoTreatment visco = ViscoTreatment::artificial) {
  // The fast-math runs also use the trimmed candidate ranges: the variant predicted fastest.
  Case c = random_block(two_d, bnd, seed);
  c.parameters.mdbc_corrector = mdbc_corrector;  // MDBCCorrector 1: mDBC in both stages
  c.parameters.slip = slip;
  c.parameters.no_penetration = no_penetration;
  if (visco == ViscoTreatment::laminar_sps) {
    // A viscosity large enough for the laminar term to be a few per cent of the rates (a
    // term missing on one backend shows far above the tolerance).
    c.parameters.visco_treatment = visco;
    c.parameters.visco = 1e-2;
  }
  if (no_penetration) {
    // The water 0.35 dp lower, moving down at 0.05 m/s: its bottom layer within reach of the
    // correction (0.75 dp of the floor's top layer, physics/mdbc.hpp), so that it acts.
    for (std::size_t i = 0; i < c.particles.size(); ++i)
      if (c.particles.kind[i] == ParticleKind::fluid) {
        c.particles.position[i][2] -= 0.35 * c.dp;
        c.particles.velocity[i][2] = double(float(c.particles.velocity[i][2] - 0.05));
      }
  }
  SCOPED_TRACE(std::string(two_d ? "2D" : "3D") + (bnd == BoundaryMethod::mdbc ? " mDBC" : " DBC") +
               (mdbc_corrector ? " (both stages)" : "") + " SlipMode " + std::to_string(int(slip)) +
               (no_penetration ? " NoPenetration" : "") +
               (visco == ViscoTreatment::laminar_sps ? " laminar+SPS" : "") + " lanes " +
               std::to_string(lanes) + (fast ? " fast-math trimmed" : " exact") + " cell_reach " +
               std::to_string(cell_reach));
  CudaOptions opt;
  opt.cell_reach = cell_reach;
  opt.lanes = lanes;
  opt.fast_math = fast;
  opt.trim_ranges = fast;
  CpuBackend cpu(c);
  CudaBackend gpu(c, opt);
  cpu.interact();
  gpu.interact();
  const ParticleState sc = cpu.state(), sg = gpu.state();
  ASSERT_EQ(sc.size(), sg.size());
  const auto [da, na] = rms_diff(sc, sg, [](const ParticleState& s, std::size_t i) {
    return fluid_only(s, i, {s.ax[i], s.ay[i], s.az[i]});
  });
  const auto [dr, nr] = rms_diff(sc, sg, [](const ParticleState& s, std::size_t i) {
    return std::array<double, 3>{s.ar[i], 0.0, 0.0};
  });
  ::testing::Test::RecordProperty("rms_rel_acceleration", std::to_string(da / na));
  ::testing::Test::RecordProperty("rms_rel_density_rate", std::to_string(dr / nr));
  std::printf("[cpu-vs-gpu] %s lanes %d %s: rates RMS rel. diff: a %.3g, drho/dt %.3g\n",
              two_d ? "2D" : "3D", lanes, fast ? "fast-math" : "exact", da / na, dr / nr);
  EXPECT_GT(na, 0.0);
  EXPECT_LT(da, 1e-4 * na);
  EXPECT_LT(dr, 1e-4 * nr);
  if (visco == ViscoTreatment::laminar_sps) {
    // The strain rates the next pass's SPS stress comes from.
    ASSERT_EQ(sc.sps_strain.size(), sc.size());
    ASSERT_EQ(sg.sps_strain.size(), sg.size());
    const auto [ds, ns] = rms_diff(sc, sg, [](const ParticleState& s, std::size_t i) {
      const physics::SymTensor& e = s.sps_strain[i];
      return std::array<double, 3>{e.xx + e.yy + e.zz, e.xz, e.xy + e.yz};
    });
    EXPECT_GT(ns, 0.0);
    EXPECT_LT(ds, 1e-4 * ns);
  }

  CpuBackend cpu2(c);
  CudaBackend gpu2(c, opt);
  const double dtc = cpu2.step(), dtg = gpu2.step();
  EXPECT_NEAR(dtg, dtc, 1e-9 * dtc);
  const ParticleState tc = cpu2.state(), tg = gpu2.state();
  ASSERT_EQ(tc.size(), tg.size());
  const auto [dx, nx] = rms_diff(tc, tg, [](const ParticleState& s, std::size_t i) {
    return std::array<double, 3>{s.x[i], s.y[i], s.z[i]};
  });
  const auto [dv, nv] = rms_diff(tc, tg, [](const ParticleState& s, std::size_t i) {
    return fluid_only(s, i, {s.vx[i], s.vy[i], s.vz[i]});
  });
  const auto [drho, nrho] = rms_diff(tc, tg, [](const ParticleState& s, std::size_t i) {
    return std::array<double, 3>{s.rho[i], 0.0, 0.0};
  });
  std::printf("[cpu-vs-gpu] %s: one step RMS diff: x %.3g dp, v %.3g (rel.), rho %.3g rho0\n",
              two_d ? "2D" : "3D", dx / c.dp, dv / nv, drho / c.constants.rho0);
  (void)nx;
  (void)nrho;
  EXPECT_LT(dx, 1e-6 * c.dp);
  EXPECT_LT(dv, 1e-4 * nv);
  EXPECT_LT(drho, 1e-6 * c.constants.rho0);
}

}  // namespace

TEST(CpuVsGpu, OneStepOfARandomBlock) {
  WT_REQUIRE_CUDA();
  for (int lanes : {1, 8})
    for (bool fast : {false, true}) {
      compare_one_step(true, BoundaryMethod::dbc, 11, lanes, fast);
      compare_one_step(true, BoundaryMethod::mdbc, 12, lanes, fast);
      compare_one_step(false, BoundaryMethod::dbc, 13, lanes, fast);
      compare_one_step(false, BoundaryMethod::mdbc, 14, lanes, fast);
    }
  compare_one_step(true, BoundaryMethod::mdbc, 15, 8, true, true);
  compare_one_step(false, BoundaryMethod::mdbc, 16, 8, true, true);
}

// DualSPHysics v5.4's mDBC: SlipMode 2 and 3 (wall slip velocities, the pressure clone, dry
// walls off) and NoPenetration, on both backends, within the same tolerances.
TEST(CpuVsGpu, OneStepWithSlipModesAndNoPenetration) {
  WT_REQUIRE_CUDA();
  for (int lanes : {1, 8})
    for (bool two_d : {true, false}) {
      compare_one_step(two_d, BoundaryMethod::mdbc, 21, lanes, false, false, 0, SlipMode::no_slip,
                       false);
      compare_one_step(two_d, BoundaryMethod::mdbc, 22, lanes, lanes == 8, false, 0,
                       SlipMode::free_slip, true);
    }
}

// ViscoTreatment 2: the laminar term, the strain rates and (in the step's corrector pass) the
// SPS stress from the predictor's strain rates, on both backends.
TEST(CpuVsGpu, OneStepWithLaminarSps) {
  WT_REQUIRE_CUDA();
  for (int lanes : {1, 8})
    for (bool two_d : {true, false}) {
      compare_one_step(two_d, BoundaryMethod::mdbc, 31, lanes, lanes == 8, false, 0, SlipMode::vel0,
                       false, ViscoTreatment::laminar_sps);
      compare_one_step(two_d, BoundaryMethod::dbc, 32, lanes, lanes == 8, false, 0, SlipMode::vel0,
                       false, ViscoTreatment::laminar_sps);
      compare_one_step(two_d, BoundaryMethod::mdbc, 33, lanes, false, false, 0, SlipMode::free_slip,
                       false, ViscoTreatment::laminar_sps);
    }
}

// Smaller cells searched deeper (CudaOptions::cell_reach 3, 4): the same neighbours, so the
// CPU's rates and step within the same tolerances (the candidates come in another order).
TEST(CpuVsGpu, OneStepWithSmallerCells) {
  WT_REQUIRE_CUDA();
  for (int reach : {3, 4}) {
    compare_one_step(true, BoundaryMethod::mdbc, 17, 4, true, false, reach);
    compare_one_step(false, BoundaryMethod::dbc, 18, 1, true, false, reach);
    compare_one_step(false, BoundaryMethod::mdbc, 19, 1, false, false, reach);
  }
}

// The trimmed candidate ranges (CudaOptions::trim_ranges) drop only candidates outside the
// support: with one lane per particle the sums run in the same order, so the rates are
// bitwise those of the whole cell block; with 8 lanes the lanes' partial sums regroup
// (rounding only).
TEST(CpuVsGpu, TrimmedRangesKeepEveryNeighbour) {
  WT_REQUIRE_CUDA();
  for (bool two_d : {true, false})
    for (int lanes : {1, 8}) {
      const Case c = random_block(two_d, BoundaryMethod::dbc, two_d ? 21u : 22u);
      CudaOptions on, off;
      on.lanes = off.lanes = lanes;
      on.fast_math = off.fast_math = false;
      on.trim_ranges = true;
      off.trim_ranges = false;
      CudaBackend a(c, on), b(c, off);
      a.interact();
      b.interact();
      const ParticleState sa = a.state(), sb = b.state();
      ASSERT_EQ(sa.size(), sb.size());
      double dmax = 0.0, amax = 0.0;
      for (std::size_t i = 0; i < sa.size(); ++i) {
        ASSERT_EQ(sa.id[i], sb.id[i]);
        dmax = std::max({dmax, std::abs(sa.ax[i] - sb.ax[i]), std::abs(sa.az[i] - sb.az[i]),
                         std::abs(sa.ar[i] - sb.ar[i])});
        amax = std::max({amax, std::abs(sb.ax[i]), std::abs(sb.az[i]), std::abs(sb.ar[i])});
      }
      std::printf("[cpu-vs-gpu] trimmed ranges %s lanes %d: max |diff| %.3g of max %.3g\n",
                  two_d ? "2D" : "3D", lanes, dmax, amax);
      EXPECT_GT(amax, 0.0);
      if (lanes == 1)
        EXPECT_NEAR(dmax, 0.0, 0.0);
      else
        EXPECT_LT(dmax, 1e-5 * amax);
    }
}

TEST(CpuVsGpu, FlumeGaugeSeries) {
  WT_REQUIRE_CUDA();
  FlumeSpec f;
  f.dp = 0.01;
  const Case c = make_flume_case(f);
  Gauge g;
  g.type = Gauge::Type::swl;
  g.point0 = {1.035, 0.0, -0.12};
  g.point2 = {1.035, 0.0, 0.08};
  g.dp_search = 0.0025;
  Simulation cpu(c, SimulationOptions{8});
  CudaSimulation gpu(c);
  gpu.set_gauges({g});
  const double t_end = 3.0, ts = 0.01;
  std::vector<double> ec, eg;
  for (double next = ts; next <= t_end + 1e-9; next += ts) {
    while (cpu.time() < next - 1e-12) cpu.step();
    ec.push_back(measure_swl(cpu, g)[2]);
    gpu.advance(1000000, next);
    eg.push_back(gpu.readings().at(0).value[2]);
  }
  ASSERT_EQ(ec.size(), eg.size());
  double d2 = 0.0, lo = 1e9, hi = -1e9;
  for (std::size_t k = 0; k < ec.size(); ++k) {
    d2 += (ec[k] - eg[k]) * (ec[k] - eg[k]);
    lo = std::min(lo, ec[k]);
    hi = std::max(hi, ec[k]);
  }
  const double rms = std::sqrt(d2 / double(ec.size()));
  std::printf("[cpu-vs-gpu] flume gauge: %zu samples, range %.4f m, RMS diff %.3g m (%.3g dp)\n",
              ec.size(), hi - lo, rms, rms / c.dp);
  RecordProperty("flume_gauge_rms_m", std::to_string(rms));
  EXPECT_GT(hi - lo, 0.003);
  EXPECT_LT(rms, 0.1 * c.dp);
  EXPECT_EQ(gpu.diagnostics().excluded(), cpu.diagnostics().excluded());

  // The piston on the device is where sample_motion puts it.
  const ParticleState s = gpu.state();
  const double t = gpu.time();
  std::size_t moving = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.motion[i] < 0) continue;
    const MotionSample ms = sample_motion(c.motions[std::size_t(s.motion[i])], t);
    EXPECT_NEAR(s.x[i] - s.x_ref[i], ms.displacement[0], 1e-9);
    EXPECT_NEAR(s.z[i] - s.z_ref[i], ms.displacement[2], 1e-9);
    EXPECT_NEAR(s.vx[i], ms.velocity[0], 1e-6);
    ++moving;
  }
  EXPECT_GT(moving, 0u);
}

// The flap (a turning paddle, <wavepaddles><flap>) of the bundled flap flume on the device:
// after 1.5 s its particles, velocities and mDBC normals are where the CPU's rule
// (physics/imposed_motion.hpp with sample_motion's exact angle) puts them at the device's time
// (the motion tables' Hermite interpolation of the angle: within 1e-9 m).
TEST(CpuVsGpu, FlapTurnsOnTheDeviceAsOnTheCpu) {
  WT_REQUIRE_CUDA();
  const Case c =
      read_case(std::string(WAVETANK_SOURCE_DIR) + "/data/flume2d/flume2d_flap_waveC_dp0.01.xml");
  CudaSimulation gpu(c);
  gpu.advance(1000000, 1.5);
  const ParticleState sg = gpu.state();
  std::size_t moving = 0;
  double dn = 0.0;
  for (std::size_t i = 0; i < sg.size(); ++i) {
    if (sg.motion[i] < 0) continue;
    const MotionSample ms = sample_motion(c.motions[std::size_t(sg.motion[i])], gpu.time());
    const Motion& m = c.motions[std::size_t(sg.motion[i])];
    ASSERT_TRUE(m.turns);
    const double p[3] = {sg.x_ref[i], sg.y_ref[i], sg.z_ref[i]};
    const physics::RigidMotion rm = rigid_motion(ms, m.axis_point);
    double x[3], u[3];
    physics::place_rigid(rm, p, x, u);
    EXPECT_NEAR(sg.x[i], x[0], 1e-9);
    EXPECT_NEAR(sg.z[i], x[2], 1e-9);
    EXPECT_NEAR(sg.vx[i], u[0], 1e-6);
    EXPECT_NEAR(sg.vz[i], u[2], 1e-6);
    double n[3];
    physics::turn_normal(rm, c.particles.normal[sg.id[i]].data(), n);
    dn = std::max({dn, std::abs(sg.nx[i] - n[0]), std::abs(sg.nz[i] - n[2])});
    ++moving;
  }
  EXPECT_GT(moving, 20u);
  EXPECT_LT(dn, 1e-9);
}

namespace {
// Two device runs of one case hold the same particles, bitwise (x, z, vx, rho; same order).
void expect_same_state(const CudaSimulation& a, const CudaSimulation& b) {
  const ParticleState sa = a.state(), sb = b.state();
  ASSERT_EQ(sa.size(), sb.size());
  double dmax = 0.0;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa.id[i], sb.id[i]);
    dmax = std::max({dmax, std::abs(sa.x[i] - sb.x[i]), std::abs(sa.z[i] - sb.z[i]),
                     std::abs(sa.vx[i] - sb.vx[i]), std::abs(sa.rho[i] - sb.rho[i])});
  }
  EXPECT_NEAR(dmax, 0.0, 0.0);
}

/// The flume at dp 0.02 (boundary method bnd) for 40 steps with the default options and with
/// `other`: the same time and state to the last bit.
void expect_same_run(BoundaryMethod bnd, const CudaOptions& other) {
  FlumeSpec f;
  f.dp = 0.02;
  f.boundary = bnd;
  const Case c = make_flume_case(f);
  CudaSimulation a(c), b(c, other);
  a.advance(40);
  b.advance(40);
  EXPECT_NEAR(a.time(), b.time(), 0.0);
  expect_same_state(a, b);
}
}  // namespace

// The device's cell sort (sort.cu: a counting sort with atomics, each cell's slots then put in
// ascending old index) against std::stable_sort on the host: after steps that carry particles
// across cells (random velocities of up to 2 m/s), the order of the next sort is that of a
// stable sort of the previous order by cell index (the CPU's CellGrid, which the device uses
// with cell_reach set to the CPU's reach). CudaSimulation::interact() sorts the current positions
// (a tank: nothing moves before the sort). Both sorts: the counting sort and CUB's radix sort
// (CudaOptions::counting_sort).
// A chain of movements (<mvrect> back and forth, next=, <begin finish>) on the device: its
// tables are sampled on the host by sample_motion, so the paddle is where the chain puts it
// (cubic Hermite between table nodes: within a micrometre of the exact position where the
// velocity jumps between movements, exact elsewhere) until it stops at finish.
TEST(CpuVsGpu, ChainedMotionOnTheDeviceFollowsTheChain) {
  WT_REQUIRE_CUDA();
  const std::string xml = R"(<?xml version="1.0"?><case><casedef><constantsdef>
      <gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" /><hswl value="0" auto="true" />
      <gamma value="7" /><speedsystem value="0" auto="true" /><coefsound value="20" />
      <speedsound value="0" auto="true" /><coefh value="1.2" /><cflnumber value="0.2" />
      </constantsdef><mkconfig boundcount="240" fluidcount="10" /><geometry>
      <definition dp="0.02"><pointmin x="-0.5" y="0" z="-0.5" /><pointmax x="2" y="0" z="1" />
      </definition><commands><mainlist><setdrawmode mode="full" />
      <setmkbound mk="10" /><drawbox><boxfill>solid</boxfill><point x="-0.06" y="0" z="0" />
      <size x="0.06" y="0" z="0.5" /></drawbox>
      <setmkbound mk="0" /><drawbox><boxfill>bottom | right</boxfill>
      <point x="-0.2" y="0" z="0" /><size x="1.2" y="0" z="0.6" /></drawbox>
      <setmkfluid mk="0" /><fillbox x="0.5" y="0" z="0.1"><modefill>void</modefill>
      <point x="-1" y="0" z="-1" /><size x="3" y="0" z="1.3" /></fillbox>
      </mainlist></commands></geometry>
      <motion><objreal ref="10"><begin mov="1" start="0.02" finish="0.5" />
      <mvrect id="1" duration="0.1" next="2"><vel x="0.1" y="0" z="0" /></mvrect>
      <mvrect id="2" duration="0.1" next="1"><vel x="-0.05" y="0" z="0" /></mvrect>
      </objreal></motion></casedef>
      <execution><parameters><parameter key="TimeMax" value="1" />
      <parameter key="TimeOut" value="0.1" /></parameters></execution></case>)";
  const Case c = read_case_text(xml, "chain.xml");
  ASSERT_EQ(c.motions.at(0).type, Motion::Type::chain);
  CudaSimulation gpu(c);
  for (double t : {0.15, 0.33, 0.6}) {
    gpu.advance(1000000, t);
    const ParticleState s = gpu.state();
    const double now = gpu.time();
    std::size_t moving = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.motion[i] < 0) continue;
      const MotionSample ms = sample_motion(c.motions[std::size_t(s.motion[i])], now);
      EXPECT_NEAR(s.x[i] - s.x_ref[i], ms.displacement[0], 1e-6) << "t = " << now;
      EXPECT_NEAR(s.z[i] - s.z_ref[i], 0.0, 1e-12);
      ++moving;
    }
    EXPECT_GT(moving, 0u);
  }
  // By finish (0.48 s of the chain): out 0.01 m and back 0.005 m twice, then 0.08 s out at
  // 0.1 m/s; the device held it there at t = 0.6 s (checked above against sample_motion).
  const MotionSample end = sample_motion(c.motions[0], 0.5);
  EXPECT_NEAR(end.displacement[0], 0.01 - 0.005 + 0.01 - 0.005 + 0.008, 1e-12);
}

// <mvcir> (a translation carrying ref round the axis) on the device: the paddle moves in x
// and z together, as sample_motion puts it, within the tables' cubic Hermite error
// (the circle's curvature over a node interval: under a micrometre).
TEST(CpuVsGpu, CircularMotionOnTheDeviceFollowsItsCircle) {
  WT_REQUIRE_CUDA();
  const std::string xml = R"(<?xml version="1.0"?><case><casedef><constantsdef>
      <gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" /><hswl value="0" auto="true" />
      <gamma value="7" /><speedsystem value="0" auto="true" /><coefsound value="20" />
      <speedsound value="0" auto="true" /><coefh value="1.2" /><cflnumber value="0.2" />
      </constantsdef><mkconfig boundcount="240" fluidcount="10" /><geometry>
      <definition dp="0.02"><pointmin x="-0.5" y="0" z="-0.5" /><pointmax x="2" y="0" z="1" />
      </definition><commands><mainlist><setdrawmode mode="full" />
      <setmkbound mk="10" /><drawbox><boxfill>solid</boxfill><point x="-0.06" y="0" z="0" />
      <size x="0.06" y="0" z="0.5" /></drawbox>
      <setmkbound mk="0" /><drawbox><boxfill>bottom | right</boxfill>
      <point x="-0.2" y="0" z="0" /><size x="1.2" y="0" z="0.6" /></drawbox>
      <setmkfluid mk="0" /><fillbox x="0.5" y="0" z="0.1"><modefill>void</modefill>
      <point x="-1" y="0" z="-1" /><size x="3" y="0" z="1.3" /></fillbox>
      </mainlist></commands></geometry>
      <motion><objreal ref="10"><begin mov="1" start="0" />
      <mvcir id="1" anglesunits="degrees"><vel ang="90" /><ref x="-0.03" y="0" z="0.3" />
      <axisp1 x="0" y="0" z="0.3" /><axisp2 x="0" y="1" z="0.3" /></mvcir>
      </objreal></motion></casedef>
      <execution><parameters><parameter key="TimeMax" value="1" />
      <parameter key="TimeOut" value="0.1" /></parameters></execution></case>)";
  const Case c = read_case_text(xml, "circle.xml");
  ASSERT_EQ(c.motions.at(0).type, Motion::Type::circular);
  CudaSimulation gpu(c);
  for (double t : {0.1, 0.3}) {
    gpu.advance(1000000, t);
    const ParticleState s = gpu.state();
    const double now = gpu.time();
    const MotionSample ms = sample_motion(c.motions[0], now);
    EXPECT_GT(std::abs(ms.displacement[2]), 1e-3);  // it moves in z too
    std::size_t moving = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.motion[i] < 0) continue;
      EXPECT_NEAR(s.x[i] - s.x_ref[i], ms.displacement[0], 1e-6) << "t = " << now;
      EXPECT_NEAR(s.z[i] - s.z_ref[i], ms.displacement[2], 1e-6) << "t = " << now;
      ++moving;
    }
    EXPECT_GT(moving, 0u);
  }
}

// A chain mixing translations and turns about different axes, with an <mvcir> in it
// (DualSPHysics's semantics, bodies/motion.hpp; tests/data/solver/case/mixed_chain_2d.xml):
// 0.1 s of <mvrect>, 0.15 s of <mvrot>, 0.1 s of <mvcir>, 0.15 s of <mvrotace> about another
// axis continuing the mvcir's rate, a wait, and again. On the device and on the CPU, at each
// backend's own time, the paddle's particles and velocities are where physics::place_rigid
// puts them for sample_motion's exact motion (the device through its tables: the cubic
// Hermite of the rotation vector, within 1e-9 m), and the motion does turn and translate.
TEST(CpuVsGpu, MixedChainOnTheDeviceAsOnTheCpu) {
  WT_REQUIRE_CUDA();
  const Case c =
      read_case(std::string(WAVETANK_SOURCE_DIR) + "/tests/data/solver/case/mixed_chain_2d.xml");
  ASSERT_EQ(c.motions.at(0).type, Motion::Type::chain);
  ASSERT_TRUE(c.motions[0].turns);
  CudaSimulation gpu(c);
  Simulation cpu(c, SimulationOptions{2});
  auto check = [&](const ParticleState& s, double now, const char* who) {
    const Motion& m = c.motions[0];
    const MotionSample ms = sample_motion(m, now);
    const physics::RigidMotion rm = rigid_motion(ms, m.axis_point);
    std::size_t moving = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.motion[i] < 0) continue;
      const double p[3] = {s.x_ref[i], s.y_ref[i], s.z_ref[i]};
      double x[3], u[3];
      physics::place_rigid(rm, p, x, u);
      EXPECT_NEAR(s.x[i], x[0], 1e-9) << who << " t = " << now;
      EXPECT_NEAR(s.y[i], x[1], 1e-12) << who << " t = " << now;
      EXPECT_NEAR(s.z[i], x[2], 1e-9) << who << " t = " << now;
      EXPECT_NEAR(s.vx[i], u[0], 1e-5) << who << " t = " << now;
      EXPECT_NEAR(s.vz[i], u[2], 1e-5) << who << " t = " << now;
      ++moving;
    }
    EXPECT_GT(moving, 20u) << who;
    return ms;
  };
  bool turned = false, moved = false;
  for (double t : {0.08, 0.2, 0.33, 0.45, 0.6}) {
    gpu.advance(1000000, t);
    check(gpu.state(), gpu.time(), "gpu");
    while (cpu.time() < t) cpu.step();
    const MotionSample ms = check(cpu.state(), cpu.time(), "cpu");
    turned = turned || std::abs(turn_angle(ms, {0.0, 1.0, 0.0})) > 0.05;
    moved = moved || std::abs(ms.displacement[0]) > 2e-3;
  }
  EXPECT_TRUE(turned);
  EXPECT_TRUE(moved);
}

TEST(CpuVsGpu, CellSortIsAStableSortByCell) {
  WT_REQUIRE_CUDA();
  for (bool counting : {true, false})
    for (bool two_d : {true, false}) {
      Case c = random_block(two_d, BoundaryMethod::dbc, two_d ? 31u : 32u);
      std::mt19937 rng(two_d ? 5u : 6u);
      std::uniform_real_distribution<double> vel(-2.0, 2.0);
      for (std::size_t i = 0; i < c.particles.size(); ++i) {
        if (c.particles.kind[i] != ParticleKind::fluid) continue;
        for (int a = 0; a < 3; ++a)
          if (!(two_d && a == 1)) c.particles.velocity[i][std::size_t(a)] = double(float(vel(rng)));
      }
      const CellGrid grid = Simulation(c, SimulationOptions{1}).cells().grid;
      CudaOptions o;
      o.counting_sort = counting;
      o.cell_reach = grid.reach;  // the CPU's cells (3D's automatic choice is smaller ones)
      CudaSimulation g(c, o);
      g.advance(3);
      const ParticleState before = g.state();
      g.interact();
      const ParticleState after = g.state();
      ASSERT_EQ(after.size(), before.size());
      std::vector<std::uint32_t> key(before.size());
      for (std::size_t i = 0; i < before.size(); ++i)
        key[i] = grid.index(grid.coords(before.x[i], before.y[i], before.z[i]));
      std::vector<std::size_t> order(before.size());
      std::iota(order.begin(), order.end(), std::size_t(0));
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
      std::size_t moved = 0, wrong = 0;
      for (std::size_t k = 0; k < order.size(); ++k) {
        moved += order[k] != k ? 1 : 0;
        wrong += after.id[k] != before.id[order[k]] ? 1 : 0;
      }
      std::printf(
          "[cpu-vs-gpu] %s sort %s: %zu particles, %zu out of the previous order, %zu "
          "differ from the stable sort\n",
          counting ? "counting" : "radix", two_d ? "2D" : "3D", order.size(), moved, wrong);
      EXPECT_GT(moved, std::size_t(20));  // the sort had something to do
      EXPECT_EQ(wrong, std::size_t(0));
    }
}

// The counting sort and CUB's radix sort give the same order, so the same run to the last bit:
// the flume with its piston and mDBC, 40 steps.
TEST(CpuVsGpu, CountingAndRadixSortsGiveTheSameRun) {
  WT_REQUIRE_CUDA();
  CudaOptions radix;
  radix.counting_sort = false;
  expect_same_run(BoundaryMethod::mdbc, radix);
}

TEST(CpuVsGpu, GraphReplayIsThePlainLaunchSequence) {
  WT_REQUIRE_CUDA();
  CudaOptions plain;
  plain.use_graph = false;
  expect_same_run(BoundaryMethod::dbc, plain);
}

TEST(CpuVsGpu, ParticleLeavingTheDomainIsExcluded) {
  WT_REQUIRE_CUDA();
  TankSpec t;
  t.dp = 0.02;
  t.tank = {0.6, 0.0, 0.4};
  t.fluid = {0.6, 0.0, 0.2};
  Case c = make_tank_case(t);
  c.parameters.domain_min = {-0.1, 0.0, -0.1};
  c.parameters.domain_max = {0.7, 0.0, 0.45};
  // One fluid particle alone above the water (z = 0.40 m, more than 2h over the surface),
  // shot upwards at 5 m/s: it leaves the domain's top (0.45 m) after about 0.01 s.
  c.particles.velocity.resize(c.particles.size(), Vec3{0.0, 0.0, 0.0});
  c.particles.position.push_back({0.3, 0.0, 0.40});
  c.particles.velocity.push_back({0.0, 0.0, 5.0});
  c.particles.density.push_back(c.constants.rho0);
  c.particles.kind.push_back(ParticleKind::fluid);
  c.particles.mk.push_back(c.particles.mk.empty() ? 1u : c.particles.mk.back());
  if (!c.particles.normal.empty()) c.particles.normal.push_back({0.0, 0.0, 0.0});
  CpuBackend cpu(c);
  CudaBackend gpu(c);
  while (cpu.time() < 0.05) cpu.step();
  while (gpu.time() < 0.05) gpu.step();
  EXPECT_EQ(cpu.diagnostics().excluded_position, 1u);
  EXPECT_EQ(gpu.diagnostics().excluded_position, 1u);
  EXPECT_EQ(gpu.state().size(), c.particles.size() - 1);
}

// The phase timer (CudaSimulation::profile_phases) only adds events to the plain launch
// sequence: the same steps as advance() to the last bit, every operator group reported once
// with a non-negative time. A tank without moving boundaries (with a piston the host samples
// the motion over each batch's window, so the batch length moves the piston's interpolated
// position by ~1e-9 m), with mDBC so that its passes run.
TEST(CpuVsGpu, PhaseProfileRunsThePlainSteps) {
  WT_REQUIRE_CUDA();
  TankSpec t;
  t.dp = 0.02;
  t.boundary = BoundaryMethod::mdbc;
  const Case c = make_tank_case(t);
  CudaSimulation a(c), b(c);
  a.advance(5);
  b.advance(5);
  const auto phases = a.profile_phases(30);
  b.advance(30);
  EXPECT_NEAR(a.time(), b.time(), 0.0);
  const std::vector<std::string> expected = {
      "begin, move",       "sort",
      "pack (1)",          "mdbc (1)",
      "interaction (1)",   "predictor, bodies, move",
      "pack (2)",          "mdbc (2)",
      "interaction (2)",   "corrector, bodies, damping, move",
      "finish, exclusion", "gauges"};
  ASSERT_EQ(phases.size(), expected.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    EXPECT_EQ(phases[k].name, expected[k]);
    EXPECT_GE(phases[k].ms_per_step, 0.0) << phases[k].name;
    sum += phases[k].ms_per_step;
  }
  EXPECT_GT(sum, 0.0);
  expect_same_state(a, b);
}

// mDBC with several threads per boundary particle (CudaOptions::mdbc_lanes) sums the same
// ghost-node terms in another order (float sums, physics::MdbcFloatSums): after the first
// pass the boundary densities agree with one thread per particle to within float rounding of
// ~1000 kg/m^3.
TEST(CpuVsGpu, MdbcLanesSumTheSameGhostNodes) {
  WT_REQUIRE_CUDA();
  FlumeSpec f;
  f.dp = 0.01;
  f.boundary = BoundaryMethod::mdbc;
  const Case c = make_flume_case(f);
  CudaOptions one, many;
  one.mdbc_lanes = 1;
  many.mdbc_lanes = 16;
  CudaSimulation a(c, one), b(c, many);
  a.advance(3);
  b.advance(3);
  const ParticleState sa = a.state(), sb = b.state();
  ASSERT_EQ(sa.size(), sb.size());
  int bound = 0;
  double dmax = 0.0;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    ASSERT_EQ(sa.id[i], sb.id[i]);
    if (sa.kind[i] == ParticleKind::fluid) continue;
    ++bound;
    dmax = std::max(dmax, double(std::abs(sa.rho[i] - sb.rho[i])));
  }
  EXPECT_GT(bound, 100);
  // A few float ulps at 1000 kg/m^3 (6.1e-5 each), grown over three steps.
  EXPECT_LT(dmax, 1e-3);
}

// The device's gauges (a warp per swl gauge finding the surface 32 points at a time, 8 threads
// per point summing the kernel) against gauges.cpp's on the CPU after one step of the same
// tank: swl lines of 2 to 400 points (many 32-point chunks), one that starts above the water
// (no point above the threshold: its lower end, as gauges.cpp), one under water (its upper
// end), a velocity point and a maxz gauge. One step apart the two states differ by ~1e-8 dp.
TEST(CpuVsGpu, GaugesMatchTheCpuGauges) {
  WT_REQUIRE_CUDA();
  TankSpec t;
  t.dp = 0.01;
  t.tank = {0.6, 0.0, 0.5};
  t.fluid = {0.6, 0.0, 0.3};
  t.boundary = BoundaryMethod::mdbc;
  const Case c = make_tank_case(t);
  std::vector<Gauge> gauges;
  auto swl = [&](double x, double z0, double z2, double search) {
    Gauge g;
    g.type = Gauge::Type::swl;
    g.point0 = {x, 0.0, z0};
    g.point2 = {x, 0.0, z2};
    g.dp_search = search;
    gauges.push_back(g);
  };
  swl(0.30, 0.05, 0.45, 0.001);   // 400 points across the surface at 0.3 m
  swl(0.155, 0.28, 0.32, 0.02);   // 3 points
  swl(0.42, 0.20, 0.40, 0.0033);  // 61 points
  swl(0.25, 0.35, 0.45, 0.005);   // above the water
  swl(0.35, 0.05, 0.20, 0.005);   // under water
  Gauge v;
  v.type = Gauge::Type::velocity;
  v.point0 = {0.3, 0.0, 0.15};
  gauges.push_back(v);
  Gauge mz;
  mz.type = Gauge::Type::maxz;
  mz.point0 = {0.2, 0.0, 0.0};
  mz.point2 = {0.2, 0.0, 0.5};
  mz.dist_limit = 0.02;
  gauges.push_back(mz);
  Simulation cpu(c, SimulationOptions{4});
  cpu.step();
  for (int lanes : {4, 8, 16, 32}) {  // threads per gauge point (CudaOptions::gauge_lanes)
    SCOPED_TRACE("gauge_lanes " + std::to_string(lanes));
    CudaOptions o;
    o.gauge_lanes = lanes;
    CudaSimulation gpu(c, o);
    gpu.set_gauges(gauges);
    gpu.step();
    gpu.measure_gauges();
    const auto r = gpu.readings();
    ASSERT_EQ(r.size(), gauges.size());
    for (std::size_t k = 0; k < 5; ++k) {
      const Vec3 e = measure_swl(cpu, gauges[k]);
      EXPECT_NEAR(r[k].value[2], e[2], 1e-6) << "swl gauge " << k;
    }
    EXPECT_NEAR(r[3].value[2], 0.35, 1e-9);  // above the water: its lower end
    EXPECT_NEAR(r[4].value[2], 0.20, 1e-9);  // under water: its upper end
    EXPECT_NEAR(r[0].value[2], 0.30, 0.5 * t.dp);
    const Vec3 u = measure_velocity(cpu, v.point0);
    for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(r[5].value[a], u[a], 1e-6);
    EXPECT_NEAR(r[6].value[2], measure_maxz(cpu, mz), 1e-6);
  }
}
