// Test helper shared by the resume tests: a run stopped at t1 and resumed to t2 in base/split,
// and the same run uninterrupted to t2 in base/whole; and a file's text.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "wavetank/solver/run.hpp"

namespace wavetank::solver::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// Runs c to t1, resumes it to t2 (base/split), and runs it to t2 at once (base/whole);
/// returns the uninterrupted run's result.
inline RunResult run_split_and_whole(const Case& c, const std::filesystem::path& base, double t1,
                                     double t2) {
  std::filesystem::remove_all(base);
  RunOptions o;
  o.snapshots = false;
  o.out = base / "split";
  o.t_max = t1;
  run_case(c, o);
  o.resume = true;
  o.t_max = t2;
  run_case(c, o);
  RunOptions u;
  u.snapshots = false;
  u.out = base / "whole";
  u.t_max = t2;
  return run_case(c, u);
}

}  // namespace wavetank::solver::test
