// When a run writes its output rows: every TimeOut, or the table of <special><timeout>
// (DualSPHysics's JDsOutputTime::GetNextTime).
#pragma once

#include "wavetank/solver/case/case.hpp"

namespace wavetank::solver {

/// The first output time after t [s]. Without a table: the next multiple of p.time_out. With
/// one (entries (t_i, dt_i)): before t_0, t_0; from t_i on, the first t_i + n dt_i after t,
/// but not past t_(i+1). A t within 1e-9 of an output time counts as that time (the run stops
/// its steps on the output times).
double next_output_time(const Parameters& p, double t);

}  // namespace wavetank::solver
