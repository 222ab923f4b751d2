// The explicit stability limit of the mooring time step dtM.
//
// The line is integrated with the semi-implicit (symplectic) Euler scheme: v += h a(r, v),
// r += h v. For a linear oscillator x'' + 2 zeta omega x' + omega^2 x = 0 its amplification
// matrix has determinant 1 - 2 zeta omega h and trace 2 - 2 zeta omega h - (omega h)^2; the
// Jury conditions give stability iff
//     omega h < 2 (sqrt(1 + zeta^2) - zeta)          (= 2 without damping, ~1/zeta when large).
// The stiffest mode of a lumped line is the axial one in which adjacent nodes move in
// opposition (MoorDyn user guide, "Model stability and segment damping"): with k = EA/l,
// c = BA/l and node mass m = w l, k_mode = 4k, c_mode = 4c, so
//     omega = 2 sqrt(k/m) = (2N/L) sqrt(EA/w),   zeta = c / sqrt(k m) = BA N / (L sqrt(EA w)).
// (4k is the Gershgorin bound of the stiffness row, so the limit is conservative by at most
// 1/sin((N-1) pi / 2N); added mass only lowers omega and is left out.) A line that can reach
// the seabed also gets the node's seabed spring kBot d l, damper cBot d l and the friction
// slope mu fricDamp added to the same oscillator.
#pragma once

#include <vector>

#include "wavetank/solver/mooring/mooring_config.hpp"

namespace wavetank::solver::mooring {

/// omega h < 2 (sqrt(1 + zeta^2) - zeta): the largest stable step [s] of the semi-implicit
/// Euler scheme for a damped oscillator (omega [rad/s], zeta [-]); +inf for omega = 0.
double symplectic_euler_limit(double omega, double zeta);

struct LineStability {
  double omega_axial = 0.0;       ///< highest axial mode 2 sqrt(k/m) [rad/s]
  double zeta_axial = 0.0;        ///< its damping ratio [-]
  double dt_axial = 0.0;          ///< stability limit of that mode [s]
  bool may_touch_seabed = false;  ///< the line can reach the seabed (see line_may_touch_seabed)
  double omega_contact = 0.0;     ///< axial + seabed oscillator [rad/s]
  double zeta_contact = 0.0;      ///< [-]
  double dt_contact = 0.0;        ///< its limit [s]
  double dt_limit = 0.0;          ///< the limit that applies: dt_contact if may_touch_seabed [s]
};

/// Whether a line of unstretched length L between its anchor and fairlead can reach within
/// 0.1 L of the seabed: the point of the ellipsoid with foci at the ends and major axis L (the
/// region an inextensible line can occupy) lowest along the bed's normal, with the 0.1 L
/// margin for body motion. The bed is the plane z = seabed_z + dzdx x + dzdy y [m].
bool line_may_touch_seabed(const LineConfig& line, double seabed_z, double dzdx = 0.0,
                           double dzdy = 0.0);

/// The limits of one line (BA already resolved to N s; seabed_z [m]).
LineStability line_stability(const LineConfig& line, const MooringEnvironment& env, double ba,
                             double seabed_z);

/// One line end attached to a free connection point, as its stability limit sees it.
struct PointAttachment {
  double k = 0.0;  ///< stiffness of the end segment EA/l [N/m]
  double c = 0.0;  ///< its internal damping BA/l [N s/m]
  double m = 0.0;  ///< dry mass of the end node, w l / 2 [kg] (it moves with the point)
  /// The segment's other node is integrated too (an interior node, or another free point),
  /// rather than held by an anchor or a body.
  bool other_free = false;
};

/// The limit of a free connection point (MoorDyn's Point), whose node is integrated by the
/// same semi-implicit Euler scheme. Its row of the stiffness matrix has K_pp = sum k and an
/// off-diagonal k for each attached segment whose other node is integrated; Gershgorin's
/// bound on omega^2 is then (K_pp + sum_other_free k) / m_p with m_p = M + sum m, the point's
/// mass and the dry masses of its end nodes (added mass, which only lowers omega, left out, as
/// for the lines). Likewise for the damping, which makes zeta = C / (2 sqrt(K m_p)). With
/// multi-segment lines this never binds below the lines' own limits (a mediant of their
/// k/m), but a point on single-segment lines has no interior node to limit dtM: there, and
/// in that case exactly (its neighbours held), it is the point's own oscillator.
struct PointStability {
  double mass = 0.0;       ///< m_p [kg]
  double stiffness = 0.0;  ///< K, the Gershgorin bound [N/m]
  double damping = 0.0;    ///< C [N s/m]
  double omega = 0.0;      ///< sqrt(K / m_p) [rad/s]
  double zeta = 0.0;       ///< [-]
  double dt_limit = 0.0;   ///< [s] (+inf for a fixed point or one without lines)
};

/// The limit of a free point of mass `mass` [kg] with the line ends `ends` attached.
PointStability point_stability(double mass, const std::vector<PointAttachment>& ends);

}  // namespace wavetank::solver::mooring
