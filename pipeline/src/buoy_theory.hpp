// The theory of a small floating body that follows the water at the surface, as the report's
// free-buoy sections draw it (sections_buoy.cpp).
#pragma once

#include <utility>

#include "context.hpp"

namespace wavetank::pipeline {

/// Surge [m] (from the start x) and heave [m] against t [s] (0 to t1 + 0.01 s, every 5 ms) of
/// a body at the surface that starts at x [m] and drifts with the wave's mean drift: heave is
/// eta at its drifted mean position, surge the particle excursion there plus the drift.
std::pair<analysis::Signal, analysis::Signal> theory_buoy(const WaveTheory& th, double x,
                                                          double t1);

}  // namespace wavetank::pipeline
