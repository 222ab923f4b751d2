// The case model: everything a simulation needs, as a plain struct with no behaviour.
// The DualSPHysics/GenCase XML reader (case/xml_reader) fills it; the backends read it.
// Units are SI throughout; positions are in the case's frame (z up, gravity along -z).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wavetank::wavetheory {
class PaddleLaw;
}

namespace wavetank::solver {

namespace mooring {
struct MooringConfig;
}

using Vec3 = std::array<double, 3>;

/// What a particle is. Fixed and moving are boundary particles; floating are boundary
/// particles of a rigid body (floating-bodies issue); fluid is fluid.
enum class ParticleKind : std::uint8_t { fixed = 0, moving = 1, floating = 2, fluid = 3 };

/// The initial particles, structure of arrays, one entry per particle.
struct InitialParticles {
  std::vector<Vec3> position;   ///< [m]
  std::vector<Vec3> velocity;   ///< [m/s]
  std::vector<double> density;  ///< [kg/m^3]
  std::vector<ParticleKind> kind;
  std::vector<std::uint32_t> mk;  ///< DualSPHysics mk (mkbound + 11, or mkfluid + 1... as GenCase)
  std::vector<Vec3> normal;       ///< mDBC boundary normal to the ghost node [m] (0 if none)
  std::size_t size() const { return position.size(); }
};

enum class KernelType { wendland, cubic_spline };
enum class BoundaryMethod { dbc, mdbc };
/// DualSPHysics's SlipMode of mDBC (v5.4): the velocity a wall shows the fluid.
enum class SlipMode { vel0 = 1, no_slip = 2, free_slip = 3 };
enum class StepAlgorithm { symplectic, verlet };
enum class DensityDiffusion { none, molteni, fourtakas, fourtakas_full };
/// ViscoTreatment: Monaghan's artificial viscosity (1) or laminar viscosity with the SPS
/// turbulence closure (2), physics/viscosity.hpp.
enum class ViscoTreatment { artificial = 1, laminar_sps = 2 };

/// Physical constants (the <constantsdef> element), resolved: "auto" values computed.
struct Constants {
  Vec3 gravity{0.0, 0.0, -9.81};  ///< [m/s^2]
  double rho0 = 1000.0;           ///< reference density [kg/m^3]
  double hswl = 0.0;              ///< still-water level height used for the speed of sound [m]
  double gamma = 7.0;             ///< Tait exponent [-]
  double coefsound = 20.0;        ///< c0 = coefsound * sqrt(g hswl) [-] when speedsound is auto
  double c0 = 0.0;                ///< speed of sound [m/s] (resolved)
  double coefh = 1.0;             ///< h = coefh * sqrt(3 dp^2) in 3D, sqrt(2 dp^2) in 2D [-]
  double h = 0.0;                 ///< smoothing length [m] (resolved)
  double cflnumber = 0.2;         ///< CFL coefficient [-]
  double b = 0.0;                 ///< Tait constant B = c0^2 rho0 / gamma [Pa] (resolved)
  double massfluid = 0.0;         ///< fluid particle mass rho0 dp^D [kg] (resolved)
  double massbound = 0.0;         ///< boundary particle mass [kg] (resolved)
};

/// One entry of <special><timeout> (DualSPHysics's JDsOutputTime): from `time` on, an output
/// every `interval`.
struct TimeOutSegment {
  double time = 0.0;      ///< [s], >= 0, increasing from entry to entry
  double interval = 0.0;  ///< [s], > 0
};

/// The run parameters (the <parameters> element), DualSPHysics codes mapped to enums. The keys,
/// their defaults and ranges are declared in solver/case/parameter_table.cpp, from which the
/// reader starts; tests/solver/case/test_parameter_table.cpp holds these defaults to it.
struct Parameters {
  StepAlgorithm step = StepAlgorithm::symplectic;
  /// VerletSteps: with StepAlgorithm 1, every this many steps one is an Euler step
  /// (physics/verlet.hpp) [-], a whole number >= 1.
  double verlet_steps = 40.0;
  /// DtAllParticles: the time step's largest speed over every particle (true) or over the
  /// fluid and floating particles (false, DualSPHysics's default).
  bool dt_all_particles = false;
  /// MinFluidStop: the run ends (normally, its outputs written) once fewer than this fraction
  /// of the initial fluid particles are left [-], in [0, 1]; 0: never.
  double min_fluid_stop = 0.0;
  KernelType kernel = KernelType::wendland;
  BoundaryMethod boundary = BoundaryMethod::dbc;
  /// MDBCCorrector: the mDBC ghost-node pass also before the symplectic corrector's
  /// interaction; false (DualSPHysics's default, JSph::LoadConfigParameters): only before the
  /// predictor's, the corrector's pass reading the boundary densities it set.
  bool mdbc_corrector = false;
  /// SlipMode (mDBC only): 1 the wall's own velocity (English et al. 2022, the seed's); 2
  /// no-slip and 3 free-slip, DualSPHysics v5.4's mDBC with the pressure clone and dry walls
  /// switched off (physics/mdbc.hpp, slip_state).
  SlipMode slip = SlipMode::vel0;
  /// NoPenetration (SlipMode 2 or 3 only): fluid particles at a wall's surface have their
  /// velocity towards it reflected, component by component (physics/mdbc.hpp,
  /// no_penetration_add).
  bool no_penetration = false;
  ViscoTreatment visco_treatment = ViscoTreatment::artificial;
  /// Visco: the artificial viscosity's alpha [-] (ViscoTreatment 1), or the kinematic
  /// viscosity nu [m^2/s] of the laminar term (ViscoTreatment 2; water: 1e-6), as DualSPHysics
  double visco = 0.01;
  double visco_bound_factor = 1.0;  ///< multiplies Visco in fluid-boundary pairs [-]
  DensityDiffusion density_dt = DensityDiffusion::none;
  double density_dt_value = 0.1;  ///< delta [-]
  /// Shifting: DualSPHysics's particle shifting (physics/shifting.hpp), its code 0-3: none,
  /// near no boundary (1), near no fixed boundary (2), everywhere (3).
  int shifting = 0;
  double shift_coef = -2.0;  ///< ShiftCoef: A of dr = A h |u| dt grad C [-], <= 0
  /// ShiftTFS: the free-surface threshold of div r [-] (0: not used; 1.5 in 2D, 2.75 in 3D
  /// in DualSPHysics's examples), below the dimension.
  double shift_tfs = 0.0;
  double coef_dt_min = 0.05;  ///< dtmin = coef_dt_min * h / c0 unless dt_min given [-]
  double dt_ini = 0.0;        ///< initial dt [s] (0: h / c0 based)
  double dt_min = 0.0;        ///< [s] (0: from coef_dt_min)
  double dt_fixed = 0.0;      ///< [s] (0: variable dt)
  double time_max = 1.0;      ///< [s]
  double time_out = 0.01;     ///< output interval [s]
  /// <special><timeout>: the output times as a table (output_times.hpp), which replaces
  /// time_out for the outputs' schedule when not empty; time_out stays the default interval
  /// of force and mesh gauges and of <savedt>.
  std::vector<TimeOutSegment> time_out_table;
  double parts_out_max = 1.0;   ///< allowed fraction of fluid particles excluded [-]
  double rho_out_min = 700.0;   ///< [kg/m^3]
  double rho_out_max = 1300.0;  ///< [kg/m^3]
  Vec3 domain_min{};            ///< simulation domain lower corner [m]
  Vec3 domain_max{};            ///< simulation domain upper corner [m]
  /// IncZ, the older growth of the domain's top: posmax z = the particles' top + inc_z times
  /// their height (DualSPHysics v5.0 JSph::LoadConfigParameters: CfgDomainParticlesPrcMax.z,
  /// deprecated there; not combined with <simulationdomain>) [-]
  double inc_z = 0.0;
  /// Periodic boundaries per axis x, y, z. DualSPHysics makes an axis periodic when any of its
  /// keys XPeriodicIncY/XPeriodicIncZ, YPeriodicIncX/YPeriodicIncZ, ZPeriodicIncX/ZPeriodicIncY
  /// is present (JSph::LoadCaseConfig), whatever its value; periodic_increment[axis] is the
  /// shift of the other coordinates across that period [m]. The seed's 3D case is y-periodic.
  std::array<bool, 3> periodic{false, false, false};
  std::array<Vec3, 3> periodic_increment{};
  double ft_pause = 0.0;  ///< FtPause: floating bodies held still until this time [s]
};

/// Active wave absorption at a piston (DualSPHysics's <awas_zsurf>; Altomare et al. 2017,
/// "Long-crested wave generation and absorption for SPH-based DualSPHysics model", Coastal
/// Engineering 127, eq. 12): the run driver (awas.hpp) measures the surface at a gauge in front
/// of the paddle and adds sqrt(g/d) (eta_target - eta_measured) to the paddle's velocity. The
/// reader keeps what was written; awas.hpp resolves the defaults against the case.
struct AwasConfig {
  std::optional<double> start;  ///< start of the correction [s] (unset: the law's start + ramp)
  double swl = 0.0;             ///< still-water level z [m]
  int elevation_order = 2;      ///< order of the target elevation at the gauge (1 or 2)
  /// The gauge's distance in front of the paddle: gauge_x times [m], h or dp, as written
  /// (value, valueh, valuedp); unset: 5 dp.
  enum class Unit { metres, h, dp };
  std::optional<double> gauge_x;
  Unit gauge_x_unit = Unit::metres;
  double gauge_y = 0.0;                  ///< [m]
  std::optional<double> gauge_zmin;      ///< lower end of the gauge's line [m] (unset: domain)
  std::optional<double> gauge_zmax;      ///< upper end [m] (unset: domain)
  double gauge_dp = 0.1;                 ///< step of the line [-] times dp
  std::optional<double> mass_coef;       ///< surface mass threshold [-] times the fluid mass
  double limit_ace = 2.0;                ///< correction acceleration limit [-] times the law's peak
  double drift_stroke = 0.0;             ///< drift correction trigger [-] times the amplitude
  double drift_period = 0.0;             ///< drift correction duration [-] times the period
  double drift_power = 1.0;              ///< drift correction profile exponent [-] (>= 1)
  std::optional<double> control_period;  ///< control update interval [s] (unset: period / 100)
  double law_period = 0.0;               ///< the paddle's (peak) period T [s], from its element
  double law_ramp = 0.0;                 ///< the paddle's start ramp [s], from its element
  std::string where;                     ///< FILE:LINE of <awas_zsurf>, for messages
};

/// A moving boundary motion of one mk (the <motion> element).
struct Motion {
  enum class Type {
    none,
    rect_sinusoidal,
    file,
    piston_wave,
    paddle_law,
    rotation,
    rot_sinusoidal,
    rect,      ///< <mvrect>: constant velocity
    rect_ace,  ///< <mvrectace>: constant acceleration
    rot_ace,   ///< <mvrotace>: constant angular acceleration
    rot_file,  ///< <mvrotfile>: an angle series
    chain,     ///< movements run one after the other (<begin mov>, next=): `segments`
    /// <mvcir>, <mvcirace>, <mvcirsinu>: a translation that carries the point cir_ref round
    /// the axis (cir_point, cir_dir) by the angle of the mvrot, mvrotace or mvrotsinu law
    /// (omega_rot, rot_accel, rot_*); the boundary keeps its orientation.
    circular,
    circular_ace,
    circular_sinusoidal,
    /// <mvrotadvfile>: three angles from a file about `axis_point` (euler_* below);
    /// <mvpathfile>: the same and a translation from the file (movecenter true).
    rot_adv_file,
    path_file
  } type = Type::none;
  std::uint32_t mkbound = 0;  ///< which boundary mk moves
  double start = 0.0;         ///< [s]
  double duration = -1.0;     ///< [s] (-1: until the end)
  // rect_sinusoidal: x(t) = amplitude * sin(2 pi freq t + phase) per axis.
  Vec3 amplitude{};  ///< [m]
  Vec3 frequency{};  ///< [Hz]
  Vec3 phase{};      ///< [rad]
  // file: time and displacement columns, linear interpolation.
  std::vector<double> file_time;        ///< [s]
  std::vector<Vec3> file_displacement;  ///< [m]
  std::string file;                     ///< the motion file's path as resolved (file type)
  /// file / rot_file of an <objreal> (mvrectfile, mvfile, mvrotfile): DualSPHysics's
  /// JMotionObj::ProcesTime reads the file at file_time[0] + tau and moves by the change from
  /// its first row (DfLastPos = DfPos[0]); false (a piston's usefiledata): the values as
  /// they are, at tau.
  bool file_from_first_row = false;
  // piston_wave: DualSPHysics <wavepaddles><piston>, driven by wavetheory's Madsen.
  int wave_order = 2;
  double depth = 0.0;        ///< [m]
  double wave_height = 0.0;  ///< [m]
  double wave_period = 0.0;  ///< [s]
  double wave_phase = 0.0;   ///< [rad]
  double ramp = 0.0;         ///< [periods]
  Vec3 piston_dir{1.0, 0.0, 0.0};
  // rotation (<mvrot>): angle = omega_rot (t - start) about the axis below; rot_sinusoidal
  // (<mvrotsinu>): angle = rot_amplitude (sin(2 pi rot_frequency tau + rot_phase) -
  // sin(rot_phase)), from the rest position as mvrectsinu.
  double omega_rot = 0.0;      ///< [rad/s]
  double rot_amplitude = 0.0;  ///< [rad]
  double rot_frequency = 0.0;  ///< [Hz]
  double rot_phase = 0.0;      ///< [rad]
  // rect (<mvrect>): displacement lin_velocity tau; rect_ace (<mvrectace>): v0 tau +
  // lin_accel tau^2 / 2, v0 = lin_velocity (its <velini>) or, without one, the velocity the
  // previous movement of a chain ended with. rot_ace (<mvrotace>): angle w0 tau +
  // rot_accel tau^2 / 2, w0 = omega_rot likewise (initial_given). rot_file (<mvrotfile>):
  // file_time and file_angle, interpolated linearly.
  Vec3 lin_velocity{};        ///< [m/s]
  Vec3 lin_accel{};           ///< [m/s^2]
  double rot_accel = 0.0;     ///< [rad/s^2]
  bool initial_given = true;  ///< rect_ace / rot_ace / circular_ace: <velini> was given
  /// rect_sinusoidal / rot_sinusoidal / circular_sinusoidal: <phase> was given; without it a
  /// movement of a chain continues its predecessor's phase (DualSPHysics's PhasePrev).
  bool phase_given = true;
  std::vector<double> file_angle;  ///< rot_file: angle at each file_time [rad]
  /// rot_adv_file / path_file (DualSPHysics's JMotionMovRotAdvFile, JMotionMovPathFile): at
  /// file time file_time[0] + tau the angles a (linear between rows) give the rotation
  /// M(a) M(a_0)^-1 about axis_point (the <center>), M(a) = R_e0(a1) R_e1(a2) R_e2(a3) for the
  /// axes e0 e1 e2 of `euler_axes` (<intrinsic> false, DualSPHysics's default) or
  /// R_e2(a3) R_e1(a2) R_e0(a1) (true); path_file adds the translation file_displacement(t) -
  /// file_displacement[0] after it.
  std::vector<Vec3> file_angles3;  ///< [rad]
  std::string euler_axes = "XYZ";
  bool euler_intrinsic = false;
  // circular*: the reference point [m] and the axis (a point [m], unit direction) it turns
  // about, right-handed (DualSPHysics JMotionMovCir: ref, axisp1 -> axisp2).
  Vec3 cir_ref{}, cir_point{}, cir_dir{0.0, 0.0, 1.0};
  /// chain: the movements in the order they run from <begin mov>; each runs for its duration
  /// (<= 0: until the end), from where the previous left the boundary, then hands over to
  /// segments[next[k]] (-1: none, the boundary stays where it is). Their start is 0 (tau of
  /// the chain); each turns about its own axis (case axes), translations and turns in any
  /// order (a rigid motion, bodies/motion.hpp). The chain's axis_point is the centre of its
  /// samples (its first turn's axis point) and `turns` says whether any movement turns.
  std::vector<Motion> segments;
  std::vector<int> next;
  /// <begin finish>: the motion stops at this time [s] (held where it is), if set.
  std::optional<double> finish;
  // paddle_law: a wavemaker law of wavetheory (paddle_law.hpp): <flap>, <piston_spectrum>,
  // <flap_spectrum>, <piston_solitary>, <piston_focused>, <flap_focused>. A piston moves its
  // X(t) along piston_dir; a flap (and mvrot, mvrotsinu) turns about the axis through
  // axis_point along axis_dir
  // (a unit vector) by atan(X / hinge_depth), X its displacement at the still-water level.
  std::shared_ptr<const wavetheory::PaddleLaw> law;
  bool turns = false;            ///< the motion turns its particles about the axis below
  Vec3 axis_point{};             ///< a point of the axis (a flap's hinge) [m]
  Vec3 axis_dir{0.0, 1.0, 0.0};  ///< its direction (unit) [-]
  double hinge_depth = 0.0;      ///< depth of the hinge below the still water l [m]
  std::string paddle;            ///< the element's name, for messages and logs
  /// Active absorption (a piston's <awas_zsurf>): the run driver corrects the law.
  std::optional<AwasConfig> awas;
};

/// DualSPHysics's <special><savedt> (JDsSaveDt): the time steps of the run written to
/// DtInfo.csv (per interval: the steps' count and the mean, min and max of each term) and,
/// with all_dt, every step's dt to DtAllInfo.csv (io/save_dt.hpp).
struct SaveDtConfig {
  double start = 0.0;              ///< first time recorded [s]
  std::optional<double> finish;    ///< last time recorded [s] (unset: the run's end)
  std::optional<double> interval;  ///< a row of DtInfo.csv per interval [s] (unset: TimeOut)
  bool full_info = false;          ///< also AceMax, ViscDtMax and VelMax
  bool all_dt = false;             ///< also DtAllInfo.csv
};

/// A damping zone (DualSPHysics <damping><dampingzone>).
struct DampingZone {
  Vec3 limit_min{};        ///< where damping starts [m]
  Vec3 limit_max{};        ///< where it reaches redumax [m]
  double overlimit = 0.0;  ///< distance beyond limit_max at full damping [m]
  double redumax = 10.0;   ///< maximum reduction [-]
  Vec3 factorxyz{1.0, 1.0, 1.0};
};

/// Measurement points (DualSPHysics <special><gauges>, or the command line).
struct Gauge {
  enum class Type { swl, velocity, maxz } type = Type::swl;
  std::string name;
  Vec3 point0{};            ///< swl: lower end of the vertical search line; velocity: the point [m]
  Vec3 point2{};            ///< swl: upper end [m]
  double dp_search = 0.0;   ///< step along the line [m]
  double mass_limit = 0.0;  ///< swl: mass threshold of the free surface [kg] (resolved)
  double dist_limit = 0.0;  ///< maxz: horizontal search radius around the line [m]
  double time_start = 0.0, time_end = -1.0, time_out = -1.0;  ///< [s] (-1: case defaults)
};

/// When a force or mesh gauge measures (DualSPHysics's computedt and computetime, from the
/// gauge or <default>): every compute_dt from time_start to time_end, at the first step at or
/// after each multiple of compute_dt.
struct GaugeTiming {
  double compute_dt = -1.0;  ///< [s]; 0: every step; < 0: TimeOut (DualSPHysics's default)
  double time_start = 0.0;   ///< [s]
  double time_end = -1.0;    ///< [s]; < 0: the end of the run
};

/// A force gauge (DualSPHysics <gauges><force>, JGaugeForce): the force the fluid exerts on
/// the particles of one fixed or moving boundary, written to GaugesForce_<name>.csv.
struct ForceGauge {
  std::string name;           ///< <force name="..."> (required; names the output file)
  std::uint32_t mkbound = 0;  ///< <target mkbound="..."> (the user's mkbound)
  GaugeTiming timing;
  std::string where;  ///< FILE:LINE:COL of its element, for messages
};

/// A mesh gauge (DualSPHysics <gauges><mesh>, JGaugeMesh): a grid of points
/// point + i d1 + j d2 + k d3 (d_a = vec_a / |vec_a| distpt_a; n_a = floor((length_a +
/// 0.01 distpt_a) / distpt_a) + 1 points along an axis, 1 where vec_a is zero or length_a <
/// distpt_a, as JMeshData::MakeMeshPt), measuring the kernel-interpolated velocity, its
/// component along dirdat, the density and the free surface per column of the third axis.
struct MeshGauge {
  std::string name;                    ///< <mesh name="...">: GaugesMesh_<name>_<Data>.csv
  Vec3 point{};                        ///< first point of the grid [m]
  std::array<Vec3, 3> step{};          ///< d1, d2, d3: the spacing vector of each axis [m]
  std::array<unsigned, 3> n{1, 1, 1};  ///< points along each axis
  Vec3 dirdat{1.0, 0.0, 0.0};          ///< unit direction of the veldir output [-]
  bool vel = false, veldir = false, rhop = false, zsurf = false;  ///< <outputdata>
  /// Kernel correction (<kclimit>): Shepard-normalised values where sum W V >= kc_limit [-];
  /// a negative value: none (raw kernel sums everywhere).
  double kc_limit = 0.5;
  /// Value written below kc_limit (<kcdummy>) [m/s or kg/m^3]; absent: the raw sums.
  std::optional<double> kc_dummy = 0.0;
  double mass_limit = 0.0;  ///< free-surface mass threshold [kg] (resolved; < 0: -coef)
  GaugeTiming timing;
  std::string where;  ///< FILE:LINE:COL of its element, for messages
  unsigned points() const { return n[0] * n[1] * n[2]; }
};

/// A floating rigid body made of the boundary particles of one mkbound (DualSPHysics
/// <floatings><floating>). Resolved by the reader: mass, centre and inertia are always set
/// (from the particles where the case does not give them, as GenCase does). In 2D the mass
/// and inertia are per metre of width, like the particle masses rho0 dp^2.
struct FloatingDef {
  std::uint32_t mkbound = 0;  ///< the user's mkbound
  double mass = 0.0;          ///< [kg] (2D: [kg/m])
  /// Mass of each of its particles in the SPH sums (masspart; massbound unless given) [kg]
  double particle_mass = 0.0;
  Vec3 centre{};                  ///< centre of mass at t = 0 [m]
  std::array<Vec3, 3> inertia{};  ///< about the centre, case axes, by rows [kg m^2]
  std::array<bool, 3> translation_free{true, true, true};  ///< translationDOF x, y, z
  std::array<bool, 3> rotation_free{true, true, true};     ///< rotationDOF x, y, z
  Vec3 velocity{};                                         ///< initial linear velocity [m/s]
  Vec3 omega{};                                            ///< initial angular velocity [rad/s]
  std::size_t first = 0, count = 0;  ///< its particles: [first, first + count) of the case
  std::string where;                 ///< FILE:LINE of its <floating>, for messages
};

struct Case {
  std::string name;               ///< file stem
  std::string source;             ///< the path it was read from
  bool two_d = false;             ///< pointmin.y == pointmax.y
  double dp = 0.0;                ///< particle spacing [m]
  Vec3 point_min{}, point_max{};  ///< the definition's box [m]
  Constants constants;
  Parameters parameters;
  InitialParticles particles;
  std::vector<Motion> motions;
  std::vector<DampingZone> damping;
  std::vector<Gauge> gauges;
  std::vector<ForceGauge> force_gauges;  ///< <force> gauges, in the case's order
  std::vector<MeshGauge> mesh_gauges;    ///< <mesh> gauges, in the case's order
  std::vector<FloatingDef> floatings;
  /// The <moorings> block (lines attached to floatings), or null when the case has none.
  std::shared_ptr<const mooring::MooringConfig> moorings;
  std::optional<SaveDtConfig> save_dt;  ///< <special><savedt>
  std::vector<std::string> warnings;    ///< things the reader accepted but the user should know
  /// DualSPHysics's mk numbering (mkconfig): particle mk = mkfluid + mk_fluid_first for fluid,
  /// mkbound + mk_bound_first for boundaries, with mk_bound_first = fluidcount + 1 (GenCase).
  std::uint32_t mk_fluid_first = 1;
  std::uint32_t mk_bound_first = 11;
};

}  // namespace wavetank::solver
