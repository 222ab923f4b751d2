// `wavetank pipeline`: one campaign file -> theory, SPH, tracking and analysis -> one report
// (docs/pipeline.md). A shell over wavetank::pipeline: progress per stage on stderr, the
// summary as JSON with --json, exit 1 when a stage failed (the report says which and why).
#include <iostream>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/pipeline.hpp"
#include "wavetank/solver/cuda_backend.hpp"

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
};

void run_pipeline_cmd(const PipelineCmd& o) {
  namespace pl = wavetank::pipeline;
  if (o.device == "cuda") {
    std::string why;
    if (wavetank::solver::cuda_device_count(&why) == 0)
      throw UsageError("pipeline: --device cuda: " + why);
  }
  const pl::Campaign c = pl::read_campaign(o.campaign);
  pl::PipelineOptions po;
  po.out = o.out;
  po.profile = o.profile;
  po.force = o.force;
  po.threads = o.threads;
  po.device = o.device;
  po.tool_version = WAVETANK_VERSION;
  po.on_progress = [](const pl::Progress& p) {
    if (p.finished)
      fmt::print(stderr, "[{}/{}] {}: {}{}\n", p.index, p.count, p.stage, pl::to_string(p.state),
                 p.text.empty() ? "" : " (" + p.text + ")");
    else
      fmt::print(stderr, "[{}/{}] {}: {}\n", p.index, p.count, p.stage, p.text);
  };
  const pl::PipelineResult r = pl::run_pipeline(c, po);
  int failed = 0;
  for (const auto& s : r.stages) failed += s.state == pl::StageState::failed;
  if (o.json) {
    std::ifstream in(r.summary);
    // summary.json is the pipeline's document (docs/pipeline.md): printed as written.
    std::cout << nlohmann::json::parse(in).dump(2) << "\n";
  }
  fmt::print(stderr, "pipeline: report {}{}\n", r.report.string(),
             failed ? fmt::format(" ({} stage(s) FAILED: see the report)", failed) : "");
  if (failed) throw std::runtime_error(fmt::format("{} pipeline stage(s) failed", failed));
}
}  // namespace

void add_pipeline(CLI::App& app) {
  auto o = std::make_shared<PipelineCmd>();
  CLI::App* sub = app.add_subcommand(
      "pipeline", "Run a campaign (theory + SPH + video + gauges) into one HTML report");
  sub->add_option("CAMPAIGN", o->campaign, "Campaign file (.toml, docs/pipeline.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--out", o->out, "Output folder (index.html, summary.json, stage outputs)")
      ->required();
  sub->add_option("--profile", o->profile,
                  "Resolution profile of the campaign ([profile.NAME]: quick, fine)");
  sub->add_flag("--force", o->force, "Rerun every stage, even those whose inputs are unchanged");
  sub->add_option("--threads", o->threads, "OpenMP threads of the SPH runs")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--device", o->device,
                  "SPH backend: cpu or cuda (a CUDA build and a GPU; default cpu)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  sub->add_flag("--json", o->json, "Print summary.json (metrics, offsets, stages) on stdout");
  sub->footer(
      "Examples:\n  wavetank pipeline data/nanociem/campaign.toml -o out/nanociem\n"
      "  wavetank pipeline data/nanociem/campaign.toml -o out/fine --profile fine --threads 8\n"
      "  wavetank pipeline data/nanociem/campaign.toml -o out/fine --profile fine --device cuda");
  sub->callback([o] { run_pipeline_cmd(*o); });
}

}  // namespace wavetank::cli
