// The columns of mooring.csv (written by `wavetank run` and `wavetank mooring`): per line,
// MoorDyn's end tensions (|EA strain + BA strain rate| of the end segment, as MoorDyn's
// FAIRTEN/ANCHTEN outputs and MoorDynPlus's tension output) with their peaks over the output
// interval, then the net force of the line on each end node (the fairlead's is the force on
// the body) with the peak of its magnitude, and whether the line has broken; then the position
// of every connection point.
#pragma once

#include <ostream>
#include <string>

#include "wavetank/solver/mooring/mooring_system.hpp"

namespace wavetank::solver::mooring {

/// The header line (names and units), without the newline.
std::string tensions_header(const MooringSystem& m);
/// One row at time t [s]: m.tensions() in the header's order, then a newline.
void write_tensions_row(std::ostream& out, double t, const MooringSystem& m);

}  // namespace wavetank::solver::mooring
