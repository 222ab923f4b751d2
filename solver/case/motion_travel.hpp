// The check that every imposed motion (<motion>, <wavepaddles><piston>) keeps its boundary
// particles inside the simulation domain over the run: a paddle driven beyond the room the case
// gives it is refused when the case is read, not discovered as lost particles mid-run.
// Private to the case reader.
#pragma once

#include "wavetank/solver/case/case.hpp"
#include "xml_source.hpp"

namespace wavetank::solver::detail {

/// Throws std::invalid_argument naming the <piston> or <objreal> element when the particles of a
/// moving mk, displaced by its motion at any time in [0, TimeMax], leave
/// [domain_min, domain_max] by more than the kernel support 2h; `c` must have its particles,
/// motions and parameters.
void check_motion_travel(const XmlSource& src, const Case& c);

}  // namespace wavetank::solver::detail
