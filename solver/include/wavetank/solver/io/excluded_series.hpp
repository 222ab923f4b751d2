// OUT/excluded.csv: every fluid particle the run excluded (DualSPHysics's PartOut record), one
// row each, in the order excluded:
//   t [s], step, id, reason, x [m], y [m], z [m], vx [m/s], vy [m/s], vz [m/s], rho [kg/m^3]
// t and step are those of the step at whose end it was excluded; reason is "position" (out of
// the domain) or "density" (out of [RhopOutMin, RhopOutMax]); x, v and rho are its state then.
// t comes first so that a resumed run can cut the rows after its checkpoint like gauges.csv.
#pragma once

#include <ostream>
#include <span>
#include <string>

#include "wavetank/solver/simulation.hpp"

namespace wavetank::solver::io {

std::string excluded_header();
/// One row per particle; 9 significant digits for the times, as the other series.
void write_excluded_rows(std::ostream& out, std::span<const ExcludedParticle> rows);

}  // namespace wavetank::solver::io
