// Floating rigid bodies on the device (DESIGN.md step 5), the CUDA twin of
// bodies/floating.cpp's reduce / predictor / corrector / place, with the same formulas
// (physics/rigid_body.hpp):
//  - slots: the sorted index of every body particle by id (the sort permutes particles each
//    step; a body's particles are visited in id order, whatever the cell order);
//  - bodies: one block per body sums F = sum m_p a_p and M = sum (x_p - c) x m_p a_p in
//    double over its particles in a fixed order (each thread a fixed stride of the id list,
//    then a shared-memory tree): no float atomics, the same sums on every replay; thread 0
//    then takes the body's predictor (pass 0, from t) or corrector (pass 1, at t + dt/2) step
//    with dt from the device's control block, as FloatingBodies does (FtPause included), or
//    a Verlet step's (pass 2: FloatingBodies::verlet_step, the corrector's update from t on
//    the loads of the step's one pass, as DualSPHysics's ComputeStep_Ver runs
//    RunFloating(dt, false));
//  - place: x_p = c + R r_p, v_p = V + omega x R r_p, mDBC normals n_p = R n_p0.
// Mooring lines: their loads (BodyData::moor, written by the host node of cuda/moorings.cu)
// are added to the fluid's and the weight, as in FloatingBodies::accelerations.
#include "cuda/device_data.cuh"

namespace wavetank::solver::cuda {

namespace {

using physics::V3;

constexpr int kBodyBlock = 256;

int blocks(int n, int b) { return (n + b - 1) / b; }

struct SlotArgs {
  int n;
  BodyData b;
  Fields f;
  const Control* ctl;
  bool force;
};

__global__ void slot_kernel(SlotArgs a) {
  if (!a.force && !a.ctl->active) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n || a.f.kind[i] != kFloating) return;
  a.b.slot[a.f.id[i]] = std::uint32_t(i);
}

struct BodyArgs {
  BodyData b;
  Fields f;
  Work w;
  const Control* ctl;
  int pass;
};

__global__ void body_kernel(BodyArgs a) {
  if (!a.ctl->active) return;
  BodyDev& B = a.b.body[blockIdx.x];
  __shared__ double sh[6][kBodyBlock];
  // The stage's centre: t (pass 0 and Verlet's 2) or t + dt/2 (pass 1).
  const V3 c = B.s.centre;
  const double mp = B.particle_mass;
  V3 f{}, m{};
  for (int e = B.first + int(threadIdx.x); e < B.first + B.count; e += kBodyBlock) {
    const std::uint32_t i = a.b.slot[a.b.id[e]];
    const V3 fp{mp * double(a.w.ax[i]), mp * double(a.w.ay[i]), mp * double(a.w.az[i])};
    const V3 r{a.f.x[i] - c.x, a.f.y[i] - c.y, a.f.z[i] - c.z};
    f = physics::add(f, fp);
    m = physics::add(m, physics::cross(r, fp));
  }
  const int t = int(threadIdx.x);
  sh[0][t] = f.x;
  sh[1][t] = f.y;
  sh[2][t] = f.z;
  sh[3][t] = m.x;
  sh[4][t] = m.y;
  sh[5][t] = m.z;
  __syncthreads();
  for (int s = kBodyBlock / 2; s > 0; s >>= 1) {
    if (t < s)
      for (int k = 0; k < 6; ++k) sh[k][t] += sh[k][t + s];
    __syncthreads();
  }
  if (t != 0) return;
  B.force = {sh[0][0], sh[1][0], sh[2][0]};
  B.moment = {sh[3][0], sh[4][0], sh[5][0]};
  // FloatingBodies::predictor / corrector / verlet_step.
  const double dt = a.ctl->dt;
  if (a.pass != 1) B.s0 = B.s;
  const double ts = a.pass == 0 ? a.ctl->t : a.ctl->t + 0.5 * dt;
  if (ts < a.b.ft_pause) {
    physics::RigidState s = B.s0;
    s.velocity = s.omega = V3{};
    B.s = s;
    return;
  }
  const V3 weight = physics::scale(B.mass, V3{a.b.gx, a.b.gy, a.b.gz});
  // The lines' load (cuda/moorings.cuh): at t in the predictor, in the corrector (and Verlet's
  // step) the mean of t and t + dt, added as FloatingBodies::accelerations adds it.
  const int stage = a.pass == 0 ? 0 : 1;
  V3 fm{}, mm{};
  if (a.b.moor) {
    fm = a.b.moor[blockIdx.x].force[stage];
    mm = a.b.moor[blockIdx.x].moment[stage];
  }
  V3 acc, alpha;
  physics::rigid_accelerations(B.mass, B.inertia, B.dof, a.pass == 0 ? B.s0 : B.s,
                               physics::add(physics::add(B.force, weight), fm),
                               physics::add(B.moment, mm), acc, alpha);
  B.s = a.pass == 0 ? physics::rigid_predictor(B.s0, acc, alpha, dt)
                    : physics::rigid_corrector(B.s0, acc, alpha, dt);
}

__global__ void place_kernel(BodyArgs a) {
  if (!a.ctl->active) return;
  const int e = blockIdx.x * blockDim.x + threadIdx.x;
  if (e >= a.b.n_entries) return;
  const BodyDev& B = a.b.body[a.b.owner[e]];
  const std::uint32_t id = a.b.id[e], i = a.b.slot[id];
  const physics::M3 R = physics::rotation_matrix(B.s.q);
  const V3 r{a.b.r0[3 * e], a.b.r0[3 * e + 1], a.b.r0[3 * e + 2]};
  const physics::RigidPoint p = physics::rigid_point(B.s.centre, B.s.velocity, B.s.omega, R, r);
  a.f.x[i] = p.x.x;
  a.f.y[i] = p.x.y;
  a.f.z[i] = p.x.z;
  a.f.vx[i] = float(p.v.x);
  a.f.vy[i] = float(p.v.y);
  a.f.vz[i] = float(p.v.z);
  const V3 n = physics::mul(R, V3{a.b.n0[3 * e], a.b.n0[3 * e + 1], a.b.n0[3 * e + 2]});
  a.b.nx[id] = n.x;
  a.b.ny[id] = n.y;
  a.b.nz[id] = n.z;
}

}  // namespace

void launch_body_slots(const Params& p, const BodyData& b, Fields f, const Control* ctl, bool force,
                       cudaStream_t s) {
  if (b.n_bodies == 0 || p.n == 0) return;
  slot_kernel<<<blocks(p.n, 256), 256, 0, s>>>(SlotArgs{p.n, b, f, ctl, force});
  WT_CUDA_LAUNCH("slot_kernel");
}

void launch_bodies(const Params&, const BodyData& b, Fields f, Work w, const Control* ctl, int pass,
                   cudaStream_t s) {
  if (b.n_bodies == 0) return;
  const BodyArgs args{b, f, w, ctl, pass};
  body_kernel<<<b.n_bodies, kBodyBlock, 0, s>>>(args);
  WT_CUDA_LAUNCH("body_kernel");
  if (b.n_entries == 0) return;
  place_kernel<<<blocks(b.n_entries, 128), 128, 0, s>>>(args);
  WT_CUDA_LAUNCH("place_kernel");
}

}  // namespace wavetank::solver::cuda
