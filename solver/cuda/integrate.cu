// Step control and integration on the device (DESIGN.md steps 1, 6, 7), the CUDA twins of
// cpu/integrator.cpp, bodies/damping_zones.cpp and the end of Simulation::step():
//  - begin_step: decides on the device whether this step runs (t < t_stop, the step budget,
//    the motion tables cover t + dt, no NaN so far) and clears the pass reductions, so that a
//    batch of captured steps replays without the host reading anything;
//  - move: imposed motions (piston, sinusoid, file) from the host-sampled tables;
//  - predictor / corrector: physics/symplectic.hpp, each fused with the imposed motion at
//    the stage's end and the corrector with the periodic wrap and the damping zones
//    (physics/damping.hpp, DampingProfile::factors);
//  - verlet: physics/verlet.hpp's update (StepAlgorithm 1), fused as the corrector;
//  - finish_step: dt from both passes, or Verlet's one (physics/time_step.hpp), DtMin and the
//    dt-collapse rules (numerical_faults.hpp's dt_collapse_step, as the CPU), t += dt, and
//    Verlet's step counter;
//  - exclude: fluid particles out of the domain or the density range, or non-finite
//    (numerical_faults.hpp's exclusion_check, as the CPU), are marked excluded (they sort
//    after every cell and are never neighbours again) and recorded in the Faults buffer.
#include "cuda/device_data.cuh"
#include "wavetank/solver/physics/imposed_motion.hpp"
#include "wavetank/solver/physics/symplectic.hpp"
#include "wavetank/solver/physics/time_step.hpp"
#include "wavetank/solver/physics/verlet.hpp"

namespace wavetank::solver::cuda {

namespace {

int blocks(int n, int b) { return (n + b - 1) / b; }

__global__ void begin_step_kernel(Control* c, const Bounds* b, bool has_motion, Faults fl) {
  const bool fits = !has_motion || c->t + c->dt <= b->table_end;
  // A stop (NaN, dt collapse, PartsOutMax) ends the run at the step that caused it, as on the
  // CPU; a full record buffer ends the batch so that the host can empty it.
  const bool stopped =
      c->nan_flag != 0 || c->dt_collapse != 0 ||
      parts_out_exceeded(c->excl_pos + c->excl_rho + c->excl_nan, fl.initial_fluid,
                         fl.parts_out_max) ||
      c->records - b->records_base > fl.capacity ||
      min_fluid_reached(c->excl_pos + c->excl_rho + c->excl_nan, fl.initial_fluid, fl.min_fluid);
  const bool run = !stopped && c->steps < b->step_limit && c->t < b->t_stop - 1e-12;
  c->active = run && fits ? 1 : 0;
  if (run && !fits) c->table_overrun = 1;
  for (int p = 0; p < 2; ++p)
    for (int k = 0; k < 3; ++k) c->red[p][k] = 0u;
}

struct MoveArgs {
  int n;
  Fields f;
  Static st;
  MotionTables mt;
  const Control* ctl;
  double frac;  ///< the stage time is t + frac dt
};

// Moving boundary particle i at stage time t: the tables' rigid motion between the two nodes
// about t (physics::interpolate_nodes: cubic Hermite of the displacement and of the rotation
// vector; linear for the velocities).
__device__ void move_particle(int i, Fields f, const Static& st, const MotionTables& mt, double t) {
  const std::uint32_t id = f.id[i];
  const int m = st.motion[id];
  if (m < 0) return;
  const double t0 = mt.head[0], tdt = mt.head[1];
  double s = (t - t0) / tdt;
  if (s < 0.0) s = 0.0;
  const double smax = double(mt.nodes - 1);
  if (s > smax) s = smax;
  int k = int(s);
  if (k > mt.nodes - 2) k = mt.nodes - 2;
  const double u = s - double(k);
  const double* n0 =
      mt.data + (std::size_t(m) * std::size_t(mt.nodes) + std::size_t(k)) * kTableStride;
  const double* n1 = n0 + kTableStride;
  const bool turns = mt.axes && mt.axes[4 * m + 3] != 0.0;
  const double* ax = turns ? mt.axes + 4 * m : nullptr;
  const physics::RigidMotion rm = physics::interpolate_nodes(
      n0, n1, u, tdt, turns ? physics::V3{ax[0], ax[1], ax[2]} : physics::V3{});
  if (turns) {
    // A turning motion (physics/imposed_motion.hpp, as the CPU's move_boundaries); its mDBC
    // normal turns with it.
    const double p[3] = {st.xref[id], st.yref[id], st.zref[id]};
    double x[3], w[3];
    physics::place_rigid(rm, p, x, w);
    f.x[i] = x[0];
    f.y[i] = x[1];
    f.z[i] = x[2];
    f.vx[i] = float(w[0]);
    f.vy[i] = float(w[1]);
    f.vz[i] = float(w[2]);
    const double n[3] = {mt.n0x[id], mt.n0y[id], mt.n0z[id]};
    double nt[3];
    physics::turn_normal(rm, n, nt);
    mt.nx[id] = nt[0];
    mt.ny[id] = nt[1];
    mt.nz[id] = nt[2];
    return;
  }
  f.x[i] = st.xref[id] + rm.d.x;
  f.y[i] = st.yref[id] + rm.d.y;
  f.z[i] = st.zref[id] + rm.d.z;
  f.vx[i] = float(rm.v.x);
  f.vy[i] = float(rm.v.y);
  f.vz[i] = float(rm.v.z);
}

__global__ void move_kernel(MoveArgs a) {
  if (!a.ctl->active) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n || a.f.kind[i] != kMoving) return;
  move_particle(i, a.f, a.st, a.mt, a.ctl->t + a.frac * a.ctl->dt);
}

/// The predictor and corrector stages: the integration of every particle, fused with what
/// the stage does to the same particle afterwards (one kernel instead of four): the imposed
/// motion of the moving boundaries at the stage's end time and, after the corrector, the
/// periodic wrap and the damping zones of the fluid. Floating bodies (bodies.cu, between
/// these in the recipe) touch only their own particles, so the order per particle is that of
/// the step's recipe.
struct IntegrateArgs {
  int n;
  double rho0;
  bool keep_wall_rho;  ///< SlipMode 2 and 3: walls keep their mDBC density (no rho0 floor)
  Fields f;
  Work w;
  const Control* ctl;
  Static st;
  MotionTables mt;      ///< data null: no imposed motion
  double oy, period_y;  ///< periodic y (period 0: none) [m]
  int zones;
  const physics::DampingProfile* prof;
  unsigned long long verlet_steps;  ///< Verlet only
  physics::ShiftConstants shift;    ///< Shifting (Work::shift unless its mode is none)
};

// Shifting (physics/shifting.hpp; CPU: Simulation::corrector, Simulation::verlet): the
// displacement of fluid particle i from its pass's sums and the velocity (vx, vy, vz) [m/s]
// the update starts from.
__device__ physics::ShiftDisplacement shift_of(const IntegrateArgs& a, int i, double vx, double vy,
                                               double vz, double dt) {
  if (!a.w.shift) return {0.0, 0.0, 0.0};
  return physics::shift_displacement(a.shift, a.w.shift[i], vx, vy, vz, dt);
}

// Periodic y (DualSPHysics's YPeriodicInc*; CPU: Simulation::wrap_periodic): a fluid particle
// that left the period [oy, oy + period) re-enters from the other side. Its neighbours across
// the seam come from the wrapped cell rows of the search (grid.cuh, range_trim.hpp), which
// carry the image's shift.
__device__ void wrap_periodic(int i, Fields f, double oy, double period) {
  f.y[i] = physics::wrap_into_period(f.y[i], oy, period);
}

// Damping zones (physics/damping.hpp, DampingProfile::factors; CPU: bodies/damping_zones.cpp).
__device__ void damp(int i, Fields f, int zones, const physics::DampingProfile* prof, double dt) {
  const double p[3] = {f.x[i], f.y[i], f.z[i]};
  double vx = f.vx[i], vy = f.vy[i], vz = f.vz[i];
  for (int z = 0; z < zones; ++z) {
    double fk[3];
    prof[z].factors(p, dt, fk);
    vx *= fk[0];
    vy *= fk[1];
    vz *= fk[2];
  }
  f.vx[i] = float(vx);
  f.vy[i] = float(vy);
  f.vz[i] = float(vz);
}

/// Whether boundary particle i keeps the density the mDBC pass gave it (physics::
/// mdbc_slip_applies: SlipMode 2 and 3 walls, and floating particles with a normal).
__device__ bool keeps_mdbc_density(const IntegrateArgs& a, int i, std::uint8_t kind) {
  if (!a.keep_wall_rho) return false;  // the normals may be absent (DBC)
  const std::uint32_t id = a.f.id[i];
  return physics::mdbc_slip_applies(true, kind == kFloating, a.st.nx[id], a.st.ny[id], a.st.nz[id]);
}

__global__ void predictor_kernel(IntegrateArgs a) {
  if (!a.ctl->active) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n) return;
  const std::uint8_t kind = a.f.kind[i];
  if (kind == kExcluded) return;
  const double dt = a.ctl->dt;
  const double x0 = a.f.x[i], y0 = a.f.y[i], z0 = a.f.z[i];
  const float vx0 = a.f.vx[i], vy0 = a.f.vy[i], vz0 = a.f.vz[i], rho0 = a.f.rho[i];
  a.w.x0[i] = x0;
  a.w.y0[i] = y0;
  a.w.z0[i] = z0;
  a.w.vx0[i] = vx0;
  a.w.vy0[i] = vy0;
  a.w.vz0[i] = vz0;
  a.w.rho0[i] = rho0;
  const double rho = physics::symplectic_half(double(rho0), double(a.w.ar[i]), dt);
  if (kind == kFluid) {
    a.f.rho[i] = float(rho);
    a.f.x[i] = physics::symplectic_half(x0, double(vx0), dt);
    a.f.y[i] = physics::symplectic_half(y0, double(vy0), dt);
    a.f.z[i] = physics::symplectic_half(z0, double(vz0), dt);
    a.f.vx[i] = float(physics::symplectic_half(double(vx0), double(a.w.ax[i]), dt));
    a.f.vy[i] = float(physics::symplectic_half(double(vy0), double(a.w.ay[i]), dt));
    a.f.vz[i] = float(physics::symplectic_half(double(vz0), double(a.w.az[i]), dt));
  } else {
    // As cpu/integrator.cpp: the rho0 floor, except SlipMode 2 and 3 walls and floating
    // particles with a normal.
    if (!keeps_mdbc_density(a, i, kind))
      a.f.rho[i] = float(physics::wall_density_floor(rho, a.rho0));
    if (kind == kMoving && a.mt.data) move_particle(i, a.f, a.st, a.mt, a.ctl->t + 0.5 * dt);
  }
}

__global__ void corrector_kernel(IntegrateArgs a) {
  if (!a.ctl->active) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n) return;
  const std::uint8_t kind = a.f.kind[i];
  if (kind == kExcluded) return;
  const double dt = a.ctl->dt;
  const double rho_new =
      physics::symplectic_density(double(a.w.rho0[i]), double(a.w.ar[i]), double(a.f.rho[i]), dt);
  if (kind == kFluid) {
    a.f.rho[i] = float(rho_new);
    const double vx1 = double(a.w.vx0[i]) + dt * double(a.w.ax[i]);
    const double vy1 = double(a.w.vy0[i]) + dt * double(a.w.ay[i]);
    const double vz1 = double(a.w.vz0[i]) + dt * double(a.w.az[i]);
    // NoPenetration (physics/mdbc.hpp; CPU: Simulation::corrector): per component, v^n plus
    // its mean correction and the displacement with that velocity where one was made.
    const float4 np = a.w.nopen ? a.w.nopen[i] : make_float4(0.f, 0.f, 0.f, 0.f);
    // Shifting: from v^{n+1/2}, the velocity before this update.
    const physics::ShiftDisplacement d =
        shift_of(a, i, double(a.f.vx[i]), double(a.f.vy[i]), double(a.f.vz[i]), dt);
    double vx, vy, vz, x, y, z;
    physics::no_penetration_update(double(a.w.vx0[i]), vx1, a.w.x0[i], np.x, dt, vx, x);
    physics::no_penetration_update(double(a.w.vy0[i]), vy1, a.w.y0[i], np.y, dt, vy, y);
    physics::no_penetration_update(double(a.w.vz0[i]), vz1, a.w.z0[i], np.z, dt, vz, z);
    a.f.x[i] = x + d.x;
    a.f.y[i] = y + d.y;
    a.f.z[i] = z + d.z;
    a.f.vx[i] = float(vx);
    a.f.vy[i] = float(vy);
    a.f.vz[i] = float(vz);
    if (a.period_y > 0.0) wrap_periodic(i, a.f, a.oy, a.period_y);
    if (a.zones > 0) damp(i, a.f, a.zones, a.prof, dt);
  } else {
    if (!keeps_mdbc_density(a, i, kind))
      a.f.rho[i] = float(physics::wall_density_floor(rho_new, a.rho0));
    if (kind == kMoving && a.mt.data) move_particle(i, a.f, a.st, a.mt, a.ctl->t + dt);
  }
}

// Verlet (cpu/verlet.cpp's twin): the fluid's x, v, rho from q^n, q^{n-1} and the rates of the
// step's one pass; walls integrate their density; then what the corrector fuses after its
// update. q^{n-1} is by id, so that the thread of a particle reads and writes its own entry.
__global__ void verlet_kernel(IntegrateArgs a) {
  if (!a.ctl->active) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.n) return;
  const std::uint8_t kind = a.f.kind[i];
  if (kind == kExcluded) return;
  const double dt = a.ctl->dt;
  const physics::VerletStage vs = physics::verlet_stage(a.ctl->verlet_count, a.verlet_steps);
  const std::uint32_t id = a.f.id[i];
  const float4 m1 = a.w.verlet_m1[id];
  const double x0 = a.f.x[i], y0 = a.f.y[i], z0 = a.f.z[i];
  const float vx0 = a.f.vx[i], vy0 = a.f.vy[i], vz0 = a.f.vz[i], rho0 = a.f.rho[i];
  a.w.x0[i] = x0;
  a.w.y0[i] = y0;
  a.w.z0[i] = z0;
  a.w.verlet_m1[id] = make_float4(vx0, vy0, vz0, rho0);
  const double rb = vs.euler ? double(rho0) : double(m1.w);
  const double rho_new = physics::verlet_update(rb, double(a.w.ar[i]), vs.factor, dt);
  if (kind == kFluid) {
    const double ax = a.w.ax[i], ay = a.w.ay[i], az = a.w.az[i];
    const physics::ShiftDisplacement d = shift_of(a, i, vx0, vy0, vz0, dt);  // from v^n
    a.f.x[i] = physics::verlet_position(x0, double(vx0), ax, dt) + d.x;
    a.f.y[i] = physics::verlet_position(y0, double(vy0), ay, dt) + d.y;
    a.f.z[i] = physics::verlet_position(z0, double(vz0), az, dt) + d.z;
    a.f.vx[i] = float(physics::verlet_update(vs.euler ? vx0 : m1.x, ax, vs.factor, dt));
    a.f.vy[i] = float(physics::verlet_update(vs.euler ? vy0 : m1.y, ay, vs.factor, dt));
    a.f.vz[i] = float(physics::verlet_update(vs.euler ? vz0 : m1.z, az, vs.factor, dt));
    a.f.rho[i] = float(rho_new);
    if (a.period_y > 0.0) wrap_periodic(i, a.f, a.oy, a.period_y);
    if (a.zones > 0) damp(i, a.f, a.zones, a.prof, dt);
  } else {
    if (!a.keep_wall_rho) a.f.rho[i] = float(physics::wall_density_floor(rho_new, a.rho0));
    if (kind == kMoving && a.mt.data) move_particle(i, a.f, a.st, a.mt, a.ctl->t + dt);
  }
}

struct FinishArgs {
  double h, c0, cfl, dt_min, dt_fixed;
  unsigned long long verlet_steps;  ///< 0: symplectic (two passes)
  Control* ctl;
  const Bounds* b;
  StepRecord* log;  ///< <savedt>: the batch's step records, or null
  unsigned long long log_capacity;
};

__device__ bool finite_bits(unsigned int b) { return b < 0x7f800000u; }

__global__ void finish_step_kernel(FinishArgs a) {
  Control* c = a.ctl;
  if (!c->active) return;
  for (int p = 0; p < 2; ++p)
    for (int k = 0; k < 3; ++k)
      if (!finite_bits(c->red[p][k]) && c->nan_flag == 0) c->nan_flag = 1 + p;
  // The smaller of both passes' estimates (the predictor's on a tie, as Simulation::step);
  // Verlet has one pass.
  const int passes = a.verlet_steps > 0 ? 1 : 2;
  double dtn = 1e300;
  int by = 0;
  for (int p = 0; p < passes; ++p) {
    const double visc = double(__uint_as_float(c->red[p][0]));
    const double ace = sqrt(double(__uint_as_float(c->red[p][1])));
    const double vel = sqrt(double(__uint_as_float(c->red[p][2])));
    const double d =
        a.dt_fixed > 0.0 ? a.dt_fixed : physics::variable_dt(a.h, a.c0, a.cfl, ace, vel, visc);
    if (d < dtn) {
      dtn = d;
      by = p;
    }
  }
  const DtCollapse rule = dt_collapse_step(dtn, DtLimits{a.dt_min, a.dt_fixed, a.cfl, a.h, a.c0},
                                           c->dt_min_hits, c->dt_min_streak);
  if (rule != DtCollapse::none) {
    c->dt_collapse = int(rule);
    c->dt_estimate = dtn;
    for (int k = 0; k < 3; ++k) c->collapse_red[k] = c->red[by][k];
  }
  if (a.log) {
    // The step's record (Simulation::end_step's): its start, its dt and the terms of the
    // estimate that chose the next one.
    const unsigned long long slot = c->steps - a.b->steps_base;
    if (slot < a.log_capacity) {
      const double visc = double(__uint_as_float(c->red[by][0]));
      const double ace = sqrt(double(__uint_as_float(c->red[by][1])));
      const double vel = sqrt(double(__uint_as_float(c->red[by][2])));
      const physics::DtTerms d = physics::dt_terms(a.h, a.c0, ace, vel, visc);
      a.log[slot] = StepRecord{c->t, c->dt, a.cfl * d.force, a.cfl * d.acoustic, ace, visc, vel};
    }
  }
  if (dtn < a.dt_min) dtn = a.dt_min;  // DualSPHysics's clamp
  c->t += c->dt;
  c->last_dt = c->dt;
  c->dt = dtn;
  c->max_speed = sqrt(double(__uint_as_float(c->red[passes - 1][2])));
  if (a.verlet_steps > 0)
    c->verlet_count = physics::verlet_stage(c->verlet_count, a.verlet_steps).next_count;
  ++c->steps;
}

struct ExcludeArgs {
  Params p;
  Fields f;
  Control* ctl;
  const Bounds* b;
  Faults fl;
};

__global__ void exclude_kernel(ExcludeArgs a) {
  if (!a.ctl->active) return;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= a.p.n || a.f.kind[i] != kFluid) return;
  const double x = a.f.x[i], y = a.f.y[i], z = a.f.z[i];
  const float vx = a.f.vx[i], vy = a.f.vy[i], vz = a.f.vz[i], rho = a.f.rho[i];
  const ExclusionCheck why =
      exclusion_check(a.p.excl, x, y, z, double(vx), double(vy), double(vz), double(rho));
  if (why == ExclusionCheck::keep) return;
  a.f.kind[i] = kExcluded;
  if (why == ExclusionCheck::non_finite) {
    atomicAdd(&a.ctl->excl_nan, 1ull);
    if (atomicCAS(&a.ctl->nan_flag, 0, 3) == 0) a.ctl->nan_id = a.f.id[i];
    return;
  }
  atomicAdd(why == ExclusionCheck::position ? &a.ctl->excl_pos : &a.ctl->excl_rho, 1ull);
  // The record (the few excluded particles of a step; an overflow ends the batch, see Faults).
  const unsigned long long slot = atomicAdd(&a.ctl->records, 1ull) - a.b->records_base;
  if (slot >= a.fl.capacity) return;
  ExclusionRecord& r = a.fl.records[slot];
  r.t = a.ctl->t;
  r.step = a.ctl->steps;
  r.x = x;
  r.y = y;
  r.z = z;
  r.vx = vx;
  r.vy = vy;
  r.vz = vz;
  r.rho = rho;
  r.id = a.f.id[i];
  r.reason = std::uint32_t(why);
}

}  // namespace

void launch_begin_step(Control* ctl, const Bounds* b, bool has_motion, const Faults& fl,
                       cudaStream_t s) {
  begin_step_kernel<<<1, 1, 0, s>>>(ctl, b, has_motion, fl);
  WT_CUDA_LAUNCH("begin_step_kernel");
}

void launch_move(const Params& p, Fields f, Static st, MotionTables mt, const Control* ctl,
                 double frac, cudaStream_t s) {
  if (p.n == 0 || mt.data == nullptr) return;
  move_kernel<<<blocks(p.n, 256), 256, 0, s>>>(MoveArgs{p.n, f, st, mt, ctl, frac});
  WT_CUDA_LAUNCH("move_kernel");
}

void launch_predictor(const Params& p, const Grid& g, Fields f, Work w, Static st, MotionTables mt,
                      const Control* ctl, cudaStream_t s) {
  if (p.n == 0) return;
  predictor_kernel<<<blocks(p.n, 256), 256, 0, s>>>(
      IntegrateArgs{p.n, p.rho0, p.slip != physics::MdbcSlip::vel0, f, w, ctl, st, mt, g.oy,
                    g.period_y, p.n_damping, p.damping, p.verlet_steps, p.shift});
  WT_CUDA_LAUNCH("predictor_kernel");
}

void launch_corrector(const Params& p, const Grid& g, Fields f, Work w, Static st, MotionTables mt,
                      const Control* ctl, cudaStream_t s) {
  if (p.n == 0) return;
  corrector_kernel<<<blocks(p.n, 256), 256, 0, s>>>(
      IntegrateArgs{p.n, p.rho0, p.slip != physics::MdbcSlip::vel0, f, w, ctl, st, mt, g.oy,
                    g.period_y, p.n_damping, p.damping, p.verlet_steps, p.shift});
  WT_CUDA_LAUNCH("corrector_kernel");
}

void launch_verlet(const Params& p, const Grid& g, Fields f, Work w, Static st, MotionTables mt,
                   const Control* ctl, cudaStream_t s) {
  if (p.n == 0) return;
  verlet_kernel<<<blocks(p.n, 256), 256, 0, s>>>(
      IntegrateArgs{p.n, p.rho0, p.slip != physics::MdbcSlip::vel0, f, w, ctl, st, mt, g.oy,
                    g.period_y, p.n_damping, p.damping, p.verlet_steps, p.shift});
  WT_CUDA_LAUNCH("verlet_kernel");
}

void launch_finish_step(const Params& p, Control* ctl, const Bounds* b, cudaStream_t s) {
  finish_step_kernel<<<1, 1, 0, s>>>(FinishArgs{p.h, p.c0, p.cfl, p.dt_min, p.dt_fixed,
                                                p.verlet_steps, ctl, b, p.step_log,
                                                p.step_log_capacity});
  WT_CUDA_LAUNCH("finish_step_kernel");
}

void launch_exclude(const Params& p, Fields f, Control* ctl, const Bounds* b, const Faults& fl,
                    cudaStream_t s) {
  if (p.n == 0) return;
  exclude_kernel<<<blocks(p.n, 256), 256, 0, s>>>(ExcludeArgs{p, f, ctl, b, fl});
  WT_CUDA_LAUNCH("exclude_kernel");
}

}  // namespace wavetank::solver::cuda
