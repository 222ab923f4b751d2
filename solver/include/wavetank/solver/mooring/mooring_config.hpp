// The mooring model's input, as plain structs: environment and solver options (MoorDyn's
// <solverOptions>), line properties (<linedefault>/<line>), the bodies the fairleads belong to.
// Filled by read_moorings() (moorings_xml.hpp) or by hand in tests. SI units throughout; the
// frame is the case's (z up).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "wavetank/solver/case/case.hpp"

namespace wavetank::solver::mooring {

/// Environment and solver options (MoorDynPlus <solverOptions>, MoorDyn v1 user guide sec. 3).
struct MooringEnvironment {
  double gravity = 9.81;     ///< magnitude of g, acting along -z [m/s^2]
  double rho_w = 1025.0;     ///< water density [kg/m^3]
  double water_depth = 0.0;  ///< seabed depth below the free surface [m]
  double free_surface =
      0.0;               ///< z of the still free surface [m]; seabed at free_surface - water_depth
  double k_bot = 3.0e6;  ///< seabed stiffness per unit contact area [Pa/m]
  double c_bot = 3.0e5;  ///< seabed damping per unit contact area [Pa s/m]
  double friction_coefficient = 0.0;  ///< seabed (dynamic) friction coefficient mu [-]
  double fric_damp = 200.0;  ///< slope of the saturated friction law F = mu fricDamp |v| [s/m]
  double stat_dyn_fric_scale = 1.0;  ///< mu_static / mu_dynamic [-]
  double dt_m = 1.0e-4;              ///< requested mooring time step dtM [s]
  bool dt_m_auto = true;             ///< dtM = min(dt_m, auto_safety * stability limit)
  double auto_safety = 0.5;          ///< fraction of the stability limit used by auto dtM [-]
  double dt_ic = 1.0;                ///< dynamic relaxation: convergence check interval dtIC [s]
  double cd_scale_ic = 5.0;  ///< dynamic relaxation: drag coefficients multiplied by this [-]
  double thresh_ic = 0.001;  ///< dynamic relaxation: relative fairlead tension change [-]
  double tmax_ic = 0.0;      ///< dynamic relaxation: maximum relaxation time [s] (0: none)
  /// A sloped seabed, the plane z = seabed_z() + dzdx x + dzdy y (water_depth is then the
  /// depth at x = y = 0); contact acts along its normal [-] (0, 0: flat).
  double seabed_dzdx = 0.0, seabed_dzdy = 0.0;
  double seabed_z() const { return free_surface - water_depth; }  ///< at x = y = 0 [m]
};

/// Mechanical and hydrodynamic properties of one line (MoorDynPlus <line>, MoorDyn line type).
struct LineProperties {
  double ea = 0.0;               ///< axial stiffness EA [N]
  double diameter = 0.0;         ///< volume-equivalent diameter d [m]
  double mass_per_length = 0.0;  ///< massDenInAir w [kg/m]
  /// Internal damping BA [N s]; a negative value is -zeta, the damping ratio of the highest
  /// axial mode, BA = zeta (L/N) sqrt(EA w) (MoorDyn v1 user guide; MoorDynPlus ILine::Setup).
  double ba = -0.8;
  double can = 1.0;            ///< transverse added-mass coefficient [-]
  double cat = 0.0;            ///< tangential added-mass coefficient [-]
  double cdn = 1.6;            ///< transverse drag coefficient (frontal area d l) [-]
  double cdt = 0.05;           ///< tangential drag coefficient (surface area pi d l) [-]
  double break_tension = 0.0;  ///< end tension that breaks the line [N] (0: never)
  double length = 0.0;         ///< unstretched length L [m]
  int segments = 0;            ///< number of segments N [-]
};

/// One line: properties plus its two ends. The anchor end (node 0) is fixed, on a connection
/// point, or on a body (a line between two bodies); the fairlead end (node N) follows a body
/// or a connection point.
struct LineConfig {
  std::string name;  ///< "line 0", ... (for messages)
  LineProperties props;
  Vec3 anchor{};               ///< anchor (fixconnection) position [m]
  Vec3 fairlead{};             ///< fairlead (vesselconnection) initial position [m]
  std::uint32_t body_ref = 0;  ///< the body (mkbound) the fairlead belongs to
  /// A line between two bodies (MoorDynPlus: two <vesselconnection>): the anchor end at
  /// `anchor` (its position at t = 0 [m]) moves with body `anchor_body_ref` (mkbound), which
  /// receives the line's net force on node 0 as the fairlead's body receives node N's.
  bool anchor_on_body = false;
  std::uint32_t anchor_body_ref = 0;
  /// Connection points (MooringConfig::points) the ends are attached to, or -1: the anchor
  /// end at `anchor`, the fairlead end on body `body_ref`. An end on a point starts at the
  /// point's position (`anchor`/`fairlead` are then ignored).
  int anchor_point = -1, fairlead_point = -1;
  double water_depth = -1.0;  ///< per-line depth override [m] (<0: the environment's)
};

/// A body with fairleads: its reference (mkbound) and its reference point at t = 0.
struct MooringBody {
  std::uint32_t ref = 0;      ///< mkbound of the floating body
  Vec3 centre{};              ///< reference point (centre) at t = 0 [m]; moments are about it
  double water_depth = -1.0;  ///< per-body depth override for its lines [m] (<0: none)
};

/// A connection point joining line ends (MoorDyn's Point): fixed, or free with its own mass,
/// volume, drag and added mass (MoorDyn v2 Point::doRHS: net force = the attached end nodes'
/// net forces + (rho_w V - M) g e_z + 1/2 rho_w CdA |v| v against the water; mass matrix
/// M I + rho_w V Ca I + the end nodes' mass matrices).
struct MooringPoint {
  std::string name;  ///< for messages
  Vec3 position{};   ///< at t = 0 [m] (a free point's start for the static solve)
  bool fixed = false;
  double mass = 0.0;    ///< [kg]
  double volume = 0.0;  ///< displaced volume [m^3]
  double cda = 0.0;     ///< drag coefficient times frontal area [m^2]
  double ca = 0.0;      ///< added-mass coefficient of the volume [-]
};

/// Output sampling requested by <savedata><time> (all optional; <0: not given).
struct MooringOutputRequest {
  double start = -1.0, end = -1.0, dt_out = -1.0;  ///< [s]
  /// <savevtk_moorings value="true"> (or <savevtk_lines>): VTK files of the lines asked for.
  bool vtk_lines = false;
};

/// The whole mooring system of a case.
struct MooringConfig {
  std::string source;  ///< where it was read from (for messages)
  MooringEnvironment env;
  std::vector<MooringBody> bodies;
  std::vector<LineConfig> lines;
  std::vector<MooringPoint> points;  ///< connection points (none: every line anchor-to-body)
  double start_time = 0.0;           ///< mooring forces act on bodies from this time [s]
  double ramp_time = 0.0;            ///< and reach full value linearly over this time [s]
  MooringOutputRequest output;
  std::vector<std::string> warnings;  ///< accepted but doubtful or not implemented for output
};

}  // namespace wavetank::solver::mooring
