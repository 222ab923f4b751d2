// CSV series of floating bodies and mooring lines, shared by `wavetank run` (both backends)
// and `wavetank mooring`. Headers name the quantity, its body or line, and the unit:
//   bodies.csv   t [s], then per body mkM: x(mkM) [m], y, z (centre), vx(mkM) [m/s], vy, vz,
//                wx(mkM) [rad/s], wy, wz, qw(mkM) [-], qx, qy, qz (orientation from t = 0),
//                fx(mkM) [N], fy, fz, mx(mkM) [N m], my, mz (fluid force and moment about
//                the centre; in 2D per metre of width) and, with moorings, mooring_fx(mkM) [N],
//                mooring_fy, mooring_fz (the lines' force as the last stage used it)
//   mooring.csv  t [s], then per line K: lineK_fairlead_tension [N], lineK_anchor_tension [N],
//                lineK_fairlead_peak [N], lineK_anchor_peak [N] (peaks over the interval, from
//                every mooring sub-step)
#pragma once

#include <ostream>
#include <string>

namespace wavetank::solver {
class FloatingBodies;
namespace mooring {
class MooringSystem;
}

namespace io {

std::string bodies_header(const FloatingBodies& b);
/// One row at time t [s]; the stream's precision applies.
void write_bodies_row(std::ostream& out, double t, const FloatingBodies& b);

std::string tensions_header(const mooring::MooringSystem& m);
/// One row at time t [s] of the current tensions and the peaks since the last reset_peaks().
void write_tensions_row(std::ostream& out, double t, const mooring::MooringSystem& m);

}  // namespace io
}  // namespace wavetank::solver
