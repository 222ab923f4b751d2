// Periodic y on the device (DualSPHysics's YPeriodicInc*; CPU: Simulation::wrap_periodic):
// after the corrector, a fluid particle that left the period [oy, oy + period_y) re-enters
// from the other side. Its neighbours across the seam come from the wrapped cell rows of the
// search (grid.cuh, range_trim.hpp), which carry the image's shift.
#include <cmath>

#include "cuda/device_data.cuh"

namespace wavetank::solver::cuda {

namespace {

__global__ void wrap_periodic_kernel(int n, double oy, double period, Fields f,
                                     const Control* ctl) {
  if (!ctl->active) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n || f.kind[i] != kFluid) return;
  const double q = (f.y[i] - oy) / period;
  if (q < 0.0 || q >= 1.0) f.y[i] -= period * floor(q);
}

}  // namespace

void launch_wrap_periodic(const Params& p, const Grid& g, Fields f, const Control* ctl,
                          cudaStream_t s) {
  if (!(g.period_y > 0.0) || p.n == 0) return;
  wrap_periodic_kernel<<<(p.n + 255) / 256, 256, 0, s>>>(p.n, g.oy, g.period_y, f, ctl);
  WT_CUDA_LAUNCH("wrap_periodic_kernel");
}

}  // namespace wavetank::solver::cuda
