// Cell sort on the device (DESIGN.md step 2): the cell of each particle (the grid of
// cell_list.hpp: x fastest, then y, then z; the same clamping as CellGrid::coords), a CUB
// radix sort of (cell, index) pairs over the key bits in use, a gather of every reordered
// array (and of each boundary particle's new index, Work::bound_slot), and the CSR cell starts.
// Excluded particles get the key ncells and end up last. Source: the sorted-cell layout of
// DualSPHysics (Dominguez et al. 2011, CPC 182); CUB DeviceRadixSort (Merrill & Grimshaw 2011,
// "High performance and scalable radix sorting").
#include <cub/device/device_radix_sort.cuh>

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
};

__global__ void keys_kernel(KeyArgs a) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n) return;
  if (a.f.kind[i] == kExcluded) {
    a.key[i] = a.g.ncells;
    return;
  }
  a.key[i] = cell_index(a.g, a.two_d, a.f.x[i], a.f.y[i], a.f.z[i]);
}

struct GatherArgs {
  int n;
  Fields from, to;
  const std::uint32_t* perm;
  const std::int32_t* bound_rank;  ///< by id (Params::bound_rank)
  std::uint32_t* bound_slot;       ///< Work::bound_slot
};

__global__ void gather_kernel(GatherArgs a) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n) return;
  const std::uint32_t k = a.perm[i];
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

struct StartArgs {
  int n;
  std::uint32_t ncells;  ///< real cells; the sentinel is ncells, start has ncells + 2 entries
  const std::uint32_t* cell;
  std::uint32_t* start;
};

// start[c] = first sorted index whose cell is >= c, for c = 0 .. ncells + 1: one thread per
// cell, a lower-bound binary search in the sorted cells (no serial runs over empty cells).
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

int blocks(int n, int b) { return (n + b - 1) / b; }

}  // namespace

std::size_t sort_temp_bytes(int n, int key_bits) {
  std::size_t bytes = 0;
  WT_CUDA(cub::DeviceRadixSort::SortPairs(
      nullptr, bytes, static_cast<const std::uint32_t*>(nullptr),
      static_cast<std::uint32_t*>(nullptr), static_cast<const std::uint32_t*>(nullptr),
      static_cast<std::uint32_t*>(nullptr), n, 0, key_bits));
  return bytes;
}

void launch_sort(const Params& p, const Grid& g, Fields from, Fields to, Work w, void* temp,
                 std::size_t temp_bytes, int key_bits, cudaStream_t s) {
  const int n = p.n;
  if (n == 0) return;
  keys_kernel<<<blocks(n, 256), 256, 0, s>>>(KeyArgs{n, g, p.two_d, from, w.key});
  WT_CUDA_LAUNCH("keys_kernel");
  WT_CUDA(cub::DeviceRadixSort::SortPairs(temp, temp_bytes, w.key, w.cell, w.iota, w.perm, n, 0,
                                          key_bits, s));
  gather_kernel<<<blocks(n, 256), 256, 0, s>>>(
      GatherArgs{n, from, to, w.perm, p.bound_rank, w.bound_slot});
  WT_CUDA_LAUNCH("gather_kernel");
  starts_kernel<<<blocks(int(g.ncells) + 2, 256), 256, 0, s>>>(
      StartArgs{n, g.ncells, w.cell, w.start});
  WT_CUDA_LAUNCH("starts_kernel");
}

}  // namespace wavetank::solver::cuda
