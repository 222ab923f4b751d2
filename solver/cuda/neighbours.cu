// The step's neighbour list on the device (CudaOptions::neighbour_list): once a step, after the
// first pack, each particle's candidates within 2h + skin are written out in the order of the
// cell sweep, so that both interaction passes of the symplectic step read a compact list
// instead of sweeping the cell block, where about 40 % of the 3D candidates lie outside the
// support and idle their warp's lanes (bench/RESULTS.md, the roofline of the 3D step). The
// passes still test r < 2h on every entry, so they sum the same pairs in the same order as
// the sweep; the corrector's pass sweeps the cells instead if a particle moved half the skin
// since the list's positions (Control::list_disp2, the second pack's check).
// Layout: entry k of particle i at nlist[k n + i], so that the threads of a warp (consecutive
// particles) read consecutive words; a particle with more entries than nlist_cap keeps only
// its count and sweeps the cells in its passes, and the host grows the list after the batch.
// Source: the Verlet list (Verlet 1967, Phys. Rev. 159; Allen & Tildesley, Computer Simulation
// of Liquids, 2nd ed., sec. 5.3), on GPUs as in HOOMD-blue's (Anderson, Lorenz & Travesset
// 2008, J. Comput. Phys. 227) column-major list of one thread per particle.
#include "cuda/device_data.cuh"
#include "cuda/grid.cuh"

namespace wavetank::solver::cuda {

namespace {

struct BuildArgs {
  Params p;
  Grid g;
  Fields f;
  Work w;
  Control* ctl;
  bool trim;
  bool force;
};

template <int D>
__global__ void build_list_kernel(BuildArgs a) {
  if (!a.force && !a.ctl->active) return;  // uniform over the grid
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  const Params& p = a.p;
  std::uint32_t m = 0;
  if (i < p.n && a.f.kind[i] != kExcluded) {
    const float4 pi4 = a.w.pos[i];
    const bool bi = a.w.vel[i].w < 0.f;
    // An mDBC wall takes nothing from its neighbours in the pass (its density is the ghost
    // node's), so it lists none; a DBC or floating boundary particle lists fluid ones only.
    if (!(bi && p.mdbc && a.f.kind[i] != kFloating)) {
      const float rl = a.w.list_radius, rl2 = rl * rl;
      // The interaction pass's margin over float rounding of the cell faces and of sqrt.
      const float radius = rl * (1.f + 1e-4f) + 1e-3f * float(a.g.size);
      const CellCoords cc = cell_of_index(a.g, a.w.cell[i]);
      const std::uint32_t n = std::uint32_t(p.n), cap = a.w.nlist_cap;
      std::uint32_t* out = a.w.nlist + i;
      auto rows = [&](std::uint32_t b, std::uint32_t e, float sy) {
        const std::uint32_t image = sy == 0.f ? 0u : (sy > 0.f ? kImagePlus : kImageMinus);
        for (std::uint32_t j = b; j < e; ++j) {
          if (j == std::uint32_t(i) && image == 0u) continue;
          if (bi && __ldg(&a.w.vel[j]).w < 0.f) continue;
          const float4 pj = __ldg(&a.w.pos[j]);
          const float dx = pi4.x - pj.x, dz = pi4.z - pj.z;
          const float dy = D == 3 ? pi4.y - (pj.y + sy) : 0.f;
          if (dx * dx + dy * dy + dz * dz >= rl2) continue;
          if (m < cap) out[std::size_t(m) * n] = j | (image << kImageBits);
          ++m;
        }
      };
      if (a.trim)
        for_each_range_near(a.g, a.w.start, cc, pi4.x, pi4.y, pi4.z, radius, D == 2, rows);
      else
        for_each_range(a.g, a.w.start, cc, rows);
    }
  }
  if (i < a.p.n) a.w.ncount[i] = m;
  // The batch's largest count, for the host's capacity (one atomic per warp).
  for (int o = 16; o > 0; o >>= 1) {
    const std::uint32_t other = __shfl_xor_sync(0xffffffffu, m, o);
    m = other > m ? other : m;
  }
  if ((threadIdx.x & 31u) == 0u && m > 0u) atomicMax(&a.ctl->list_max, m);
}

int blocks(int n, int b) { return (n + b - 1) / b; }

}  // namespace

void launch_build_list(const Params& p, const Grid& g, Fields f, Work w, Control* ctl, bool trim,
                       bool force, cudaStream_t s) {
  if (p.n == 0 || w.nlist == nullptr) return;
  const BuildArgs args{p, g, f, w, ctl, trim, force};
  if (p.two_d)
    build_list_kernel<2><<<blocks(p.n, 128), 128, 0, s>>>(args);
  else
    build_list_kernel<3><<<blocks(p.n, 128), 128, 0, s>>>(args);
  WT_CUDA_LAUNCH("build_list_kernel");
}

}  // namespace wavetank::solver::cuda
