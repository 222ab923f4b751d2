// One mooring line as a lumped-mass model in MoorDyn's formulation (Hall & Goupee 2015,
// "Validation of a lumped-mass mooring line model with DeepCwind semisubmersible model test
// data", Ocean Engineering 104, 590-603, sec. 2): N segments, N+1 nodes; node 0 is the anchor
// (fixed, or moved by a connection point or a second body), node N the fairlead (kinematic,
// moved by its body or a connection point); the interior nodes carry mass,
// added mass, wet weight, Morison drag in still water and seabed contact, and are integrated
// with the semi-implicit (symplectic) Euler scheme, whose stability limit stability.hpp gives.
#pragma once

#include <array>
#include <vector>

#include "wavetank/solver/mooring/mooring_config.hpp"

namespace wavetank::solver::mooring {

class Line {
 public:
  /// Validates the line (positive EA, d, w, L, N >= 1; anchor not below the seabed; ends
  /// apart), resolves BA and places the nodes evenly on the straight anchor-fairlead segment.
  /// Throws std::invalid_argument naming the line and the parameter.
  Line(const LineConfig& config, const MooringEnvironment& env);

  const LineConfig& config() const { return config_; }
  int segments() const { return n_; }
  double segment_length() const { return l_; }  ///< unstretched segment length l = L/N [m]
  /// Resolved internal damping BA [N s] (from -zeta: BA = zeta l sqrt(EA w), MoorDyn user guide).
  double ba() const { return ba_; }
  double area() const { return area_; }  ///< pi d^2 / 4 [m^2]
  /// Wet weight per unit length, fully submerged: (w - rho_w A) g [N/m].
  double wet_weight_per_length() const;
  double seabed_z() const { return seabed_z_; }  ///< the bed's height at x = y = 0 [m]
  /// The bed's height under (x, y): seabed_z() + dzdx x + dzdy y [m].
  double seabed_height(double x, double y) const;
  /// Upward unit normal of the bed plane (-dzdx, -dzdy, 1) / sqrt(1 + dzdx^2 + dzdy^2).
  const Vec3& seabed_normal() const { return bed_n_; }
  /// Depth of r below the bed plane, along its normal (<= 0 above it) [m].
  double seabed_penetration(const Vec3& r) const;
  const MooringEnvironment& environment() const { return env_; }

  const std::vector<Vec3>& positions() const { return r_; }   ///< node positions [m]
  const std::vector<Vec3>& velocities() const { return v_; }  ///< node velocities [m/s]
  /// Replaces all node positions and velocities (N+1 each; the ends are the anchor and the
  /// fairlead). For tests and restarts.
  void set_state(const std::vector<Vec3>& r, const std::vector<Vec3>& v);
  /// Moves the fairlead node (position [m], velocity [m/s]).
  void set_fairlead(const Vec3& r, const Vec3& v);
  /// Moves the anchor node (an anchor on a free connection point) [m], [m/s].
  void set_anchor(const Vec3& r, const Vec3& v);
  /// Mass matrix of end node 0 (anchor) or N (fairlead) at the last evaluation: its
  /// half-segment mass and added mass, m I + rho_w V [Can (I - q q^T) + Cat q q^T] with q
  /// along the end segment (MoorDyn's M[0], M[N]) [kg], by rows.
  std::array<Vec3, 3> end_mass(bool fairlead) const;

  /// Multiplies Cdn and Cdt (dynamic relaxation's cdScaleIC); 1 restores them.
  void set_drag_scale(double s) { drag_scale_ = s; }

  /// Evaluates all node forces at the current state (Hall & Goupee 2015 eqs. 1-9) and stores
  /// them; returns the interior accelerations in `accel` (size N+1, ends zero).
  void evaluate(std::vector<Vec3>& accel);
  /// One semi-implicit Euler step of length h [s]: forces at the current state, then
  /// v += h a, r += h v for the interior nodes; the fairlead is then set to (r_fair, v_fair),
  /// its state at the end of the step. The tensions of the state at the start are kept.
  void advance(double h, const Vec3& r_fair, const Vec3& v_fair);

  /// Force the line exerts on its fairlead's body at the last evaluation: the net force on the
  /// fairlead node (end-segment tension and damping, the node's half-segment wet weight, drag,
  /// seabed) [N], MoorDyn's Fnet[N]. The anchor force is the same at node 0 (Fnet[0]).
  const Vec3& fairlead_force() const { return force_.back(); }
  const Vec3& anchor_force() const { return force_.front(); }
  /// MoorDyn's fairlead tension: |EA strain + BA strain rate| of the last segment, the value of
  /// MoorDyn's FAIRTEN output and MoorDyn_GetLineFairTen [N].
  double fairlead_tension() const;
  /// MoorDyn's anchor tension: the same for the first segment (ANCHTEN) [N].
  double anchor_tension() const;
  /// Potential energy of the current node positions [J]: segment strain energy
  /// EA/(2l) max(l_s - l, 0)^2, wet weight W_i z_i of every node (W_i with the wetted length
  /// of this state) and seabed spring kBot d len max(delta, 0)^2 / 2, delta the node's depth
  /// below the bed plane along its normal (seabed_penetration). At rest the interior
  /// node forces are minus its gradient (exactly where the wetted lengths do not change).
  double potential_energy() const;
  /// Net force on every node at the last evaluation (N+1; at rest, the interior ones are the
  /// static residual) [N].
  const std::vector<Vec3>& node_force() const { return force_; }
  /// Seabed contact force on each node at the last evaluation [N].
  const std::vector<Vec3>& seabed_force() const { return bed_; }
  /// Axial force T + C of each segment at the last evaluation (T >= 0; C may be negative) [N].
  const std::vector<double>& segment_force() const { return seg_axial_; }
  /// Whether any node was below the seabed at the last evaluation.
  bool touched_seabed() const { return touched_; }

 private:
  LineConfig config_;
  MooringEnvironment env_;
  int n_ = 0;
  double l_ = 0.0, ba_ = 0.0, area_ = 0.0, seabed_z_ = 0.0;
  Vec3 bed_n_{0.0, 0.0, 1.0};
  double drag_scale_ = 1.0;
  bool touched_ = false;
  std::vector<Vec3> r_, v_, force_, bed_, accel_;
  std::vector<double> seg_axial_, seg_wet_;
  std::vector<Vec3> seg_vec_;
};

}  // namespace wavetank::solver::mooring
