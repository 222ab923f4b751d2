// Gauges on the device, after every step (the definitions of gauges.hpp / gauges.cpp, which
// follow DualSPHysics's JGaugeSwl, JGaugeVelocity and JGaugeMaxZ):
//  - per point of a swl line or velocity probe, the Shepard sums sum_j W V_j and
//    sum_j W V_j u_j over fluid within 2h, with the double-precision kernel evaluators;
//  - per swl gauge, the mass M = m sum W V along the line and the free surface where M falls
//    below the threshold, interpolated between the last point above and the first below;
//  - per maxz gauge, the highest fluid particle within 2h horizontally (an atomicMax on
//    order-preserving bits of the double z);
//  - the peaks of the output interval (max eta, max speed).
#include "cuda/device_data.cuh"
#include "cuda/grid.cuh"
#include "wavetank/solver/physics/kernels.hpp"

namespace wavetank::solver::cuda {

namespace {

int blocks(int n, int b) { return (n + b - 1) / b; }

constexpr unsigned long long kSign = 0x8000000000000000ull;

__device__ unsigned long long ordered(double v) {
  const auto b = static_cast<unsigned long long>(__double_as_longlong(v));
  return (b & kSign) ? ~b : (b | kSign);
}
__device__ double unordered(unsigned long long o) {
  const unsigned long long b = (o & kSign) ? (o & ~kSign) : ~o;
  return __longlong_as_double(static_cast<long long>(b));
}

struct GaugeArgs {
  Params p;
  Grid g;
  Fields f;
  Work w;
  Gauges gs;
  const Control* ctl;
  bool force;
  bool update_peak;
};

__global__ void gauge_reset_kernel(GaugeArgs a) {
  if (!a.force && !a.ctl->active) return;
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= a.gs.n) return;
  a.gs.zmax[k] = ordered(a.gs.line[3 * k + 1]);
}

template <int D, class Kernel>
__global__ void gauge_sums_kernel(GaugeArgs a) {
  if (!a.force && !a.ctl->active) return;
  const int q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q >= a.gs.n_points) return;
  const Kernel kernel(a.p.h);
  const double px = a.gs.points[3 * q], py = a.gs.points[3 * q + 1], pz = a.gs.points[3 * q + 2];
  const double m = a.p.massfluid;
  double sw = 0.0, su = 0.0, sv = 0.0, sz = 0.0;
  const CellCoords cc = cell_coords(a.g, a.p.two_d, px, py, pz);
  for_each_range(a.g, a.w.start, cc, [&](std::uint32_t b, std::uint32_t e, float sy) {
    for (std::uint32_t j = b; j < e; ++j) {
      if (a.f.kind[j] != kFluid) continue;
      const double dx = px - a.f.x[j], dz = pz - a.f.z[j];
      const double dy = D == 2 ? 0.0 : py - (a.f.y[j] + double(sy));
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= a.p.support2) continue;
      const double wv = kernel.w(sqrt(r2)) * m / double(a.f.rho[j]);
      sw += wv;
      su += wv * double(a.f.vx[j]);
      sv += wv * double(a.f.vy[j]);
      sz += wv * double(a.f.vz[j]);
    }
  });
  double* s = a.gs.sums + 4 * q;
  s[0] = sw;
  s[1] = su;
  s[2] = sv;
  s[3] = sz;
}

__global__ void gauge_maxz_kernel(GaugeArgs a) {
  if (!a.force && !a.ctl->active) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.p.n || a.f.kind[i] != kFluid) return;
  for (int k = 0; k < a.gs.n; ++k) {
    if (a.gs.type[k] != 2) continue;
    const double* p0 = a.gs.points + 3 * a.gs.first[k];
    const double dx = a.f.x[i] - p0[0], dy = a.p.two_d ? 0.0 : a.f.y[i] - p0[1];
    if (dx * dx + dy * dy <= a.gs.limit[k]) atomicMax(&a.gs.zmax[k], ordered(a.f.z[i]));
  }
}

__global__ void gauge_finish_kernel(GaugeArgs a) {
  if (!a.force && !a.ctl->active) return;
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= a.gs.n) return;
  double* v = a.gs.value + 3 * k;
  const int b = a.gs.first[k], e = a.gs.first[k + 1];
  double peak_candidate = 0.0;
  if (a.gs.type[k] == 0) {
    const double m = a.p.massfluid, limit = a.gs.limit[k];
    const double dirz = a.gs.line[3 * k], z0 = a.gs.line[3 * k + 1], z2 = a.gs.line[3 * k + 2];
    double mpre = 0.0;
    double eta = 0.0;
    bool found = false;
    for (int q = b; q < e && !found; ++q) {
      const double mass = a.gs.sums[4 * q] * m;
      if (mass > limit) mpre = mass;
      if (mass < limit && mpre > 0.0) {
        const double f = (limit - mpre) / (mass - mpre) - 1.0;
        eta = a.gs.points[3 * q + 2] + dirz * f;
        found = true;
      }
    }
    if (!found) eta = mpre > 0.0 ? z2 : z0;
    v[0] = 0.0;
    v[1] = 0.0;
    v[2] = eta;
    peak_candidate = eta;
  } else if (a.gs.type[k] == 1) {
    const double* s = a.gs.sums + 4 * b;
    if (s[0] > 0.0) {
      v[0] = s[1] / s[0];
      v[1] = s[2] / s[0];
      v[2] = s[3] / s[0];
    } else {
      v[0] = v[1] = v[2] = 0.0;
    }
    peak_candidate = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  } else {
    v[0] = 0.0;
    v[1] = 0.0;
    v[2] = unordered(a.gs.zmax[k]);
    peak_candidate = v[2];
  }
  if (a.update_peak && peak_candidate > a.gs.peak[k]) a.gs.peak[k] = peak_candidate;
}

}  // namespace

void launch_gauges(const Params& p, const Grid& g, Fields f, Work w, Gauges gs, const Control* ctl,
                   bool force, bool update_peak, cudaStream_t s) {
  if (gs.n == 0) return;
  const GaugeArgs a{p, g, f, w, gs, ctl, force, update_peak};
  gauge_reset_kernel<<<blocks(gs.n, 64), 64, 0, s>>>(a);
  WT_CUDA_LAUNCH("gauge_reset_kernel");
  if (gs.n_points > 0) {
    const int gr = blocks(gs.n_points, 64);
    if (p.two_d) {
      if (p.wendland)
        gauge_sums_kernel<2, physics::WendlandC2<2, double>><<<gr, 64, 0, s>>>(a);
      else
        gauge_sums_kernel<2, physics::CubicSpline<2, double>><<<gr, 64, 0, s>>>(a);
    } else {
      if (p.wendland)
        gauge_sums_kernel<3, physics::WendlandC2<3, double>><<<gr, 64, 0, s>>>(a);
      else
        gauge_sums_kernel<3, physics::CubicSpline<3, double>><<<gr, 64, 0, s>>>(a);
    }
    WT_CUDA_LAUNCH("gauge_sums_kernel");
  }
  if (p.n > 0 && gs.n_maxz > 0) {
    gauge_maxz_kernel<<<blocks(p.n, 256), 256, 0, s>>>(a);
    WT_CUDA_LAUNCH("gauge_maxz_kernel");
  }
  gauge_finish_kernel<<<blocks(gs.n, 64), 64, 0, s>>>(a);
  WT_CUDA_LAUNCH("gauge_finish_kernel");
}

}  // namespace wavetank::solver::cuda
