// What floating bodies and mooring lines cost per SPH step, against the fluid.
// For a case with floatings (default: data/decay/decay_ci.xml) it times, over the same steps:
//   step   a whole symplectic step (Simulation::step),
//   bodies the floating-body operators of that step (two force reductions, the predictor and
//          corrector integration, two placements of the body particles), replayed on the
//          state after each step,
// and for the seed's mooring line (its own case's <moorings>, dtM as given) the cost of
// advancing the line over one SPH step of the measured mean dt.
//   bench_bodies [CASE.xml] [--steps N] [--threads N] [--mooring SEED.xml]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"
#include "wavetank/solver/mooring/moorings_xml.hpp"
#include "wavetank/solver/simulation.hpp"

using namespace wavetank::solver;
using clk = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string file = "data/decay/decay_ci.xml", moor = "data/seed/nanociem_moored_waveC.xml";
  int steps = 50, threads = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--steps" && i + 1 < argc)
      steps = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (a == "--mooring" && i + 1 < argc)
      moor = argv[++i];
    else
      file = a;
  }
  const Case c = read_case(file);
  Simulation sim(c, SimulationOptions{threads});
  for (int k = 0; k < 5; ++k) sim.step();  // warm-up
  double t_step = 0.0, t_bodies = 0.0, dt_sum = 0.0;
  for (int k = 0; k < steps; ++k) {
    auto a = clk::now();
    dt_sum += sim.step();
    auto b = clk::now();
    t_step += std::chrono::duration<double>(b - a).count();
    // Replay the step's body operators on a copy (same particles, same loads).
    Simulation copy = sim;
    const StepContext pre{copy.time(), copy.next_dt(), Stage::predictor};
    const StepContext cor{copy.time() + 0.5 * copy.next_dt(), copy.next_dt(), Stage::corrector};
    a = clk::now();
    copy.floating_bodies(pre);
    copy.floating_bodies(cor);
    b = clk::now();
    t_bodies += std::chrono::duration<double>(b - a).count();
  }
  const double n = double(sim.state().size());
  std::printf("case %s: %zu particles (%zu floating bodies), %d steps, %d threads\n", file.c_str(),
              sim.state().size(), sim.bodies().size(), steps, threads);
  std::printf("  whole step      %10.1f us  (%7.1f ns per particle-step)\n", 1e6 * t_step / steps,
              1e9 * t_step / steps / n);
  std::printf("  floating bodies %10.1f us  (%5.2f %% of the step)\n", 1e6 * t_bodies / steps,
              100.0 * t_bodies / t_step);
  const double dt_mean = dt_sum / steps;
  try {
    const auto mc = mooring::read_mooring_case(moor);
    mooring::MooringSystem sys(mc.config);
    sys.relax();
    std::vector<mooring::BodyPose> poses(mc.config.bodies.size());
    for (std::size_t b = 0; b < poses.size(); ++b) poses[b].position = mc.config.bodies[b].centre;
    const int reps = 200;
    const auto a = clk::now();
    for (int k = 0; k < reps; ++k) sys.step(k * dt_mean, dt_mean, poses);
    const double t = std::chrono::duration<double>(clk::now() - a).count() / reps;
    std::printf("  mooring (%zu line(s) of %s, dtM %.3g s, %ld sub-steps per SPH step of %.3g s)\n",
                sys.line_count(), moor.c_str(), sys.dt_m(), long(std::ceil(dt_mean / sys.dt_m())),
                dt_mean);
    std::printf("                  %10.1f us  (%5.2f %% of the step above)\n", 1e6 * t,
                100.0 * t / (t_step / steps));
  } catch (const std::exception& e) {
    std::printf("  mooring: not measured (%s)\n", e.what());
  }
  return 0;
}
