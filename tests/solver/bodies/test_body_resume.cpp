// Checkpoint and resume with a floating body and a mooring line: a run stopped at t1 and
// resumed to t2 writes the same bodies.csv and mooring.csv as an uninterrupted run to t2 (the
// bodies and the line's nodes are in the checkpoint), and its end state matches within 1e-12.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "../split_run.hpp"
#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/mooring/mooring_config.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"
#include "wavetank/solver/run.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;
namespace fs = std::filesystem;

namespace {

/// A 2D tank with a 4 x 4 floating block at the surface, free in x, z and pitch, pulled down by
/// a taut line to the floor.
Case moored_block() {
  TankSpec t;
  t.dp = 0.02;
  t.tank = {0.6, 0.0, 0.3};
  t.fluid = {0.6, 0.0, 0.16};
  Case c = make_tank_case(t);
  InitialParticles out;
  FloatingDef f;
  f.mkbound = 40;
  const double x0 = 0.27, z0 = 0.13;  // lattice (i + 1/2) dp
  auto inside = [&](const Vec3& p) {
    return p[0] > x0 - 0.011 && p[0] < x0 + 3 * 0.02 + 0.011 && p[2] > z0 - 0.011;
  };
  auto copy = [&](std::size_t i) {
    out.position.push_back(c.particles.position[i]);
    out.velocity.push_back({0, 0, 0});
    out.density.push_back(c.particles.density[i]);
    out.kind.push_back(c.particles.kind[i]);
    out.mk.push_back(c.particles.mk[i]);
    out.normal.push_back(c.particles.normal[i]);
  };
  for (std::size_t i = 0; i < c.particles.size(); ++i)
    if (c.particles.kind[i] != ParticleKind::fluid) copy(i);
  f.first = out.size();
  for (int ix = 0; ix < 4; ++ix)
    for (int iz = 0; iz < 4; ++iz) {
      out.position.push_back({x0 + ix * 0.02, 0.0, z0 + iz * 0.02});
      out.velocity.push_back({0, 0, 0});
      out.density.push_back(1000.0);
      out.kind.push_back(ParticleKind::floating);
      out.mk.push_back(c.mk_bound_first + f.mkbound);
      out.normal.push_back({0, 0, 0});
    }
  f.count = 16;
  for (std::size_t i = 0; i < c.particles.size(); ++i)
    if (c.particles.kind[i] == ParticleKind::fluid && !inside(c.particles.position[i])) copy(i);
  c.particles = out;
  f.mass = 600.0 * 16 * 0.02 * 0.02;
  f.particle_mass = c.constants.massbound;
  f.centre = {x0 + 0.03, 0.0, z0 + 0.03};
  f.inertia = {Vec3{1e-3, 0, 0}, Vec3{0, 1e-3, 0}, Vec3{0, 0, 1e-3}};
  f.translation_free = {true, false, true};
  f.rotation_free = {false, true, false};
  c.floatings.push_back(f);
  auto m = std::make_shared<mooring::MooringConfig>();
  m->env.water_depth = 0.16;
  m->env.free_surface = 0.16;
  m->env.rho_w = 1000.0;
  m->env.dt_m = 2e-5;
  m->bodies.push_back({40, f.centre, -1.0});
  mooring::LineConfig l;
  l.name = "line 0";
  l.props.ea = 50.0;
  l.props.diameter = 0.002;
  l.props.mass_per_length = 0.005;
  l.props.length = 0.11;
  l.props.segments = 8;
  l.anchor = {x0 + 0.03, 0.0, 0.0};
  l.fairlead = {x0 + 0.03, 0.0, z0 - 0.01};
  l.body_ref = 40;
  m->lines.push_back(l);
  c.moorings = m;
  c.parameters.time_out = 0.01;
  return c;
}

}  // namespace

TEST(BodyResume, MooredBodyContinuesToTheSameSeries) {
  const Case c = moored_block();
  const fs::path base = fs::path(testing::TempDir()) / "wavetank_body_resume";
  const RunResult r = test::run_split_and_whole(c, base, 0.04, 0.08);
  ASSERT_GT(r.steps, 50u);
  const std::string bodies = test::slurp(base / "whole" / "bodies.csv");
  ASSERT_GT(std::count(bodies.begin(), bodies.end(), '\n'), 8);
  EXPECT_EQ(test::slurp(base / "split" / "bodies.csv"), bodies);
  EXPECT_EQ(test::slurp(base / "split" / "mooring.csv"),
            test::slurp(base / "whole" / "mooring.csv"));
  // The line pulls: its fairlead tension is positive and the body moved.
  Simulation a(c), b(c);
  {
    std::ifstream f(base / "split" / "checkpoint.bin", std::ios::binary);
    a.load(f);
  }
  {
    std::ifstream f(base / "whole" / "checkpoint.bin", std::ios::binary);
    b.load(f);
  }
  EXPECT_NEAR(a.bodies().state(0).centre.z, b.bodies().state(0).centre.z, 1e-12);
  EXPECT_NEAR(a.bodies().state(0).omega.y, b.bodies().state(0).omega.y, 1e-12);
  EXPECT_GT(b.bodies().moorings()->tensions()[0].fairlead, 0.0);
  EXPECT_GT(std::abs(b.bodies().state(0).velocity.z), 0.0);
}

// <savevtk_moorings> in a coupled run: one .vtp of the lines per output row, listed once each in
// OUT/moorings.pvd with the row's time, across a resume; the fairlead's segment in the file
// carries mooring.csv's fairlead tension (both MoorDyn's end-segment tension).
TEST(BodyResume, LinesVtkEveryOutputListedOnceAcrossAResume) {
  Case c = moored_block();
  auto m = std::make_shared<mooring::MooringConfig>(*c.moorings);
  m->output.vtk_lines = true;
  c.moorings = m;
  const fs::path base = fs::path(testing::TempDir()) / "wavetank_lines_vtk";
  test::run_split_and_whole(c, base, 0.04, 0.08);
  for (const char* run : {"split", "whole"}) {
    const fs::path d = base / run;
    // mooring.csv: each row's time and the line's fairlead tension.
    std::ifstream csv(d / "mooring.csv");
    std::string line;
    std::getline(csv, line);
    std::vector<std::pair<double, double>> rows;
    while (std::getline(csv, line)) {
      const auto c1 = line.find(',');
      rows.emplace_back(std::stod(line), std::stod(line.substr(c1 + 1)));
    }
    ASSERT_GT(rows.size(), 5u) << run;
    const std::string pvd = test::slurp(d / "moorings.pvd");
    std::vector<std::pair<double, std::string>> sets;
    for (auto p = pvd.find("<DataSet"); p != std::string::npos; p = pvd.find("<DataSet", p + 1)) {
      const auto ts = pvd.find("timestep=\"", p) + 10;
      const auto fl = pvd.find("file=\"", p) + 6;
      sets.emplace_back(std::stod(pvd.substr(ts)), pvd.substr(fl, pvd.find('"', fl) - fl));
    }
    ASSERT_EQ(sets.size(), rows.size()) << run << ": one data set per output row";
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_NEAR(sets[k].first, rows[k].first, 1e-9 * (1.0 + rows[k].first)) << run << " " << k;
      ASSERT_TRUE(fs::exists(d / sets[k].second)) << sets[k].second;
    }
    // The last file: 8 segments, the fairlead's (the last cell) at mooring.csv's tension.
    const std::string vtp = test::slurp(d / sets.back().second);
    const auto at = vtp.find("Name=\"tension\"");
    ASSERT_NE(at, std::string::npos);
    std::istringstream vals(vtp.substr(vtp.find('>', at) + 1));
    std::vector<double> t(8);
    for (double& v : t) vals >> v;
    ASSERT_TRUE(vals) << "fewer than 8 segment tensions";
    EXPECT_NEAR(t.back(), rows.back().second, 1e-6 * (1.0 + rows.back().second));
  }
}
