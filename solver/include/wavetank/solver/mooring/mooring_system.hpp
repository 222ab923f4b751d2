// The mooring system a floating body calls once per SPH step: lines whose fairleads follow
// the bodies, sub-stepped with dtM inside the outer step, end tensions tracked at every
// sub-step (with the peak since the last reset_peaks()), dynamic relaxation for the initial
// state (MoorDyn v1 / MoorDynPlus DoDynamicRelaxIC).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "wavetank/solver/mooring/line.hpp"
#include "wavetank/solver/mooring/mooring_config.hpp"
#include "wavetank/solver/mooring/stability.hpp"
#include "wavetank/solver/mooring/static_solve.hpp"

namespace wavetank::solver::mooring {

using Mat3 = std::array<Vec3, 3>;  ///< rotation matrix, by rows
inline constexpr Mat3 kIdentity{Vec3{1.0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0}, Vec3{0.0, 0.0, 1.0}};

/// A body's state at the start of an outer step.
struct BodyPose {
  Vec3 position{};            ///< reference point (its centre at t = 0 is MooringBody::centre) [m]
  Mat3 rotation = kIdentity;  ///< orientation relative to t = 0 (body -> case frame)
  Vec3 velocity{};            ///< of the reference point [m/s]
  Vec3 angular_velocity{};    ///< [rad/s]
};

/// What the lines do to a body: force and moment about its reference point [N], [N m].
struct BodyLoad {
  Vec3 force{};
  Vec3 moment{};
};

/// End tensions of one line: the last sub-step's, and the peak since reset_peaks() [N], [s].
/// `fairlead` and `anchor` are MoorDyn's tensions, |EA strain + BA strain rate| of the end
/// segment (Line::fairlead_tension); the net forces on the end nodes are separate.
struct EndTensions {
  double fairlead = 0.0, anchor = 0.0;
  double fairlead_peak = 0.0, anchor_peak = 0.0;
  double fairlead_peak_time = 0.0, anchor_peak_time = 0.0;
  /// Net force of the line on its fairlead node (what the body feels) and on its anchor node
  /// (MoorDyn's Fnet[N], Fnet[0]) [N].
  Vec3 fairlead_force{}, anchor_force{};
  /// Peaks of |fairlead_force| and |anchor_force| since reset_peaks() [N].
  double fairlead_force_peak = 0.0, anchor_force_peak = 0.0;
};

struct StabilityReport {
  std::vector<LineStability> lines;
  /// Per connection point (config().points): a free point's limit; a fixed point's is +inf.
  std::vector<PointStability> points;
  double limit = 0.0;  ///< smallest limit of the lines and the free points [s]
  double dt_m = 0.0;   ///< the dtM in use (after auto) [s]
  bool dt_m_auto = false;
};

/// How the initial state was reached: the static equilibrium of every line (Newton,
/// static_solve.hpp); only where that fails, MoorDyn's dynamic relaxation from its best state.
struct RelaxationReport {
  bool static_converged = false;  ///< every line's static solve converged
  /// Per line: the static solve's iterations, residual [N] and force scale [N].
  std::vector<StaticResult> static_lines;
  double static_residual = 0.0;  ///< largest interior node residual over the lines [N]
  bool ran = false;        ///< the dynamic relaxation ran (static solve failed and tmaxIC > 0)
  bool converged = false;  ///< the dynamic relaxation met MoorDyn's threshIC test
  double time = 0.0;       ///< relaxation time spent [s]
  std::vector<double> fairlead_tensions;       ///< per line at the end [N]
  std::vector<std::array<double, 2>> history;  ///< (t [s], first line's fairlead tension [N])
};

struct MooringOptions {
  /// Refuse a dtM above the stability limit (std::invalid_argument). Off only in tests that
  /// demonstrate the instability.
  bool check_stability = true;
  /// The static solve of the initial state (relax()); max_iterations = 0 skips it, so that
  /// the dynamic relaxation alone makes the initial state (tests of that fallback).
  StaticOptions static_solve{};
};

class MooringSystem {
 public:
  /// Builds the lines, computes the stability limit and fixes dtM: with env.dt_m_auto,
  /// dtM = min(dt_m, auto_safety * limit); otherwise a dt_m above the limit is an error
  /// naming dtM and the limit (the lines' and the free points', stability.hpp). Every body a
  /// line end is on (fairlead, or anchor end of a line between two bodies) must be in
  /// config.bodies.
  explicit MooringSystem(const MooringConfig& config, MooringOptions options = {});

  const MooringConfig& config() const { return config_; }
  const StabilityReport& stability() const { return stability_; }
  double dt_m() const { return stability_.dt_m; }
  std::size_t line_count() const { return lines_.size(); }
  const Line& line(std::size_t i) const { return lines_.at(i); }
  Line& line(std::size_t i) { return lines_.at(i); }
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Index in config().bodies of the body with this mkbound; throws if absent.
  std::size_t body_index(std::uint32_t ref) const;

  /// The initial state, fairleads at their initial positions: the static equilibrium of every
  /// line (solve_static). Where a line's solve does not converge (a warning says so), MoorDyn's
  /// dynamic relaxation follows from the best state reached: drag times cdScaleIC, chunks of
  /// dtIC until the fairlead tensions change by less than threshIC over the last two chunks
  /// (MoorDyn's test) or tmaxIC is reached. Resets the peaks.
  RelaxationReport relax();

  /// Advances the lines from t to t + dt [s] in ceil(dt / dtM) equal sub-steps, each fairlead
  /// moving linearly with its point's velocity from `poses` (one per config().bodies, the state
  /// at t; MoorDynPlus's fairlead extrapolation). Returns per body the force and moment of its
  /// lines at t + dt, times the start/ramp factor.
  std::vector<BodyLoad> step(double t, double dt, const std::vector<BodyPose>& poses);

  /// The lines' force and moment on each body at their current state, for the bodies' poses
  /// `poses` at time t [s] (start/ramp factor applied): what step() returns, without a step.
  std::vector<BodyLoad> loads(double t, const std::vector<BodyPose>& poses) const;

  /// The complete dynamic state (node positions and velocities, tensions and peaks, broken
  /// flags) as numbers, for checkpoints; set_state() restores it exactly.
  std::vector<double> state() const;
  /// Throws std::runtime_error if `s` was not written by state() of the same configuration.
  void set_state(const std::vector<double>& s);

  std::vector<EndTensions> tensions() const { return tensions_; }
  /// Starts a new peak interval (the peaks become the current values).
  void reset_peaks();
  /// Called with (line, t [s], fairlead tension [N], anchor tension [N]) at every sub-step:
  /// the full-resolution record (for tests, or a user who wants every value).
  using SubstepObserver = std::function<void(std::size_t, double, double, double)>;
  void set_substep_observer(SubstepObserver f) { observer_ = std::move(f); }
  /// Whether line i broke (its end tension reached breaktension).
  bool broken(std::size_t i) const { return broken_.at(i) != 0; }
  /// Position [m] and velocity [m/s] of connection point p (config().points[p]).
  const Vec3& point_position(std::size_t p) const { return pr_.at(p); }
  const Vec3& point_velocity(std::size_t p) const { return pv_.at(p); }

 private:
  MooringConfig config_;
  MooringOptions options_;
  std::vector<Line> lines_;
  std::vector<Vec3> fair_local_;  ///< fairlead in the body frame, relative to the centre
  std::vector<std::size_t> line_body_;
  /// A line between two bodies: its anchor end's body (kNoBody: none) and that end in the body
  /// frame, relative to the centre [m].
  std::vector<std::size_t> anchor_body_;
  std::vector<Vec3> anchor_local_;
  std::vector<char> broken_;
  std::vector<EndTensions> tensions_;
  StabilityReport stability_;
  std::vector<std::string> warnings_;
  SubstepObserver observer_;
  static constexpr std::size_t kNoBody = static_cast<std::size_t>(-1);  ///< a line on two points
  std::vector<int> point_free_;           ///< per point: its index among the free ones, or -1
  std::vector<std::size_t> free_points_;  ///< the free points' indices in config().points
  std::vector<Vec3> pr_, pv_;             ///< every point's position and velocity [m], [m/s]
  double last_time_ = 0.0;                ///< time of the last recorded tensions [s]

  Vec3 fairlead_point(std::size_t line, const BodyPose& pose) const;
  Vec3 fairlead_velocity(std::size_t line, const BodyPose& pose) const;
  /// Moves the anchor end of a line between two bodies to where its body takes it `tau` [s]
  /// after the poses' time (its velocity from the pose); no-op for other lines.
  void move_body_anchor(std::size_t line, const std::vector<BodyPose>& poses, double tau);
  void record(std::size_t line, double t);
  void substeps(double t, double dt, const std::vector<BodyPose>& poses, bool track);
  void substeps_with_points(double t, long n, double h, const std::vector<BodyPose>& poses,
                            bool track);
  void attach_points();
};

}  // namespace wavetank::solver::mooring
