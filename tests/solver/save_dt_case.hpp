// Test helper shared by the savedt tests (tests/solver/cpu/test_save_dt.cpp and
// tests/solver/gpu/test_backend_save_dt.cpp) and the output schedule's: a small 2D still tank
// (with <savedt>), and a CSV's rows as numbers (csv_rows.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "csv_rows.hpp"
#include "wavetank/solver/case_builder.hpp"

namespace wavetank::solver::test {

/// A 2D still tank, 0.4 m x 0.16 m of water at dp = 0.02 m, TimeOut 0.01 s (also the output
/// schedule's test, tests/solver/cpu/test_output_times.cpp).
inline Case small_still_tank() {
  TankSpec t;
  t.dp = 0.02;
  t.tank = {0.4, 0.0, 0.3};
  t.fluid = {0.4, 0.0, 0.16};
  Case c = make_tank_case(t);
  c.parameters.time_out = 0.01;
  return c;
}

/// The still tank with <savedt>.
inline Case save_dt_tank(const SaveDtConfig& sd) {
  Case c = small_still_tank();
  c.save_dt = sd;
  return c;
}

}  // namespace wavetank::solver::test
