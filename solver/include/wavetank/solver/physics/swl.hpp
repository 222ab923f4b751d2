// The free-surface rule of a swl gauge (DualSPHysics v5 JGaugeSwl::CalculeCpu/Gpu), for both
// backends' gauges (gauges.cpp, cuda/gauges.cu): along the gauge's line the surface lies where
// the kernel-interpolated fluid mass falls below the threshold, found by linear
// interpolation between the last point above it and the first below.
#pragma once

#include "wavetank/solver/physics/hostdevice.hpp"

namespace wavetank::solver::physics {

/// The surface's offset from the first point below the threshold, in steps of the line
/// (negative: back towards the point above): (limit - m_above) / (m_here - m_above) - 1, with
/// m_above the mass at the last point above the threshold, m_here the mass here [kg].
WAVETANK_HD inline double swl_crossing(double limit, double m_above, double m_here) {
  return (limit - m_above) / (m_here - m_above) - 1.0;
}

}  // namespace wavetank::solver::physics
