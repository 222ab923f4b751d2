// CudaSimulation (cuda_backend.hpp): the device query, the set-up (the CPU simulation's
// initial state and grid copied to the device, the device's own cell size and lanes), and the
// Backend interface over CudaSimulation::Impl (impl.hpp).
#include "cuda/impl.hpp"
#include "wavetank/solver/pair_census.hpp"
#include "wavetank/solver/step_constants.hpp"

namespace wavetank::solver {

using namespace cuda;

int cuda_device_count(std::string* why) {
  int n = 0;
  const cudaError_t e = cudaGetDeviceCount(&n);
  if (e != cudaSuccess) {
    if (why) *why = std::string("cudaGetDeviceCount: ") + cudaGetErrorString(e);
    (void)cudaGetLastError();
    return 0;
  }
  if (n == 0 && why) *why = "no CUDA device";
  return n;
}

bool cuda_backend_built() { return true; }

CudaSimulation::CudaSimulation(const Case& c, CudaOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (!c.floatings.empty() && !options.floating_bodies)
    throw std::invalid_argument(
        c.source +
        ": <floatings>: floating bodies are switched off on the CUDA backend "
        "(CudaOptions::floating_bodies false); run this case on the CPU backend");
  std::string why;
  const int ndev = cuda_device_count(&why);
  if (ndev == 0) throw std::runtime_error("CUDA backend: no usable CUDA device (" + why + ")");
  if (options.device < 0 || options.device >= ndev)
    throw std::invalid_argument("CUDA backend: device " + std::to_string(options.device) +
                                " does not exist (" + std::to_string(ndev) + " found)");
  if (options.lanes != 0 &&
      (options.lanes < 1 || options.lanes > 32 || (options.lanes & (options.lanes - 1)) != 0))
    throw std::invalid_argument(
        "CUDA backend: lanes must be 0 (automatic) or a power of two up to 32");
  if (options.mdbc_lanes != 0 && (options.mdbc_lanes < 1 || options.mdbc_lanes > 32 ||
                                  (options.mdbc_lanes & (options.mdbc_lanes - 1)) != 0))
    throw std::invalid_argument(
        "CUDA backend: mdbc_lanes must be 0 (automatic) or a power of two up to 32");
  if (options.gauge_lanes != 0 && options.gauge_lanes != 4 && options.gauge_lanes != 8 &&
      options.gauge_lanes != 16 && options.gauge_lanes != 32)
    throw std::invalid_argument("CUDA backend: gauge_lanes must be 0 (automatic), 4, 8, 16 or 32");
  if (options.block_size < 32 || options.block_size > 1024 || options.block_size % 32 != 0)
    throw std::invalid_argument("CUDA backend: block_size must be a multiple of 32 in [32, 1024]");
  WT_CUDA(cudaSetDevice(options.device));
  m.c = c;
  m.o = options;
  // The CPU simulation's constructor checks the case, builds the initial state (motions at
  // t = 0, first cell sort) and the grid: the device starts from exactly that state.
  const Simulation cpu(c, SimulationOptions{1});
  const ParticleState& s = cpu.state();
  const CellGrid& cg = cpu.cells().grid;
  const auto& k = c.constants;
  const auto& pr = c.parameters;
  const int n = int(s.size());
  Params& p = m.p;
  p.n = n;
  // Threads per particle: enough threads to fill the device (about 2^18: measured on an
  // H100, 4 lanes beat 8 on the 80k-particle 2D flume and 1 beats 2 at 2.1M), at most 8.
  m.lanes = options.lanes;
  if (m.lanes == 0) {
    m.lanes = 1;
    while (m.lanes < 8 && std::int64_t(n) * m.lanes < (std::int64_t(1) << 18)) m.lanes *= 2;
  }
  // mDBC: the same rule over the boundary particles alone (one thread each would leave the
  // device idle on the 2D flume's ~10,000), for about 2^17 threads, at most 8: on an H100
  // 8 lanes took 18.8 us a pass on the 2D flume against 23.9 with 16 and 31.4 with 32
  // (bench/RESULTS.md).
  m.mdbc_lanes = options.mdbc_lanes;
  if (m.mdbc_lanes == 0) {
    std::int64_t nb = 0;
    for (int i = 0; i < n; ++i) nb += s.kind[std::size_t(i)] != ParticleKind::fluid ? 1 : 0;
    m.mdbc_lanes = 1;
    while (m.mdbc_lanes < 8 && nb * m.mdbc_lanes < (std::int64_t(1) << 17)) m.mdbc_lanes *= 2;
  }
  p.two_d = c.two_d;
  p.mdbc = pr.boundary == BoundaryMethod::mdbc;
  p.mdbc_corrector = pr.mdbc_corrector;
  p.slip = p.mdbc ? physics::MdbcSlip(int(pr.slip)) : physics::MdbcSlip::vel0;
  p.no_penetration = p.mdbc && pr.no_penetration;
  p.dp = c.dp;
  p.wendland = pr.kernel == KernelType::wendland;
  p.h = k.h;
  p.support2 = 4.0 * k.h * k.h;
  p.c0 = k.c0;
  p.cfl = k.cflnumber;
  p.rho0 = k.rho0;
  p.gamma = k.gamma;
  p.b = k.b;
  p.massfluid = k.massfluid;
  p.massbound = k.massbound;
  p.gx = k.gravity[0];
  p.gy = k.gravity[1];
  p.gz = k.gravity[2];
  // The pair constants, the exclusion limits and DtMin: step_constants.hpp, as the CPU's.
  const StepConstants sc = derive_step_constants(c);
  p.dt_min = sc.dt_min;
  p.dt_fixed = pr.dt_fixed;
  p.verlet_steps = pr.step == StepAlgorithm::verlet ? std::uint64_t(pr.verlet_steps) : 0;
  p.excl = sc.excl;
  p.pair = sc.pair;
  p.shift = sc.shift;
  // Damping zones: the profiles the CPU builds (bodies/damping_zones.cpp).
  std::vector<physics::DampingProfile> prof;
  for (const DampingZone& z : c.damping) prof.push_back(make_damping_profile(z));
  p.n_damping = int(prof.size());
  p.damping = m.upload(prof);

  // The CPU's grid, or the same span and search radius (2h x 1.1) in smaller cells searched
  // deeper (pair_census.hpp).
  const CellGrid gg = cuda_search_grid(cg, k.h, c.two_d, options.cell_reach);
  const int reach = gg.reach;
  Grid& g = m.g;
  g.ox = gg.origin[0];
  g.oy = gg.origin[1];
  g.oz = gg.origin[2];
  g.size = gg.size;
  g.size_y = gg.size_y;
  g.period_y = gg.period_y;
  g.nx = gg.n[0];
  g.ny = gg.n[1];
  g.nz = gg.n[2];
  g.ncells = std::uint32_t(gg.cell_count());
  g.reach = reach;

  WT_CUDA(cudaStreamCreateWithFlags(&m.stream, cudaStreamNonBlocking));
  const std::size_t nn = std::size_t(n);
  for (Fields& fl : m.f) {
    fl.x = m.alloc<double>(nn);
    fl.y = m.alloc<double>(nn);
    fl.z = m.alloc<double>(nn);
    fl.vx = m.alloc<float>(nn);
    fl.vy = m.alloc<float>(nn);
    fl.vz = m.alloc<float>(nn);
    fl.rho = m.alloc<float>(nn);
    fl.id = m.alloc<std::uint32_t>(nn);
    fl.kind = m.alloc<std::uint8_t>(nn);
  }
  Work& w = m.w;
  w.x0 = m.alloc<double>(nn);
  w.y0 = m.alloc<double>(nn);
  w.z0 = m.alloc<double>(nn);
  w.vx0 = m.alloc<float>(nn);
  w.vy0 = m.alloc<float>(nn);
  w.vz0 = m.alloc<float>(nn);
  w.rho0 = m.alloc<float>(nn);
  w.ax = m.alloc<float>(nn);
  w.ay = m.alloc<float>(nn);
  w.az = m.alloc<float>(nn);
  w.ar = m.alloc<float>(nn);
  w.pos = m.alloc<float4>(nn);
  w.vel = m.alloc<float4>(nn);
  w.key = m.alloc<std::uint32_t>(nn);
  w.cell = m.alloc<std::uint32_t>(nn);
  w.perm = m.alloc<std::uint32_t>(nn);
  const bool slip = p.slip != physics::MdbcSlip::vel0;
  w.wall = slip ? m.alloc<float4>(nn) : nullptr;
  w.wall_n = p.no_penetration ? m.alloc<float4>(nn) : nullptr;
  w.nopen = p.no_penetration ? m.alloc<float4>(nn) : nullptr;
  w.shift = p.shift.mode != physics::ShiftMode::none ? m.alloc<physics::ShiftSum>(nn) : nullptr;
  const bool sps = p.pair.laminar_sps;
  w.sps_strain = sps ? m.alloc<physics::SymTensor>(c.particles.size()) : nullptr;
  w.tau = sps ? m.alloc<physics::SymTensor>(nn) : nullptr;
  w.verlet_m1 = p.verlet_steps > 0 ? m.alloc<float4>(c.particles.size()) : nullptr;
  m.sort.counting = options.counting_sort;
  while ((1ull << m.sort.key_bits) <= std::uint64_t(g.ncells)) ++m.sort.key_bits;
  w.count = m.alloc<std::uint32_t>(std::size_t(g.ncells) + 2);
  WT_CUDA(cudaMemset(w.count, 0, (std::size_t(g.ncells) + 2) * sizeof(std::uint32_t)));
  w.iota = nullptr;
  if (!m.sort.counting) {
    std::vector<std::uint32_t> iota(nn);
    for (std::size_t i = 0; i < nn; ++i) iota[i] = std::uint32_t(i);
    w.iota = m.upload(iota);
  }
  w.start = m.alloc<std::uint32_t>(std::size_t(g.ncells) + 2);
  {
    // The boundary particles' ranks (id order) and their slots in the sorted arrays.
    std::vector<std::int32_t> rank(c.particles.size(), -1);
    for (std::size_t id = 0; id < c.particles.size(); ++id)
      if (c.particles.kind[id] != ParticleKind::fluid) rank[id] = p.n_bound++;
    p.bound_rank = m.upload(rank);
    w.bound_slot = m.alloc<std::uint32_t>(std::size_t(std::max(p.n_bound, 1)));
    w.mdbc_sums = p.mdbc ? m.alloc<float>(std::size_t(physics::MdbcFloatSums<3>::kWithVelocity) *
                                          std::size_t(std::max(p.n_bound, 1)))
                         : nullptr;
  }
  m.sort.temp_bytes = sort_temp_bytes(m.sort, n, g.ncells);
  m.sort.temp = m.alloc<unsigned char>(m.sort.temp_bytes);
  WT_CUDA(cudaMemset(w.ax, 0, nn * sizeof(float)));
  WT_CUDA(cudaMemset(w.ay, 0, nn * sizeof(float)));
  WT_CUDA(cudaMemset(w.az, 0, nn * sizeof(float)));
  WT_CUDA(cudaMemset(w.ar, 0, nn * sizeof(float)));

  // Initial state (the CPU's, in its cell order) and the per-id static data.
  {
    auto to_f = [](const std::vector<double>& v) { return std::vector<float>(v.begin(), v.end()); };
    std::vector<std::uint8_t> kind(nn);
    for (std::size_t i = 0; i < nn; ++i) kind[i] = std::uint8_t(s.kind[i]);
    const Fields& f0 = m.f[0];
    auto put = [&](auto* d, const auto& v) {
      WT_CUDA(cudaMemcpy(d, v.data(), v.size() * sizeof(v[0]), cudaMemcpyHostToDevice));
    };
    put(f0.x, s.x);
    put(f0.y, s.y);
    put(f0.z, s.z);
    put(f0.vx, to_f(s.vx));
    put(f0.vy, to_f(s.vy));
    put(f0.vz, to_f(s.vz));
    put(f0.rho, to_f(s.rho));
    put(f0.id, s.id);
    put(f0.kind, kind);
    const std::size_t np = c.particles.size();
    std::vector<std::int32_t> motion(np, -1);
    std::vector<double> xr(np), yr(np), zr(np), nx(np), ny(np), nz(np);
    for (std::size_t i = 0; i < nn; ++i) {
      const std::size_t id = s.id[i];
      motion[id] = s.motion[i];
      xr[id] = s.x_ref[i];
      yr[id] = s.y_ref[i];
      zr[id] = s.z_ref[i];
      nx[id] = s.nx[i];
      ny[id] = s.ny[i];
      nz[id] = s.nz[i];
      if (s.kind[i] == ParticleKind::fluid) ++m.initial_fluid;
      if (s.motion[i] >= 0) m.has_motion = true;
    }
    m.st.motion = m.upload(motion);
    m.st.xref = m.upload(xr);
    m.st.yref = m.upload(yr);
    m.st.zref = m.upload(zr);
    double* dnx = m.upload(nx);
    double* dny = m.upload(ny);
    double* dnz = m.upload(nz);
    m.st.nx = dnx;
    m.st.ny = dny;
    m.st.nz = dnz;
    m.init_bodies(cpu, dnx, dny, dnz);
    if (sps) {
      std::vector<physics::SymTensor> strain(np);
      for (std::size_t i = 0; i < nn; ++i) strain[s.id[i]] = s.sps_strain[i];
      put(w.sps_strain, strain);
    }
    if (w.verlet_m1) {  // the CPU's initial q^{n-1} (its state), by id
      std::vector<float4> m1(np, make_float4(0.f, 0.f, 0.f, 0.f));
      for (std::size_t i = 0; i < nn; ++i)
        m1[s.id[i]] =
            make_float4(float(s.vxm1[i]), float(s.vym1[i]), float(s.vzm1[i]), float(s.rhom1[i]));
      put(w.verlet_m1, m1);
    }
  }
  // The exclusion records (Faults): each fluid particle is excluded once, so the initial
  // fluid count never overflows; larger cases hold 65,536 (4 MiB) per batch by default.
  m.faults.capacity = options.excluded_capacity > 0
                          ? options.excluded_capacity
                          : std::min<std::uint64_t>(std::max<std::uint64_t>(m.initial_fluid, 1),
                                                    std::uint64_t(1) << 16);
  m.faults.records = m.alloc<ExclusionRecord>(std::size_t(m.faults.capacity));
  m.faults.initial_fluid = m.initial_fluid;
  m.faults.parts_out_max = pr.parts_out_max;
  m.faults.min_fluid = min_fluid_count(pr.min_fluid_stop, m.initial_fluid);
  m.recorded.assign(c.particles.size(), 0);
  if (m.has_motion) {
    const std::size_t doubles = 2 + c.motions.size() * kTableNodes * kTableStride;
    m.d_table = m.alloc<double>(doubles);
    WT_CUDA(cudaMallocHost(reinterpret_cast<void**>(&m.h_table), doubles * sizeof(double)));
    m.mt = MotionTables{m.d_table, m.d_table + 2, kTableNodes, nullptr, nullptr,
                        nullptr,   nullptr,       nullptr,     nullptr, nullptr};
    bool turns = false;
    std::vector<double> axes;
    for (const Motion& mo : c.motions) {
      turns = turns || mo.turns;
      axes.insert(axes.end(),
                  {mo.axis_point[0], mo.axis_point[1], mo.axis_point[2], mo.turns ? 1.0 : 0.0});
    }
    if (turns) {
      // The case's normals by id (the rest pose), and the live ones the move turns.
      const std::size_t np = c.particles.size();
      std::vector<double> n0[3];
      for (auto& v : n0) v.assign(np, 0.0);
      for (std::size_t id = 0; id < np && id < c.particles.normal.size(); ++id)
        for (int a = 0; a < 3; ++a) n0[a][id] = c.particles.normal[id][std::size_t(a)];
      m.mt.axes = m.upload(axes);
      m.mt.n0x = m.upload(n0[0]);
      m.mt.n0y = m.upload(n0[1]);
      m.mt.n0z = m.upload(n0[2]);
      m.mt.nx = const_cast<double*>(m.st.nx);  // Static's arrays, written by the move
      m.mt.ny = const_cast<double*>(m.st.ny);
      m.mt.nz = const_cast<double*>(m.st.nz);
    }
  }
  WT_CUDA(cudaMallocHost(reinterpret_cast<void**>(&m.h_ctl), sizeof(Control)));
  WT_CUDA(cudaMallocHost(reinterpret_cast<void**>(&m.h_bounds), sizeof(Bounds)));
  m.d_ctl = m.alloc<Control>(1);
  m.d_bounds = m.alloc<Bounds>(1);
  std::memset(m.h_ctl, 0, sizeof(Control));
  m.h_ctl->t = cpu.time();
  m.h_ctl->dt = cpu.next_dt();
  WT_CUDA(cudaMemcpy(m.d_ctl, m.h_ctl, sizeof(Control), cudaMemcpyHostToDevice));
  std::memset(m.h_bounds, 0, sizeof(Bounds));
  WT_CUDA(cudaMemcpy(m.d_bounds, m.h_bounds, sizeof(Bounds), cudaMemcpyHostToDevice));
  WT_CUDA(cudaDeviceSynchronize());
}

CudaSimulation::~CudaSimulation() = default;

double CudaSimulation::step() {
  const double t0 = time();
  impl_->advance(1, 1e300);
  return impl_->h_ctl->t - t0;
}

std::uint64_t CudaSimulation::advance(std::uint64_t n, double t_stop) {
  return impl_->advance(n, t_stop);
}

std::vector<CudaPhaseTime> CudaSimulation::profile_phases(int steps) {
  if (steps < 1) throw std::invalid_argument("profile_phases: steps must be at least 1");
  return impl_->profile(steps);
}

PassExtrema CudaSimulation::interact() {
  Impl& m = *impl_;
  m.read_control();
  m.check_stop();
  const double t = m.h_ctl->t, dt = m.h_ctl->dt;
  m.write_bounds(1e300, m.h_ctl->steps + 1, t, 4.0 * dt);
  cudaStream_t s = m.stream;
  const int par = m.cur;
  Fields from = m.f[par], to = m.f[1 - par];
  launch_begin_step(m.d_ctl, m.d_bounds, m.has_motion, m.faults, s);
  launch_move(m.p, from, m.st, m.mt, m.d_ctl, 0.0, s);
  launch_sort(m.p, m.g, from, to, m.w, m.sort, s);
  launch_body_slots(m.p, m.bd, to, m.d_ctl, true, s);
  launch_pack(m.p, m.g, to, m.w, m.d_ctl, true, s);
  launch_mdbc(m.p, m.g, to, m.w, m.st, m.d_ctl, m.mdbc_lanes, m.o.trim_ranges, true, s);
  m.interact(to, 0, true, s);
  m.cur = 1 - m.cur;
  m.cells_valid = true;
  m.read_control();
  PassExtrema e;
  float v[3];
  std::memcpy(v, m.h_ctl->red[0], sizeof v);
  e.visc_dt_max = double(v[0]);
  e.ace_max = std::sqrt(double(v[1]));
  e.vel_max = std::sqrt(double(v[2]));
  return e;
}

double CudaSimulation::time() const {
  impl_->read_control();
  return impl_->h_ctl->t;
}

double CudaSimulation::next_dt() const {
  impl_->read_control();
  return impl_->h_ctl->dt;
}

const Case& CudaSimulation::case_def() const { return impl_->c; }

const FloatingBodies& CudaSimulation::bodies() const {
  impl_->read_bodies();
  return impl_->bodies;
}

std::string CudaSimulation::device_name() const {
  cudaDeviceProp prop{};
  WT_CUDA(cudaGetDeviceProperties(&prop, impl_->o.device));
  return std::string(prop.name) + " (CUDA device " + std::to_string(impl_->o.device) + ")";
}

Diagnostics CudaSimulation::diagnostics() const {
  impl_->read_control();
  return impl_->diag();
}

std::vector<ExcludedParticle> CudaSimulation::take_excluded() {
  std::vector<ExcludedParticle> out;
  out.swap(impl_->excluded);
  return out;
}

void CudaSimulation::record_steps(bool on) {
  Impl& m = *impl_;
  if (on && !m.p.step_log) {
    m.p.step_log_capacity = std::uint64_t(std::max(1, m.o.batch_max));
    m.p.step_log = m.alloc<StepRecord>(std::size_t(m.p.step_log_capacity));
  } else if (!on) {
    m.p.step_log = nullptr;
    m.p.step_log_capacity = 0;
  }
  m.drop_graphs();  // the finishing kernel's arguments change
}

std::vector<StepRecord> CudaSimulation::take_step_records() {
  return std::exchange(impl_->step_records, {});
}

bool CudaSimulation::stopped_on_nan() const {
  impl_->read_control();
  return impl_->h_ctl->nan_flag != 0;
}

const ParticleState& CudaSimulation::state() const {
  impl_->host_state = impl_->download_state();
  return impl_->host_state;
}

std::uint64_t CudaSimulation::batch_steps() const {
  return std::uint64_t(std::max(1, impl_->o.batch_max));
}

}  // namespace wavetank::solver
