// Checkpoint state (io/checkpoint.hpp, both backends' format): the live particles of the
// current buffer in their current order (float velocities and densities widen to double and
// narrow back exactly), the control block's time, dt and counters, the bodies' rigid states
// and the mooring loads at the present pose, the body particles' normals, the lines' state.
#include "cuda/impl.hpp"

namespace wavetank::solver {

namespace {
constexpr std::size_t kBodyNumbers = 19;  // FloatingBodies::checkpoint per body
constexpr std::size_t kLoadNumbers = 12;  // MooringHost::checkpoint per body
}  // namespace

CheckpointState CudaSimulation::export_state() const {
  Impl& m = *impl_;
  m.read_control();
  const Control& k = *m.h_ctl;
  CheckpointState c;
  c.t = k.t;
  c.next_dt = k.dt;
  c.diagnostics = m.diag();
  const ParticleState s = m.download_state();  // the live particles, in the device's order
  c.id = s.id;
  c.x = s.x;
  c.y = s.y;
  c.z = s.z;
  c.vx = s.vx;  // float on the device: exact in double
  c.vy = s.vy;
  c.vz = s.vz;
  c.rho = s.rho;
  for (const physics::SymTensor& e : s.sps_strain)
    c.sps_strain.insert(c.sps_strain.end(), {e.xx, e.xy, e.xz, e.yy, e.yz, e.zz});
  for (std::size_t i = 0; i < s.vxm1.size(); ++i)  // float on the device: exact in double
    c.verlet_prev.insert(c.verlet_prev.end(), {s.vxm1[i], s.vym1[i], s.vzm1[i], s.rhom1[i]});
  c.verlet_count = k.verlet_count;
  const std::size_t nb = m.bodies.size();
  c.bodies.push_back(double(nb));
  if (nb > 0) {
    WT_CUDA(cudaStreamSynchronize(m.stream));
    const auto dev = m.down(m.bd.body, nb);
    const std::vector<double> moor = m.moor.checkpoint();  // empty without lines
    for (std::size_t b = 0; b < nb; ++b) {
      const physics::RigidState& r = dev[b].s;
      c.bodies.insert(c.bodies.end(),
                      {r.centre.x, r.centre.y, r.centre.z, r.velocity.x, r.velocity.y, r.velocity.z,
                       r.omega.x, r.omega.y, r.omega.z, r.q.w, r.q.x, r.q.y, r.q.z});
      for (std::size_t q = 0; q < 6; ++q)  // force[0], moment[0]: the loads at this pose
        c.bodies.push_back(moor.empty() ? 0.0 : moor[1 + kLoadNumbers * b + q]);
    }
    if (!moor.empty()) c.lines.assign(moor.begin() + long(1 + kLoadNumbers * nb), moor.end());
    const std::size_t np = m.c.particles.size();
    const auto nx = m.down(m.st.nx, np), ny = m.down(m.st.ny, np), nz = m.down(m.st.nz, np);
    for (std::size_t i = 0; i < np; ++i) {
      if (m.c.particles.kind[i] != ParticleKind::floating) continue;
      c.body_normal_id.push_back(std::uint32_t(i));
      c.body_nx.push_back(nx[i]);
      c.body_ny.push_back(ny[i]);
      c.body_nz.push_back(nz[i]);
    }
  }
  return c;
}

void CudaSimulation::import_state(const CheckpointState& c) {
  Impl& m = *impl_;
  check_checkpoint(c, m.c);
  const std::size_t n = std::size_t(m.p.n), np = m.c.particles.size();
  if (n != np) throw std::runtime_error("checkpoint: the device holds another particle count");
  const std::size_t nb = m.bodies.size();
  if (c.bodies.empty() || std::size_t(c.bodies[0]) != nb ||
      c.bodies.size() != 1 + kBodyNumbers * nb)
    throw std::runtime_error("checkpoint: written for another set of floating bodies");
  WT_CUDA(cudaStreamSynchronize(m.stream));
  // The live particles in the checkpoint's order, then the excluded ones (marked so, at
  // their initial place: the sort keeps them after every cell and no pass reads them).
  std::vector<double> x(n), y(n), z(n);
  std::vector<float> vx(n), vy(n), vz(n), rho(n);
  std::vector<std::uint32_t> id(n);
  std::vector<std::uint8_t> kind(n);
  std::vector<std::uint8_t> live(np, 0);
  std::size_t j = 0;
  for (std::size_t k = 0; k < c.id.size(); ++k, ++j) {
    const std::uint32_t i = c.id[k];
    live[i] = 1;
    x[j] = c.x[k];
    y[j] = c.y[k];
    z[j] = c.z[k];
    vx[j] = float(c.vx[k]);
    vy[j] = float(c.vy[k]);
    vz[j] = float(c.vz[k]);
    rho[j] = float(c.rho[k]);
    id[j] = i;
    kind[j] = std::uint8_t(m.c.particles.kind[i]);
  }
  for (std::size_t i = 0; i < np; ++i) {
    if (live[i]) continue;
    const Vec3& q = m.c.particles.position[i];
    x[j] = q[0];
    y[j] = q[1];
    z[j] = q[2];
    vx[j] = vy[j] = vz[j] = 0.0f;
    rho[j] = float(m.c.constants.rho0);
    id[j] = std::uint32_t(i);
    kind[j] = kExcluded;
    ++j;
  }
  const Fields& f = m.f[0];
  auto up = [](auto* d, const auto& v) {
    WT_CUDA(cudaMemcpy(d, v.data(), v.size() * sizeof(v[0]), cudaMemcpyHostToDevice));
  };
  up(f.x, x);
  up(f.y, y);
  up(f.z, z);
  up(f.vx, vx);
  up(f.vy, vy);
  up(f.vz, vz);
  up(f.rho, rho);
  up(f.id, id);
  up(f.kind, kind);
  if (m.w.sps_strain) {  // by id; the excluded particles' stay zero (never read)
    std::vector<physics::SymTensor> strain(np);
    for (std::size_t k = 0; k < c.id.size(); ++k) {
      const float* e = c.sps_strain.data() + 6 * k;
      strain[c.id[k]] = {e[0], e[1], e[2], e[3], e[4], e[5]};
    }
    up(m.w.sps_strain, strain);
  }
  if (m.w.verlet_m1) {  // by id; the excluded particles' are never read
    std::vector<float4> m1(np, make_float4(0.f, 0.f, 0.f, 0.f));
    for (std::size_t k = 0; k < c.id.size(); ++k) {
      const double* q = c.verlet_prev.data() + 4 * k;
      m1[c.id[k]] = make_float4(float(q[0]), float(q[1]), float(q[2]), float(q[3]));
    }
    up(m.w.verlet_m1, m1);
  }
  if (nb > 0) {
    std::vector<BodyDev> dev = m.down(m.bd.body, nb);
    std::vector<double> moor{double(nb)};
    for (std::size_t b = 0; b < nb; ++b) {
      const double* p = c.bodies.data() + 1 + kBodyNumbers * b;
      physics::RigidState r;
      r.centre = {p[0], p[1], p[2]};
      r.velocity = {p[3], p[4], p[5]};
      r.omega = {p[6], p[7], p[8]};
      r.q = {p[9], p[10], p[11], p[12]};
      dev[b].s = dev[b].s0 = r;
      dev[b].force = dev[b].moment = physics::V3{0.0, 0.0, 0.0};
      // force[1], moment[1] (the corrector's mean) are set by the next step's line node.
      for (int rep = 0; rep < 2; ++rep) moor.insert(moor.end(), p + 13, p + 19);
    }
    up(m.bd.body, dev);
    std::vector<double> nx = m.down(m.st.nx, np), ny = m.down(m.st.ny, np),
                        nz = m.down(m.st.nz, np);
    for (std::size_t k = 0; k < c.body_normal_id.size(); ++k) {
      const std::uint32_t i = c.body_normal_id[k];
      nx[i] = c.body_nx[k];
      ny[i] = c.body_ny[k];
      nz[i] = c.body_nz[k];
    }
    up(m.bd.nx, nx);  // Static's arrays, writable through BodyData
    up(m.bd.ny, ny);
    up(m.bd.nz, nz);
    if (m.bodies.moorings()) {
      moor.insert(moor.end(), c.lines.begin(), c.lines.end());
      m.moor.restore(moor);
    } else if (!c.lines.empty()) {
      throw std::runtime_error("checkpoint: has mooring lines, this case has none");
    }
  }
  if (m.bodies.moorings() && nb > 0 && c.lines.empty())
    throw std::runtime_error("checkpoint: has no mooring lines, this case has");
  m.cur = 0;
  m.cells_valid = false;  // the loaded order is not the cell list's
  m.read_control();
  Control& k = *m.h_ctl;
  const Diagnostics& d = c.diagnostics;
  k.t = c.t;
  k.dt = c.next_dt;
  k.last_dt = d.last_dt;
  k.max_speed = d.max_fluid_speed;
  k.steps = d.steps;
  k.dt_min_hits = d.dt_min_hits;
  k.dt_min_streak = d.dt_min_streak;
  k.excl_pos = d.excluded_position;
  k.excl_rho = d.excluded_density;
  k.excl_nan = d.excluded_nan;
  k.nan_flag = 0;
  k.dt_collapse = 0;
  k.table_overrun = 0;
  k.verlet_count = c.verlet_count;
  WT_CUDA(cudaMemcpy(m.d_ctl, m.h_ctl, sizeof(Control), cudaMemcpyHostToDevice));
  WT_CUDA(cudaDeviceSynchronize());
  // The exclusions before the checkpoint are in its excluded.csv rows, not to be recorded
  // again; the record count goes on from the present one.
  m.records_base = k.records;
  m.excluded.clear();
  m.has_last = false;
  m.mark_recorded_from_device();
}

}  // namespace wavetank::solver
