// Periodic y (DualSPHysics's YPeriodicInc*; the seed's 3D flume): a 3D channel of still water
// with walls in x and a floor but none in y. Water that flows out through one y end comes back
// through the other: with a uniform current v_y across the period no particle is excluded, the
// fluid particle count and mass are conserved, every particle stays in the period, and the
// water stays level (the swl gauge at the period's ends reads the same depth as in the middle,
// within dp/2), as a wall-less direction must.
#include <gtest/gtest.h>

#include <cmath>

#include "periodic_channel.hpp"
#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;

using wavetank::solver::testing::periodic_channel;

TEST(PeriodicY, CurrentThroughThePeriodLosesNothing) {
  const Case c = periodic_channel(0.5);
  wavetank::solver::testing::CpuBackend cpu(c);
  wavetank::solver::testing::expect_current_through_the_period(cpu, c);
}

TEST(PeriodicY, UnsupportedAxesAndShiftsAreRefused) {
  Case c = periodic_channel(0.0);
  c.parameters.periodic_increment[1][2] = 0.01;
  EXPECT_THROW(Simulation{c}, std::invalid_argument);
  Case x = periodic_channel(0.0);
  x.parameters.periodic[0] = true;
  EXPECT_THROW(Simulation{x}, std::invalid_argument);
}
