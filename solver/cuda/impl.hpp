// Private to the CUDA backend: CudaSimulation's state on the host side (device memory, the
// control block's pinned copy, the graphs, the exclusion records, the bodies' host mirror)
// and the step recipe as a sequence of kernel launches (the same order as Simulation::step),
// captured in a CUDA Graph (one per buffer parity, since the sort gathers into the other
// copy of the arrays) and replayed in batches with the device deciding which steps run.
// Host code only: compiled by the host compiler; the kernels and their launchers are in the
// .cu files (device_data.cuh declares them).
#pragma once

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
#include <utility>
#include <vector>

#include "cuda/device_data.cuh"
#include "cuda/moorings.cuh"
#include "wavetank/solver/bodies/damping_zones.hpp"
#include "wavetank/solver/bodies/motion.hpp"
#include "wavetank/solver/cuda_backend.hpp"
#include "wavetank/solver/gauges.hpp"

namespace wavetank::solver {

using namespace cuda;

namespace cuda {
/// Motion table nodes per batch (write_bounds): a cubic Hermite table of every motion.
constexpr int kTableNodes = 257;
}  // namespace cuda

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
  /// The cell list (Work::start) describes f[cur]: false from construction or a loaded state
  /// until the first step's sort. The gauges read it; sort_cells() makes it valid.
  bool cells_valid = false;
  /// set_motion_corrections: added to the motions when their tables are written.
  std::vector<MotionCorrection> corrections;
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
  std::vector<StepRecord> step_records;    ///< since the last take_step_records()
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
    if (p.verlet_steps > 0) return enqueue_verlet_step(par, s);
    Fields from = f[par], to = f[1 - par];
    launch_begin_step(d_ctl, d_bounds, has_motion, faults, s);
    launch_move(p, from, st, mt, d_ctl, 0.0, s);  // 1. boundaries at t
    mark("begin, move", s);
    launch_sort(p, g, from, to, w, sort, s);  // 2. cells
    mark("sort", s);
    launch_body_slots(p, bd, to, d_ctl, false, s);
    launch_pack(p, g, to, w, d_ctl, false, s);
    mark("pack (1)", s);
    launch_mdbc(p, g, to, w, st, d_ctl, mdbc_lanes, o.trim_ranges, false, s);  // 3. mDBC
    mark("mdbc (1)", s);
    interact(to, 0, false, s);  // 4. predictor pass
    mark("interaction (1)", s);
    launch_predictor(p, g, to, w, st, mt, d_ctl, s);  // 7a., 1. boundaries at t + dt/2
    launch_bodies(p, bd, to, w, d_ctl, 0, s);         // 5. bodies at t + dt/2
    moor.fork(bd, d_ctl, d_bounds, false, s);         //    lines t -> t + dt on the host
    mark("predictor, bodies, move", s);
    launch_pack(p, g, to, w, d_ctl, false, s);
    mark("pack (2)", s);
    if (p.mdbc_corrector)
      launch_mdbc(p, g, to, w, st, d_ctl, mdbc_lanes, o.trim_ranges, false, s);  // 3.
    mark("mdbc (2)", s);
    interact(to, 1, false, s);  // 4. corrector pass
    mark("interaction (2)", s);
    // 7b., periodic y into the period, 6. damping, 1. boundaries at t + dt
    launch_corrector(p, g, to, w, st, mt, d_ctl, s);
    moor.join(s);                              //    the lines' loads
    launch_bodies(p, bd, to, w, d_ctl, 1, s);  // 5. bodies at t + dt
    mark("corrector, bodies, damping, move", s);
    launch_finish_step(p, d_ctl, d_bounds, s);          // 7c. dt, t
    launch_exclude(p, to, d_ctl, d_bounds, faults, s);  // exclusion, its records
    mark("finish, exclusion", s);
    launch_gauges(p, g, to, w, gs, d_ctl, false, true, s);  // gauges, peaks
    mark("gauges", s);
  }

  /// A Verlet step (StepAlgorithm 1; Simulation::step_verlet's recipe): one pass, one update.
  void enqueue_verlet_step(int par, cudaStream_t s) {
    Fields from = f[par], to = f[1 - par];
    launch_begin_step(d_ctl, d_bounds, has_motion, faults, s);
    launch_move(p, from, st, mt, d_ctl, 0.0, s);  // 1. boundaries at t
    mark("begin, move", s);
    launch_sort(p, g, from, to, w, sort, s);  // 2. cells
    mark("sort", s);
    launch_body_slots(p, bd, to, d_ctl, false, s);
    launch_pack(p, g, to, w, d_ctl, false, s);
    mark("pack", s);
    launch_mdbc(p, g, to, w, st, d_ctl, mdbc_lanes, o.trim_ranges, false, s);  // 3. mDBC
    mark("mdbc", s);
    interact(to, 0, false, s);  // 4. the one pass
    mark("interaction", s);
    moor.fork(bd, d_ctl, d_bounds, true, s);  //    lines t -> t + dt from the step-start pose
    // 7., periodic y into the period, 6. damping, 1. boundaries at t + dt
    launch_verlet(p, g, to, w, st, mt, d_ctl, s);
    moor.join(s);                              //    the lines' loads
    launch_bodies(p, bd, to, w, d_ctl, 2, s);  // 5. bodies at t + dt (the pass's loads)
    mark("verlet, bodies, damping, move", s);
    launch_finish_step(p, d_ctl, d_bounds, s);          // 7c. dt, t, the Verlet counter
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
    h_bounds->steps_base = h_ctl->steps;
    h_bounds->table_end = std::numeric_limits<double>::infinity();
    if (has_motion) {
      const double dt_tab = span / double(kTableNodes - 1);
      h_table[0] = t;
      h_table[1] = dt_tab;
      for (std::size_t m = 0; m < c.motions.size(); ++m)
        for (int k = 0; k < kTableNodes; ++k) {
          const double tk = t + dt_tab * double(k);
          const MotionSample ms = corrections.empty()
                                      ? sample_motion(c.motions[m], tk)
                                      : sample_motion(c.motions[m], tk, corrections[m]);
          physics::write_node(rigid_motion(ms, c.motions[m].axis_point),
                              h_table + 2 + (m * kTableNodes + std::size_t(k)) * kTableStride);
        }
      h_bounds->table_end = t + span;
      const std::size_t bytes =
          (2 + c.motions.size() * kTableNodes * kTableStride) * sizeof(double);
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
      throw SimulationError(nan_pass_message(k.nan_flag == 2      ? "corrector"
                                             : p.verlet_steps > 0 ? "interaction"
                                                                  : "predictor",
                                             t_start, k.steps));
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
  /// <savedt>: the records of the batch's steps (those since steps0) onto the host's list.
  void drain_step_log(std::uint64_t steps0) {
    if (!p.step_log) return;
    const std::size_t n =
        std::size_t(std::min<unsigned long long>(h_ctl->steps - steps0, p.step_log_capacity));
    if (n == 0) return;
    const auto rec = down(p.step_log, n);
    step_records.insert(step_records.end(), rec.begin(), rec.end());
  }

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

  /// Sorts f[cur] into f[1 - cur] and builds the cell list, as a step starts: the state is
  /// the same particles in cell order (a step after it sorts them again).
  void sort_cells() {
    launch_sort(p, g, f[cur], f[1 - cur], w, sort, stream);
    cur = 1 - cur;
    WT_CUDA(cudaStreamSynchronize(stream));
    cells_valid = true;
  }

  std::uint64_t advance(std::uint64_t n, double t_stop) {
    std::uint64_t done = 0;
    read_control();
    while (done < n) {
      check_stop();
      const double t = h_ctl->t, dt = h_ctl->dt;
      if (t >= t_stop - 1e-12) break;
      if (min_fluid_reached(h_ctl->excl_pos + h_ctl->excl_rho + h_ctl->excl_nan, initial_fluid,
                            faults.min_fluid))
        break;  // MinFluidStop: the run ends here (the driver says so)
      const std::uint64_t steps0 = h_ctl->steps;
      std::uint64_t batch =
          std::min<std::uint64_t>(n - done, std::uint64_t(std::max(1, o.batch_max)));
      if (t_stop < 1e299 && dt > 0.0) {
        const double est = std::ceil((t_stop - t) / dt) + 1.0;
        if (est < double(batch)) batch = std::max<std::uint64_t>(1, std::uint64_t(est));
      }
      write_bounds(t_stop, steps0 + batch, t, 4.0 * double(batch + 1) * dt);
      for (std::uint64_t k = 0; k < batch; ++k) launch_step();
      cells_valid = true;  // every step sorts
      read_control();
      drain_records();  // a device-to-host copy only after a batch that excluded particles
      drain_step_log(steps0);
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
    const auto strain = m.w.sps_strain ? m.down(m.w.sps_strain, m.c.particles.size())
                                       : std::vector<physics::SymTensor>{};
    const auto m1 =
        m.w.verlet_m1 ? m.down(m.w.verlet_m1, m.c.particles.size()) : std::vector<float4>{};
    std::size_t live = 0;
    for (std::size_t i = 0; i < n; ++i) live += kind[i] != kExcluded ? 1 : 0;
    ParticleState s;
    s.resize(live);
    s.sps_strain.resize(strain.empty() ? 0 : live);
    for (auto* v : {&s.vxm1, &s.vym1, &s.vzm1, &s.rhom1}) v->resize(m1.empty() ? 0 : live);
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
      if (!strain.empty()) s.sps_strain[j] = strain[k];
      if (!m1.empty()) {
        s.vxm1[j] = m1[k].x;
        s.vym1[j] = m1[k].y;
        s.vzm1[j] = m1[k].z;
        s.rhom1[j] = m1[k].w;
      }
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

}  // namespace wavetank::solver
