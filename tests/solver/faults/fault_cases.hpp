// Numerical faults of a run, one test body for every backend (STYLE.md item 5): an
// excluded particle is recorded in excluded.csv with its time, step, id and reason;
// PartsOutMax, a collapsing dt and a NaN stop the run with the time, the step, the particle
// and the reason, after writing the outputs, a checkpoint and run_status.json; a dt that
// touches DtMin briefly is clamped (DualSPHysics) and the run goes on. The CPU tests
// (test_numerical_faults.cpp) and the GPU tests (gpu/test_gpu_faults.cpp) call these bodies
// with their backend's run.
//
// The cases are isolated fluid particles (5 h apart, no boundaries, no gravity): nothing acts on
// them, so each moves at its initial velocity and keeps its density, and DualSPHysics's dt
// estimate (physics/time_step.hpp) is known in closed form: with no neighbours and no
// acceleration it is CFL h / max(c0, 10 |v|max). The expectations below come from that, from
// straight-line motion to the domain's edge, and from the rules documented in
// numerical_faults.hpp.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../split_run.hpp"  // slurp
#include "wavetank/solver/run.hpp"
#include "wavetank/solver/simulation.hpp"

namespace wavetank::solver::test::faults {

namespace fs = std::filesystem;

/// What a fault test needs of a backend.
struct FaultBackend {
  std::string name;  ///< "cpu", "cuda": part of the output folders' names
  std::function<RunResult(const Case&, const RunOptions&)> run;
  /// Loads out/checkpoint.bin into a new simulation of the case: its steps and live particles.
  std::function<void(const Case&, const fs::path&, std::uint64_t& steps, std::size_t& live)>
      checkpoint;
  /// A NaN stop writes a checkpoint (the CPU restores the step's start; the GPU does not).
  bool checkpoint_after_nan = true;
};

constexpr double kDp = 0.01, kC0 = 10.0, kCfl = 0.2, kDtIni = 1e-4;
const double kH = std::sqrt(2.0) * kDp;  // 2D, coefh 1
constexpr double kEdge = 0.5;            // domain [-0.5, 0.5]^2 (x, z)

/// A 4 x 4 lattice of fluid particles at rest, 0.1 m apart (> 2h: no pairs), in a 2D domain
/// [-0.5, 0.5]^2; the callers give some of them a velocity or a density.
inline Case isolated_particles(double dt_min) {
  Case c;
  c.name = "isolated";
  c.two_d = true;
  c.dp = kDp;
  auto& k = c.constants;
  k.gravity = {0.0, 0.0, 0.0};
  k.c0 = kC0;
  k.h = kH;
  k.cflnumber = kCfl;
  k.b = k.c0 * k.c0 * k.rho0 / k.gamma;
  k.massfluid = k.massbound = k.rho0 * kDp * kDp;
  auto& p = c.parameters;
  p.dt_ini = kDtIni;
  p.dt_min = dt_min;
  p.time_out = 0.01;
  p.domain_min = {-kEdge, 0.0, -kEdge};
  p.domain_max = {kEdge, 0.0, kEdge};
  c.point_min = p.domain_min;
  c.point_max = p.domain_max;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      c.particles.position.push_back({-0.15 + 0.1 * i, 0.0, -0.15 + 0.1 * j});
      c.particles.velocity.push_back({0.0, 0.0, 0.0});
      c.particles.density.push_back(k.rho0);
      c.particles.kind.push_back(ParticleKind::fluid);
      c.particles.mk.push_back(1);
      c.particles.normal.push_back({0.0, 0.0, 0.0});
    }
  return c;
}

/// Particle `id` starts at x0 moving along +x at v [m/s].
inline void launch(Case& c, std::size_t id, double x0, double v) {
  c.particles.position[id][0] = x0;
  c.particles.velocity[id] = {v, 0.0, 0.0};
}

/// DualSPHysics's estimate for isolated particles whose fastest moves at v [s].
inline double estimate(double v) { return kCfl * kH / std::max(kC0, 10.0 * v); }

inline fs::path fresh(const FaultBackend& b, const std::string& name) {
  // The process id: two builds' test runs at once (release, sanitizers) never share a folder.
  const fs::path d = fs::path(::testing::TempDir()) /
                     ("wavetank_faults_" + b.name + "_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

inline std::vector<std::vector<std::string>> csv_rows(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

inline RunOptions options(const fs::path& out, double t_max) {
  RunOptions o;
  o.out = out;
  o.t_max = t_max;
  o.threads = 1;
  o.snapshots = false;
  return o;
}

/// Runs the case, expects a SimulationError, returns its message.
inline std::string failing_run(const FaultBackend& b, const Case& c, const RunOptions& o) {
  try {
    b.run(c, o);
  } catch (const SimulationError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the run did not stop";
  return "";
}

/// The stop left everything a user needs: the series, excluded.csv, a loadable checkpoint at
/// the stop (where the backend writes one), and run_status.json saying failed and why (`why`
/// in its reason).
inline void expect_saved(const FaultBackend& b, const Case& c, const fs::path& out,
                         const std::string& why, bool with_checkpoint = true) {
  for (const char* f : {"gauges.csv", "probes.csv", "excluded.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string status = test::slurp(out / "run_status.json");
  EXPECT_NE(status.find("\"status\": \"failed\""), std::string::npos) << status;
  EXPECT_NE(status.find("\"completed\": false"), std::string::npos) << status;
  EXPECT_NE(status.find(why), std::string::npos) << status;
  if (!with_checkpoint) {
    EXPECT_FALSE(fs::exists(out / "checkpoint.bin"));
    return;
  }
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
  std::uint64_t steps = 0;
  std::size_t live = 0;
  EXPECT_NO_THROW(b.checkpoint(c, out, steps, live));
}

/// "t = T s (step N)" in a message.
inline bool time_and_step(const std::string& msg, double& t, unsigned long& step) {
  std::smatch m;
  if (!std::regex_search(msg, m, std::regex(R"(t = ([-+0-9.eE]+) s \(step ([0-9]+)\))")))
    return false;
  t = std::stod(m[1]);
  step = std::stoul(m[2]);
  return true;
}

// Particle 5 moves at 2 m/s from x = 0.3 and leaves the domain (x > 0.5) at t* = 0.1 s;
// particle 10 starts with a density of 1200 kg/m^3 above RhopOutMax = 1100 and is excluded
// after the first step (t = DtIni). Both are in excluded.csv with their reason, the run ends.
inline void excluded_particles_are_recorded(const FaultBackend& b) {
  Case c = isolated_particles(1e-5);
  c.parameters.rho_out_max = 1100.0;
  launch(c, 5, 0.3, 2.0);
  c.particles.density[10] = 1200.0;
  const fs::path out = fresh(b, "excluded");
  const RunResult r = b.run(c, options(out, 0.15));
  EXPECT_EQ(r.diagnostics.excluded_position, 1u);
  EXPECT_EQ(r.diagnostics.excluded_density, 1u);
  EXPECT_NE(test::slurp(out / "run_status.json").find("\"status\": \"completed\""),
            std::string::npos);

  const auto rows = csv_rows(out / "excluded.csv");
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> header{"t [s]",    "step",     "id",          "reason",
                                        "x [m]",    "y [m]",    "z [m]",       "vx [m/s]",
                                        "vy [m/s]", "vz [m/s]", "rho [kg/m^3]"};
  EXPECT_EQ(rows[0], header);
  // Density first: excluded at the end of step 1.
  ASSERT_EQ(rows[1].size(), 11u);
  EXPECT_EQ(rows[1][2], "10");
  EXPECT_EQ(rows[1][3], "density");
  EXPECT_EQ(rows[1][1], "1");
  EXPECT_NEAR(std::stod(rows[1][0]), kDtIni, 1e-12);
  EXPECT_NEAR(std::stod(rows[1][10]), 1200.0, 1e-6);
  // Position: at the first step end past t* = 0.2 m / 2 m/s, i.e. within one step of it.
  ASSERT_EQ(rows[2].size(), 11u);
  EXPECT_EQ(rows[2][2], "5");
  EXPECT_EQ(rows[2][3], "position");
  const double t_star = (kEdge - 0.3) / 2.0, step = estimate(2.0);
  const double t_row = std::stod(rows[2][0]);
  EXPECT_GE(t_row, t_star - 1e-9);
  EXPECT_LE(t_row, t_star + step + 1e-9);
  EXPECT_GT(std::stod(rows[2][4]), kEdge);
  EXPECT_NEAR(std::stod(rows[2][4]), 0.3 + 2.0 * t_row, 1e-9);  // straight line at 2 m/s
  EXPECT_NEAR(std::stod(rows[2][7]), 2.0, 1e-12);
  EXPECT_EQ(r.warnings.size(), 1u);  // "2 fluid particles were excluded (each in ...)"
}

/// The three-leavers case of the PartsOutMax and resume tests: particles 0, 1 and 3 leave at
/// t = 0.1, 0.0667 and 0.05 s (2, 3 and 4 m/s from x = 0.3).
inline Case three_leavers() {
  Case c = isolated_particles(1e-5);
  launch(c, 0, 0.3, 2.0);
  launch(c, 1, 0.3, 3.0);
  launch(c, 3, 0.3, 4.0);
  return c;
}

// With PartsOutMax = 0.15 of 16 (2.4) the third leaver stops the run at t = 0.1 s, naming
// particle 0.
inline void parts_out_max_stops(const FaultBackend& b) {
  Case c = three_leavers();
  c.parameters.parts_out_max = 0.15;
  const fs::path out = fresh(b, "partsoutmax");
  const std::string msg = failing_run(b, c, options(out, 0.5));
  EXPECT_NE(msg.find("PartsOutMax"), std::string::npos) << msg;
  EXPECT_NE(msg.find("3 of 16 fluid particles excluded"), std::string::npos) << msg;
  EXPECT_NE(msg.find("particle 0 (position)"), std::string::npos) << msg;
  double t = 0.0;
  unsigned long step = 0;
  ASSERT_TRUE(time_and_step(msg, t, step)) << msg;
  EXPECT_GE(t, 0.1 - 1e-9);
  EXPECT_LE(t, 0.1 + estimate(2.0) + 1e-9);
  expect_saved(b, c, out, "PartsOutMax");
  const auto rows = csv_rows(out / "excluded.csv");
  ASSERT_EQ(rows.size(), 4u);  // header and the three, fastest first
  EXPECT_EQ(rows[1][2], "3");
  EXPECT_EQ(rows[2][2], "1");
  EXPECT_EQ(rows[3][2], "0");
  EXPECT_EQ(rows[3][1], std::to_string(step));
  std::uint64_t steps = 0;
  std::size_t live = 0;
  b.checkpoint(c, out, steps, live);
  EXPECT_EQ(steps, step);  // the checkpoint is the stop's state
  EXPECT_EQ(live, 13u);
}

// A fluid particle at v = CFL h / (10 * 0.6 DtMin) keeps the estimate at 0.6 DtMin from the
// first step on: clamped every step, the run stops by rule 1 once the clamped steps span more
// than kDtCollapseSpan h / c0, i.e. at step floor(kDtCollapseSpan h / c0 / DtMin) + 1.
inline void dt_streak_stops(const FaultBackend& b) {
  const double dt_min = 1e-4;
  Case c = isolated_particles(dt_min);
  const double v = kCfl * kH / (10.0 * 0.6 * dt_min);
  launch(c, 6, -0.05, v);
  const fs::path out = fresh(b, "dtstreak");
  const std::string msg = failing_run(b, c, options(out, 1.0));
  EXPECT_NE(msg.find("dt collapse"), std::string::npos) << msg;
  EXPECT_NE(msg.find("in a row"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fastest: particle 6"), std::string::npos) << msg;
  double t = 0.0;
  unsigned long step = 0;
  ASSERT_TRUE(time_and_step(msg, t, step)) << msg;
  const auto expected =
      static_cast<unsigned long>(std::floor(kDtCollapseSpan * kH / kC0 / dt_min)) + 1;
  EXPECT_EQ(step, expected);
  EXPECT_NEAR(t, kDtIni + double(expected - 1) * dt_min, 1e-9);
  expect_saved(b, c, out, "dt collapse");
  std::uint64_t steps = 0;
  std::size_t live = 0;
  b.checkpoint(c, out, steps, live);
  EXPECT_EQ(steps, expected);  // the stop's step, complete
}

// v = h / (10 * 0.5 DtMin): the estimate is half of CFL DtMin, the step DtMin would be twice
// the stability bound: rule 2 stops at the first step.
inline void dt_unstable_stops(const FaultBackend& b) {
  const double dt_min = 1e-4;
  Case c = isolated_particles(dt_min);
  launch(c, 9, 0.05, kH / (10.0 * 0.5 * dt_min));
  const fs::path out = fresh(b, "dtunstable");
  const std::string msg = failing_run(b, c, options(out, 1.0));
  EXPECT_NE(msg.find("dt collapse"), std::string::npos) << msg;
  EXPECT_NE(msg.find("stability limit"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fastest: particle 9"), std::string::npos) << msg;
  double t = 0.0;
  unsigned long step = 0;
  ASSERT_TRUE(time_and_step(msg, t, step)) << msg;
  EXPECT_EQ(step, 1u);
  EXPECT_NEAR(t, kDtIni, 1e-12);
  expect_saved(b, c, out, "dt collapse");
}

// The fast particle (estimate 0.8 DtMin) leaves the domain within a few steps: dt is clamped
// to DtMin on those steps only (DualSPHysics), far fewer than rule 1's span, and the run ends
// with the DtMin warning.
inline void brief_dt_min_goes_on(const FaultBackend& b) {
  const double dt_min = 1e-4;
  Case c = isolated_particles(dt_min);
  const double v = kCfl * kH / (10.0 * 0.8 * dt_min), x0 = kEdge - 2.5 * v * dt_min;
  launch(c, 7, x0, v);
  const fs::path out = fresh(b, "dttouch");
  const RunResult r = b.run(c, options(out, 0.01));
  // Clamped from step 1 until it leaves, 2.5 DtMin of travel after DtIni: 2 or 3 steps.
  EXPECT_GE(r.diagnostics.dt_min_hits, 1u);
  EXPECT_LE(r.diagnostics.dt_min_hits, 3u);
  EXPECT_EQ(r.diagnostics.excluded_position, 1u);
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || w.find("DtMin") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_NE(test::slurp(out / "run_status.json").find("\"status\": \"completed\""),
            std::string::npos);
}

// A NaN density: the run stops naming the particle, the step and the time of the step's
// start, with the outputs written (and a checkpoint of the step's start where the backend
// restores it: the CPU).
inline void nan_stops(const FaultBackend& b) {
  Case c = isolated_particles(1e-5);
  c.particles.density[12] = std::numeric_limits<double>::quiet_NaN();
  const fs::path out = fresh(b, "nan");
  const std::string msg = failing_run(b, c, options(out, 0.1));
  EXPECT_NE(msg.find("particle 12"), std::string::npos) << msg;
  EXPECT_NE(msg.find("NaN"), std::string::npos) << msg;
  double t = 1.0;
  unsigned long step = 0;
  ASSERT_TRUE(time_and_step(msg, t, step)) << msg;
  EXPECT_EQ(step, 1u);
  EXPECT_NEAR(t, 0.0, 1e-15);
  expect_saved(b, c, out, "NaN", b.checkpoint_after_nan);
}

// excluded.csv after a stop and --resume equals the uninterrupted run's, also when the stopped
// run had written rows past its checkpoint (a kill between a checkpoint and the next).
inline void excluded_csv_resumes(const FaultBackend& b) {
  const Case c = three_leavers();
  const fs::path base = fresh(b, "resume");
  // Uninterrupted to 0.12 s; stopped at 0.06 s (between the second and third exclusions) and
  // resumed to 0.12 s (one thread each: the split_run helper's default of two is slow here).
  b.run(c, options(base / "whole", 0.12));
  b.run(c, options(base / "split", 0.06));
  RunOptions r = options(base / "split", 0.12);
  r.resume = true;
  b.run(c, r);
  const std::string whole = test::slurp(base / "whole" / "excluded.csv");
  EXPECT_EQ(csv_rows(base / "whole" / "excluded.csv").size(), 4u);
  EXPECT_EQ(csv_rows(base / "split" / "excluded.csv").size(), 4u);
  EXPECT_EQ(test::slurp(base / "split" / "excluded.csv"), whole);

  // Stop at 0.06 again, add the row a run killed after its checkpoint could have left, resume.
  RunOptions o = options(base / "killed", 0.06);
  b.run(c, o);
  std::ofstream(base / "killed" / "excluded.csv", std::ios::app)
      << "0.0667,700,1,position,0.5,0,-0.05,3,0,0,1000\n";
  o.resume = true;
  o.t_max = 0.12;
  b.run(c, o);
  EXPECT_EQ(test::slurp(base / "killed" / "excluded.csv"), whole);
}

}  // namespace wavetank::solver::test::faults
