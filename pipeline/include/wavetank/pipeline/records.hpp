// The records the buoy sections read, by column name: our solver's bodies.csv and mooring.csv,
// DualSPHysics's FloatingInfo and MoorDynPlus_tension.csv (through the analysis readers), and
// the tracker's trajectory CSV (which has text columns: status, method).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wavetank/analysis/series.hpp"

namespace wavetank::pipeline {

/// Surge and heave of one floating body about its initial (or rest) position.
struct BodyMotion {
  std::string source;      ///< file (and mk) it came from
  analysis::Signal surge;  ///< x - x(t0) [m]
  analysis::Signal heave;  ///< z - z(t0) [m]
  /// Rotation about y from the file's orientation (pitch_from_quaternion) [rad]; empty when
  /// the file has none (a FloatingInfo file, a tracked trajectory).
  analysis::Signal pitch;
  /// The tilt of the body's z axis from the vertical (tilt_from_quaternion) [rad]; empty with
  /// the pitch.
  analysis::Signal tilt;
  double x0 = 0.0, z0 = 0.0;  ///< the reference position [m]
  std::vector<std::string> notes;
};

/// The pitch [rad] of a unit quaternion (w, x, y, z) of a rotation from the rest pose (our
/// bodies.csv's qw..qz, Hamilton's convention): the middle angle of the z-y-x (yaw, pitch,
/// roll) Tait-Bryan sequence, asin(2 (w y - x z)) in [-pi/2, pi/2]. For a rotation about y
/// alone by theta, q = (cos theta/2, 0, sin theta/2, 0) and the pitch is theta.
double pitch_from_quaternion(double w, double x, double y, double z);

/// The tilt [rad] of a unit quaternion's rotation: the angle between the rotated z axis and
/// the vertical, acos(1 - 2 (x^2 + y^2)) in [0, pi] (the z component of R e_z). Unlike the
/// pitch it is whatever the axis of the tilt and the yaw: a sphere rolling about x has a tilt
/// and no pitch.
double tilt_from_quaternion(double w, double x, double y, double z);

/// From bodies.csv (`x(mkM) [m]`, `z(mkM) [m]`, `qw(mkM) [-]`..`qz` when present, ...) or a
/// DualSPHysics FloatingInfo file (`Center.x`, `Center.z`); `mk` picks the body in bodies.csv.
/// Throws std::runtime_error naming the file and the columns it has when the body is not there.
BodyMotion read_body_motion(const std::filesystem::path& file, int mk);

/// Tension records of mooring lines [N].
struct MooringTension {
  std::string source;
  std::vector<std::string> names;         ///< e.g. "line1 fairlead"
  std::vector<analysis::Signal> tension;  ///< [N]
  std::vector<analysis::Signal> peak;     ///< interval peaks where the file has them [N]
};

/// From our mooring.csv (`lineK_fairlead_tension [N]`, `lineK_anchor_tension`,
/// `lineK_fairlead_peak`, `lineK_anchor_peak`) or MoorDynPlus_tension.csv (`Fairlead_Li`,
/// `Anchor_Li`).
MooringTension read_mooring_tension(const std::filesystem::path& file);

/// A tracked trajectory: `t [s]`, `surge [m]`, `heave [m]` (other columns ignored); rows with
/// status "lost" are left out and counted in `notes`. Malformed rows are errors FILE:LINE.
BodyMotion read_trajectory(const std::filesystem::path& file);

/// One column of a heave record in any CSV the analysis readers know, as a Signal.
analysis::Signal read_column(const std::filesystem::path& file, const std::string& column);

}  // namespace wavetank::pipeline
