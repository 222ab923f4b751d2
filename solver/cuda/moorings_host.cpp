// MooringHost (moorings_host.hpp): the lines' step of FloatingBodies::corrector, run by the host
// node of the CUDA step, and their checkpoint.
#include "cuda/moorings_host.hpp"

#include <stdexcept>
#include <string>

namespace wavetank::solver::cuda {

using physics::V3;

namespace {

Vec3 arr(const V3& a) { return {a.x, a.y, a.z}; }
V3 v3(const Vec3& a) { return {a[0], a[1], a[2]}; }
mooring::Mat3 mat(const physics::M3& m) {
  return {Vec3{m.r0.x, m.r0.y, m.r0.z}, Vec3{m.r1.x, m.r1.y, m.r1.z}, Vec3{m.r2.x, m.r2.y, m.r2.z}};
}

constexpr std::size_t kPerBody = 12;  // MooringLoad as numbers

}  // namespace

void MooringHost::bind(FloatingBodies& bodies, MooringStepIn* in, physics::RigidState* states,
                       MooringLoad* loads, int* stop) {
  sys_ = bodies.moorings();
  n_ = bodies.size();
  in_ = in;
  states_ = states;
  loads_ = loads;
  stop_ = stop;
  failure_ = nullptr;
  for (std::size_t b = 0; b < n_; ++b) loads_[b] = MooringLoad{};
  *stop_ = 0;
  if (!sys_) return;
  const auto& mb = sys_->config().bodies;
  which_.assign(mb.size(), 0);
  poses_.assign(mb.size(), mooring::BodyPose{});
  for (std::size_t k = 0; k < mb.size(); ++k) {
    std::size_t b = 0;
    while (b < n_ && bodies.def(b).mkbound != mb[k].ref) ++b;
    if (b == n_)  // FloatingBodies's constructor refuses this case first
      throw std::invalid_argument("mooring lines attached to body " + std::to_string(mb[k].ref) +
                                  ", which is not a <floating>");
    which_[k] = b;
    poses_[k].position = arr(bodies.state(b).centre);
  }
  // The FloatingBodies constructor's initial loads: the lines at t = 0, centres only.
  const std::vector<mooring::BodyLoad> l0 = sys_->loads(0.0, poses_);
  for (std::size_t k = 0; k < mb.size(); ++k) {
    loads_[which_[k]].force[0] = v3(l0[k].force);
    loads_[which_[k]].moment[0] = v3(l0[k].moment);
  }
}

void MooringHost::node(void* self) { static_cast<MooringHost*>(self)->step(); }

void MooringHost::step() noexcept {
  if (!in_->active || failure_) return;
  try {
    const double dt = in_->dt;
    // Simulation::step calls FloatingBodies::corrector(t_c - dt/2, dt) at the corrector's time
    // t_c = t + dt/2: the same rounding gives the lines the CPU's times. A Verlet step calls
    // FloatingBodies::verlet_step(t, dt).
    const double t = in_->verlet != 0 ? in_->t : (in_->t + 0.5 * dt) - 0.5 * dt;
    // FloatingBodies::corrector's poses: the step-start centre and orientation, the half-step
    // (predictor) velocity and angular velocity.
    for (std::size_t k = 0; k < which_.size(); ++k) {
      const physics::RigidState& s0 = states_[2 * which_[k]];
      const physics::RigidState& sh = states_[2 * which_[k] + 1];
      poses_[k].position = arr(s0.centre);
      poses_[k].rotation = mat(physics::rotation_matrix(s0.q));
      poses_[k].velocity = arr(sh.velocity);
      poses_[k].angular_velocity = arr(sh.omega);
    }
    const std::vector<mooring::BodyLoad> l1 = sys_->step(t, dt, poses_);
    for (std::size_t k = 0; k < which_.size(); ++k) {
      MooringLoad& L = loads_[which_[k]];
      const V3 f1 = v3(l1[k].force), m1 = v3(l1[k].moment);
      L.force[1] = physics::scale(0.5, physics::add(L.force[0], f1));
      L.moment[1] = physics::scale(0.5, physics::add(L.moment[0], m1));
      L.force[0] = f1;
      L.moment[0] = m1;
    }
  } catch (...) {
    // The step completes on the device with the step-start load, and is the last one: the
    // stop flag ends the batch (moorings.cu) and the host rethrows this after it.
    failure_ = std::current_exception();
    for (std::size_t b = 0; b < n_; ++b) {
      loads_[b].force[1] = loads_[b].force[0];
      loads_[b].moment[1] = loads_[b].moment[0];
    }
    *stop_ = 1;
  }
}

std::vector<double> MooringHost::checkpoint() const {
  if (!sys_) return {};
  std::vector<double> v{double(n_)};
  for (std::size_t b = 0; b < n_; ++b)
    for (const V3& a :
         {loads_[b].force[0], loads_[b].moment[0], loads_[b].force[1], loads_[b].moment[1]})
      v.insert(v.end(), {a.x, a.y, a.z});
  const std::vector<double> s = sys_->state();
  v.insert(v.end(), s.begin(), s.end());
  return v;
}

void MooringHost::restore(const std::vector<double>& v) {
  if (!sys_) {
    if (!v.empty()) throw std::runtime_error("checkpoint: has mooring lines, this case has none");
    return;
  }
  if (v.empty()) throw std::runtime_error("checkpoint: has no mooring lines, this case has");
  if (std::size_t(v[0]) != n_ || v.size() < 1 + kPerBody * n_)
    throw std::runtime_error("checkpoint: mooring loads written for another set of bodies");
  sys_->set_state(std::vector<double>(v.begin() + long(1 + kPerBody * n_), v.end()));
  const double* p = v.data() + 1;
  for (std::size_t b = 0; b < n_; ++b, p += kPerBody) {
    loads_[b].force[0] = {p[0], p[1], p[2]};
    loads_[b].moment[0] = {p[3], p[4], p[5]};
    loads_[b].force[1] = {p[6], p[7], p[8]};
    loads_[b].moment[1] = {p[9], p[10], p[11]};
  }
  failure_ = nullptr;
  *stop_ = 0;
}

void MooringHost::reset_peaks() {
  if (sys_) sys_->reset_peaks();
}

}  // namespace wavetank::solver::cuda
