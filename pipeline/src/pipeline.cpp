// The runner: plans the stages of a campaign, runs each one catching its failure, builds the
// report section by section and writes OUT/index.html and OUT/summary.json.
#include "wavetank/pipeline/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>

#include "context.hpp"
#include "wavetank/pipeline/stamp.hpp"
#include "wavetank/pipeline/sweep.hpp"

namespace wavetank::pipeline {

std::string to_string(StageState s) {
  switch (s) {
    case StageState::done:
      return "done";
    case StageState::up_to_date:
      return "up to date";
    case StageState::failed:
      return "FAILED";
    case StageState::not_applicable:
      return "not applicable";
  }
  return "?";
}

bool PipelineResult::ok() const {
  for (const auto& s : stages)
    if (s.state == StageState::failed) return false;
  return true;
}

namespace {

constexpr int kSummarySchemaVersion = 2;

/// The unit of each number's key in summary.json; "as the series" for the metrics that carry
/// the compared quantity's unit (m for a surface or a motion, m/s for a velocity).
nlohmann::json summary_units() {
  return {{"amplitude_ratio", "-"},
          {"phase_error_deg", "deg"},
          {"lag", "s"},
          {"rmse", "as the series"},
          {"nrmse", "-"},
          {"correlation", "-"},
          {"skill", "-"},
          {"mean_height", "m"},
          {"mean_period", "s"},
          {"window", "s"},
          {"height", "m"},
          {"stroke", "m"},
          {"wavelength", "m"},
          {"crest", "m"},
          {"trough", "m"},
          {"kd", "-"},
          {"ursell", "-"},
          {"kr", "-"},
          {"kr_raw", "-"},
          {"incident_height", "m"},
          {"reflected_height", "m"},
          {"offset", "s"},
          {"uncertainty", "s"},
          {"damped_period", "s"},
          {"natural_period", "s"},
          {"damping_ratio", "-"},
          {"release", "m"},
          {"release_time", "s"},
          {"equilibrium", "m"},
          {"theory_x", "m"},
          {"max_excursion", "m"},
          {"max", "N"},
          {"peak", "N"},
          {"mean", "N"},
          {"min", "N"},
          {"tension_published_peak", "N"},
          {"ratio_to_published", "-"},
          {"mean_of_samples", "N"},
          {"samples_ratio_to_published", "-"},
          {"seconds", "s"},
          {"wall_seconds", "s"},
          {"t_end", "s"},
          {"hm0", "m"},
          {"hm0_band", "m"},
          {"tp", "s"},
          {"df", "Hz"},
          {"tm01", "s"},
          {"tm02", "s"},
          {"h13", "m"},
          {"hmax", "m"},
          {"tz", "s"},
          {"waves_counted", "-"},
          {"celerity", "m/s"},
          {"crest_time", "s"},
          {"theory_crest_time", "s"},
          {"x", "m"},
          {"dp", "m"},
          {"surge_min", "m"},
          {"surge_max", "m"},
          {"heave_amplitude", "m"},
          {"pitch_amplitude_deg", "deg"},
          {"tilt_max_deg", "deg"},
          {"drift", "m"},
          {"tension_peak", "N"},
          {"tension_peak_sampled", "N"},
          {"dp_finer", "m"},
          {"dp_coarser", "m"},
          {"change", "as the metric"},
          {"relative_change", "-"}};
}

struct Planned {
  std::string name;
  bool section = false;  ///< a report section: its failure is written in its place
  std::function<std::string(const std::function<void(const std::string&)>&)> run;
};

void add_provenance(Context& ctx, const std::vector<StageResult>& stages) {
  const Campaign& c = *ctx.campaign;
  auto& r = ctx.report;
  r.add_section("Provenance", "What produced this report.");
  analysis::Table p;
  p.caption = "Tool, campaign and parameters";
  p.header = {"item", "value"};
  p.rows.push_back({"tool", "wavetank " + ctx.options->tool_version});
  p.rows.push_back({"campaign", c.file.string() + " (FNV-1a " +
                                    (c.file.empty() ? std::string("n/a") : hex(hash_file(c.file))) +
                                    ")"});
  if (ctx.profile)
    p.rows.push_back(
        {"profile", ctx.profile->name + ": dp = " + ctx.profile->dp +
                        " m, tmax = " + num(ctx.profile->tmax) + " s" +
                        (ctx.profile->about.empty() ? "" : " (" + ctx.profile->about + ")")});
  p.rows.push_back({"flume", "depth " + num(c.flume.depth) + " m, gauge at " +
                                 num(c.flume.gauge_x) + " m, probe z " + num(c.flume.probe_z) +
                                 " m"});
  if (c.buoy.radius > 0)
    p.rows.push_back({"buoy", "R = " + num(c.buoy.radius) + " m, M = " + num(c.buoy.mass) +
                                  " kg, x = " + num(c.buoy.x) + " m" +
                                  (c.buoy.moored_x != c.buoy.x
                                       ? " (free), " + num(c.buoy.moored_x) + " m (moored)"
                                       : std::string())});
  p.rows.push_back(
      {"SPH backend", ctx.options->device == "cuda"
                          ? std::string("cuda (GPU)")
                          : "cpu, " + std::to_string(ctx.options->threads) + " threads"});
  r.add_table(p);

  analysis::Table sph;
  sph.caption = "SPH runs";
  sph.header = {"wave", "source", "particles", "steps", "t_end [s]", "wall time [s]", "this time"};
  for (const auto& w : ctx.waves)
    if (w.sph)
      sph.rows.push_back({w.wave->name, w.sph->source,
                          w.sph->particles ? std::to_string(w.sph->particles) : "n/a",
                          w.sph->steps ? std::to_string(w.sph->steps) : "n/a", num(w.sph->t_end),
                          num(w.sph->wall_seconds, 4), w.sph->ran ? "ran" : "reused"});
    else if (!w.wave->sph_skipped.empty())
      sph.rows.push_back({w.wave->name, w.wave->sph_skipped, "", "", "", "", "not run"});
  if (!sph.rows.empty()) r.add_table(sph);

  analysis::Table st;
  st.caption = "Stages (run times of this invocation)";
  st.header = {"stage", "state", "time [s]", "note"};
  for (const auto& s : stages)
    st.rows.push_back({s.name, to_string(s.state), num(s.seconds, 3), s.message});
  r.add_table(st);

  analysis::Table in;
  in.caption = "Inputs (FNV-1a 64-bit hashes; a changed input reruns its stage)";
  in.header = {"role", "file", "hash"};
  for (const auto& h : ctx.inputs) in.rows.push_back({h.role, h.path, h.hash});
  r.add_table(in);
}

/// When the full report cannot be written (no gnuplot, a figure failed): a plain page that
/// says so and lists the stages, so that nothing computed is lost silently.
void write_fallback_html(const std::filesystem::path& file, const std::string& why,
                         const std::vector<StageResult>& stages) {
  std::ofstream o(file);
  o << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>wavetank pipeline: report "
       "failed</title></head><body><h1>The report could not be written</h1><p>"
    << analysis::html_escape(why) << "</p><p>Results are in summary.json and the stage folders.</p>"
    << "<table border=\"1\"><tr><th>stage</th><th>state</th><th>note</th></tr>";
  for (const auto& s : stages)
    o << "<tr><td>" << analysis::html_escape(s.name) << "</td><td>" << to_string(s.state)
      << "</td><td>" << analysis::html_escape(s.message) << "</td></tr>";
  o << "</table></body></html>\n";
}

/// OUT/pipeline.json: what --collect needs to build the report of a submission.
void write_pipeline_record(const std::filesystem::path& out, const Campaign& c,
                           const PipelineOptions& o) {
  const nlohmann::json j = {
      {"schema_version", 1},
      {"campaign", std::filesystem::absolute(c.file).lexically_normal().string()},
      {"profile", o.profile},
      {"threads", o.threads},
      {"device", o.device},
      {"force", o.force},
      {"tool_version", o.tool_version}};
  std::ofstream(out / "pipeline.json") << j.dump(2) << '\n';
}

}  // namespace

PipelineRecord read_pipeline_record(const std::filesystem::path& out) {
  const auto file = out / "pipeline.json";
  std::ifstream in(file);
  nlohmann::json j;
  try {
    if (in) j = nlohmann::json::parse(in);
  } catch (const std::exception&) {
  }
  if (!j.is_object() || !j.contains("campaign"))
    throw std::runtime_error(file.string() +
                             ": missing or not a wavetank pipeline record (it is written by "
                             "`wavetank pipeline CAMPAIGN -o " +
                             out.string() + " --executor slurm`)");
  PipelineRecord r;
  r.campaign = j.value("campaign", std::string());
  r.profile = j.value("profile", std::string("quick"));
  r.threads = j.value("threads", 2);
  r.device = j.value("device", std::string("cpu"));
  r.force = j.value("force", false);
  r.tool_version = j.value("tool_version", std::string());
  return r;
}

PipelineResult run_pipeline(Campaign campaign, const PipelineOptions& options) {
  Context ctx;
  ctx.options = &options;
  ctx.out = options.out;
  std::filesystem::create_directories(ctx.out);
  if (options.executor != "local" && options.executor != "slurm" && options.executor != "collect")
    throw std::invalid_argument("pipeline: executor '" + options.executor +
                                "': expected local, slurm or collect");
  expand_sweep(campaign);
  if (!campaign.profiles.empty() || !options.profile.empty()) {
    bool any_case = false;
    for (const auto& w : campaign.waves) any_case |= w.sph && !w.sph->case_template.empty();
    if (any_case || !campaign.profiles.empty()) {
      const Profile& p = find_profile(campaign, options.profile);
      resolve_profile(campaign, p);
    }
  }
  ctx.campaign = &campaign;
  for (const auto& p : campaign.profiles)
    if (p.name == options.profile) ctx.profile = &p;
  ctx.report = analysis::Report(campaign.title);
  for (const auto& w : campaign.waves) ctx.waves.push_back({&w, {}, {}, {}});

  // The SPH tasks: submitted to Slurm (then no report until --collect), gathered from their
  // folders (--collect), or run here by the plan's "sph runs" stage.
  std::vector<SphTask> tasks = plan_sph_tasks(ctx);
  const bool to_run =
      std::any_of(tasks.begin(), tasks.end(), [](auto& t) { return !t.up_to_date; });
  PipelineResult result;
  if (options.executor == "slurm" && to_run) {
    int index = 0;
    for (auto& t : tasks)
      if (!t.up_to_date) {
        t.array_index = index++;
        prepare_task_dir(t);
      }
    write_tasks_file(ctx.out, tasks, "slurm");
    write_pipeline_record(ctx.out, campaign, options);
    SlurmJob job;
    job.settings = options.slurm;
    job.out = std::filesystem::absolute(ctx.out).lexically_normal();
    job.wavetank = options.wavetank;
    job.threads = options.threads;
    job.device = options.device;
    job.array_limit = options.jobs;
    job.name = "wavetank-" + identifier(campaign.title).substr(0, 40);
    if (job.wavetank.empty())
      throw std::invalid_argument("pipeline: the slurm executor needs the wavetank executable");
    result.submitted = submit_slurm(tasks, job, options.collect_job);
    return result;
  }
  if (options.executor != "collect") write_tasks_file(ctx.out, tasks, options.executor);

  // The plan.
  std::vector<Planned> plan;
  plan.push_back({"theory", false, [&](auto&) {
                    for (auto& w : ctx.waves) stage_theory(ctx, w);
                    return std::string();
                  }});
  if (options.executor == "collect" && to_run)
    plan.push_back({"sph tasks", false, [&](auto&) { return collect_sph_tasks(ctx); }});
  else if (to_run)
    plan.push_back({"sph runs", false, [&](auto& prog) {
                      return run_sph_local(ctx, std::max(1, options.jobs), prog);
                    }});
  auto need_theory = [](const WaveState& w) {
    if (!w.theory) throw std::runtime_error("needs the theory stage, which failed");
  };
  for (auto& w : ctx.waves) {
    const Wave& wv = *w.wave;
    if (wv.sph)
      plan.push_back({"sph " + wv.name, false, [&](auto& prog) {
                        need_theory(w);
                        return stage_sph(ctx, w, prog);
                      }});
    if (wv.experiment && !wv.experiment->dat.empty())
      plan.push_back({"experiment " + wv.name, false, [&](auto&) {
                        need_theory(w);
                        stage_experiment(ctx, w);
                        return std::string();
                      }});
    if (wv.experiment && (!wv.experiment->video.empty() || !wv.experiment->trajectory.empty()))
      plan.push_back({"tracking " + wv.name, false, [&](auto& prog) {
                        need_theory(w);
                        return stage_tracking(ctx, w, prog);
                      }});
  }
  plan.push_back({"wave table", true, [&](auto&) {
                    section_wave_table(ctx);
                    return std::string();
                  }});
  plan.push_back({"time alignment", true, [&](auto&) {
                    section_alignment(ctx);
                    return std::string();
                  }});
  for (auto& w : ctx.waves) {
    const Wave& wv = *w.wave;
    const bool has_exp = wv.experiment && !wv.experiment->dat.empty();
    if (wv.kind != WaveKind::regular) {
      if (wv.sph || has_exp)
        plan.push_back(
            {(wv.kind == WaveKind::irregular ? "sea state " : "solitary wave ") + wv.name, true,
             [&](auto&) {
               need_theory(w);
               if (w.wave->kind == WaveKind::irregular)
                 section_sea_state(ctx, w);
               else
                 section_solitary(ctx, w);
               return std::string();
             }});
      continue;
    }
    if (wv.sph || has_exp)
      plan.push_back({"free surface " + wv.name, true, [&](auto&) {
                        need_theory(w);
                        section_free_surface(ctx, w);
                        return std::string();
                      }});
    if (wv.sph)
      plan.push_back({"orbital velocities " + wv.name, true, [&](auto&) {
                        need_theory(w);
                        section_orbital(ctx, w);
                        return std::string();
                      }});
    if (!campaign.flume.reflection_gauges.empty() &&
        (wv.sph || !wv.sph3d_gauges.empty() ||
         (has_exp && !wv.experiment->reflection_columns.empty())))
      plan.push_back({"reflection " + wv.name, true, [&](auto&) {
                        need_theory(w);
                        section_reflection(ctx, w);
                        return std::string();
                      }});
  }
  if (campaign.decay)
    plan.push_back({"decay test", true, [&](auto&) {
                      section_decay(ctx);
                      return std::string();
                    }});
  for (auto& w : ctx.waves) {
    const Wave& wv = *w.wave;
    const bool tracked =
        wv.experiment && (!wv.experiment->video.empty() || !wv.experiment->trajectory.empty());
    if (wv.free_buoy || tracked)
      plan.push_back({"free buoy " + wv.name, true, [&](auto&) {
                        need_theory(w);
                        section_free_buoy(ctx, w);
                        return std::string();
                      }});
    if (wv.moored_buoy)
      plan.push_back({"moored buoy " + wv.name, true, [&](auto&) {
                        need_theory(w);
                        section_moored_buoy(ctx, w);
                        return std::string();
                      }});
  }

  // The report's head: title, notes, what is synthetic.
  if (!campaign.notes.empty()) ctx.report.add_paragraph(campaign.notes);
  std::vector<std::string> synthetic;
  for (const auto& w : campaign.waves) {
    if (w.experiment && w.experiment->synthetic)
      synthetic.push_back("wave " + w.name +
                          ": the experiment (wavemaker .dat, video) is SYNTHETIC");
    for (const auto* b :
         {w.free_buoy ? &*w.free_buoy : nullptr, w.moored_buoy ? &*w.moored_buoy : nullptr})
      if (b && b->synthetic)
        synthetic.push_back("wave " + w.name + ": the " + (b == &*w.free_buoy ? "free" : "moored") +
                            " buoy's SPH and experiment records are SYNTHETIC stand-ins");
  }
  if (campaign.decay && campaign.decay->synthetic)
    synthetic.push_back("decay test: the SPH and experiment records are SYNTHETIC stand-ins");
  else if (campaign.decay && campaign.decay->experiment_synthetic)
    synthetic.push_back("decay test: the experiment record is SYNTHETIC (the SPH run is ours)");
  if (!synthetic.empty()) {
    ctx.report.add_section("Synthetic data",
                           "Parts of this report are computed from synthetic inputs, not "
                           "measurements; their agreement checks the pipeline, not the physics.");
    ctx.report.add_list(synthetic);
  }

  const int count = static_cast<int>(plan.size()) + 1;
  auto emit = [&](Progress p) {
    if (options.on_progress) options.on_progress(p);
  };
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Planned& st = plan[i];
    const int index = static_cast<int>(i) + 1;
    emit({st.name, index, count, "started", false, StageState::done});
    const auto t0 = std::chrono::steady_clock::now();
    StageResult sr{st.name, StageState::done, "", 0.0};
    try {
      sr.message = st.run([&](const std::string& text) {
        emit({st.name, index, count, text, false, StageState::done});
      });
      if (sr.message == "up to date") sr.state = StageState::up_to_date;
      if (sr.message == "no video") sr.state = StageState::not_applicable;
    } catch (const std::exception& e) {
      sr.state = StageState::failed;
      sr.message = e.what();
      if (st.section) {
        ctx.report.add_section(st.name + ": FAILED",
                               std::string("This section failed: ") + e.what());
      }
    }
    sr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    emit({st.name, index, count, sr.message, true, sr.state});
    result.stages.push_back(sr);
  }
  result.offsets = ctx.offsets;

  // The report.
  const auto t0 = std::chrono::steady_clock::now();
  StageResult rep{"report", StageState::done, "", 0.0};
  emit({"report", count, count, "writing " + (ctx.out / "index.html").string(), false,
        StageState::done});
  std::vector<StageResult> listed = result.stages;
  listed.push_back({"report", StageState::done, "index.html", 0.0});
  try {
    add_provenance(ctx, listed);
    analysis::ReportOptions ro;
    ro.gnuplot = options.gnuplot.empty() ? analysis::default_gnuplot() : options.gnuplot;
    if (ro.gnuplot.empty())
      throw std::runtime_error("no gnuplot: install gnuplot-nox (scripts/install-deps.sh)");
    result.report = ctx.report.write(ctx.out, ro).html;
  } catch (const std::exception& e) {
    rep.state = StageState::failed;
    rep.message = e.what();
    write_fallback_html(ctx.out / "index.html", e.what(), result.stages);
    result.report = ctx.out / "index.html";
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  emit({"report", count, count, rep.message, true, rep.state});
  result.stages.push_back(rep);

  auto& js = ctx.summary;
  // Schema 2 (docs/pipeline.md, "summary.json"): identifiers as keys, every record's
  // "synthetic" flag, units by key name.
  js["schema_version"] = kSummarySchemaVersion;
  js["units"] = summary_units();
  js["campaign"] = campaign.title;
  js["tool_version"] = options.tool_version;
  js["profile"] = options.profile;
  for (const auto& s : result.stages)
    js["stages"].push_back({{"name", s.name},
                            {"state", to_string(s.state)},
                            {"seconds", s.seconds},
                            {"message", s.message}});
  for (const auto& h : ctx.inputs) js["inputs"][h.path] = h.hash;
  for (const auto& w : ctx.waves)
    if (w.sph)
      js["waves"][w.wave->name]["sph"] = {{"particles", w.sph->particles},
                                          {"steps", w.sph->steps},
                                          {"wall_seconds", w.sph->wall_seconds},
                                          {"t_end", w.sph->t_end},
                                          {"source", w.sph->source}};
  result.summary = ctx.out / "summary.json";
  std::ofstream(result.summary) << js.dump(2) << '\n';
  return result;
}

}  // namespace wavetank::pipeline
