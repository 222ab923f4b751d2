// Private to the CUDA backend: the device-side data of a simulation (raw pointers, plain
// structs), the control block that keeps t and dt on the device, the argument structs of the
// kernel drivers, and error checking. Included by the .cu files and by the backend's host
// side (impl.hpp); nvcc never sees Eigen, pugixml or the case reader.
#pragma once

#include <cuda_runtime.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "cuda/moorings_data.hpp"
#include "wavetank/solver/numerical_faults.hpp"
#include "wavetank/solver/physics/damping.hpp"
#include "wavetank/solver/physics/imposed_motion.hpp"
#include "wavetank/solver/physics/mdbc.hpp"
#include "wavetank/solver/physics/rigid_body.hpp"
#include "wavetank/solver/physics/shifting.hpp"
#include "wavetank/solver/physics/sph_pair.hpp"
#include "wavetank/solver/step_record.hpp"

namespace wavetank::solver::cuda {

/// Kind codes on the device: ParticleKind's values, and one for excluded particles (sorted
/// after every cell, never a neighbour).
constexpr std::uint8_t kFixed = 0, kMoving = 1, kFloating = 2, kFluid = 3, kExcluded = 255;

inline void check(cudaError_t e, const char* what, const char* file, int line) {
  if (e != cudaSuccess)
    throw std::runtime_error(std::string("CUDA: ") + what + " failed at " + file + ":" +
                             std::to_string(line) + ": " + cudaGetErrorString(e));
}
#define WT_CUDA(call) ::wavetank::solver::cuda::check((call), #call, __FILE__, __LINE__)
#define WT_CUDA_LAUNCH(name) \
  ::wavetank::solver::cuda::check(cudaGetLastError(), name, __FILE__, __LINE__)

/// The arrays the per-step sort reorders (two copies, swapped each step).
struct Fields {
  double *x, *y, *z;    ///< position [m]
  float *vx, *vy, *vz;  ///< velocity [m/s]
  float* rho;           ///< density [kg/m^3]
  std::uint32_t* id;    ///< index in the case's particles
  std::uint8_t* kind;   ///< kFixed..kFluid, kExcluded
};

/// Arrays in the current (sorted) order that every step rewrites before reading.
struct Work {
  double *x0, *y0, *z0;       ///< position at the step start [m]
  float *vx0, *vy0, *vz0;     ///< [m/s]
  float* rho0;                ///< [kg/m^3]
  float *ax, *ay, *az;        ///< [m/s^2]
  float* ar;                  ///< [kg/(m^3 s)]
  float4* pos;                ///< (x - origin [m], pressure [Pa]) as floats
  float4* vel;                ///< (v [m/s], rho [kg/m^3], negative for boundaries)
  std::uint32_t* key;         ///< cell of each particle before the sort
  std::uint32_t* cell;        ///< cell of each particle after the sort
  std::uint32_t* perm;        ///< sorted i <- unsorted perm[i]
  std::uint32_t* count;       ///< particles per cell (ncells+2 entries; zero between sorts)
  const std::uint32_t* iota;  ///< 0, 1, ..., n-1 (the radix sort's values; null otherwise)
  std::uint32_t* start;       ///< CSR: cell c holds [start[c], start[c+1]); ncells+2 entries
  /// [k] the sorted index of the k-th boundary particle (Params::bound_rank), rewritten by
  /// every sort: the mDBC pass runs over this list, not over all particles.
  std::uint32_t* bound_slot;
  /// mDBC SlipMode 2 and 3 (null otherwise), written by the mDBC pass for the boundary
  /// particles: (tangential velocity the viscosity sees [m/s], 1 wet / 0 switched off).
  float4* wall;
  /// mDBC (null otherwise): the ghost-node sums of each boundary particle (physics::
  /// MdbcFloatSums::s, sum r of the k-th boundary particle at [r n_bound + k]), from the sums
  /// kernel to the solve kernel.
  float* mdbc_sums;
  /// NoPenetration (null otherwise): the mDBC normal of each boundary particle [m] (written
  /// with `wall`), and per fluid particle the corrector pass's mean correction of each
  /// component (x, y, z [m/s], 0 where nothing corrected it; w unused), which the corrector
  /// applies (physics::no_penetration_update).
  float4* wall_n;
  float4* nopen;
  /// Shifting (null otherwise): per fluid particle grad C and div r of the pass whose update
  /// shifts (the corrector's, Verlet's one), which that update turns into the shift
  /// (physics/shifting.hpp).
  physics::ShiftSum* shift;
  /// ViscoTreatment 2 (null otherwise): each particle's strain rate from the last interaction
  /// pass, by id (never reordered) [1/s], and tau/rho^2 in the sorted order, which the pack
  /// kernel derives from it before each pass (zero for non-fluid particles) [m^5/(kg s^2)].
  physics::SymTensor* sps_strain;
  physics::SymTensor* tau;
  /// StepAlgorithm 1 (null otherwise): each particle's velocity [m/s] and density [kg/m^3]
  /// of the step before the last, q^{n-1} (physics/verlet.hpp), by id (never reordered).
  float4* verlet_m1;
};

/// Per-particle data indexed by id (never reordered).
struct Static {
  const std::int32_t* motion;        ///< index of the motion table (-1: none)
  const double *xref, *yref, *zref;  ///< moving boundaries: rest position [m]
  const double *nx, *ny, *nz;        ///< mDBC normal to the ghost node [m]
};

struct Grid {
  double ox, oy, oz;  ///< origin [m]
  double size;        ///< cell side in x and z [m]
  double size_y;      ///< cell side in y [m] (= size unless periodic in y)
  double period_y;    ///< periodic y (YPeriodicInc*): the period [m], from oy; 0: not periodic
  int nx, ny, nz;
  std::uint32_t ncells;  ///< nx ny nz; key ncells marks excluded particles
  int reach;             ///< cells searched on each side: 1 (cells >= 2h) or 2 (cells >= h)
};

/// Device-resident step control. The host writes only `bounds` between batches.
struct Bounds {
  double t_stop;                  ///< no step starts at t >= t_stop [s]
  double table_end;               ///< motion tables cover up to this time [s]
  unsigned long long step_limit;  ///< no step starts once steps == step_limit
  /// Control::records when the batch started: a record's slot in the buffer is
  /// records - records_base (the host copies the buffer after each batch).
  unsigned long long records_base;
  /// Control::steps when the batch started: a step's slot in Params::step_log.
  unsigned long long steps_base;
};

struct Control {
  double t;          ///< [s]
  double dt;         ///< the step to take next [s]
  double last_dt;    ///< [s]
  double max_speed;  ///< fluid, after the last corrector pass [m/s]
  unsigned long long steps, dt_min_hits, excl_pos, excl_rho, excl_nan;
  unsigned int red[2][3];  ///< float bits of: max visc term, max |a|^2, max |v|^2, per pass
  int active;              ///< this step runs
  /// A non-finite value stopped the run: 1 or 2 a reduction of the predictor or corrector
  /// pass, 3 the state of particle nan_id (the first found).
  int nan_flag;
  int table_overrun;  ///< a step would have needed motion beyond table_end
  unsigned int nan_id;
  unsigned long long dt_min_streak;  ///< consecutive steps, up to the last, raised to DtMin
  unsigned long long records;        ///< exclusion records written since the start (all batches)
  double dt_estimate;                ///< dt collapse: the estimate of the stop's step [s]
  unsigned int collapse_red[3];      ///< dt collapse: the reductions (red) of that pass
  int dt_collapse;                   ///< DtCollapse of the stop (0: none)
  /// Verlet: steps since the last Euler step (physics::verlet_stage's count).
  unsigned long long verlet_count;
};

/// One fluid particle excluded on the device, as the host writes it to excluded.csv
/// (ExcludedParticle): written by the exclusion kernel at the end of the step.
struct ExclusionRecord {
  double t;                 ///< end of the step [s]
  unsigned long long step;  ///< that step's number
  double x, y, z;           ///< [m]
  float vx, vy, vz;         ///< [m/s]
  float rho;                ///< [kg/m^3]
  std::uint32_t id;
  std::uint32_t reason;  ///< ExclusionCheck::position or density
};

/// The fault rules' constants and the exclusion record buffer (fixed capacity; a step that
/// overflows it ends the batch, and the host recovers the records it could not hold).
struct Faults {
  ExclusionRecord* records;
  unsigned long long capacity;
  unsigned long long initial_fluid;
  double parts_out_max;  ///< PartsOutMax [-]
  /// MinFluidStop's count (min_fluid_count): no step starts with fewer fluid particles left.
  unsigned long long min_fluid;
};

/// Motion tables: per motion, nodes at t0 + k dt of the rigid motion (displacement xyz [m],
/// velocity xyz [m/s], rotation quaternion wxyz [-], angular velocity xyz [rad/s], at
/// physics/imposed_motion.hpp's kNode* offsets) sampled on the host by sample_motion
/// (bodies/motion.hpp), read by physics::interpolate_nodes (cubic Hermite of the displacement
/// and of the rotation vector, linear rates). The host rewrites the block (head, then data)
/// before each batch of steps.
constexpr int kTableStride = physics::kNodeSize;
struct MotionTables {
  const double* head;  ///< {t0 [s], dt [s]}
  const double* data;  ///< [motion][node][kTableStride]
  int nodes;           ///< nodes per motion
  /// Turning motions (null when none): per motion the centre of its rotation [m] and 1 for a
  /// turning motion, 0 for a translation (4 numbers each); the case's mDBC normals by id [m],
  /// and the normals mDBC reads (Static's arrays), which the move turns with the particle.
  const double* axes;
  const double *n0x, *n0y, *n0z;
  double *nx, *ny, *nz;
};

/// Everything a step's kernels read (constants of the case).
struct Params {
  int n;  ///< particles (excluded ones included, at the end after the sort)
  bool two_d;
  bool mdbc;
  bool mdbc_corrector;            ///< mDBC before the corrector's pass too (MDBCCorrector)
  physics::MdbcSlip slip;         ///< SlipMode (Work::wall unless vel0)
  bool no_penetration;            ///< NoPenetration (Work::wall_n, Work::nopen)
  physics::ShiftConstants shift;  ///< Shifting (Work::shift unless mode none)
  double dp;                      ///< particle spacing [m]
  bool wendland;
  double h;         ///< [m]
  double support2;  ///< (2h)^2 [m^2]
  double c0, cfl, rho0, gamma;
  double b;                     ///< Tait B [Pa] (the case's, derived or given)
  double massfluid, massbound;  ///< [kg]
  double gx, gy, gz;            ///< [m/s^2]
  double dt_min, dt_fixed;      ///< [s]
  /// StepAlgorithm 1: VerletSteps (>= 1); 0 under the symplectic scheme.
  unsigned long long verlet_steps;
  ExclusionLimits excl;  ///< exclusion domain and density range
  physics::PairConstants pair;
  int n_damping;
  const physics::DampingProfile* damping;
  /// By particle id: the mass a neighbour sees [kg] (massbound, or a floating body's
  /// masspart); null without floating bodies (boundary neighbours weigh massbound).
  const float* mass_by_id;
  int n_bound;  ///< boundary particles (fixed, moving, floating): never excluded
  /// By particle id: its rank among the boundary particles (id order), -1 for fluid.
  const std::int32_t* bound_rank;
  /// <savedt> (Backend::record_steps): a StepRecord per step of the batch, or null.
  StepRecord* step_log;
  unsigned long long step_log_capacity;  ///< records it holds (the batch's most steps)
};

/// One floating body on the device (the state FloatingBodies keeps on the host).
struct BodyDev {
  physics::RigidState s;   ///< now
  physics::RigidState s0;  ///< at the step's start
  physics::M3 inertia;     ///< body frame (= case axes at t = 0) [kg m^2]
  physics::Dof dof;
  double mass;                ///< [kg] (2D: [kg/m])
  double particle_mass;       ///< masspart [kg]
  physics::V3 force, moment;  ///< fluid loads of the last stage [N], [N m]
  int first, count;           ///< its entries in BodyData's particle list
};

/// The floating bodies: a list of their particles ("entries", body by body, in id order)
/// with the body-frame offsets of t = 0, and the slot of each particle id in the current
/// (sorted) order, rewritten after every sort.
struct BodyData {
  int n_bodies;
  int n_entries;
  BodyDev* body;
  const std::uint32_t* id;    ///< [entry] particle id
  const std::int32_t* owner;  ///< [entry] body
  const double* r0;           ///< [entry][3] x - c at t = 0 [m]
  const double* n0;           ///< [entry][3] mDBC normal at t = 0 [m]
  double *nx, *ny, *nz;       ///< by id: the normals mDBC reads (Static's arrays) [m]
  std::uint32_t* slot;        ///< by id: index in the sorted arrays (body particles only)
  double gx, gy, gz;          ///< [m/s^2]
  double ft_pause;            ///< bodies held still before this time [s]
  /// [body] the mooring lines' loads (cuda/moorings.cuh), null without lines.
  const MooringLoad* moor;
};

/// Gauges measured on the device every step.
struct Gauges {
  int n;                 ///< gauges
  int n_points;          ///< points of all gauges
  const int* type;       ///< 0 swl, 1 velocity, 2 maxz
  const int* first;      ///< first point of gauge g in `points`; points of g: first[g+1]-first[g]
  const double* points;  ///< [point][3] [m]
  double* sums;          ///< [point][5]: sum W V, sum W V u, v, w, sum W m
  double* value;         ///< [g][3]: (0, 0, eta) or (u, v, w) [m] or [m/s]
  double* peak;          ///< [g]: max eta [m] or max speed [m/s]
  unsigned long long* zmax;  ///< [g] ordered bits of the maxz reduction
  const double* limit;       ///< [g] swl mass threshold [kg]; maxz: squared radius [m^2]
  const double* line;        ///< [g][3]: step of the line in z, point0 z, point2 z [m]
  int n_maxz;                ///< gauges of type maxz
  int lanes;                 ///< threads per point in the sums (4, 8, 16 or 32)
};

// Kernel drivers (one argument struct each; all asynchronous on `stream`).
/// Runs the step only if no fault stopped the run (NaN, dt collapse, PartsOutMax) and the
/// record buffer did not overflow in the batch.
void launch_begin_step(Control* ctl, const Bounds* b, bool has_motion, const Faults& fl,
                       cudaStream_t s);
void launch_move(const Params& p, Fields f, Static st, MotionTables mt, const Control* ctl,
                 double frac, cudaStream_t s);
/// How the cell sort runs (CudaOptions::counting_sort) and CUB's scratch for it.
struct SortPlan {
  bool counting = true;  ///< the counting sort; false: CUB's radix sort
  int key_bits = 1;      ///< the radix sort's key bits (cells + the sentinel)
  void* temp = nullptr;
  std::size_t temp_bytes = 0;
};
/// Keys, the cell starts, a stable sort by cell, gather from `from` into `to` (sort.cu).
void launch_sort(const Params& p, const Grid& g, Fields from, Fields to, Work w,
                 const SortPlan& plan, cudaStream_t s);
/// CUB's scratch bytes for `plan` (its temp and temp_bytes unused).
std::size_t sort_temp_bytes(const SortPlan& plan, int n, std::uint32_t ncells);
/// mDBC's ghost-node densities of the boundary particles, `lanes` threads each, from the
/// packed copies (launch_pack runs first); writes rho and the boundary's packed entries.
/// trim: the rows and cells around the ghost node that reach within the support only.
void launch_mdbc(const Params& p, const Grid& g, Fields f, Work w, Static st, const Control* ctl,
                 int lanes, bool trim, bool force, cudaStream_t s);
void launch_pack(const Params& p, const Grid& g, Fields f, Work w, const Control* ctl, bool force,
                 cudaStream_t s);
/// trim: search grid.cuh's for_each_range_near (rows and cells beyond the support skipped).
void launch_interact(const Params& p, const Grid& g, Fields f, Work w, Control* ctl, int pass,
                     int block, int lanes, bool trim, bool force, cudaStream_t s);
/// The same pass compiled with --use_fast_math (interaction_fast.cu).
void launch_interact_fast(const Params& p, const Grid& g, Fields f, Work w, Control* ctl, int pass,
                          int block, int lanes, bool trim, bool force, cudaStream_t s);
/// 7a. The predictor stage (physics/symplectic.hpp), then the moving boundaries at t + dt/2.
void launch_predictor(const Params& p, const Grid& g, Fields f, Work w, Static st, MotionTables mt,
                      const Control* ctl, cudaStream_t s);
/// 7b. The corrector stage, then per fluid particle the periodic wrap into the period (no-op
/// without one) and the damping zones (6.), and the moving boundaries at t + dt.
void launch_corrector(const Params& p, const Grid& g, Fields f, Work w, Static st, MotionTables mt,
                      const Control* ctl, cudaStream_t s);
/// 7. Verlet (StepAlgorithm 1, physics/verlet.hpp): the step's update from its one pass, then
/// the periodic wrap and the damping zones (6.) of the fluid, and the moving boundaries at
/// t + dt; q^{n-1} (Work::verlet_m1) takes the step's start values.
void launch_verlet(const Params& p, const Grid& g, Fields f, Work w, Static st, MotionTables mt,
                   const Control* ctl, cudaStream_t s);
/// dt from the passes (one under Verlet, with its counter), t, the dt-collapse rules.
void launch_finish_step(const Params& p, Control* ctl, const Bounds* b, cudaStream_t s);
/// Marks the fluid particles that leave the run (exclusion_check) and records them.
void launch_exclude(const Params& p, Fields f, Control* ctl, const Bounds* b, const Faults& fl,
                    cudaStream_t s);
/// Floating bodies (bodies.cu): slots after the sort; per stage (pass 0: predictor at t,
/// 1: corrector at t + dt/2, 2: a Verlet step's update from t) the force reduction, the body's
/// step and its particles.
void launch_body_slots(const Params& p, const BodyData& b, Fields f, const Control* ctl, bool force,
                       cudaStream_t s);
void launch_bodies(const Params& p, const BodyData& b, Fields f, Work w, const Control* ctl,
                   int pass, cudaStream_t s);
void launch_gauges(const Params& p, const Grid& g, Fields f, Work w, Gauges gs, const Control* ctl,
                   bool force, bool update_peak, cudaStream_t s);
/// Force gauges (physics/gauge_force.hpp): adds to force[3 k .. 3 k + 2] the force of the
/// fluid on the boundary particles whose gauge_by_id[id] is k (-1: none) [N]; `force` zeroed
/// by the caller.
void launch_gauge_forces(const Params& p, const Grid& g, Fields f, Work w, const int* gauge_by_id,
                         double* force, cudaStream_t s);

}  // namespace wavetank::solver::cuda
