// CudaSimulation (cuda_backend.hpp): device memory, the step recipe as a sequence of kernel
// drivers (the same order as Simulation::step), its capture in a CUDA Graph (one per
// buffer parity, since the sort gathers into the other copy of the arrays), batched replay
// with the device deciding which steps run, and the copies back to the host.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "cuda/device_data.cuh"
#include "cuda/moorings.cuh"
#include "wavetank/solver/bodies/damping_zones.hpp"
#include "wavetank/solver/bodies/motion.hpp"
#include "wavetank/solver/cuda_backend.hpp"
#include "wavetank/solver/gauges.hpp"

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

namespace {
constexpr int kTableNodes = 257;
}  // namespace

struct CudaSimulation::Impl {
  Case c;
  CudaOptions o;
  Params p{};
  Grid g{};
  cudaStream_t stream = nullptr;
  Fields f[2]{};
  int cur = 0;
  Work w{};
  Static st{};
  Control* d_ctl = nullptr;
  Bounds* d_bounds = nullptr;
  Control* h_ctl = nullptr;
  Bounds* h_bounds = nullptr;
  SortPlan sort;
  double* d_table = nullptr;  // head (2) + data
  double* h_table = nullptr;
  MotionTables mt{};
  bool has_motion = false;
  Gauges gs{};
  std::vector<Gauge> gauge_defs;
  std::vector<void*> gauge_allocs;
  std::uint64_t initial_fluid = 0;
  BodyData bd{};                           ///< floating bodies on the device (bodies.cu)
  mutable FloatingBodies bodies;           ///< their host mirror (definitions, last read state)
  MooringLink moor;                        ///< its mooring lines, stepped by a host node
  int lanes = 1;                           ///< threads per particle in the interaction pass
  int mdbc_lanes = 1;                      ///< threads per boundary particle in the mDBC pass
  Faults faults{};                         ///< the fault rules' constants and the record buffer
  unsigned long long records_base = 0;     ///< Control::records at the batch start
  std::vector<std::uint8_t> recorded;      ///< by id: excluded and recorded (or NaN)
  std::vector<ExcludedParticle> excluded;  ///< since the last take_excluded()
  bool has_last = false;                   ///< `last` is an exclusion of this run
  ExcludedParticle last{};                 ///< the latest one recorded
  cudaGraphExec_t exec[2] = {nullptr, nullptr};
  std::vector<void*> allocs;
  mutable ParticleState host_state;  ///< state()'s copy

  template <typename T>
  T* alloc(std::size_t n) {
    void* ptr = nullptr;
    WT_CUDA(cudaMalloc(&ptr, std::max<std::size_t>(n, 1) * sizeof(T)));
    allocs.push_back(ptr);
    return static_cast<T*>(ptr);
  }
  template <typename T>
  T* upload(const std::vector<T>& v) {
    T* d = alloc<T>(v.size());
    if (!v.empty()) WT_CUDA(cudaMemcpy(d, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice));
    return d;
  }

  ~Impl() {
    for (auto& e : exec)
      if (e) cudaGraphExecDestroy(e);
    for (void* ptr : gauge_allocs) cudaFree(ptr);
    for (void* ptr : allocs) cudaFree(ptr);
    if (h_ctl) cudaFreeHost(h_ctl);
    if (h_bounds) cudaFreeHost(h_bounds);
    if (h_table) cudaFreeHost(h_table);
    if (stream) cudaStreamDestroy(stream);
  }

  void drop_graphs() {
    for (auto& e : exec)
      if (e) {
        cudaGraphExecDestroy(e);
        e = nullptr;
      }
  }

  /// The interaction pass, exact or fast-math (CudaOptions::fast_math).
  void interact(Fields to, int pass, bool force, cudaStream_t s) {
    if (o.fast_math)
      launch_interact_fast(p, g, to, w, d_ctl, pass, o.block_size, lanes, o.trim_ranges, force, s);
    else
      launch_interact(p, g, to, w, d_ctl, pass, o.block_size, lanes, o.trim_ranges, force, s);
  }

  /// Phase timing (CudaSimulation::profile_phases): an event recorded after each operator
  /// group of an ungraphed step; null otherwise (then mark() does nothing).
  struct PhaseMarks {
    std::vector<const char*> names;
    std::vector<cudaEvent_t> events;  // events[0]: the step's start
    std::size_t k = 0;
  };
  PhaseMarks* marks = nullptr;
  void mark(const char* what, cudaStream_t s) {
    if (!marks) return;
    PhaseMarks& pm = *marks;
    if (pm.k == pm.names.size()) {
      pm.names.push_back(what);
      cudaEvent_t e = nullptr;
      WT_CUDA(cudaEventCreate(&e));
      pm.events.push_back(e);
    }
    WT_CUDA(cudaEventRecord(pm.events[pm.k + 1], s));
    ++pm.k;
  }

  void enqueue_step(int par, cudaStream_t s) {
    Fields from = f[par], to = f[1 - par];
    launch_begin_step(d_ctl, d_bounds, has_motion, faults, s);
    launch_move(p, from, st, mt, d_ctl, 0.0, s);  // 1. boundaries at t
    mark("begin, move", s);
    launch_sort(p, g, from, to, w, sort, s);  // 2. cells
    mark("sort", s);
    launch_body_slots(p, bd, to, d_ctl, false, s);
    launch_pack(p, g, to, w, d_ctl, false, s);
    mark("pack (1)", s);
    launch_mdbc(p, g, to, w, st, d_ctl, mdbc_lanes, false, s);  // 3. mDBC
    mark("mdbc (1)", s);
    interact(to, 0, false, s);  // 4. predictor pass
    mark("interaction (1)", s);
    launch_predictor(p, g, to, w, st, mt, d_ctl, s);  // 7a., 1. boundaries at t + dt/2
    launch_bodies(p, bd, to, w, d_ctl, 0, s);         // 5. bodies at t + dt/2
    moor.fork(bd, d_ctl, d_bounds, s);                //    lines t -> t + dt on the host
    mark("predictor, bodies, move", s);
    launch_pack(p, g, to, w, d_ctl, false, s);
    mark("pack (2)", s);
    if (p.mdbc_corrector) launch_mdbc(p, g, to, w, st, d_ctl, mdbc_lanes, false, s);  // 3.
    mark("mdbc (2)", s);
    interact(to, 1, false, s);  // 4. corrector pass
    mark("interaction (2)", s);
    // 7b., periodic y into the period, 6. damping, 1. boundaries at t + dt
    launch_corrector(p, g, to, w, st, mt, d_ctl, s);
    moor.join(s);                              //    the lines' loads
    launch_bodies(p, bd, to, w, d_ctl, 1, s);  // 5. bodies at t + dt
    mark("corrector, bodies, damping, move", s);
    launch_finish_step(p, d_ctl, s);                    // 7c. dt, t
    launch_exclude(p, to, d_ctl, d_bounds, faults, s);  // exclusion, its records
    mark("finish, exclusion", s);
    launch_gauges(p, g, to, w, gs, d_ctl, false, true, s);  // gauges, peaks
    mark("gauges", s);
  }

  /// `steps` ungraphed steps with the phase events; GPU milliseconds per step of each phase.
  std::vector<CudaPhaseTime> profile(int steps) {
    PhaseMarks pm;
    cudaEvent_t start = nullptr;
    WT_CUDA(cudaEventCreate(&start));
    pm.events.push_back(start);
    std::vector<double> ms;
    int done = 0;
    read_control();
    marks = &pm;
    try {
      for (; done < steps; ++done) {
        check_stop();
        const std::uint64_t steps0 = h_ctl->steps;
        write_bounds(1e300, steps0 + 1, h_ctl->t, 4.0 * h_ctl->dt);
        pm.k = 0;
        WT_CUDA(cudaEventRecord(pm.events[0], stream));
        enqueue_step(cur, stream);
        cur = 1 - cur;
        WT_CUDA(cudaStreamSynchronize(stream));
        ms.resize(pm.k, 0.0);
        for (std::size_t k = 0; k < pm.k; ++k) {
          float e = 0.0f;
          WT_CUDA(cudaEventElapsedTime(&e, pm.events[k], pm.events[k + 1]));
          ms[k] += double(e);
        }
        read_control();
        drain_records();
        if (h_ctl->steps == steps0) break;  // the device ran no step (a stop)
      }
    } catch (...) {
      marks = nullptr;
      for (cudaEvent_t e : pm.events) cudaEventDestroy(e);
      throw;
    }
    marks = nullptr;
    for (cudaEvent_t e : pm.events) cudaEventDestroy(e);
    std::vector<CudaPhaseTime> out;
    for (std::size_t k = 0; k < ms.size(); ++k)
      out.push_back({pm.names[k], done > 0 ? ms[k] / done : 0.0});
    return out;
  }

  void launch_step() {
    const int par = cur;
    if (o.use_graph) {
      if (!exec[par]) {
        cudaGraph_t graph = nullptr;
        WT_CUDA(cudaStreamBeginCapture(stream, cudaStreamCaptureModeThreadLocal));
        try {
          enqueue_step(par, stream);
        } catch (...) {
          cudaStreamEndCapture(stream, &graph);
          if (graph) cudaGraphDestroy(graph);
          throw;
        }
        WT_CUDA(cudaStreamEndCapture(stream, &graph));
        WT_CUDA(cudaGraphInstantiate(&exec[par], graph, 0));
        WT_CUDA(cudaGraphDestroy(graph));
      }
      WT_CUDA(cudaGraphLaunch(exec[par], stream));
    } else {
      enqueue_step(par, stream);
    }
    cur = 1 - cur;
  }

  void read_control() {
    WT_CUDA(cudaMemcpyAsync(h_ctl, d_ctl, sizeof(Control), cudaMemcpyDeviceToHost, stream));
    WT_CUDA(cudaStreamSynchronize(stream));
  }

  /// Writes the bounds of the next batch and (with motions) the tables for [t, t + span].
  void write_bounds(double t_stop, std::uint64_t limit, double t, double span) {
    h_bounds->t_stop = t_stop;
    h_bounds->step_limit = limit;
    h_bounds->records_base = records_base;
    h_bounds->table_end = std::numeric_limits<double>::infinity();
    if (has_motion) {
      const double dt_tab = span / double(kTableNodes - 1);
      h_table[0] = t;
      h_table[1] = dt_tab;
      for (std::size_t m = 0; m < c.motions.size(); ++m)
        for (int k = 0; k < kTableNodes; ++k) {
          const MotionSample ms = sample_motion(c.motions[m], t + dt_tab * double(k));
          double* node = h_table + 2 + (m * kTableNodes + std::size_t(k)) * 6;
          for (int a = 0; a < 3; ++a) {
            node[a] = ms.displacement[std::size_t(a)];
            node[3 + a] = ms.velocity[std::size_t(a)];
          }
        }
      h_bounds->table_end = t + span;
      const std::size_t bytes = (2 + c.motions.size() * kTableNodes * 6) * sizeof(double);
      WT_CUDA(cudaMemcpyAsync(d_table, h_table, bytes, cudaMemcpyHostToDevice, stream));
    }
    WT_CUDA(cudaMemcpyAsync(d_bounds, h_bounds, sizeof(Bounds), cudaMemcpyHostToDevice, stream));
  }

  Diagnostics diag() const {
    Diagnostics d;
    d.steps = h_ctl->steps;
    d.dt_min_hits = h_ctl->dt_min_hits;
    d.dt_min_streak = h_ctl->dt_min_streak;
    d.excluded_position = h_ctl->excl_pos;
    d.excluded_density = h_ctl->excl_rho;
    d.excluded_nan = h_ctl->excl_nan;
    d.initial_fluid = initial_fluid;
    d.last_dt = h_ctl->last_dt;
    d.max_fluid_speed = h_ctl->max_speed;
    return d;
  }

  /// The stops, in Simulation::step's order, with its messages (numerical_faults.hpp). The
  /// device ran no step after the one that caused it: h_ctl is that step's.
  void check_stop() const {
    const Control& k = *h_ctl;
    const double t_start = k.t - k.last_dt;  // the failed step's start [s]
    if (k.nan_flag == 3) throw SimulationError(nan_particle_message(k.nan_id, t_start, k.steps));
    if (k.nan_flag != 0)
      throw SimulationError(
          nan_pass_message(k.nan_flag == 1 ? "predictor" : "corrector", t_start, k.steps));
    const double pom = c.parameters.parts_out_max;
    if (parts_out_exceeded(k.excl_pos + k.excl_rho + k.excl_nan, initial_fluid, pom))
      throw SimulationError(parts_out_max_message(
          diag(), k.t, pom, has_last && last.step == k.steps ? &last : nullptr, c.two_d));
    if (k.dt_collapse != 0) {
      PassExtrema e;
      e.visc_dt_max = double(bits_float(k.collapse_red[0]));
      e.ace_max = std::sqrt(double(bits_float(k.collapse_red[1])));
      e.vel_max = std::sqrt(double(bits_float(k.collapse_red[2])));
      throw SimulationError(dt_collapse_message(DtCollapse(k.dt_collapse), k.dt_estimate, e,
                                                download_state(), c, p.dt_min, k.dt_min_streak, k.t,
                                                k.steps));
    }
  }

  static float bits_float(unsigned int b) {
    float v;
    std::memcpy(&v, &b, sizeof v);
    return v;
  }

  void keep_record(const ExcludedParticle& e) {
    excluded.push_back(e);
    last = e;
    has_last = true;
    recorded[e.id] = 1;
  }

  /// After a batch (h_ctl just read): the exclusion records it wrote, into `excluded`. A
  /// batch that overflowed the buffer ended with the step that did (begin_step), so the
  /// particles marked excluded but not yet recorded are exactly that step's rest: they are
  /// found in the particle arrays (still as excluded), their reason by the same rule.
  void drain_records() {
    const unsigned long long fresh = h_ctl->records - records_base;
    if (fresh == 0) return;
    const std::size_t held = std::size_t(std::min<unsigned long long>(fresh, faults.capacity));
    const auto rec = down(faults.records, held);
    for (const ExclusionRecord& r : rec)
      keep_record({r.t,
                   r.step,
                   r.id,
                   r.reason == std::uint32_t(ExclusionCheck::density) ? ExclusionReason::density
                                                                      : ExclusionReason::position,
                   {r.x, r.y, r.z},
                   {double(r.vx), double(r.vy), double(r.vz)},
                   double(r.rho)});
    if (fresh > held) {
      const std::size_t n = std::size_t(p.n);
      const Fields& cf = f[cur];
      const auto kind = down(cf.kind, n);
      const auto id = down(cf.id, n);
      const auto x = down(cf.x, n), y = down(cf.y, n), z = down(cf.z, n);
      const auto vx = down(cf.vx, n), vy = down(cf.vy, n), vz = down(cf.vz, n);
      const auto rho = down(cf.rho, n);
      for (std::size_t i = 0; i < n; ++i) {
        if (kind[i] != kExcluded || recorded[id[i]]) continue;
        if (c.particles.kind[id[i]] != ParticleKind::fluid) continue;
        const ExclusionCheck why = exclusion_check(p.excl, x[i], y[i], z[i], double(vx[i]),
                                                   double(vy[i]), double(vz[i]), double(rho[i]));
        if (why == ExclusionCheck::non_finite) {  // named by nan_id, stops the run
          recorded[id[i]] = 1;
          continue;
        }
        keep_record(
            {h_ctl->t,
             h_ctl->steps,
             id[i],
             why == ExclusionCheck::density ? ExclusionReason::density : ExclusionReason::position,
             {x[i], y[i], z[i]},
             {double(vx[i]), double(vy[i]), double(vz[i])},
             double(rho[i])});
      }
    }
    records_base = h_ctl->records;
  }

  /// Marks the ids the device state holds as excluded (after a load: recorded before).
  void mark_recorded_from_device() {
    std::fill(recorded.begin(), recorded.end(), std::uint8_t(0));
    const std::size_t n = std::size_t(p.n);
    const auto kind = down(f[cur].kind, n);
    const auto id = down(f[cur].id, n);
    for (std::size_t i = 0; i < n; ++i)
      if (kind[i] == kExcluded) recorded[id[i]] = 1;
  }

  std::uint64_t advance(std::uint64_t n, double t_stop) {
    std::uint64_t done = 0;
    read_control();
    while (done < n) {
      check_stop();
      const double t = h_ctl->t, dt = h_ctl->dt;
      if (t >= t_stop - 1e-12) break;
      const std::uint64_t steps0 = h_ctl->steps;
      std::uint64_t batch =
          std::min<std::uint64_t>(n - done, std::uint64_t(std::max(1, o.batch_max)));
      if (t_stop < 1e299 && dt > 0.0) {
        const double est = std::ceil((t_stop - t) / dt) + 1.0;
        if (est < double(batch)) batch = std::max<std::uint64_t>(1, std::uint64_t(est));
      }
      write_bounds(t_stop, steps0 + batch, t, 4.0 * double(batch + 1) * dt);
      for (std::uint64_t k = 0; k < batch; ++k) launch_step();
      read_control();
      drain_records();  // a device-to-host copy only after a batch that excluded particles
      done += h_ctl->steps - steps0;
      moor.check();  // the lines' failure in this batch (its last step), as the CPU throws it
      if (h_ctl->table_overrun) {
        const int zero = 0;
        WT_CUDA(cudaMemcpyAsync(reinterpret_cast<char*>(d_ctl) + offsetof(Control, table_overrun),
                                &zero, sizeof zero, cudaMemcpyHostToDevice, stream));
        WT_CUDA(cudaStreamSynchronize(stream));
        h_ctl->table_overrun = 0;
      } else if (h_ctl->steps == steps0) {
        check_stop();
        break;  // nothing ran: t_stop reached
      }
    }
    check_stop();
    return done;
  }

  /// The floating bodies of the CPU simulation `cpu` (its state at t = 0): definitions,
  /// particle list in id order with the offsets of FloatingBodies (x - c, normals at t = 0),
  /// neighbour masses by id. nx, ny, nz: the device normals by id, which place rotates.
  void init_bodies(const Simulation& cpu, double* nx, double* ny, double* nz) {
    bodies = cpu.bodies();
    if (bodies.empty()) return;
    const std::size_t np = c.particles.size();
    std::vector<float> mass(np);
    std::vector<std::vector<std::uint32_t>> ids(bodies.size());
    for (std::size_t id = 0; id < np; ++id) {
      const bool fluid = c.particles.kind[id] == ParticleKind::fluid;
      mass[id] = float(fluid ? c.constants.massfluid : c.constants.massbound);
      if (c.particles.kind[id] != ParticleKind::floating) continue;
      for (std::size_t b = 0; b < bodies.size(); ++b)
        if (bodies.def(b).mkbound + c.mk_bound_first == c.particles.mk[id]) {
          mass[id] = float(bodies.def(b).particle_mass);
          ids[b].push_back(std::uint32_t(id));
        }
    }
    std::vector<BodyDev> dev(bodies.size());
    std::vector<std::uint32_t> eid;
    std::vector<std::int32_t> owner;
    std::vector<double> r0, n0;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const FloatingDef& d = bodies.def(b);
      BodyDev& B = dev[b];
      B.s = B.s0 = bodies.state(b);
      auto v3 = [](const Vec3& a) { return physics::V3{a[0], a[1], a[2]}; };
      B.inertia = {v3(d.inertia[0]), v3(d.inertia[1]), v3(d.inertia[2])};
      for (std::size_t a = 0; a < 3; ++a) {
        B.dof.translation[a] = d.translation_free[a];
        B.dof.rotation[a] = d.rotation_free[a];
      }
      B.mass = d.mass;
      B.particle_mass = d.particle_mass;
      B.force = B.moment = physics::V3{};
      B.first = int(eid.size());
      B.count = int(ids[b].size());
      for (const std::uint32_t id : ids[b]) {
        eid.push_back(id);
        owner.push_back(std::int32_t(b));
        for (std::size_t a = 0; a < 3; ++a) {
          r0.push_back(c.particles.position[id][a] - d.centre[a]);
          n0.push_back(c.particles.normal[id][a]);
        }
      }
    }
    p.mass_by_id = upload(mass);
    bd.n_bodies = int(dev.size());
    bd.n_entries = int(eid.size());
    bd.body = upload(dev);
    bd.id = upload(eid);
    bd.owner = upload(owner);
    bd.r0 = upload(r0);
    bd.n0 = upload(n0);
    bd.nx = nx;
    bd.ny = ny;
    bd.nz = nz;
    bd.slot = alloc<std::uint32_t>(np);
    bd.gx = c.constants.gravity[0];
    bd.gy = c.constants.gravity[1];
    bd.gz = c.constants.gravity[2];
    bd.ft_pause = c.parameters.ft_pause;
    bd.moor = moor.init(bodies);
  }

  /// The particles (cell order, excluded ones left out), copied from the device.
  ParticleState download_state() const {
    const Impl& m = *this;
    WT_CUDA(cudaStreamSynchronize(m.stream));
    const std::size_t n = std::size_t(m.p.n);
    const Fields& cf = m.f[m.cur];
    const auto x = m.down(cf.x, n), y = m.down(cf.y, n), z = m.down(cf.z, n);
    const auto vx = m.down(cf.vx, n), vy = m.down(cf.vy, n), vz = m.down(cf.vz, n);
    const auto rho = m.down(cf.rho, n);
    const auto id = m.down(cf.id, n);
    const auto kind = m.down(cf.kind, n);
    const auto ax = m.down(m.w.ax, n), ay = m.down(m.w.ay, n), az = m.down(m.w.az, n),
               ar = m.down(m.w.ar, n);
    const auto motion = m.down(m.st.motion, m.c.particles.size());
    const auto xr = m.down(m.st.xref, m.c.particles.size());
    const auto yr = m.down(m.st.yref, m.c.particles.size());
    const auto zr = m.down(m.st.zref, m.c.particles.size());
    const auto nx = m.down(m.st.nx, m.c.particles.size());
    const auto ny = m.down(m.st.ny, m.c.particles.size());
    const auto nz = m.down(m.st.nz, m.c.particles.size());
    std::size_t live = 0;
    for (std::size_t i = 0; i < n; ++i) live += kind[i] != kExcluded ? 1 : 0;
    ParticleState s;
    s.resize(live);
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (kind[i] == kExcluded) continue;
      const std::uint32_t k = id[i];
      s.x[j] = x[i];
      s.y[j] = y[i];
      s.z[j] = z[i];
      s.vx[j] = vx[i];
      s.vy[j] = vy[i];
      s.vz[j] = vz[i];
      s.rho[j] = rho[i];
      s.kind[j] = ParticleKind(kind[i]);
      s.mk[j] = k < m.c.particles.mk.size() ? m.c.particles.mk[k] : 0;
      s.id[j] = k;
      s.motion[j] = motion[k];
      s.x_ref[j] = xr[k];
      s.y_ref[j] = yr[k];
      s.z_ref[j] = zr[k];
      s.nx[j] = nx[k];
      s.ny[j] = ny[k];
      s.nz[j] = nz[k];
      s.ax[j] = ax[i];
      s.ay[j] = ay[i];
      s.az[j] = az[i];
      s.ar[j] = ar[i];
      ++j;
    }
    return s;
  }

  /// The bodies' device state copied into the host mirror.
  void read_bodies() const {
    if (bodies.empty()) return;
    WT_CUDA(cudaStreamSynchronize(stream));
    const auto dev = down(bd.body, bodies.size());
    for (std::size_t b = 0; b < dev.size(); ++b) {
      BodyLoads l;
      l.fluid_force = dev[b].force;
      l.fluid_moment = dev[b].moment;
      moor.mirror(b, l);
      bodies.set_mirror(b, dev[b].s, l);
    }
  }

  template <typename T>
  std::vector<T> down(const T* d, std::size_t n) const {
    std::vector<T> v(n);
    if (n) WT_CUDA(cudaMemcpy(v.data(), d, n * sizeof(T), cudaMemcpyDeviceToHost));
    return v;
  }
};

CudaSimulation::CudaSimulation(const Case& c, CudaOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (!c.floatings.empty() && !options.floating_bodies)
    throw std::invalid_argument(
        c.source +
        ": <floatings>: floating bodies are switched off on the CUDA backend "
        "(CudaOptions::floating_bodies false); run this case with --device cpu");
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
  // (bench/RESULTS.md, seventh session).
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
  p.massfluid = k.massfluid;
  p.massbound = k.massbound;
  p.gx = k.gravity[0];
  p.gy = k.gravity[1];
  p.gz = k.gravity[2];
  p.dt_min = pr.dt_min > 0.0 ? pr.dt_min : pr.coef_dt_min * k.h / k.c0;
  p.dt_fixed = pr.dt_fixed;
  // Exclusion domain: as Simulation (the case's, or the particles' bounding box at t = 0).
  const bool given = pr.domain_min != pr.domain_max;
  for (int a = 0; a < 3; ++a) {
    if (given) {
      p.excl.lo[a] = pr.domain_min[std::size_t(a)];
      p.excl.hi[a] = pr.domain_max[std::size_t(a)];
    } else {
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for (const auto& q : c.particles.position) {
        lo = std::min(lo, q[std::size_t(a)]);
        hi = std::max(hi, q[std::size_t(a)]);
      }
      if (c.particles.size() == 0) lo = hi = 0.0;
      p.excl.lo[a] = lo;
      p.excl.hi[a] = hi;
    }
  }
  p.excl.check_y = !c.two_d && !(cg.period_y > 0.0);  // a periodic y leaves no particle
  p.excl.rho_min = pr.rho_out_min;
  p.excl.rho_max = pr.rho_out_max;
  const float hf = float(k.h);
  physics::PairConstants& pc = p.pair;
  pc.eta2 = 0.01f * hf * hf;
  pc.visc_fluid = {float(pr.visco), hf, float(k.c0)};
  pc.visc_bound = {float(pr.visco * pr.visco_bound_factor), hf, float(k.c0)};
  pc.diff.ddtkh = float(pr.density_dt_value * 2.0 * k.h);
  pc.diff.c0 = float(k.c0);
  pc.diff.eta2 = pc.eta2;
  pc.diff.ddtgz = float(k.rho0 * std::abs(k.gravity[2]) / k.b);
  pc.diff.rho0 = float(k.rho0);
  pc.diff.inv_gamma = float(1.0 / k.gamma);
  pc.ddt = physics::DiffusionMode(int(pr.density_dt));
  pc.mdbc = p.mdbc;
  // Damping zones: the profiles the CPU builds (bodies/damping_zones.cpp).
  std::vector<physics::DampingProfile> prof;
  for (const DampingZone& z : c.damping) prof.push_back(make_damping_profile(z));
  p.n_damping = int(prof.size());
  p.damping = m.upload(prof);

  if (options.cell_reach < 0 || options.cell_reach > 4)
    throw std::invalid_argument("CUDA backend: cell_reach must be 0 (automatic), 1, 2, 3 or 4");
  // The CPU's grid, or the same span and search radius (2h x 1.1) in cells of radius/reach.
  // The CPU's cells per radius, from its cell side (cell_list.hpp: side = radius / reach).
  const int cpu_reach = std::max(1, int(std::lround(2.2 * k.h / cg.size)));
  // Automatic (0): smaller cells, searched deeper, where the pass is bound by its candidates
  // (bench/RESULTS.md, 2026-12-14, H100): in 3D cells of 0.55 h (reach 4; the seed's 3D flume
  // 100.1 -> 71.4 ms a step), unless a periodic y is too narrow for nine of them; in 2D cells
  // of 0.73 h (reach 3; the 2D flume's interaction passes 5 % faster, its step 184.8 -> 181.9
  // us, where reach 4's extra ranges cost what its candidates save).
  int reach = options.cell_reach > 0 ? options.cell_reach : cpu_reach;
  if (options.cell_reach == 0) {
    const int want = c.two_d ? 3 : 4;
    const double side = cg.size * double(cpu_reach) / double(want);
    if (!(cg.period_y > 0.0) || std::floor(cg.period_y / side) >= double(2 * want + 1))
      reach = std::max(cpu_reach, want);
  }
  CellGrid gg = cg;
  if (reach != cpu_reach) {
    const double radius = cg.size * double(cpu_reach);
    gg.size = radius / double(reach);
    for (int a = 0; a < 3; ++a)
      gg.n[std::size_t(a)] =
          std::max(1, int(std::ceil(double(cg.n[std::size_t(a)]) * cg.size / gg.size - 1e-9)));
    if (c.two_d) gg.n[1] = 1;
    if (cg.period_y > 0.0) {
      // The y cells tile the period exactly (CellGrid::make): as many as fit at this side.
      gg.n[1] = int(std::floor(cg.period_y / gg.size));
      if (gg.n[1] < 2 * reach + 1)
        throw std::invalid_argument("CUDA backend: cell_reach " + std::to_string(reach) +
                                    ": the y period holds fewer than " +
                                    std::to_string(2 * reach + 1) + " cells");
      gg.size_y = cg.period_y / double(gg.n[1]);
    } else {
      gg.size_y = gg.size;
    }
  }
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
  m.recorded.assign(c.particles.size(), 0);
  if (m.has_motion) {
    const std::size_t doubles = 2 + c.motions.size() * kTableNodes * 6;
    m.d_table = m.alloc<double>(doubles);
    WT_CUDA(cudaMallocHost(reinterpret_cast<void**>(&m.h_table), doubles * sizeof(double)));
    m.mt = MotionTables{m.d_table, m.d_table + 2, kTableNodes};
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
  launch_mdbc(m.p, m.g, to, m.w, m.st, m.d_ctl, m.mdbc_lanes, true, s);
  m.interact(to, 0, true, s);
  m.cur = 1 - m.cur;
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
  return prop.name;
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

namespace wavetank::solver {

void CudaSimulation::set_gauges(const std::vector<Gauge>& gauges) {
  Impl& m = *impl_;
  for (void* ptr : m.gauge_allocs) cudaFree(ptr);
  m.gauge_allocs.clear();
  m.drop_graphs();
  m.gauge_defs = gauges;
  std::vector<int> type, first{0};
  std::vector<double> points, limit, line, peak;
  int n_maxz = 0;
  for (const Gauge& g : gauges) {
    if (g.type == Gauge::Type::swl) {
      // Points as measure_swl (gauges.cpp; DualSPHysics JGaugeSwl::SetPoints).
      const double dist = std::sqrt((g.point2[0] - g.point0[0]) * (g.point2[0] - g.point0[0]) +
                                    (g.point2[1] - g.point0[1]) * (g.point2[1] - g.point0[1]) +
                                    (g.point2[2] - g.point0[2]) * (g.point2[2] - g.point0[2]));
      const double step0 = g.dp_search > 0.0 ? g.dp_search : 0.5 * m.c.dp;
      unsigned np = unsigned(dist / step0);
      if (dist - step0 * np >= step0 * 0.1) ++np;
      if (np < 1) np = 1;
      Vec3 dir{};
      for (int a = 0; a < 3; ++a) dir[a] = (g.point2[a] - g.point0[a]) / double(np);
      Vec3 pt = g.point0;
      for (unsigned cp = 0; cp <= np; ++cp) {
        points.insert(points.end(), pt.begin(), pt.end());
        for (int a = 0; a < 3; ++a) pt[a] += dir[a];
      }
      type.push_back(0);
      limit.push_back(swl_mass_limit(m.c, g));
      line.insert(line.end(), {dir[2], g.point0[2], g.point2[2]});
    } else {
      points.insert(points.end(), g.point0.begin(), g.point0.end());
      const bool vel = g.type == Gauge::Type::velocity;
      type.push_back(vel ? 1 : 2);
      const double r = maxz_radius(m.c, g);
      limit.push_back(r * r);  // maxz: the squared radius (velocity: not used)
      line.insert(line.end(), {0.0, g.point0[2], g.point0[2]});
      if (!vel) ++n_maxz;
    }
    first.push_back(int(points.size() / 3));
    peak.push_back(initial_peak(g));
  }
  auto up = [&](const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    void* d = nullptr;
    WT_CUDA(cudaMalloc(&d, std::max<std::size_t>(1, v.size()) * sizeof(T)));
    m.gauge_allocs.push_back(d);
    if (!v.empty()) WT_CUDA(cudaMemcpy(d, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice));
    return static_cast<T*>(d);
  };
  Gauges& gs = m.gs;
  gs.n = int(gauges.size());
  gs.n_points = int(points.size() / 3);
  gs.n_maxz = n_maxz;
  gs.lanes = m.o.gauge_lanes == 0 ? 32 : m.o.gauge_lanes;
  gs.type = up(type);
  gs.first = up(first);
  gs.points = up(points);
  gs.sums = up(std::vector<double>(points.size() / 3 * 4, 0.0));
  gs.value = up(std::vector<double>(gauges.size() * 3, 0.0));
  gs.peak = up(peak);
  gs.zmax = up(std::vector<unsigned long long>(gauges.size(), 0ull));
  gs.limit = up(limit);
  gs.line = up(line);
}

void CudaSimulation::measure_gauges() {
  Impl& m = *impl_;
  launch_gauges(m.p, m.g, m.f[m.cur], m.w, m.gs, m.d_ctl, true, true, m.stream);
  WT_CUDA(cudaStreamSynchronize(m.stream));
}

std::vector<GaugeReading> CudaSimulation::readings() const {
  const Impl& m = *impl_;
  WT_CUDA(cudaStreamSynchronize(m.stream));
  const std::size_t n = std::size_t(m.gs.n);
  const auto v = m.down(m.gs.value, 3 * n);
  const auto pk = m.down(m.gs.peak, n);
  std::vector<GaugeReading> r(n);
  for (std::size_t k = 0; k < n; ++k) {
    r[k].value = {v[3 * k], v[3 * k + 1], v[3 * k + 2]};
    r[k].peak = pk[k];
  }
  return r;
}

void CudaSimulation::reset_mooring_peaks() {
  Impl& m = *impl_;
  WT_CUDA(cudaStreamSynchronize(m.stream));  // no host node in flight
  m.moor.reset_peaks();
}

void CudaSimulation::reset_peaks() {
  std::vector<double> peak;
  for (const Gauge& g : impl_->gauge_defs) peak.push_back(initial_peak(g));
  set_peaks(peak);
}

void CudaSimulation::set_peaks(const std::vector<double>& peaks) {
  Impl& m = *impl_;
  if (peaks.size() != m.gauge_defs.size())
    throw std::invalid_argument("set_peaks: " + std::to_string(peaks.size()) + " peaks for " +
                                std::to_string(m.gauge_defs.size()) + " gauges");
  if (!peaks.empty())
    WT_CUDA(
        cudaMemcpy(m.gs.peak, peaks.data(), peaks.size() * sizeof(double), cudaMemcpyHostToDevice));
}

std::vector<Vec3> CudaSimulation::velocities(const std::vector<Vec3>& points) const {
  Impl& m = *impl_;
  if (points.empty()) return {};
  const int np = int(points.size());
  std::vector<int> type(points.size(), 1), first(points.size() + 1);
  std::vector<double> pts, limit(points.size(), 4.0 * m.c.constants.h * m.c.constants.h),
      line(points.size() * 3, 0.0);
  for (int k = 0; k <= np; ++k) first[std::size_t(k)] = k;
  for (const Vec3& q : points) pts.insert(pts.end(), q.begin(), q.end());
  std::vector<void*> mem;
  auto up = [&](const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    void* d = nullptr;
    WT_CUDA(cudaMalloc(&d, std::max<std::size_t>(1, v.size()) * sizeof(T)));
    mem.push_back(d);
    if (!v.empty()) WT_CUDA(cudaMemcpy(d, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice));
    return static_cast<T*>(d);
  };
  Gauges gs{};
  gs.n = np;
  gs.n_points = np;
  gs.lanes = 32;
  gs.type = up(type);
  gs.first = up(first);
  gs.points = up(pts);
  gs.sums = up(std::vector<double>(points.size() * 4, 0.0));
  double* value = up(std::vector<double>(points.size() * 3, 0.0));
  gs.value = value;
  gs.peak = up(std::vector<double>(points.size(), 0.0));
  gs.zmax = up(std::vector<unsigned long long>(points.size(), 0ull));
  gs.limit = up(limit);
  gs.line = up(line);
  std::vector<double> v;
  try {
    launch_gauges(m.p, m.g, m.f[m.cur], m.w, gs, m.d_ctl, true, false, m.stream);
    WT_CUDA(cudaStreamSynchronize(m.stream));
    v = m.down(value, points.size() * 3);
  } catch (...) {
    for (void* d : mem) cudaFree(d);
    throw;
  }
  for (void* d : mem) cudaFree(d);
  std::vector<Vec3> r(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) r[k] = {v[3 * k], v[3 * k + 1], v[3 * k + 2]};
  return r;
}

}  // namespace wavetank::solver

// Checkpoint state (io/checkpoint.hpp, both backends' format): the live particles of the
// current buffer in their current order (float velocities and densities widen to double and
// narrow back exactly), the control block's time, dt and counters, the bodies' rigid states
// and the mooring loads at the present pose, the body particles' normals, the lines' state.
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
  const std::size_t n = std::size_t(m.p.n);
  const Fields& f = m.f[m.cur];
  const auto x = m.down(f.x, n), y = m.down(f.y, n), z = m.down(f.z, n);
  const auto vx = m.down(f.vx, n), vy = m.down(f.vy, n), vz = m.down(f.vz, n);
  const auto rho = m.down(f.rho, n);
  const auto id = m.down(f.id, n);
  const auto kind = m.down(f.kind, n);
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] == kExcluded) continue;
    c.id.push_back(id[i]);
    c.x.push_back(x[i]);
    c.y.push_back(y[i]);
    c.z.push_back(z[i]);
    c.vx.push_back(double(vx[i]));
    c.vy.push_back(double(vy[i]));
    c.vz.push_back(double(vz[i]));
    c.rho.push_back(double(rho[i]));
  }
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
