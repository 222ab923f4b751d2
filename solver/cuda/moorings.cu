// MooringLink (moorings.cuh): the mooring lines' fork and join in the captured step.
#include "cuda/moorings.cuh"

#include <cstring>

namespace wavetank::solver::cuda {

namespace {

/// t, dt, active and (s0, s) of every body: after the predictor's body update s is the
/// half-step state, s0 the step's start (bodies.cu). A Verlet step has no predictor: its bodies
/// have not moved yet, and s is the step's start for both (FloatingBodies::verlet_step, whose
/// corrector takes st_ = st0_).
__global__ void pack_kernel(const BodyDev* body, int nb, const Control* ctl, bool verlet,
                            MooringStepIn* in, physics::RigidState* states) {
  const int k = int(threadIdx.x);
  if (k == 0) *in = MooringStepIn{ctl->t, ctl->dt, ctl->active, verlet ? 1 : 0};
  for (int b = k; b < nb; b += int(blockDim.x)) {
    states[2 * b] = verlet ? body[b].s : body[b].s0;
    states[2 * b + 1] = body[b].s;
  }
}

/// After a failure of the lines: this step is the batch's last (begin_step runs no step once
/// Control::steps reaches the limit; this one counts itself in finish_step).
__global__ void stop_kernel(const int* stop, const Control* ctl, Bounds* bounds) {
  if (*stop != 0 && ctl->active) bounds->step_limit = ctl->steps + 1;
}

template <typename T>
void pinned(T** p, std::size_t n) {
  WT_CUDA(cudaMallocHost(reinterpret_cast<void**>(p), n * sizeof(T)));
  std::memset(static_cast<void*>(*p), 0, n * sizeof(T));
}

template <typename T>
void device(T** p, std::size_t n) {
  WT_CUDA(cudaMalloc(reinterpret_cast<void**>(p), n * sizeof(T)));
  WT_CUDA(cudaMemset(*p, 0, n * sizeof(T)));
}

}  // namespace

MooringLink::~MooringLink() {
  if (side_) cudaStreamSynchronize(side_);
  for (void* p : {static_cast<void*>(h_in_), static_cast<void*>(h_states_),
                  static_cast<void*>(h_loads_), static_cast<void*>(h_stop_)})
    if (p) cudaFreeHost(p);
  for (void* p : {static_cast<void*>(d_in_), static_cast<void*>(d_states_),
                  static_cast<void*>(d_loads_), static_cast<void*>(d_stop_)})
    if (p) cudaFree(p);
  if (forked_) cudaEventDestroy(forked_);
  if (joined_) cudaEventDestroy(joined_);
  if (side_) cudaStreamDestroy(side_);
}

const MooringLoad* MooringLink::init(FloatingBodies& mirror) {
  if (!mirror.moorings()) return nullptr;
  nb_ = int(mirror.size());
  const std::size_t n = mirror.size();
  pinned(&h_in_, 1);
  pinned(&h_states_, 2 * n);
  pinned(&h_loads_, n);
  pinned(&h_stop_, 1);
  device(&d_in_, 1);
  device(&d_states_, 2 * n);
  device(&d_loads_, n);
  device(&d_stop_, 1);
  host_.bind(mirror, h_in_, h_states_, h_loads_, h_stop_);
  WT_CUDA(cudaMemcpy(d_loads_, h_loads_, n * sizeof(MooringLoad), cudaMemcpyHostToDevice));
  WT_CUDA(cudaMemcpy(d_stop_, h_stop_, sizeof(int), cudaMemcpyHostToDevice));
  WT_CUDA(cudaStreamCreateWithFlags(&side_, cudaStreamNonBlocking));
  WT_CUDA(cudaEventCreateWithFlags(&forked_, cudaEventDisableTiming));
  WT_CUDA(cudaEventCreateWithFlags(&joined_, cudaEventDisableTiming));
  return d_loads_;
}

void MooringLink::fork(const BodyData& bd, const Control* ctl, Bounds* bounds, bool verlet,
                       cudaStream_t s) {
  if (!on()) return;
  const std::size_t n = std::size_t(nb_);
  pack_kernel<<<1, 32, 0, s>>>(bd.body, nb_, ctl, verlet, d_in_, d_states_);
  WT_CUDA_LAUNCH("mooring pack_kernel");
  // The side stream joins the step (and its capture) here, and rejoins it in join().
  WT_CUDA(cudaEventRecord(forked_, s));
  WT_CUDA(cudaStreamWaitEvent(side_, forked_, 0));
  WT_CUDA(cudaMemcpyAsync(h_in_, d_in_, sizeof(MooringStepIn), cudaMemcpyDeviceToHost, side_));
  WT_CUDA(cudaMemcpyAsync(h_states_, d_states_, 2 * n * sizeof(physics::RigidState),
                          cudaMemcpyDeviceToHost, side_));
  WT_CUDA(cudaLaunchHostFunc(side_, &MooringHost::node, &host_));
  WT_CUDA(
      cudaMemcpyAsync(d_loads_, h_loads_, n * sizeof(MooringLoad), cudaMemcpyHostToDevice, side_));
  WT_CUDA(cudaMemcpyAsync(d_stop_, h_stop_, sizeof(int), cudaMemcpyHostToDevice, side_));
  stop_kernel<<<1, 1, 0, side_>>>(d_stop_, ctl, bounds);
  WT_CUDA_LAUNCH("mooring stop_kernel");
  WT_CUDA(cudaEventRecord(joined_, side_));
}

void MooringLink::join(cudaStream_t s) {
  if (!on()) return;
  WT_CUDA(cudaStreamWaitEvent(s, joined_, 0));
}

void MooringLink::mirror(std::size_t b, BodyLoads& l) const {
  if (!on()) return;
  const MooringLoad& m = host_.load(b);
  l.mooring_force = m.force[1];
  l.mooring_moment = m.moment[1];
}

void MooringLink::restore(const std::vector<double>& v) {
  if (side_) WT_CUDA(cudaStreamSynchronize(side_));  // no copy of the loads in flight
  host_.restore(v);
  if (!on()) return;
  WT_CUDA(cudaMemcpy(d_loads_, h_loads_, std::size_t(nb_) * sizeof(MooringLoad),
                     cudaMemcpyHostToDevice));
  WT_CUDA(cudaMemcpy(d_stop_, h_stop_, sizeof(int), cudaMemcpyHostToDevice));
}

}  // namespace wavetank::solver::cuda
