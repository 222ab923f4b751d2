// The static equilibrium of a lumped-mass line with its ends held: the interior node positions
// at which tension, wet weight and seabed contact balance (no drag, damping or friction at
// rest). The equilibrium minimises the potential energy
//     E(r) = sum_segments EA/(2l) max(l_s - l, 0)^2 + sum_nodes W_i z_i
//            + sum_nodes kBot d len_i max(delta_i, 0)^2 / 2,
// which is convex in the node positions (a non-decreasing convex function of the convex l_s,
// plus linear and convex quadratic terms), so Newton's method on grad E = 0 with an energy
// line search (Armijo) and Levenberg-Marquardt regularisation for slack segments reaches it
// from any start (Nocedal & Wright, "Numerical Optimization", 2006, secs. 3.1 and 10.3).
// The Hessian of a taut segment (Irvine 1981, "Cable Structures", sec. 4, the tangent stiffness
// of a cable element) is
//     K = EA/l [ u u^T + (1 - l/l_s) (I - u u^T) ],   u = (r_b - r_a)/l_s,
// and that of a node below the bed kBot d len n n^T (delta_i its depth below the bed plane
// along the plane's normal n, e_z on a flat bed). Partly wetted segments make W_i
// depend on z; their derivative is left out of the Hessian (a quasi-Newton step).
#pragma once

#include <array>
#include <vector>

#include "wavetank/solver/mooring/line.hpp"

namespace wavetank::solver::mooring {

struct StaticOptions {
  int max_iterations = 400;
  /// Converged when the largest interior node residual is below tolerance times the force
  /// scale (the larger of the line's total |wet weight| and its largest segment tension), or
  /// below the round-off floor 64 eps max(|r|, L) EA/l [-].
  double tolerance = 1e-9;
  /// Start from the line's current node positions instead of initial_guess().
  bool from_current = false;
};

struct StaticResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  ///< largest |net force| on an interior node at the end [N]
  double scale = 0.0;     ///< the force scale the tolerance applies to [N]
};

/// Lines joined at free connection points, for solve_static_system.
struct StaticSystem {
  std::vector<Line*> lines;
  /// Per line: the free point (index into point_pos) its anchor end [0] and fairlead end [1]
  /// are attached to, or -1 for an end held where it is.
  std::vector<std::array<int, 2>> ends;
  std::vector<Vec3> point_pos;       ///< free points: start, then equilibrium positions [m]
  std::vector<double> point_weight;  ///< their own weight minus buoyancy (M - rho_w V) g [N]
};

/// The equilibrium of the whole system: unknowns the interior nodes of every line and the free
/// points (on which the attached end nodes' net forces and the point's weight act), energy the
/// lines' plus sum_p W_p z_p; the same Newton method as solve_static. The residual is the
/// largest net force on an unknown node or point.
StaticResult solve_static_system(StaticSystem& system, const StaticOptions& options = {});

/// A start for the solve, its nodes evenly spaced along a path of the line's length between
/// its ends: the straight chord if the line is stretched; for a heavy line whose lower end
/// is on the seabed, along the bed and then straight to the other end; otherwise a V whose
/// apex hangs below the chord (above it for a buoyant line), not below the bed [m].
std::vector<Vec3> initial_guess(const Line& line);

/// Solves for the equilibrium with the line's ends where they are, from initial_guess() (or
/// the current state); leaves the line at the best state reached with zero velocities, its
/// forces evaluated.
StaticResult solve_static(Line& line, const StaticOptions& options = {});

}  // namespace wavetank::solver::mooring
