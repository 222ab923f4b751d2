// `wavetank pipeline`: one campaign file -> theory, SPH, tracking and analysis -> one report
// (docs/pipeline.md). A shell over wavetank::pipeline: progress per stage on stderr, the
// summary as JSON with --json, exit 1 when a stage failed (the report says which and why).
// --executor slurm submits the SPH runs as a Slurm array job; --status and --collect read an
// output folder of such a submission (pipeline/slurm.hpp).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/pipeline.hpp"
#include "wavetank/pipeline/slurm.hpp"
#include "wavetank/solver/cuda_backend.hpp"
#include "wavetank/solver/stop.hpp"

namespace wavetank::cli {

namespace {
struct PipelineCmd {
  std::string campaign;
  std::string out;
  std::string profile = "quick";
  bool force = false;
  int threads = 2;
  std::string device = "cpu";
  bool json = false;
  std::string executor = "local";
  int jobs = 0;  ///< 0: local runs one at a time, Slurm has no limit
  std::string collect, status;
  wavetank::pipeline::SlurmSettings slurm;  ///< the flags (unset: -1, empty)
  bool checkpoint_given = false, signal_given = false, no_collect_job = false;
};

namespace pl = wavetank::pipeline;

void print_progress(const pl::Progress& p) {
  if (p.finished)
    fmt::print(stderr, "[{}/{}] {}: {}{}\n", p.index, p.count, p.stage, pl::to_string(p.state),
               p.text.empty() ? "" : " (" + p.text + ")");
  else
    fmt::print(stderr, "[{}/{}] {}: {}\n", p.index, p.count, p.stage, p.text);
}

void report_result(const pl::PipelineResult& r, bool json) {
  int failed = 0;
  for (const auto& s : r.stages) failed += s.state == pl::StageState::failed;
  if (json) {
    std::ifstream in(r.summary);
    // summary.json is the pipeline's document (docs/pipeline.md): printed as written.
    std::cout << nlohmann::json::parse(in).dump(2) << "\n";
  }
  fmt::print(stderr, "pipeline: report {}{}\n", r.report.string(),
             failed ? fmt::format(" ({} stage(s) FAILED: see the report)", failed) : "");
  if (failed) throw std::runtime_error(fmt::format("{} pipeline stage(s) failed", failed));
}

void print_status(const std::string& out, bool json) {
  const pl::CampaignStatus s = pl::campaign_status(out);
  if (json) {
    nlohmann::json j = {{"executor", s.executor},
                        {"job_id", s.job_id},
                        {"collect_job_id", s.collect_job_id},
                        {"collect", s.collect},
                        {"tasks", nlohmann::json::array()}};
    for (const auto& t : s.tasks)
      j["tasks"].push_back({{"array_index", t.array_index},
                            {"wave", t.wave},
                            {"state", t.state},
                            {"t", t.t},
                            {"t_end", t.t_end},
                            {"slurm", t.slurm},
                            {"reason", t.reason}});
    print_json(j, {{"t", "s"}, {"t_end", "s"}});
    return;
  }
  if (!s.job_id.empty())
    fmt::print("job {} (Slurm array){}\n", s.job_id,
               s.collect_job_id.empty() ? ""
                                        : fmt::format(", report job {}: {}", s.collect_job_id,
                                                      s.collect.empty() ? "unknown" : s.collect));
  fmt::print("{:>5}  {:<24} {:<12} {:>17}  {}\n", "task", "wave", "state", "t / t_end [s]",
             "slurm; reason");
  for (const auto& t : s.tasks) {
    std::string note = t.slurm;
    if (!t.reason.empty()) note += (note.empty() ? "" : "; ") + t.reason;
    fmt::print("{:>5}  {:<24} {:<12} {:>17}  {}\n",
               t.array_index >= 0 ? std::to_string(t.array_index) : "-", t.wave, t.state,
               fmt::format("{:.2f} / {:.2f}", t.t, t.t_end), note);
  }
}

void run_pipeline_cmd(const PipelineCmd& o) {
  if (!o.status.empty()) {
    print_status(o.status, o.json);
    return;
  }
  pl::PipelineOptions po;
  std::string campaign = o.campaign;
  if (!o.collect.empty()) {
    if (!o.campaign.empty() || !o.out.empty())
      throw UsageError(
          "pipeline: --collect OUT reads its campaign from OUT/pipeline.json; "
          "give no CAMPAIGN or -o");
    const pl::PipelineRecord rec = pl::read_pipeline_record(o.collect);
    campaign = rec.campaign.string();
    po.out = o.collect;
    po.profile = rec.profile;
    po.threads = rec.threads;
    po.device = rec.device;
    po.force = rec.force;
    po.executor = "collect";
  } else {
    if (o.campaign.empty()) throw UsageError("pipeline: give CAMPAIGN (or --status/--collect OUT)");
    if (o.out.empty()) throw UsageError("pipeline: give -o OUT");
    // Absolute: Slurm's tasks run them from wherever the cluster starts them.
    po.out = std::filesystem::absolute(o.out).lexically_normal();
    campaign = std::filesystem::absolute(o.campaign).lexically_normal().string();
    po.profile = o.profile;
    po.force = o.force;
    po.threads = o.threads;
    po.device = o.device;
    po.executor = o.executor;
    po.jobs = o.jobs;
  }
  if (po.device == "cuda" && po.executor == "local") {
    std::string why;
    if (wavetank::solver::cuda_device_count(&why) == 0)
      throw UsageError("pipeline: --device cuda: " + why);
  }
  const pl::Campaign c = pl::read_campaign(campaign);
  po.slurm = pl::merge_slurm(c.slurm, o.slurm, o.checkpoint_given, o.signal_given);
  po.collect_job = !o.no_collect_job;
  po.tool_version = WAVETANK_VERSION;
  std::error_code ec;
  po.wavetank = std::filesystem::read_symlink("/proc/self/exe", ec);
  po.on_progress = print_progress;
  // Ctrl-C (SIGINT) or SIGTERM: every local run writes its checkpoint and stops; the next
  // invocation resumes them (a second signal, 2 s or more after the first, kills at once).
  if (po.executor == "local") wavetank::solver::install_stop_handlers();
  const pl::PipelineResult r = pl::run_pipeline(c, po);
  if (r.submitted) {
    fmt::print(
        stderr, "pipeline: submitted Slurm array job {} ({}){}\n", r.submitted->job_id,
        r.submitted->script.string(),
        r.submitted->collect_job_id.empty()
            ? fmt::format("; build the report with: wavetank pipeline --collect {}",
                          po.out.string())
            : fmt::format("; report job {} runs once it has ended", r.submitted->collect_job_id));
    fmt::print(stderr, "pipeline: progress: wavetank pipeline --status {}\n", po.out.string());
    if (o.json)
      print_json({{"job_id", r.submitted->job_id},
                  {"collect_job_id", r.submitted->collect_job_id},
                  {"script", r.submitted->script.string()}},
                 nlohmann::json::object());
    return;
  }
  report_result(r, o.json);
}
}  // namespace

void add_pipeline(CLI::App& app) {
  auto o = std::make_shared<PipelineCmd>();
  CLI::App* sub = app.add_subcommand(
      "pipeline", "Run a campaign (theory + SPH + video + gauges) into one HTML report");
  sub->add_option("CAMPAIGN", o->campaign, "Campaign file (.toml, docs/pipeline.md)")
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--out", o->out, "Output folder (index.html, summary.json, stage outputs)");
  sub->add_option("--profile", o->profile,
                  "Resolution profile of the campaign ([profile.NAME]: quick, fine)");
  sub->add_flag("--force", o->force, "Rerun every stage, even those whose inputs are unchanged");
  sub->add_option("--threads", o->threads, "OpenMP threads of each SPH run")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--device", o->device,
                  "SPH backend: cpu or cuda (a CUDA build and a GPU; default cpu)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  sub->add_flag("--json", o->json, "Print summary.json (metrics, offsets, stages) on stdout");
  sub->add_option("--executor", o->executor,
                  "Where the SPH runs run: local (this machine, --jobs at once) or slurm (one "
                  "sbatch --array job, then a report job)")
      ->check(CLI::IsMember({"local", "slurm"}));
  sub->add_option("-j,--jobs", o->jobs,
                  "local: SPH runs at once (default 1); slurm: array tasks at once (%N; "
                  "default: no limit)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--collect", o->collect,
                  "Build the report of a Slurm submission in OUT once its tasks have ended")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--status", o->status,
                  "List each SPH task of OUT: queued, running (simulated time), done, failed")
      ->check(CLI::ExistingDirectory);
  auto g = sub->add_option_group("Slurm", "The array job's #SBATCH lines (over [slurm])");
  g->add_option("--partition", o->slurm.partition, "#SBATCH --partition");
  g->add_option("--account", o->slurm.account, "#SBATCH --account");
  g->add_option("--time", o->slurm.time, "#SBATCH --time per task (e.g. 04:00:00)");
  g->add_option("--gpus-per-task", o->slurm.gpus_per_task,
                "#SBATCH --gpus-per-task (default 1 with --device cuda)")
      ->check(CLI::Range(0, 64));
  g->add_option("--cpus-per-task", o->slurm.cpus_per_task,
                "#SBATCH --cpus-per-task (default --threads)")
      ->check(CLI::Range(1, 4096));
  g->add_option("--mem", o->slurm.mem, "#SBATCH --mem per task (e.g. 8G)");
  g->add_option("--sbatch", o->slurm.extra, "Another #SBATCH option (e.g. --qos=long); repeatable");
  g->add_option("--signal-seconds", o->slurm.signal_seconds,
                "Checkpoint and requeue this long before the time limit (default 120 s)")
      ->check(CLI::Range(1, 65535))
      ->each([o](const std::string&) { o->signal_given = true; });
  g->add_option("--checkpoint-every", o->slurm.checkpoint_minutes,
                "Wall-time minutes between a task's checkpoints (default 10)")
      ->check(CLI::Range(0.0, 1e5))
      ->each([o](const std::string&) { o->checkpoint_given = true; });
  g->add_flag("--no-collect-job", o->no_collect_job,
              "Do not submit the report job (run --collect OUT yourself)");
  sub->footer(
      "Examples:\n  wavetank pipeline data/nanociem/campaign.toml -o out/nanociem\n"
      "  wavetank pipeline data/nanociem/campaign.toml -o out/fine --profile fine --threads 8\n"
      "  wavetank pipeline data/nanociem/campaign.toml -o out/fine --profile fine --device cuda\n"
      "  wavetank pipeline sweep.toml -o out/sweep --jobs 4 --threads 4\n"
      "  wavetank pipeline sweep.toml -o /scratch/sweep --executor slurm --device cuda \\\n"
      "      --partition gpu --account lab --time 04:00:00\n"
      "  wavetank pipeline --status /scratch/sweep\n"
      "  wavetank pipeline --collect /scratch/sweep");
  sub->callback([o] { run_pipeline_cmd(*o); });
}

}  // namespace wavetank::cli
