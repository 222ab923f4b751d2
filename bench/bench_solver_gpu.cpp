// GPU benchmark of the SPH solver: ns per particle-step of the CUDA backend and, in
// the same process on the same machine, of the CPU backend, for a fixed number of steps:
//  - the seed's 2D flume at dp = 0.002 (make_flume_case, coefh 1.5, wave C, one swl gauge
//    measured on the device every step), with and without the CUDA Graph, and the projected
//    wall time of 12 s of flume from the measured mean dt;
//  - the 3D 20 cm flume: the same flume extruded 0.2 m across (dp = 0.002, h = 2.6 dp,
//    coefh 1.5) with three boundary layers on each side wall (the seed's 3D case is
//    y-periodic, which this solver does not implement); and a 5 cm extrusion for the block
//    size sweep and the CPU figure.
//  - a full run (--run FILE.xml --out DIR [--tmax S] [--resume] [--no-floating-bodies]
//  [--cell-reach N]:
//    CudaOptions::floating_bodies false): run_case on the CUDA backend with the
//    options `wavetank run FILE.xml -o DIR --device cuda --tmax S --no-snapshots` passes it
//    (the same library call, without building the CLI), its JSON summary on stdout;
//  - any case file (--case FILE.xml, e.g. bench/cases/flume3d_seed_nofloat_dp0.002.xml, the
//    seed's 3D 20 cm flume without its floating sphere), for --steps steps; with --phases N,
//    instead, the GPU time per step of each operator group over N ungraphed steps
//    (CudaSimulation::profile_phases) against the graphed step time, for the default options
//    and one option changed at a time (--variants NAME,NAME: some of them only).
// Each variant is a CudaOptions set (lanes per particle, exact or fast-math pair loop, cell
// reach, block size, CUDA Graph); the default options are timed twice (first and last) so
// that the run's own spread is in the output.
// Usage: bench_solver_gpu [--quick] [--cpu-threads N] [--skip-3d-full] [--skip-3d]
//          [--flume2d FILE.xml] [--case FILE.xml] [--steps N] [--warmup N] [--case-only]
//          [--phases N [--variants NAME,NAME]]
// Prints one line per measurement and a JSON line per case ("json: {...}").
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/case_builder.hpp"
#include "wavetank/solver/cuda_backend.hpp"
#include "wavetank/solver/run.hpp"
#include "wavetank/solver/simulation.hpp"
#include "wavetank/solver/stop.hpp"

using namespace wavetank::solver;
using clk = std::chrono::steady_clock;

namespace {

double seconds(clk::time_point a) { return std::chrono::duration<double>(clk::now() - a).count(); }

Case extrude(const Case& c2, double width) {
  Case c = c2;
  c.two_d = false;
  c.name = c2.name + "_3d";
  const double dp = c2.dp;
  const int layers = int(std::lround(width / dp));
  const auto& p2 = c2.particles;
  InitialParticles& p = c.particles;
  p = InitialParticles{};
  auto add = [&](std::size_t i, double y, ParticleKind kind) {
    p.position.push_back({p2.position[i][0], y, p2.position[i][2]});
    p.velocity.push_back(i < p2.velocity.size() ? p2.velocity[i] : Vec3{0.0, 0.0, 0.0});
    p.density.push_back(i < p2.density.size() ? p2.density[i] : c2.constants.rho0);
    p.kind.push_back(kind);
    p.mk.push_back(i < p2.mk.size() ? p2.mk[i] : 0);
    p.normal.push_back({0.0, 0.0, 0.0});
  };
  for (std::size_t i = 0; i < p2.size(); ++i) {
    for (int k = 0; k < layers; ++k) add(i, (k + 0.5) * dp, p2.kind[i]);
    for (int k = 0; k < 3; ++k) {
      add(i, -(k + 0.5) * dp, ParticleKind::fixed);
      add(i, width + (k + 0.5) * dp, ParticleKind::fixed);
    }
  }
  // Side-wall particles keep the mk of the 2D particle; fixed ones never move.
  if (c.parameters.domain_min != c.parameters.domain_max) {
    c.parameters.domain_min[1] = -4.0 * dp;
    c.parameters.domain_max[1] = width + 4.0 * dp;
  }
  resolve_constants(c);
  for (auto& g : c.gauges) {
    g.point0[1] = 0.5 * width;
    g.point2[1] = 0.5 * width;
  }
  return c;
}

struct GpuFigure {
  std::size_t particles = 0;
  std::uint64_t steps = 0;
  double wall = 0.0, sim_time = 0.0;
  double ns() const { return wall * 1e9 / (double(particles) * double(steps)); }
};

GpuFigure time_gpu(const Case& c, int warmup, int steps, CudaOptions o, bool gauge) {
  CudaSimulation sim(c, o);
  if (gauge && !c.gauges.empty()) sim.set_gauges(c.gauges);
  sim.advance(std::uint64_t(warmup));
  const double t0 = sim.time();
  const auto a = clk::now();
  GpuFigure f;
  f.steps = sim.advance(std::uint64_t(steps));
  f.wall = seconds(a);
  f.sim_time = sim.time() - t0;
  f.particles = sim.state().size();
  return f;
}

double time_cpu(const Case& c, int warmup, int steps, int threads, std::size_t& n) {
  Simulation sim(c, SimulationOptions{threads});
  for (int i = 0; i < warmup; ++i) sim.step();
  const auto a = clk::now();
  for (int i = 0; i < steps; ++i) sim.step();
  const double wall = seconds(a);
  n = sim.state().size();
  return wall * 1e9 / (double(n) * steps);
}

void report(const std::string& label_s, const GpuFigure& f, const std::string& extra) {
  const char* label = label_s.c_str();
  const double mean_dt = f.sim_time / double(f.steps);
  const double sps = double(f.steps) / f.wall;
  std::printf(
      "%-34s %9zu particles %6llu steps %8.3f s  %7.2f ns/particle-step  %7.0f steps/s"
      "  dt %.3g s  12 s of flume in %.1f s\n",
      label, f.particles, static_cast<unsigned long long>(f.steps), f.wall, f.ns(), sps, mean_dt,
      12.0 / mean_dt / sps);
  std::printf(
      "json: {\"case\": \"%s\", \"particles\": %zu, \"steps\": %llu, \"wall_s\": %.4f, "
      "\"ns_per_particle_step\": %.3f, \"steps_per_s\": %.1f, \"mean_dt_s\": %.4g, "
      "\"projected_12s_wall_s\": %.1f%s}\n",
      label, f.particles, static_cast<unsigned long long>(f.steps), f.wall, f.ns(), sps, mean_dt,
      12.0 / mean_dt / sps, extra.c_str());
  std::fflush(stdout);
}

// The phase table of CudaSimulation::profile_phases, and the graphed step time after it.
void phase_table(const Case& c, const char* label, const CudaOptions& o, int warmup, int steps) {
  CudaSimulation sim(c, o);
  if (!c.gauges.empty()) sim.set_gauges(c.gauges);
  sim.advance(std::uint64_t(std::max(warmup, 1)));
  const auto phases = sim.profile_phases(steps);
  double sum = 0.0;
  for (const auto& ph : phases) sum += ph.ms_per_step;
  const auto a = clk::now();
  const std::uint64_t done = sim.advance(std::uint64_t(steps));
  const double graphed = done > 0 ? seconds(a) * 1e3 / double(done) : 0.0;
  std::printf("phases (%s) over %d ungraphed steps, %zu particles, ms per step:\n", label, steps,
              c.particles.size());
  std::string js;
  for (const auto& ph : phases) {
    std::printf("  %-34s %9.4f ms  %5.1f %%\n", ph.name.c_str(), ph.ms_per_step,
                sum > 0.0 ? 100.0 * ph.ms_per_step / sum : 0.0);
    js += (js.empty() ? "\"" : ", \"") + ph.name + "\": " + std::to_string(ph.ms_per_step);
  }
  std::printf("  %-34s %9.4f ms\n  %-34s %9.4f ms\n", "sum (ungraphed)", sum,
              "graphed step (advance)", graphed);
  std::printf(
      "json: {\"phases\": \"%s\", \"phases_ms\": {%s}, \"ungraphed_ms\": %.4f, "
      "\"graphed_ms\": %.4f}\n",
      label, js.c_str(), sum, graphed);
  std::fflush(stdout);
}

struct Variant {
  const char* label;
  int lanes;  ///< 0: automatic
  bool fast;
  int reach;  ///< 0: the CPU's cells
  int block;
  bool graph;
  bool trim = true;  ///< CudaOptions::trim_ranges
};

CudaOptions options_of(const Variant& v) {
  CudaOptions o;
  o.lanes = v.lanes;
  o.fast_math = v.fast;
  o.cell_reach = v.reach;
  o.block_size = v.block;
  o.use_graph = v.graph;
  o.trim_ranges = v.trim;
  return o;
}

std::string extra_of(const Variant& v) {
  char b[192];
  std::snprintf(b, sizeof b,
                ", \"lanes\": %d, \"fast_math\": %s, \"cell_reach\": %d, \"block\": %d, "
                "\"graph\": %s, \"trim_ranges\": %s",
                v.lanes, v.fast ? "true" : "false", v.reach, v.block, v.graph ? "true" : "false",
                v.trim ? "true" : "false");
  return b;
}

void sweep(const std::string& name, const Case& c, int warmup, int steps, const Variant* v,
           std::size_t nv) {
  for (std::size_t k = 0; k < nv; ++k)
    report(name + " " + v[k].label, time_gpu(c, warmup, steps, options_of(v[k]), true),
           extra_of(v[k]));
}

std::string arg_after(int argc, char** argv, const char* flag, const char* fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], flag)) return argv[i + 1];
  return fallback;
}

bool has(int argc, char** argv, const char* flag) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], flag)) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = has(argc, argv, "--quick");
  const bool full3d = !has(argc, argv, "--skip-3d-full");
  const bool do3d = !has(argc, argv, "--skip-3d");
  const bool case_only = has(argc, argv, "--case-only");
  const int cpu_threads =
      std::atoi(arg_after(argc, argv, "--cpu-threads",
                          std::to_string(std::thread::hardware_concurrency()).c_str())
                    .c_str());
  const std::string flume_xml = arg_after(argc, argv, "--flume2d", "");
  const std::string case_xml = arg_after(argc, argv, "--case", "");
  const int case_steps = std::atoi(arg_after(argc, argv, "--steps", "20").c_str());
  const int case_warmup = std::atoi(arg_after(argc, argv, "--warmup", "3").c_str());
  const std::string run_xml = arg_after(argc, argv, "--run", "");
  std::string why;
  if (cuda_device_count(&why) == 0) {
    std::fprintf(stderr, "bench_solver_gpu: no CUDA device: %s\n", why.c_str());
    return 1;
  }
  try {
    if (!run_xml.empty()) {
      // As cli/cmd_run.cpp builds RunOptions for --device cuda --no-snapshots, and as it, a
      // SIGINT/SIGTERM (a `timeout` cutting the run) stops after the step with a checkpoint,
      // the outputs so far and run_status.json "interrupted" (a second signal kills at once).
      install_stop_handlers();
      const Case c = read_case(run_xml);
      RunOptions ro;
      ro.out = arg_after(argc, argv, "--out", "run_out");
      ro.t_max = std::atof(arg_after(argc, argv, "--tmax", "-1").c_str());
      ro.resume = has(argc, argv, "--resume");
      ro.snapshots = false;
      const auto a = clk::now();
      CudaOptions co;
      // On by default (CudaOptions); --floating-bodies is accepted for the older scripts.
      if (has(argc, argv, "--no-floating-bodies")) co.floating_bodies = false;
      co.cell_reach = std::atoi(arg_after(argc, argv, "--cell-reach", "0").c_str());
      CudaSimulation sim(c, co);
      const RunResult r = run_case(c, ro, sim);
      const double process = seconds(a);
      std::printf(
          "json: {\"run\": \"%s\", \"t_end\": %.6f, \"steps\": %llu, \"wall_seconds\": %.3f, "
          "\"wall_with_setup_s\": %.3f, \"particles\": %zu, \"ns_per_particle_step\": %.3f, "
          "\"excluded\": %llu, \"outputs\": %zu, \"wall_per_step_ms\": %.4f}\n",
          run_xml.c_str(), r.t_end, static_cast<unsigned long long>(r.steps), r.wall_seconds,
          process, r.particles, r.wall_seconds * 1e9 / (double(r.steps) * double(r.particles)),
          static_cast<unsigned long long>(r.diagnostics.excluded()), r.outputs,
          r.steps > 0 ? r.wall_seconds * 1e3 / double(r.steps) : 0.0);
      return 0;
    }
    // The first defaults (lanes 1, exact, whole cell block) first and last (the
    // run's spread), then the present defaults (CudaOptions{}: automatic lanes, fast-math,
    // trimmed), lanes x exact/fast-math with and without the trimmed ranges at the default
    // cells (1.1 h searched two deep), then other cells, blocks and no graph.
    const Variant v2[] = {{"baseline (l1 exact whole)", 1, false, 0, 128, true, false},
                          {"default (auto fast trim)", 0, true, 0, 128, true},
                          {"lanes4 exact no-trim", 4, false, 0, 128, true, false},
                          {"lanes8 exact no-trim", 8, false, 0, 128, true, false},
                          {"lanes8 fast no-trim", 8, true, 0, 128, true, false},
                          {"lanes1 exact trim", 1, false, 0, 128, true},
                          {"lanes4 exact trim", 4, false, 0, 128, true},
                          {"lanes8 exact trim", 8, false, 0, 128, true},
                          {"lanes1 fast trim", 1, true, 0, 128, true},
                          {"lanes4 fast trim", 4, true, 0, 128, true},
                          {"lanes8 fast trim", 8, true, 0, 128, true},
                          {"lanes16 fast trim", 16, true, 0, 256, true},
                          {"lanes8 fast b256 trim", 8, true, 0, 256, true},
                          {"lanes8 fast b64 trim", 8, true, 0, 64, true},
                          {"lanes8 fast reach1 trim", 8, true, 1, 128, true},
                          {"lanes8 fast reach3 trim", 8, true, 3, 128, true},
                          {"lanes8 fast no-graph trim", 8, true, 0, 128, false},
                          {"baseline again", 1, false, 0, 128, true, false}};
    const Variant v3[] = {{"baseline (l1 exact whole)", 1, false, 0, 128, true, false},
                          {"default (auto fast trim)", 0, true, 0, 128, true},
                          {"lanes1 fast no-trim", 1, true, 0, 128, true, false},
                          {"lanes4 exact no-trim", 4, false, 0, 128, true, false},
                          {"lanes1 exact trim", 1, false, 0, 128, true},
                          {"lanes1 fast trim", 1, true, 0, 128, true},
                          {"lanes2 fast trim", 2, true, 0, 128, true},
                          {"lanes4 fast trim", 4, true, 0, 128, true},
                          {"baseline again", 1, false, 0, 128, true, false}};
    if (!case_only) {
      FlumeSpec fs;
      fs.dp = 0.002;
      const Case flume = flume_xml.empty() ? make_flume_case(fs) : read_case(flume_xml);
      const std::string name = flume_xml.empty() ? "flume2d_dp0.002(builder)" : "flume2d_xml";
      {
        CudaSimulation probe(flume);
        std::printf("device: %s\n", probe.device_name().c_str());
      }
      const int steps2d = quick ? 1000 : 3000;
      sweep(name, flume, 200, steps2d, v2, sizeof v2 / sizeof v2[0]);
      std::size_t n = 0;
      const double cpu2d = time_cpu(flume, 5, quick ? 10 : 40, cpu_threads, n);
      std::printf("cpu %s %zu particles, %d threads: %.1f ns/particle-step\n", name.c_str(), n,
                  cpu_threads, cpu2d);
      std::printf(
          "json: {\"case\": \"cpu %s\", \"threads\": %d, \"particles\": %zu, "
          "\"ns_per_particle_step\": %.2f}\n",
          name.c_str(), cpu_threads, n, cpu2d);
      std::fflush(stdout);

      if (do3d) {
        FlumeSpec fs3 = fs;
        const Case f2 = make_flume_case(fs3);
        const Case f5 = extrude(f2, 0.05);
        sweep("flume3d_w0.05_dp0.002", f5, 3, quick ? 20 : 60, v3, sizeof v3 / sizeof v3[0]);
        if (full3d) {
          const Case f20 = extrude(f2, 0.2);
          const Variant vf[] = {{"baseline (l1 exact whole)", 1, false, 0, 128, true, false}};
          sweep("flume3d_w0.20_dp0.002", f20, 3, quick ? 20 : 40, vf, 1);
        }
      }
    }
    if (!case_xml.empty()) {
      const auto t0 = clk::now();
      const Case c = read_case(case_xml);
      std::printf("case %s: %zu particles, read in %.1f s\n", case_xml.c_str(), c.particles.size(),
                  seconds(t0));
      std::fflush(stdout);
      const Variant vc[] = {{"default (auto fast trim)", 0, true, 0, 128, true},
                            {"baseline (l1 exact whole)", 1, false, 0, 128, true, false},
                            {"lanes4 fast trim", 4, true, 0, 128, true}};
      const int phase_steps = std::atoi(arg_after(argc, argv, "--phases", "0").c_str());
      if (phase_steps > 0) {
        // Where a step's time goes: ungraphed, an event per operator group; then the graphed
        // step time of the same simulation. The default options, then one option changed at a
        // time: CUB's radix sort instead of the counting sort (CudaOptions::counting_sort),
        // other numbers of threads per boundary particle in mDBC (CudaOptions::mdbc_lanes;
        // automatic: 8 on the 2D flume, 1 on the 3D) and per gauge point
        // (CudaOptions::gauge_lanes; automatic: 32). --variants NAME,NAME picks some of them
        // (the 3D flume's set-up takes seconds each).
        std::vector<std::pair<std::string, CudaOptions>> variants{{"default", CudaOptions{}}};
        auto with = [&](const char* label, auto set) {
          CudaOptions o;
          set(o);
          variants.emplace_back(label, o);
        };
        with("radix sort", [](CudaOptions& o) { o.counting_sort = false; });
        with("mdbc_lanes 2", [](CudaOptions& o) { o.mdbc_lanes = 2; });
        with("mdbc_lanes 4", [](CudaOptions& o) { o.mdbc_lanes = 4; });
        with("mdbc_lanes 8", [](CudaOptions& o) { o.mdbc_lanes = 8; });
        with("mdbc_lanes 16", [](CudaOptions& o) { o.mdbc_lanes = 16; });
        with("gauge_lanes 8", [](CudaOptions& o) { o.gauge_lanes = 8; });
        with("gauge_lanes 16", [](CudaOptions& o) { o.gauge_lanes = 16; });
        // Cells of other sizes (CudaOptions::cell_reach; automatic: 4 in 3D, 3 in 2D; the CPU's:
        // 2): fewer candidates outside the support, more ranges; and two threads per particle.
        with("cell_reach 2", [](CudaOptions& o) { o.cell_reach = 2; });
        with("cell_reach 3", [](CudaOptions& o) { o.cell_reach = 3; });
        with("cell_reach 4", [](CudaOptions& o) { o.cell_reach = 4; });
        with("lanes 2", [](CudaOptions& o) { o.lanes = 2; });
        const std::string picked = arg_after(argc, argv, "--variants", "");
        for (std::size_t b = 0; !picked.empty() && b <= picked.size();) {
          const std::size_t e = std::min(picked.find(',', b), picked.size());
          const std::string name = picked.substr(b, e - b);
          if (std::none_of(variants.begin(), variants.end(),
                           [&](const auto& v) { return v.first == name; }))
            throw std::invalid_argument("--variants: no variant named '" + name + "'");
          b = e + 1;
        }
        for (const auto& [label, opts] : variants) {
          if (!picked.empty() && ("," + picked + ",").find("," + label + ",") == std::string::npos)
            continue;
          phase_table(c, label.c_str(), opts, case_warmup, phase_steps);
        }
        return 0;
      }
      sweep("case", c, case_warmup, case_steps, vc, quick ? 1 : sizeof vc / sizeof vc[0]);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_solver_gpu: %s\n", e.what());
    return 1;
  }
  return 0;
}
