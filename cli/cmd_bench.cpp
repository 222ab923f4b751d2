// `wavetank bench`: ns per particle-step of the CPU solver on the 2D flume and a 3D block
// (or on a given case): wall time of N steps / (particles x N), after a warm-up. With
// --device cuda --phases, also the GPU time of each operator group of the step
// (CudaSimulation::profile_phases: where the step's time goes).
#include <chrono>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/cuda_backend.hpp"
#include "wavetank/solver/simulation.hpp"

namespace wavetank::cli {

namespace sv = wavetank::solver;

namespace {
struct BenchOptions {
  std::string case_file;
  int steps = 200;
  int warmup = 20;
  int threads = 2;
  std::string device = "cpu";
  std::string boundary = "dbc";
  bool phases = false;
  bool json = false;
};

nlohmann::json bench_case(const std::string& label, const sv::Case& c, const BenchOptions& o) {
  std::size_t n = 0;
  double wall = 0.0;
  nlohmann::json phases = nlohmann::json::object();
  if (o.device == "cuda") {
    // The CUDA backend: steps run in captured batches; advance() returns after the last.
    sv::CudaSimulation sim(c);
    sim.advance(std::uint64_t(o.warmup));
    n = sim.state().size();
    const auto t0 = std::chrono::steady_clock::now();
    sim.advance(std::uint64_t(o.steps));
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (o.phases) {
      // The same number of steps again, ungraphed, an event after each operator group.
      nlohmann::json table = nlohmann::json::array();
      double sum = 0.0;
      for (const auto& ph : sim.profile_phases(o.steps)) {
        table.push_back({{"phase", ph.name}, {"ms_per_step", ph.ms_per_step}});
        sum += ph.ms_per_step;
      }
      fmt::print(stderr, "bench: {}: GPU time per step of each operator group (ungraphed):\n",
                 label);
      for (const auto& r : table)
        fmt::print(stderr, "  {:<34} {:8.4f} ms {:5.1f} %\n", r["phase"].get<std::string>(),
                   r["ms_per_step"].get<double>(),
                   sum > 0.0 ? 100.0 * r["ms_per_step"].get<double>() / sum : 0.0);
      phases = {{"phases", table}, {"phases_sum_ms", sum}};
    }
  } else {
    sv::Simulation sim(c, sv::SimulationOptions{o.threads});
    for (int i = 0; i < o.warmup; ++i) sim.step();
    n = sim.state().size();
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < o.steps; ++i) sim.step();
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double nsps = wall * 1e9 / (double(n) * o.steps);
  fmt::print(stderr, "bench: {}: {} particles, {} steps, {:.3f} s, {:.1f} ns per particle-step\n",
             label, n, o.steps, wall, nsps);
  nlohmann::json r = {
      {"case", label},
      {"dimensions", c.two_d ? 2 : 3},
      {"particles", n},
      {"steps", o.steps},
      {"threads", o.threads},
      {"wall_seconds", wall},
      {"h_over_dp", c.constants.h / c.dp},
      {"boundary", c.parameters.boundary == sv::BoundaryMethod::mdbc ? "mdbc" : "dbc"},
      {"ns_per_particle_step", nsps}};
  r.update(phases);
  return r;
}

void run_bench(const BenchOptions& o) {
  if (o.device == "cuda") {
    std::string why;
    if (sv::cuda_device_count(&why) == 0) throw UsageError("bench: --device cuda: " + why);
  }
  if (o.steps < 1 || o.warmup < 0) throw UsageError("bench: --steps >= 1, --warmup >= 0");
  if (o.phases && o.device != "cuda")
    throw UsageError(
        "bench: --phases times the CUDA backend's operator groups: it needs --device cuda");
  const auto bnd = o.boundary == "mdbc" ? sv::BoundaryMethod::mdbc : sv::BoundaryMethod::dbc;
  nlohmann::json results = nlohmann::json::array();
  if (!o.case_file.empty()) {
    results.push_back(bench_case(o.case_file, sv::read_case(o.case_file), o));
  } else {
    // The 2D flume of the seed at dp = 4 mm (about 27,000 particles, the size of the
    // DualSPHysics reference run), and a 3D block of water in a box.
    sv::FlumeSpec f;
    f.dp = 0.004;
    f.boundary = bnd;
    results.push_back(bench_case("flume2d_dp0.004", sv::make_flume_case(f), o));
    sv::TankSpec t;
    t.two_d = false;
    t.dp = 0.01;
    t.tank = {0.4, 0.2, 0.3};
    t.fluid = {0.4, 0.2, 0.2};
    t.coefh = 1.2;
    t.boundary = bnd;
    results.push_back(bench_case("block3d_dp0.01", sv::make_tank_case(t), o));
  }
  if (o.json) {
    print_json({{"device", o.device}, {"results", results}}, {{"dimensions", "1"},
                                                              {"particles", "1"},
                                                              {"steps", "1"},
                                                              {"threads", "1"},
                                                              {"wall_seconds", "s"},
                                                              {"h_over_dp", "1"},
                                                              {"ns_per_particle_step", "ns"},
                                                              {"ms_per_step", "ms"},
                                                              {"phases_sum_ms", "ms"}});
    return;
  }
  for (const auto& r : results)
    fmt::print("{:<22} {:>8} particles  {:>8.1f} ns per particle-step\n",
               r["case"].get<std::string>(), r["particles"].get<std::size_t>(),
               r["ns_per_particle_step"].get<double>());
}
}  // namespace

void add_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand("bench", "Benchmark the SPH solver (ns per particle-step)");
  sub->add_option("--case", o->case_file, "Case file to benchmark instead of the built-in ones")
      ->check(CLI::ExistingFile);
  sub->add_option("--steps", o->steps, "Timed steps (default 200)");
  sub->add_option("--warmup", o->warmup, "Untimed steps first (default 20)");
  sub->add_option("--threads", o->threads, "OpenMP threads (default 2)");
  sub->add_option("--device", o->device, "Backend: cpu or cuda (a CUDA build and a GPU)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  sub->add_option("--boundary", o->boundary, "Built-in cases: dbc or mdbc")
      ->check(CLI::IsMember({"dbc", "mdbc"}));
  sub->add_flag("--phases", o->phases,
                "With --device cuda: also the GPU time per step of each operator group (sort, "
                "mDBC, interaction, integration, gauges), over --steps ungraphed steps");
  sub->add_flag("--json", o->json, "Print the results as JSON");
  sub->footer(
      "Examples:\n  wavetank bench --steps 200 --json\n"
      "  wavetank bench --device cuda --case data/flume2d/flume2d_waveC_dp0.002.xml "
      "--steps 300 --phases");
  sub->callback([o] { run_bench(*o); });
}

}  // namespace wavetank::cli
