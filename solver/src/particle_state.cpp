// ParticleState: construction from a case, permutation and compaction of all its arrays.
#include "wavetank/solver/particle_state.hpp"

#include <algorithm>

namespace wavetank::solver {

namespace {
template <typename F>
void for_each_array(ParticleState& s, F&& f) {
  for_each_persistent_array(s, f);  // then the per-step scratch arrays
  f(s.x0);
  f(s.y0);
  f(s.z0);
  f(s.vx0);
  f(s.vy0);
  f(s.vz0);
  f(s.rho0);
  f(s.ax);
  f(s.ay);
  f(s.az);
  f(s.ar);
}
// sps_strain is empty unless the case asks for SPS, the Verlet arrays unless it asks for
// Verlet: permuted and compacted only then.
template <typename F>
void for_each_array_in_use(ParticleState& s, F&& f) {
  for_each_array(s, f);
  if (!s.sps_strain.empty()) f(s.sps_strain);
  if (!s.vxm1.empty())
    for (auto* v : {&s.vxm1, &s.vym1, &s.vzm1, &s.rhom1}) f(*v);
}
}  // namespace

void ParticleState::resize(std::size_t n) {
  for_each_array(*this, [n](auto& v) { v.resize(n); });
}

void ParticleState::permute(const std::vector<std::uint32_t>& perm) {
  for_each_array_in_use(*this, [&perm](auto& v) {
    auto out = v;
    for (std::size_t i = 0; i < perm.size(); ++i) out[i] = v[perm[i]];
    v.swap(out);
  });
}

void ParticleState::compact(const std::vector<std::uint8_t>& keep) {
  for_each_array_in_use(*this, [&keep](auto& v) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (keep[i]) v[w++] = v[i];
    v.resize(w);
  });
}

std::size_t ParticleState::fluid_count() const {
  return std::size_t(std::count(kind.begin(), kind.end(), ParticleKind::fluid));
}

ParticleState make_state(const Case& c) {
  const auto& p = c.particles;
  ParticleState s;
  const std::size_t n = p.size();
  s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = s.x_ref[i] = p.position[i][0];
    s.y[i] = s.y_ref[i] = p.position[i][1];
    s.z[i] = s.z_ref[i] = p.position[i][2];
    if (i < p.velocity.size()) {
      s.vx[i] = p.velocity[i][0];
      s.vy[i] = p.velocity[i][1];
      s.vz[i] = p.velocity[i][2];
    }
    s.rho[i] = i < p.density.size() ? p.density[i] : c.constants.rho0;
    s.kind[i] = p.kind[i];
    s.mk[i] = i < p.mk.size() ? p.mk[i] : 0;
    s.id[i] = std::uint32_t(i);
    s.motion[i] = -1;
    if (p.kind[i] == ParticleKind::moving)
      for (std::size_t m = 0; m < c.motions.size(); ++m)
        if (c.motions[m].mkbound + c.mk_bound_first == s.mk[i]) s.motion[i] = std::int32_t(m);
    if (i < p.normal.size()) {
      s.nx[i] = p.normal[i][0];
      s.ny[i] = p.normal[i][1];
      s.nz[i] = p.normal[i][2];
    }
  }
  if (c.parameters.visco_treatment == ViscoTreatment::laminar_sps) s.sps_strain.resize(n);
  if (c.parameters.step == StepAlgorithm::verlet) {
    // DualSPHysics starts VelrhoM1 as a copy of the initial state (JSphCpuSingle::RunInitialize).
    s.vxm1 = s.vx;
    s.vym1 = s.vy;
    s.vzm1 = s.vz;
    s.rhom1 = s.rho;
  }
  return s;
}

}  // namespace wavetank::solver
