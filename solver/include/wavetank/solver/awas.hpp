// Active wave absorption at a piston (DualSPHysics's AWAS-Zsurf), run by the time loop of
// run.hpp for both backends: at a fixed control interval it measures the free surface on a
// vertical line a distance gauge_x in front of the paddle, compares it with the elevation the
// paddle's law is meant to make there, and adds to the paddle's velocity
//   u_c = sqrt(g / d) (eta_target - eta_measured)
// (Altomare, Dominguez, Crespo, Gonzalez-Cao, Suzuki, Gomez-Gesteira & Troch (2017), "Long-
// crested wave generation and absorption for SPH-based DualSPHysics model", Coastal
// Engineering 127, 37-54, eq. 12; the shallow-water absorption of Schaffer & Klopman (2000)):
// a wave reflected back to the paddle is then not re-reflected.
// The gauge is zeroed in the still water at t = 0 (eta_measured = z - z(0)), as a laboratory
// zeroes its wave gauges before a run: the mass-threshold surface of gauges.hpp sits a
// fraction of dp above the water's top particles, and an offset of the zero would otherwise
// drive the paddle away at a steady sqrt(g/d) times it. <swl> is checked against z(0).
// The correction reaches each new u_c linearly over the next interval (a continuous paddle
// velocity), its acceleration bounded by limitace times the law's peak acceleration, and an
// optional drift correction (DualSPHysics's <correction>) brings the paddle back when it has
// wandered more than coefstroke times its amplitude from its mean position.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "wavetank/solver/backend.hpp"

namespace wavetank::solver {

/// One absorbing paddle, its settings resolved against the case.
struct AwasPaddle {
  std::size_t motion = 0;         ///< index in Case::motions
  std::uint32_t mkbound = 0;      ///< for messages and column names
  double front0 = 0.0;            ///< the paddle's front x at rest (its particles' largest x) [m]
  double gauge_x = 0.0;           ///< gauge distance in front of the paddle's front [m]
  double gauge_y = 0.0;           ///< [m] (0 in 2D)
  double zmin = 0.0, zmax = 0.0;  ///< the gauge's line [m]
  double gauge_step = 0.0;        ///< step along the line [m]
  double mass_limit = 0.0;        ///< surface mass threshold [kg] (0: gauges.hpp's default)
  double swl = 0.0;               ///< still-water level z [m]
  double depth = 0.0;             ///< d [m]
  double gravity = 9.81;          ///< g [m/s^2]
  double start = 0.0;             ///< correction starts after this time [s]
  double period = 0.0;            ///< the law's (peak) period [s]
  double control = 0.0;           ///< control interval [s]
  double ace_limit = 0.0;         ///< bound on the correction's acceleration [m/s^2] (0: none)
  double drift_limit = 0.0;       ///< drift correction trigger [m] (0: off)
  double drift_time = 0.0;        ///< drift correction duration [s]
  double drift_power = 1.0;       ///< [-]
  int elevation_order = 2;        ///< order of the target elevation
};

/// The controller of every AWAS paddle of a case (none: empty()).
class AwasController {
 public:
  /// Resolves each Motion::awas of `c`; throws std::invalid_argument naming the element
  /// (AwasConfig::where) for a paddle it cannot absorb at (no particles, no target law).
  explicit AwasController(const Case& c);

  bool empty() const { return paddles_.empty(); }
  const std::vector<AwasPaddle>& paddles() const { return paddles_; }
  /// The next control time [s] (+infinity without paddles).
  double next_time() const { return next_time_; }
  /// At the backend's time: measures each paddle's gauge, updates the corrections and sets
  /// them on `b`; the next control time follows.
  void update(Backend& b);
  /// The corrections in force, one per Case::motions entry (zero where no AWAS).
  const std::vector<MotionCorrection>& corrections() const { return corr_; }

  /// The target elevation [m] of paddle p at x [m] from its rest front, time t [s].
  double target(const AwasPaddle& p, double x, double t) const;

  /// awas.csv: the header, and the row of the last update().
  std::string csv_header() const;
  void write_row(std::ostream& out) const;
  /// One line per paddle for the run's notes.
  std::vector<std::string> describe() const;

  /// The controller's state in a checkpoint (after the run's block), and back; load throws
  /// std::runtime_error for a block of another set of paddles or a truncated one.
  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  struct Row {
    double x_gauge = 0, eta = 0, target = 0, disp = 0, vel = 0, ace = 0;
    bool limited = false, drifting = false;
  };
  struct Drift {
    double start = -1.0;  ///< start time of the drift correction in progress [s] (-1: none)
    double sign = 0.0;    ///< its direction (+1 or -1)
  };
  const Case& c_;
  std::vector<AwasPaddle> paddles_;
  std::vector<MotionCorrection> corr_;
  std::vector<Drift> drift_;
  std::vector<Row> rows_;
  /// Each gauge's reading in the still water of t = 0 [m] (NaN until measured): the zero of
  /// its elevation, as a laboratory zeroes its gauges before a run.
  std::vector<double> zero_;
  double t_row_ = 0.0;
  double next_time_;
};

}  // namespace wavetank::solver
