// Cell sort on the device (DESIGN.md step 2): a stable counting sort of the particles by
// cell (the grid of cell_list.hpp: x fastest, then y, then z; the same clamping as
// CellGrid::coords), then a gather of every reordered array (and of each boundary particle's
// new index, Work::bound_slot). Excluded particles get the key ncells and end up last.
//  1. keys: the cell of each particle, counted per cell (one atomic add each);
//  2. the cell starts: an exclusive scan of the counts (CUB DeviceScan), which is the CSR
//     start array itself;
//  3. scatter: each particle takes a slot of its cell (an atomic decrement of the count, which
//     leaves the counts at zero for the next step);
//  4. each cell's slots in ascending old index (an insertion sort per cell: a few particles
//     each), so that the order is that of a stable sort and does not depend on the atomics;
//  5. gather.
// CudaOptions::counting_sort = false runs a radix sort instead, for comparison: keys,
// CUB DeviceRadixSort::SortPairs over the key bits in use, the starts by a binary search per
// cell, gather; the same order (both are stable sorts by cell), so the same run.
// Why the counting sort: CUB's onesweep radix sort of the 2D flume's 80,000 keys over 17 bits
// ran as three passes of ten thread blocks each, 40 of the step's ~250 microseconds (Nsight
// Compute on an H200, bench/RESULTS.md); the counting sort needs one pass over the particles.
// Source: the sorted-cell layout of DualSPHysics (Dominguez et al. 2011, CPC 182); the
// counting sort of particle codes (Green 2010, "Particle Simulation using CUDA", NVIDIA);
// CUB DeviceScan (Merrill & Garland 2016, single-pass prefix scan with decoupled look-back).
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_scan.cuh>

#include "cuda/device_data.cuh"
#include "cuda/grid.cuh"

namespace wavetank::solver::cuda {

namespace {

struct KeyArgs {
  int n;
  Grid g;
  bool two_d;
  Fields f;
  std::uint32_t* key;
  std::uint32_t* count;  ///< null: no counts (the radix sort)
};

__global__ void keys_kernel(KeyArgs a) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n) return;
  const std::uint32_t k = a.f.kind[i] == kExcluded
                              ? a.g.ncells
                              : cell_index(a.g, a.two_d, a.f.x[i], a.f.y[i], a.f.z[i]);
  a.key[i] = k;
  if (a.count) atomicAdd(&a.count[k], 1u);
}

struct ScatterArgs {
  int n;
  const std::uint32_t* key;
  const std::uint32_t* start;
  std::uint32_t* count;
  std::uint32_t* perm;
};

__global__ void scatter_kernel(ScatterArgs a) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n) return;
  const std::uint32_t k = a.key[i];
  const std::uint32_t slot = a.start[k] + atomicSub(&a.count[k], 1u) - 1u;
  a.perm[slot] = std::uint32_t(i);
}

struct CellOrderArgs {
  std::uint32_t ncells;
  const std::uint32_t* start;
  std::uint32_t* perm;
};

// One thread per real cell (the excluded particles' sentinel cell is left in slot order: they
// are never neighbours and are not part of the state the host reads back). Up to kLocal
// particles sort in registers; a fuller cell sorts in place.
__global__ void cell_order_kernel(CellOrderArgs a) {
  const std::uint32_t c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c >= a.ncells) return;
  const std::uint32_t b = a.start[c], e = a.start[c + 1];
  if (e - b < 2) return;
  constexpr std::uint32_t kLocal = 32;
  if (e - b <= kLocal) {
    std::uint32_t v[kLocal];
    const std::uint32_t m = e - b;
    for (std::uint32_t k = 0; k < m; ++k) {
      const std::uint32_t x = a.perm[b + k];
      std::uint32_t j = k;
      for (; j > 0 && v[j - 1] > x; --j) v[j] = v[j - 1];
      v[j] = x;
    }
    for (std::uint32_t k = 0; k < m; ++k) a.perm[b + k] = v[k];
    return;
  }
  for (std::uint32_t k = b + 1; k < e; ++k) {
    const std::uint32_t x = a.perm[k];
    std::uint32_t j = k;
    for (; j > b && a.perm[j - 1] > x; --j) a.perm[j] = a.perm[j - 1];
    a.perm[j] = x;
  }
}

struct StartArgs {
  int n;
  std::uint32_t ncells;  ///< real cells; the sentinel is ncells, start has ncells + 2 entries
  const std::uint32_t* cell;
  std::uint32_t* start;
};

// The radix sort's starts: start[c] = first sorted index whose cell is >= c, for
// c = 0 .. ncells + 1, one thread per cell, a lower-bound binary search in the sorted cells.
__global__ void starts_kernel(StartArgs a) {
  const std::uint32_t c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c > a.ncells + 1) return;
  std::uint32_t lo = 0, hi = std::uint32_t(a.n);
  while (lo < hi) {
    const std::uint32_t mid = (lo + hi) / 2;
    if (a.cell[mid] < c)
      lo = mid + 1;
    else
      hi = mid;
  }
  a.start[c] = lo;
}

struct GatherArgs {
  int n;
  Fields from, to;
  const std::uint32_t* perm;
  const std::uint32_t* key;        ///< cell of each unsorted particle
  std::uint32_t* cell;             ///< cell of each sorted particle
  const std::int32_t* bound_rank;  ///< by id (Params::bound_rank)
  std::uint32_t* bound_slot;       ///< Work::bound_slot
};

__global__ void gather_kernel(GatherArgs a) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n) return;
  const std::uint32_t k = a.perm[i];
  a.cell[i] = a.key[k];
  a.to.x[i] = a.from.x[k];
  a.to.y[i] = a.from.y[k];
  a.to.z[i] = a.from.z[k];
  a.to.vx[i] = a.from.vx[k];
  a.to.vy[i] = a.from.vy[k];
  a.to.vz[i] = a.from.vz[k];
  a.to.rho[i] = a.from.rho[k];
  const std::uint32_t id = a.from.id[k];
  a.to.id[i] = id;
  a.to.kind[i] = a.from.kind[k];
  const std::int32_t r = a.bound_rank[id];
  if (r >= 0) a.bound_slot[r] = std::uint32_t(i);
}

int blocks(std::int64_t n, int b) { return int((n + b - 1) / b); }

}  // namespace

std::size_t sort_temp_bytes(const SortPlan& plan, int n, std::uint32_t ncells) {
  std::size_t bytes = 0;
  if (plan.counting)
    WT_CUDA(cub::DeviceScan::ExclusiveSum(nullptr, bytes,
                                          static_cast<const std::uint32_t*>(nullptr),
                                          static_cast<std::uint32_t*>(nullptr), int(ncells) + 2));
  else
    WT_CUDA(cub::DeviceRadixSort::SortPairs(
        nullptr, bytes, static_cast<const std::uint32_t*>(nullptr),
        static_cast<std::uint32_t*>(nullptr), static_cast<const std::uint32_t*>(nullptr),
        static_cast<std::uint32_t*>(nullptr), n, 0, plan.key_bits));
  return bytes;
}

void launch_sort(const Params& p, const Grid& g, Fields from, Fields to, Work w,
                 const SortPlan& plan, cudaStream_t s) {
  const int n = p.n;
  if (n == 0) return;
  keys_kernel<<<blocks(n, 256), 256, 0, s>>>(
      KeyArgs{n, g, p.two_d, from, w.key, plan.counting ? w.count : nullptr});
  WT_CUDA_LAUNCH("keys_kernel");
  std::size_t bytes = plan.temp_bytes;  // CUB takes the size by reference
  if (plan.counting) {
    // count[ncells + 1] stays 0: start[ncells + 1] = n.
    WT_CUDA(
        cub::DeviceScan::ExclusiveSum(plan.temp, bytes, w.count, w.start, int(g.ncells) + 2, s));
    scatter_kernel<<<blocks(n, 256), 256, 0, s>>>(ScatterArgs{n, w.key, w.start, w.count, w.perm});
    WT_CUDA_LAUNCH("scatter_kernel");
    cell_order_kernel<<<blocks(g.ncells, 128), 128, 0, s>>>(
        CellOrderArgs{g.ncells, w.start, w.perm});
    WT_CUDA_LAUNCH("cell_order_kernel");
  } else {
    WT_CUDA(cub::DeviceRadixSort::SortPairs(plan.temp, bytes, w.key, w.cell, w.iota, w.perm, n, 0,
                                            plan.key_bits, s));
    starts_kernel<<<blocks(std::int64_t(g.ncells) + 2, 256), 256, 0, s>>>(
        StartArgs{n, g.ncells, w.cell, w.start});
    WT_CUDA_LAUNCH("starts_kernel");
  }
  gather_kernel<<<blocks(n, 256), 256, 0, s>>>(
      GatherArgs{n, from, to, w.perm, w.key, w.cell, p.bound_rank, w.bound_slot});
  WT_CUDA_LAUNCH("gather_kernel");
}

}  // namespace wavetank::solver::cuda
