// `wavetank run`: runs an SPH case (DualSPHysics/GenCase XML) on the CPU and writes gauges,
// probes, snapshots and checkpoints into the output folder.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include "commands.hpp"
#include "output.hpp"
#include "wavetank/solver/backend.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/cuda_backend.hpp"
#include "wavetank/solver/run.hpp"
#include "wavetank/solver/stop.hpp"

namespace wavetank::cli {

namespace sv = wavetank::solver;

namespace {
struct RunCliOptions {
  std::string case_file;
  std::string out;
  std::optional<double> tmax;  ///< [s]; absent: the case's TimeMax
  int threads = 2;
  std::string device = "cpu";
  std::string resume;
  std::vector<std::string> gauges;
  std::vector<std::string> probes;
  double checkpoint_minutes = 10.0;
  bool no_snapshots = false;
  bool json = false;
};

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0.0) return "--:--";
  const long t = long(s + 0.5);
  return fmt::format("{}:{:02}:{:02}", t / 3600, (t / 60) % 60, t % 60);
}

void run_run(const RunCliOptions& o) {
  if (o.device == "cuda") {
    std::string why;
    if (sv::cuda_device_count(&why) == 0) throw UsageError("run: --device cuda: " + why);
  }
  if (o.threads < 1) throw UsageError("run: --threads must be >= 1");
  if (o.tmax && !(*o.tmax > 0.0 && std::isfinite(*o.tmax)))
    throw UsageError(fmt::format("run: --tmax must be a time > 0 s, got {}", *o.tmax));
  if (!(o.checkpoint_minutes >= 0.0))
    throw UsageError(
        fmt::format("run: --checkpoint-every must be >= 0 minutes (0: only at the end), got {}",
                    o.checkpoint_minutes));
  if (o.out.empty() && o.resume.empty()) throw UsageError("run: give -o OUT (or --resume OUT)");
  if (!o.out.empty() && !o.resume.empty() && o.out != o.resume)
    throw UsageError("run: --resume continues in its own folder; -o and --resume differ");
  const sv::Case c = sv::read_case(o.case_file);
  for (const auto& w : c.warnings) warn(w);
  sv::RunOptions ro;
  ro.out = o.resume.empty() ? o.out : o.resume;
  ro.resume = !o.resume.empty();
  if (o.tmax) ro.t_max = *o.tmax;  // else the library's default: the case's TimeMax
  ro.threads = o.threads;
  ro.device = sv::parse_device(o.device);
  ro.snapshots = !o.no_snapshots;
  ro.checkpoint_minutes = o.checkpoint_minutes;
  for (const auto& g : o.gauges) {
    const auto v = parse_numbers(g, c.two_d ? 1 : 2, "--gauge");
    ro.extra_gauges.push_back({v[0], c.two_d ? 0.0 : v[1], 0.0});
  }
  for (const auto& p : o.probes) {
    const auto v = parse_numbers(p, c.two_d ? 2 : 3, "--probe");
    ro.extra_probes.push_back(c.two_d ? sv::Vec3{v[0], 0.0, v[1]} : sv::Vec3{v[0], v[1], v[2]});
  }
  ro.on_progress = [](const sv::RunProgress& p) {
    fmt::print(stderr,
               "\rrun: t = {:.4f} / {:.4f} s, {:.0f} steps/s, ETA {}, {} particles, {} excluded   ",
               p.t, p.t_end, p.steps_per_second, clock_text(p.eta_seconds), p.particles,
               p.excluded);
  };
  sv::RunResult r;
  sv::install_stop_handlers();
  try {
    r = sv::run_case(c, ro);
  } catch (const sv::RunInterrupted& e) {
    // Not an error: the user stopped it; the shell's convention 128 + signal for the exit code.
    fmt::print(stderr, "\nwavetank: interrupted: {}: continue with --resume {}\n", e.what(),
               ro.out.string());
    std::exit(128 + e.signal);
  } catch (...) {
    fmt::print(stderr, "\n");
    throw;
  }
  fmt::print(stderr, "\n");
  for (const auto& w : r.warnings) warn(w);
  const double nsps = r.steps > 0 && r.particles > 0
                          ? r.wall_seconds * 1e9 / (double(r.steps) * double(r.particles))
                          : 0.0;
  if (o.json) {
    print_json({{"t_end", r.t_end},
                {"steps", r.steps},
                {"wall_seconds", r.wall_seconds},
                {"particles", r.particles},
                {"ns_per_particle_step", nsps},
                {"excluded", r.diagnostics.excluded()},
                {"dt_min_hits", r.diagnostics.dt_min_hits},
                {"outputs", r.outputs},
                {"notes", r.notes},
                {"out", ro.out.string()}},
               {{"t_end", "s"},
                {"steps", "1"},
                {"wall_seconds", "s"},
                {"particles", "1"},
                {"ns_per_particle_step", "ns"},
                {"excluded", "1"},
                {"dt_min_hits", "1"},
                {"outputs", "1"}});
    return;
  }
  fmt::print("run: {} to t = {:.4f} s in {} steps, {:.1f} s wall ({:.0f} ns per particle-step)\n",
             c.name, r.t_end, r.steps, r.wall_seconds, nsps);
  // What the run wrote, as it lies in the folder (bodies, lines, snapshots only where the case
  // and the options make them).
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(ro.out, ec))
    names.push_back(e.path().filename().string() + (e.is_directory() ? "/" : ""));
  std::sort(names.begin(), names.end());
  fmt::print("  outputs in {}: {}\n", ro.out.string(), fmt::join(names, ", "));
  for (const auto& n : r.notes) fmt::print("  {}\n", n);
}
}  // namespace

void add_run(CLI::App& app) {
  auto o = std::make_shared<RunCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "Run an SPH case (DualSPHysics XML) on the CPU, or the GPU with --device cuda");
  sub->add_option("case", o->case_file, "Case file (DualSPHysics/GenCase XML)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--out", o->out, "Output folder");
  sub->add_option("--tmax", o->tmax, "End time [s] (default: the case's TimeMax)");
  sub->add_option("--threads", o->threads, "OpenMP threads (default 2)");
  sub->add_option("--device", o->device, "Backend: cpu or cuda (a CUDA build and a GPU)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  sub->add_option("--resume", o->resume, "Continue the run in this folder from its checkpoint");
  sub->add_option("--gauge", o->gauges, "Free-surface gauge at x = X [m] (X,Y in 3D); repeatable");
  sub->add_option("--probe", o->probes, "Velocity probe at X,Z [m] (X,Y,Z in 3D); repeatable");
  sub->add_option("--checkpoint-every", o->checkpoint_minutes,
                  "Wall-time minutes between checkpoints (default 10; 0: only at the end)");
  sub->add_flag("--no-snapshots", o->no_snapshots, "Do not write .vtu snapshots");
  sub->add_flag("--json", o->json, "Print a JSON summary (SI units)");
  sub->footer(
      "Example:\n  wavetank run data/flume2d/flume2d_waveC_dp0.01.xml -o out/waveC --tmax 12 "
      "--gauge 1.035 --probe 1.035,-0.05\n  wavetank run data/flume2d/flume2d_waveC_dp0.01.xml "
      "--resume out/waveC --tmax 20");
  sub->callback([o] { run_run(*o); });
}

}  // namespace wavetank::cli
