// The fused interaction pass on the device (DESIGN.md step 4), the CUDA twin of
// cpu/interaction.cpp: one thread per particle, a gather over the 3 (2D) or 9 (3D) candidate
// x-rows of its cell block, the pair terms of physics/sph_pair.hpp (the same functions the CPU
// loop calls), the time-step reductions (max viscous term, max |a|^2 and |v|^2 of the fluid)
// by warp reduction and one atomic per warp into the control block; floating-body particles
// gather the fluid's force on them (physics::add_body_pair) and their speed enters the
// time step, as on the CPU. Also the pack kernel
// that builds the float copies the pass reads (CPU: PassData::fill): float4 (x - origin,
// pressure) and float4 (v, rho with the sign marking boundaries), 32 bytes per neighbour in
// two 16-byte loads.
//
// interaction_fast.cu compiles this file a second time with WT_FAST_PAIRS defined and nvcc's
// --use_fast_math (approximate division, reciprocal and square root, denormals flushed to
// zero): only the interaction kernel, as launch_interact_fast (CudaOptions::fast_math).
#include <cmath>
#include <type_traits>

#include "cuda/device_data.cuh"
#include "cuda/grid.cuh"
#include "cuda/reduce.cuh"
#include "wavetank/solver/physics/eos.hpp"
#include "wavetank/solver/physics/kernels.hpp"
#include "wavetank/solver/physics/mdbc.hpp"

namespace wavetank::solver::cuda {

namespace {

#ifndef WT_FAST_PAIRS
int blocks(int n, int b) { return (n + b - 1) / b; }

struct PackArgs {
  Params p;
  Grid g;
  Fields f;
  Work w;
  const Control* ctl;
  bool force;
};

__global__ void pack_kernel(PackArgs a) {
  if (!a.force && !a.ctl->active) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.p.n) return;
  const physics::TaitEos<double> eos(a.p.rho0, a.p.c0, a.p.gamma, a.p.b);
  const double rho = double(a.f.rho[i]);
  const bool bound = a.f.kind[i] != kFluid;
  a.w.pos[i] = make_float4(float(a.f.x[i] - a.g.ox), float(a.f.y[i] - a.g.oy),
                           float(a.f.z[i] - a.g.oz), float(eos.pressure(rho)));
  a.w.vel[i] = make_float4(a.f.vx[i], a.f.vy[i], a.f.vz[i], bound ? -a.f.rho[i] : a.f.rho[i]);
  if (a.w.tau)
    a.w.tau[i] = bound ? physics::SymTensor{}
                       : a.p.pair.lam.tau_over_rho2(a.w.sps_strain[a.f.id[i]], a.f.rho[i]);
}
#endif

struct InteractArgs {
  Params p;
  Grid g;
  Fields f;
  Work w;
  Control* ctl;
  int pass;
  int lanes;  ///< threads per particle: 1, 2, 4, 8, 16 or 32
  bool trim;  ///< for_each_range_near instead of the whole cell block
  bool force;
};

// The fluid pair rule of a pass, a type so that the kernel is compiled for it: FixedRule's
// density-diffusion variant, mDBC switch and hydrostatic form are constants of the loop (the
// pass is bound by instruction issue, and add_fluid_pair's switch per pair costs instructions
// and registers: bench/RESULTS.md); RuntimeRule keeps the switch (the laminar + SPS pass).
struct RuntimeRule {
  __device__ static void add(const physics::PairConstants& k, const physics::PairView& q,
                             physics::PairSums& s) {
    physics::add_fluid_pair(k, q, s);
  }
};
template <physics::DiffusionMode M, bool Mdbc, bool Series>
struct FixedRule {
  __device__ static void add(const physics::PairConstants& k, const physics::PairView& q,
                             physics::PairSums& s) {
    physics::accumulate(physics::fluid_pair_terms<M, Mdbc, Series>(k, q), s);
  }
};

// `lanes` threads share one particle i (lanes divides 32): lane l takes the candidates
// begin + l, begin + l + lanes, ... of every range, and the group's partial sums are added by
// warp shuffles. Small 2D cases need it to fill the GPU (one thread per particle gives a few
// warps per SM); the lanes of a group also read consecutive neighbours (coalesced).
// Sps: ViscoTreatment 2's laminar + SPS terms and strain rates (Work::tau, sps_strain), an
// instance of its own so that the artificial-viscosity pass carries none of its registers.
// Rule: the fluid pairs' terms (FixedRule or RuntimeRule, above).
template <int D, class Kernel, bool Sps, class Rule>
__global__ void interact_kernel(InteractArgs a) {
  if (!a.force && !a.ctl->active) return;  // uniform over the grid
  const int lanes = a.lanes;
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  const int i = t / lanes;
  const std::uint32_t lane = std::uint32_t(t % lanes);
  const Params& p = a.p;
  float vmax = 0.f, ace2 = 0.f, vel2 = 0.f;
  physics::PairSums s;
  physics::SymTensor strain;     // ViscoTreatment 2: the strain rate of a fluid particle
  physics::NoPenetrationSum np;  // NoPenetration, fluid particles in the corrector's pass
  physics::ShiftSum sh;          // Shifting, fluid particles in the pass whose update shifts
  // Shifting's pass: the symplectic corrector's (1), Verlet's one (0), as on the CPU.
  const bool shift_pass = a.w.shift && a.pass == (p.verlet_steps > 0 ? 0 : 1);
  s.ddt_on = p.pair.ddt != physics::DiffusionMode::none;
  const bool valid = i < p.n && a.f.kind[i] != kExcluded;
  bool bi = false, fi = false;
  float4 vi4 = make_float4(0.f, 0.f, 0.f, 0.f);
  if (valid) {
    const Kernel kernel(float(p.h));
    const float hf = float(p.h);
    const float support2 = 4.f * hf * hf;
    const float4 pi4 = a.w.pos[i];
    vi4 = a.w.vel[i];
    bi = vi4.w < 0.f;
    fi = a.f.kind[i] == kFloating;
    const float rhoi = bi ? -vi4.w : vi4.w;
    const float irhoi = 1.f / rhoi;
    const CellCoords cc = cell_of_index(a.g, a.w.cell[i]);
    const float mf = float(p.massfluid), mb = float(p.massbound);
    const bool nopen = a.pass == 1 && a.w.nopen;  // NoPenetration: the corrector's pass
    // A boundary neighbour's kind is read (once) where something depends on it: a floating
    // body's particle mass, the walls' slip state, NoPenetration, Shifting's fixed walls.
    const bool kind_needed = p.mass_by_id || a.w.wall || nopen || shift_pass;
    // sy: the periodic image's shift of j's range [m] (0 unless periodic in y); kj: j's kind
    // (kFluid for a fluid neighbour, kFixed for a boundary one whose kind is not needed).
    auto view = [&](std::uint32_t j, float sy, physics::PairView& q, std::uint8_t& kj) {
      const float4 pj4 = __ldg(&a.w.pos[j]);
      q.dx = pi4.x - pj4.x;
      q.dy = D == 3 ? pi4.y - (pj4.y + sy) : 0.f;
      q.dz = pi4.z - pj4.z;
      q.r2 = q.dx * q.dx + q.dy * q.dy + q.dz * q.dz;
      if (q.r2 >= support2 || q.r2 < 1e-18f) return false;
      const float4 vj4 = __ldg(&a.w.vel[j]);
      q.bj = vj4.w < 0.f;
      q.rhoi = rhoi;
      q.rhoj = q.bj ? -vj4.w : vj4.w;
      q.irhoi = irhoi;
      q.irhoj = 1.f / q.rhoj;
      q.pi = pi4.w;
      q.pj = pj4.w;
      kj = q.bj ? (kind_needed ? __ldg(&a.f.kind[j]) : std::uint8_t(kFixed)) : std::uint8_t(kFluid);
      // mass_by_id holds mb for every boundary particle but the floating ones.
      q.mj = q.bj ? (kj == kFloating && p.mass_by_id ? __ldg(&p.mass_by_id[a.f.id[j]]) : mb) : mf;
      q.fac = kernel.f_inside(sqrtf(q.r2));  // r2 < support2 was tested above
      q.dvx = vi4.x - vj4.x;
      q.dvy = D == 3 ? vi4.y - vj4.y : 0.f;
      q.dvz = vi4.z - vj4.z;
      q.tvx = q.dvx;
      q.tvy = q.dvy;
      q.tvz = q.dvz;
      if (a.w.wall && q.bj && !bi) {
        // SlipMode 2 and 3 (physics/mdbc.hpp): a wall's slip velocity for the viscosity, and
        // a dry wall weighs nothing; floating bodies keep their own velocity.
        // A floating neighbour keeps the velocity and mass set above: its wall entry is not
        // loaded at all (the pass is bound by these loads).
        if (kj != kFloating) {
          const float4 wj = __ldg(&a.w.wall[j]);
          const physics::SlipNeighbour sn = physics::slip_neighbour(
              false, vj4.x, vj4.y, vj4.z, q.mj, wj.x, wj.y, wj.z, wj.w != 0.f);
          q.tvx = vi4.x - sn.vx;
          q.tvy = D == 3 ? vi4.y - sn.vy : 0.f;
          q.tvz = vi4.z - sn.vz;
          q.mj = sn.mass;
        }
      }
      return true;
    };
    const std::uint32_t step = std::uint32_t(lanes);
    // Rows and cells farther than the support are skipped (trim), with a margin over the
    // float rounding of the cell faces and of sqrt: no candidate inside it is dropped.
    const float radius = 2.f * hf * (1.f + 1e-4f) + 1e-3f * float(a.g.size);
    auto ranges = [&](auto&& fn) {
      if (a.trim)
        for_each_range_near(a.g, a.w.start, cc, pi4.x, pi4.y, pi4.z, radius, D == 2, fn);
      else
        for_each_range(a.g, a.w.start, cc, fn);
    };
    if (bi) {
      // As cpu/interaction.cpp: DBC continuity from fluid neighbours, and for a floating-body
      // particle the fluid's force on it (its body sums them, bodies.cu).
      if (!p.mdbc || fi) {
        ranges([&](std::uint32_t b, std::uint32_t e, float sy) {
          for (std::uint32_t j = b + lane; j < e; j += step) {
            if (__ldg(&a.w.vel[j]).w < 0.f) continue;  // fluid neighbours only
            physics::PairView q;
            std::uint8_t kj;
            if (!view(j, sy, q, kj)) continue;
            if (!p.mdbc) physics::add_boundary_pair(p.pair, q, s);
            if (fi) physics::add_body_pair(p.pair, q, s);
            if (Sps && fi) {
              const physics::BodyPairTerms t =
                  physics::body_laminar_sps_terms(p.pair, q, a.w.tau[j]);
              s.acx += t.ax;
              s.acy += t.ay;
              s.acz += t.az;
            }
          }
        });
      }
    } else {
      const float dpf = float(p.dp);
      const physics::SymTensor tau_i = Sps ? a.w.tau[i] : physics::SymTensor{};
      ranges([&](std::uint32_t b, std::uint32_t e, float sy) {
        for (std::uint32_t j = b + lane; j < e; j += step) {
          physics::PairView q;
          std::uint8_t kj;
          if (!view(j, sy, q, kj)) continue;
          Rule::add(p.pair, q, s);
          if constexpr (Sps) {
            const physics::LaminarSpsTerms t =
                physics::laminar_sps_terms(p.pair, q, tau_i, a.w.tau[j]);
            s.acx += t.ax;
            s.acy += t.ay;
            s.acz += t.az;
            physics::add_strain(strain, t.strain);
          }
          if (nopen && q.bj && kj != kFloating) {
            const float4 nj = __ldg(&a.w.wall_n[j]);
            physics::no_penetration_add(q.dx, q.dy, q.dz, q.r2, nj.x, nj.y, nj.z, q.dvx, q.dvy,
                                        q.dvz, dpf, np);
          }
          // Shifting (physics/shifting.hpp; CPU: cpu/interaction.cpp): the neighbour's mass
          // as the pair terms see it (a dry SlipMode 2/3 wall weighs nothing).
          if (shift_pass)
            physics::shift_add_neighbour(sh, p.shift.mode, q.bj, kj == kFixed, q.dx, q.dy, q.dz,
                                         q.fac, q.mj, q.rhoj);
        }
      });
    }
  }
  // Sum the lanes of each group (every thread of the warp takes part).
  int on = s.ddt_on ? 1 : 0;
  for (int o = lanes / 2; o > 0; o >>= 1) {
    s.acx += __shfl_xor_sync(0xffffffffu, s.acx, o);
    s.acy += __shfl_xor_sync(0xffffffffu, s.acy, o);
    s.acz += __shfl_xor_sync(0xffffffffu, s.acz, o);
    s.arc += __shfl_xor_sync(0xffffffffu, s.arc, o);
    s.ddt_sum += __shfl_xor_sync(0xffffffffu, s.ddt_sum, o);
    s.vmax = max_keep_nan(s.vmax, __shfl_xor_sync(0xffffffffu, s.vmax, o));
    on &= __shfl_xor_sync(0xffffffffu, on, o);
    if constexpr (Sps) {
      strain.xx += __shfl_xor_sync(0xffffffffu, strain.xx, o);
      strain.xy += __shfl_xor_sync(0xffffffffu, strain.xy, o);
      strain.xz += __shfl_xor_sync(0xffffffffu, strain.xz, o);
      strain.yy += __shfl_xor_sync(0xffffffffu, strain.yy, o);
      strain.yz += __shfl_xor_sync(0xffffffffu, strain.yz, o);
      strain.zz += __shfl_xor_sync(0xffffffffu, strain.zz, o);
    }
    if (shift_pass) {
      sh.gx += __shfl_xor_sync(0xffffffffu, sh.gx, o);
      sh.gy += __shfl_xor_sync(0xffffffffu, sh.gy, o);
      sh.gz += __shfl_xor_sync(0xffffffffu, sh.gz, o);
      sh.div += __shfl_xor_sync(0xffffffffu, sh.div, o);
      sh.off |= __shfl_xor_sync(0xffffffffu, sh.off, o);
    }
    if (a.pass == 1 && a.w.nopen) {
      np.sx += __shfl_xor_sync(0xffffffffu, np.sx, o);
      np.sy += __shfl_xor_sync(0xffffffffu, np.sy, o);
      np.sz += __shfl_xor_sync(0xffffffffu, np.sz, o);
      np.cx += __shfl_xor_sync(0xffffffffu, np.cx, o);
      np.cy += __shfl_xor_sync(0xffffffffu, np.cy, o);
      np.cz += __shfl_xor_sync(0xffffffffu, np.cz, o);
    }
  }
  s.ddt_on = on != 0;
  if (valid && lane == 0) {
    if (bi) {
      a.w.ax[i] = fi ? s.acx : 0.f;
      a.w.ay[i] = fi && D == 3 ? s.acy : 0.f;
      a.w.az[i] = fi ? s.acz : 0.f;
      a.w.ar[i] = s.arc;
      // DualSPHysics: the time step from the fluid's and the floating particles' speeds, or
      // from every particle's with DtAllParticles 1.
      if (fi || p.pair.dt_all_particles) vel2 = vi4.x * vi4.x + vi4.y * vi4.y + vi4.z * vi4.z;
    } else {
      const float axi = s.acx + float(p.gx), ayi = D == 3 ? s.acy + float(p.gy) : 0.f,
                  azi = s.acz + float(p.gz);
      a.w.ax[i] = axi;
      a.w.ay[i] = ayi;
      a.w.az[i] = azi;
      a.w.ar[i] = s.density_rate();
      if (a.pass == 1 && a.w.nopen)
        a.w.nopen[i] = make_float4(physics::no_penetration_shift(np.sx, np.cx),
                                   physics::no_penetration_shift(np.sy, np.cy),
                                   physics::no_penetration_shift(np.sz, np.cz), 0.f);
      if (shift_pass) a.w.shift[i] = sh;
      if constexpr (Sps) a.w.sps_strain[a.f.id[i]] = strain;
      ace2 = axi * axi + ayi * ayi + azi * azi;
      vel2 = vi4.x * vi4.x + vi4.y * vi4.y + vi4.z * vi4.z;
    }
    vmax = s.vmax;
  }
  unsigned int* red = a.ctl->red[a.pass];
  warp_atomic_max(&red[0], vmax);
  warp_atomic_max(&red[1], ace2);
  warp_atomic_max(&red[2], vel2);
}

#ifndef WT_FAST_PAIRS
struct MdbcArgs {
  Params p;
  Grid g;
  Fields f;
  Work w;
  Static st;
  const Control* ctl;
  int lanes;  ///< threads per boundary particle: 1, 2, 4, 8, 16 or 32
  bool trim;  ///< for_each_range_near around the ghost node instead of the whole cell block
  bool force;
};

// mDBC ghost nodes (physics/mdbc.hpp; CPU: cpu/mdbc.cpp), in two kernels: the sums, then
// their solve. mdbc_sums_kernel: `lanes` threads per boundary particle (a power of two
// dividing 32), each summing every lanes-th candidate of each range, the group's sums added by
// warp shuffles (all threads of a warp take part, so no thread returns before them). The
// threads run over the boundary particles alone (Work::bound_slot, about 1 in 8 of the 2D
// flume's: one thread per particle left most warps idle), and read the neighbours' packed
// copies (one 16-byte load of position and one of density, instead of four arrays). The sums
// are physics::MdbcFloatSums: float, relative to the ghost node and to rest density, each
// distinct sum once (17 in 3D, 20 with the slip velocity), so a group's reduction shuffles 20 words
// instead of 46 and the cards whose double rate is 1/32 or 1/64 of float's (sm_75, 86, 89) do no
// double arithmetic per candidate; the neighbour distances have the float precision of the
// interaction pass (positions relative to the grid origin). The group's first lane stores
// them in Work::mdbc_sums. The double solve (Gauss-Jordan on a 4 x 4 system, indexed by its
// pivots, so in local memory) is a kernel of its own: in the same kernel its registers (186)
// set the whole loop's occupancy.
template <int D, class Kernel>
__global__ void mdbc_sums_kernel(MdbcArgs a) {
  if (!a.force && !a.ctl->active) return;  // uniform over the grid
  const int lanes = a.lanes;
  const std::int64_t t = std::int64_t(blockIdx.x) * blockDim.x + threadIdx.x;
  const int k = int(t / lanes);
  const std::uint32_t lane = std::uint32_t(t % lanes);
  const bool on = k < a.p.n_bound;
  const Kernel kernel(float(a.p.h));
  physics::MdbcFloatSums<D> sums;
  if (on) {
    const int i = int(a.w.bound_slot[k]);
    const std::uint32_t id = a.f.id[i];
    const double nx = a.st.nx[id], ny = a.st.ny[id], nz = a.st.nz[id];
    // SlipMode 2 and 3 on fixed and moving walls and on floating particles with a normal
    // (physics::mdbc_slip_applies, as on the CPU): the ghost's velocity sums too.
    const bool slip = physics::mdbc_slip_applies(a.p.slip != physics::MdbcSlip::vel0,
                                                 a.f.kind[i] == kFloating, nx, ny, nz);
    const double ax = a.f.x[i] + nx, ay = a.f.y[i] + ny, az = a.f.z[i] + nz;
    const CellCoords cc = cell_coords(a.g, a.p.two_d, ax, ay, az);
    // The ghost node relative to the grid origin, as the packed positions are.
    const float gx = float(ax - a.g.ox), gy = float(ay - a.g.oy), gz = float(az - a.g.oz);
    const float support2 = 4.f * kernel.h * kernel.h;
    const float mf = float(a.p.massfluid), rho0 = float(a.p.rho0);
    auto ranges = [&](auto&& fn) {
      // The rows and cells within the support of the ghost node, with the interaction pass's
      // margin over float rounding (in 3D the automatic grid's whole block holds about twice
      // the candidates of the trimmed rows: 121 against 58 h^3).
      const float radius = 2.f * kernel.h * (1.f + 1e-4f) + 1e-3f * float(a.g.size);
      if (a.trim)
        for_each_range_near(a.g, a.w.start, cc, gx, gy, gz, radius, D == 2, fn);
      else
        for_each_range(a.g, a.w.start, cc, fn);
    };
    ranges([&](std::uint32_t b, std::uint32_t e, float sy) {
      for (std::uint32_t j = b + lane; j < e; j += std::uint32_t(lanes)) {
        // A boundary neighbour (negative packed density) is skipped: the fluid's entries,
        // the only ones read further, are not written during the pass.
        const float rhoj = __ldg(&a.w.vel[j].w);
        if (rhoj < 0.f) continue;
        const float4 pj = __ldg(&a.w.pos[j]);
        const float rx = gx - pj.x, rz = gz - pj.z;
        const float ry = D == 3 ? gy - (pj.y + sy) : 0.f;
        const float r2 = rx * rx + ry * ry + rz * rz;
        if (r2 >= support2) continue;
        const float r = sqrtf(r2);
        const float w = kernel.w_inside(r);
        const float vol = mf / rhoj;
        sums.add(rx, ry, rz, w, kernel.f_inside(r), vol, rhoj - rho0);
        if (slip) {
          const float4 vj = __ldg(&a.w.vel[j]);
          sums.add_velocity(vol * w, vj.x, D == 3 ? vj.y : 0.f, vj.z);
        }
      }
    });
  }
  using Sums = physics::MdbcFloatSums<D>;
  const int n_sums = a.p.slip != physics::MdbcSlip::vel0 ? Sums::kWithVelocity : Sums::kSums;
  for (int o = lanes / 2; o > 0; o >>= 1)
#pragma unroll
    for (int r = 0; r < Sums::kWithVelocity; ++r)
      if (r < n_sums) sums.s[r] += __shfl_xor_sync(0xffffffffu, sums.s[r], o);
  if (!on || lane != 0) return;
    // Sum r of boundary particle k at [r n_bound + k]: the solve's threads read it coalesced.
#pragma unroll
  for (int r = 0; r < Sums::kWithVelocity; ++r)  // constant bounds: the sums stay in registers
    if (r < n_sums) a.w.mdbc_sums[std::size_t(r) * a.p.n_bound + k] = sums.s[r];
}

// The ghost-node system of each boundary particle solved (physics::MdbcSums::slip_state or
// ::density, in double), one thread per boundary particle: its density, and under SlipMode 2
// and 3 the velocity its wall shows the fluid (Work::wall). It rewrites the packed pressure
// and density of the particle (the pass runs after launch_pack).
template <int D>
__global__ void mdbc_solve_kernel(MdbcArgs a) {
  if (!a.force && !a.ctl->active) return;  // uniform over the grid
  const int k = int(blockIdx.x) * blockDim.x + int(threadIdx.x);
  if (k >= a.p.n_bound) return;
  const int i = int(a.w.bound_slot[k]);
  const std::uint32_t id = a.f.id[i];
  const double nx = a.st.nx[id], ny = a.st.ny[id], nz = a.st.nz[id];
  const bool slip = physics::mdbc_slip_applies(a.p.slip != physics::MdbcSlip::vel0,
                                               a.f.kind[i] == kFloating, nx, ny, nz);
  using Sums = physics::MdbcFloatSums<D>;
  const int n_sums = a.p.slip != physics::MdbcSlip::vel0 ? Sums::kWithVelocity : Sums::kSums;
  Sums sums;
#pragma unroll
  for (int r = 0; r < Sums::kWithVelocity; ++r)
    if (r < n_sums) sums.s[r] = a.w.mdbc_sums[std::size_t(r) * a.p.n_bound + k];
  const physics::MdbcSums<D> total = sums.to_sums(a.p.rho0);
  if (a.w.wall_n) a.w.wall_n[i] = make_float4(float(nx), float(ny), float(nz), 0.f);
  double rho = 0.0;
  if (slip) {
    const physics::WallSlipState ws =
        total.slip_state(a.p.slip, nx, ny, nz, double(a.f.vx[i]), double(a.f.vy[i]),
                         double(a.f.vz[i]), a.p.gx, a.p.gy, a.p.gz, a.p.rho0, a.p.c0, a.p.dp);
    // A floating particle shows the fluid its own velocity and mass (physics::slip_neighbour).
    a.w.wall[i] = a.f.kind[i] == kFloating
                      ? make_float4(a.f.vx[i], a.f.vy[i], a.f.vz[i], 1.f)
                      : make_float4(float(ws.tx), float(ws.ty), float(ws.tz), ws.wet ? 1.f : 0.f);
    rho = ws.rho;
  } else {
    if (a.w.wall) a.w.wall[i] = make_float4(a.f.vx[i], a.f.vy[i], a.f.vz[i], 1.f);
    if (!total.density(nx, ny, nz, a.p.rho0, rho)) return;
  }
  const float rf = float(rho);
  a.f.rho[i] = rf;
  // The packed copies as launch_pack writes them (boundaries: negative density).
  const physics::TaitEos<double> eos(a.p.rho0, a.p.c0, a.p.gamma, a.p.b);
  a.w.pos[i].w = float(eos.pressure(double(rf)));
  a.w.vel[i].w = -rf;
}
#endif

}  // namespace

#ifndef WT_FAST_PAIRS
void launch_pack(const Params& p, const Grid& g, Fields f, Work w, const Control* ctl, bool force,
                 cudaStream_t s) {
  if (p.n == 0) return;
  pack_kernel<<<blocks(p.n, 256), 256, 0, s>>>(PackArgs{p, g, f, w, ctl, force});
  WT_CUDA_LAUNCH("pack_kernel");
}

#endif

#ifdef WT_FAST_PAIRS
void launch_interact_fast(const Params& p, const Grid& g, Fields f, Work w, Control* ctl, int pass,
                          int block, int lanes, bool trim, bool force, cudaStream_t s) {
#else
void launch_interact(const Params& p, const Grid& g, Fields f, Work w, Control* ctl, int pass,
                     int block, int lanes, bool trim, bool force, cudaStream_t s) {
#endif
  if (p.n == 0) return;
  const InteractArgs args{p, g, f, w, ctl, pass, lanes, trim, force};
  const int grid = int((std::int64_t(p.n) * lanes + block - 1) / block);
  auto launch = [&](auto sps, auto rule) {
    constexpr bool S = decltype(sps)::value;
    using R = decltype(rule);
    if (p.two_d) {
      if (p.wendland)
        interact_kernel<2, physics::WendlandC2<2, float>, S, R><<<grid, block, 0, s>>>(args);
      else
        interact_kernel<2, physics::CubicSpline<2, float>, S, R><<<grid, block, 0, s>>>(args);
    } else {
      if (p.wendland)
        interact_kernel<3, physics::WendlandC2<3, float>, S, R><<<grid, block, 0, s>>>(args);
      else
        interact_kernel<3, physics::CubicSpline<3, float>, S, R><<<grid, block, 0, s>>>(args);
    }
  };
  using physics::DiffusionMode;
  // Fourtakas's hydrostatic term in its series form for every pair where it is exact to float
  // precision over the whole support (|dz| < 2h: |ddtgz| 2h below kSeriesLimit, with a margin),
  // as the CPU's list loop does (cpu/interaction.cpp); pow otherwise.
  const bool series = std::fabs(double(p.pair.diff.ddtgz)) * 2.0 * p.h * 1.001 <
                      physics::DensityDiffusionEval<float>::kSeriesLimit;
  if (w.tau) {
    launch(std::true_type{}, RuntimeRule{});
  } else {
    const std::false_type av;
    switch (p.pair.ddt) {
      case DiffusionMode::none:
        launch(av, FixedRule<DiffusionMode::none, false, false>{});
        break;
      case DiffusionMode::molteni:
        if (p.pair.mdbc)
          launch(av, FixedRule<DiffusionMode::molteni, true, false>{});
        else
          launch(av, FixedRule<DiffusionMode::molteni, false, false>{});
        break;
      case DiffusionMode::fourtakas:
        if (series)
          launch(av, FixedRule<DiffusionMode::fourtakas, false, true>{});
        else
          launch(av, FixedRule<DiffusionMode::fourtakas, false, false>{});
        break;
      case DiffusionMode::fourtakas_full:
        if (series)
          launch(av, FixedRule<DiffusionMode::fourtakas_full, false, true>{});
        else
          launch(av, FixedRule<DiffusionMode::fourtakas_full, false, false>{});
        break;
    }
  }
  WT_CUDA_LAUNCH("interact_kernel");
}

#ifndef WT_FAST_PAIRS
void launch_mdbc(const Params& p, const Grid& g, Fields f, Work w, Static st, const Control* ctl,
                 int lanes, bool trim, bool force, cudaStream_t s) {
  if (!p.mdbc || p.n_bound == 0) return;
  const MdbcArgs args{p, g, f, w, st, ctl, lanes, trim, force};
  const int grid = int((std::int64_t(p.n_bound) * lanes + 127) / 128);
  if (p.two_d) {
    if (p.wendland)
      mdbc_sums_kernel<2, physics::WendlandC2<2, float>><<<grid, 128, 0, s>>>(args);
    else
      mdbc_sums_kernel<2, physics::CubicSpline<2, float>><<<grid, 128, 0, s>>>(args);
  } else {
    if (p.wendland)
      mdbc_sums_kernel<3, physics::WendlandC2<3, float>><<<grid, 128, 0, s>>>(args);
    else
      mdbc_sums_kernel<3, physics::CubicSpline<3, float>><<<grid, 128, 0, s>>>(args);
  }
  WT_CUDA_LAUNCH("mdbc_sums_kernel");
  if (p.two_d)
    mdbc_solve_kernel<2><<<blocks(p.n_bound, 128), 128, 0, s>>>(args);
  else
    mdbc_solve_kernel<3><<<blocks(p.n_bound, 128), 128, 0, s>>>(args);
  WT_CUDA_LAUNCH("mdbc_solve_kernel");
}
#endif

}  // namespace wavetank::solver::cuda
