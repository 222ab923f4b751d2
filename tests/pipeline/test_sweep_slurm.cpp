// Sweeps and the Slurm executor's scripts: [sweep] read and expanded into one case per
// combination (against nested loops), a templated case's text, the input hash of each point
// (an unchanged point stays up to date, a changed one alone reruns), and the #SBATCH header the
// campaign's [slurm] table and the flags make (against the lines a user would write), checked
// by bash itself for syntax and quoting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "../../pipeline/src/context.hpp"
#include "campaign_text.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/slurm.hpp"
#include "wavetank/pipeline/stamp.hpp"
#include "wavetank/pipeline/sweep.hpp"

namespace pl = wavetank::pipeline;
namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("wt_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kHead = R"(title = "sweep"
[flume]
depth = 0.13
gauge_x = 1.035
probe_z = -0.05
[profile.quick]
dp = "0.01"
tmax = 1.0
[[wave]]
name = "A"
period = 0.7
height = 0.04
  [wave.sph]
  case = "case_A.xml"
[[wave]]
name = "C"
period = 0.9
height = 0.0267
  [wave.sph]
  case = "case_C_{len}.xml"
[[wave]]
name = "E"
period = 1.1
height = 0.02
)";

std::string error_of(const std::string& text) { return pl::test::campaign_error(text); }

std::string run_bash(const std::string& script) {
  FILE* p = popen(("bash -c " + pl::shell_quote(script) + " 2>&1").c_str(), "r");
  std::string out;
  char buf[256];
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  if (p) out += "|rc=" + std::to_string(WEXITSTATUS(pclose(p)));
  return out;
}

/// The "#SBATCH ..." lines of a script, in order.
std::vector<std::string> sbatch_lines(const std::string& script) {
  std::vector<std::string> v;
  std::istringstream in(script);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("#SBATCH ", 0) == 0) v.push_back(line.substr(8));
  return v;
}

}  // namespace

TEST(PipelineSweep, CombinationsAreTheCartesianProductFirstSlowest) {
  std::vector<pl::SweepParameter> s = {
      {"wave", {"A", "B", "C"}, 1}, {"dp", {"0.02", "0.01"}, 2}, {"m", {"1", "2"}, 3}};
  const auto got = pl::sweep_combinations(s);
  std::vector<std::vector<std::pair<std::string, std::string>>> want;
  for (const auto& w : s[0].values)
    for (const auto& d : s[1].values)
      for (const auto& m : s[2].values) want.push_back({{"wave", w}, {"dp", d}, {"m", m}});
  EXPECT_EQ(got, want);
  const auto none = pl::sweep_combinations({});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_TRUE(none[0].empty());
  EXPECT_EQ(pl::sweep_point_name("C", {{"wave", "C"}, {"dp", "0.02"}, {"len", "-0.5"}}),
            "C_dp0.02_len-0.5");
  EXPECT_EQ(pl::sweep_point_name("C", {{"note", "a b/c"}}), "C_notea-b-c");
}

TEST(PipelineSweep, ReadsValuesAsWrittenAndRejectsMistakes) {
  const auto c = pl::read_campaign_text(
      std::string(kHead) + "[sweep]\nwave = [\"A\", \"C\"]\ndp = [0.02, 0.015, 1e-3]\nn = [3, 4]\n",
      "c.toml", fs::temp_directory_path());
  ASSERT_EQ(c.sweep.size(), 3u);
  EXPECT_EQ(c.sweep[1].name, "dp");
  EXPECT_EQ(c.sweep[1].values, (std::vector<std::string>{"0.02", "0.015", "0.001"}));
  EXPECT_EQ(c.sweep[2].values, (std::vector<std::string>{"3", "4"}));
  EXPECT_NE(error_of(std::string(kHead) + "[sweep]\nwave = [\"Z\"]\n")
                .find("key 'sweep.wave': no [[wave]] named 'Z'"),
            std::string::npos);
  const std::string dup = error_of(std::string(kHead) + "[sweep]\ndp = [0.01, 0.01]\n");
  EXPECT_NE(dup.find("c.toml:26:13:"), std::string::npos) << dup;  // line 26, the second value
  EXPECT_NE(dup.find("duplicate value '0.01'"), std::string::npos) << dup;
  EXPECT_NE(error_of(std::string(kHead) + "[sweep]\ndp = []\n").find("non-empty array"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHead) + "[sweep]\n\"a b\" = [1]\n").find("parameter name"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHead) + "[slurm]\nqueue = \"x\"\n").find("unknown key"),
            std::string::npos);
}

TEST(PipelineSweep, ExpandsSweptWavesAndTemplatedCases) {
  const fs::path d = fresh("expand");
  write(d / "case_A.xml", "<case dp=\"{dp}\" mass=\"{mass}\"/>");
  for (const char* len : {"0.5", "0.7"})
    write(d / (std::string("case_C_") + len + ".xml"), "<case dp=\"{dp}\" mass=\"{mass}\"/>");
  write(d / "c.toml",
        std::string(kHead) + "[sweep]\nwave = [\"A\", \"C\"]\ndp = [0.02, 0.01]\nmass = [0.06]\n");
  pl::Campaign c = pl::read_campaign(d / "c.toml");
  // C's path has {len}: a parameter this sweep lacks; sweep it over A only first.
  c.sweep[0].values = {"A"};
  c.waves[1].sph->case_template = "case_C_0.5.xml";
  pl::expand_sweep(c);
  std::vector<std::string> names;
  for (const auto& w : c.waves) names.push_back(w.name);
  EXPECT_EQ(names, (std::vector<std::string>{"A_dp0.02_mass0.06", "A_dp0.01_mass0.06", "C", "E"}));
  EXPECT_EQ(c.waves[0].sweep_of, "A");
  EXPECT_FALSE(c.waves[2].sph.has_value());  // C not in the sweep's wave list
  EXPECT_NE(c.waves[2].sph_skipped.find("[sweep]"), std::string::npos);
  pl::resolve_profile(c, pl::find_profile(c, "quick"));
  EXPECT_EQ(pl::sweep_case_text(c, c.waves[1]), "<case dp=\"0.01\" mass=\"0.06\"/>");

  // A parameter in the path ({len}) goes there, the others into the text.
  pl::Campaign c2 = pl::read_campaign_text(
      std::string(kHead) + "[sweep]\nwave = [\"C\"]\nlen = [0.5, 0.7]\ndp = [0.02]\nmass = [1]\n",
      "c.toml", d);
  pl::expand_sweep(c2);
  pl::resolve_profile(c2, pl::find_profile(c2, "quick"));
  ASSERT_EQ(c2.waves.size(), 4u);  // A not swept (SPH skipped), C_len0.5.., C_len0.7.., E
  EXPECT_EQ(c2.waves[1].name, "C_len0.5_dp0.02_mass1");
  EXPECT_EQ(c2.waves[1].sph->case_file, (d / "case_C_0.5.xml").lexically_normal());
  EXPECT_EQ(c2.waves[2].sph->case_file, (d / "case_C_0.7.xml").lexically_normal());
  EXPECT_EQ(pl::sweep_case_text(c2, c2.waves[2]), "<case dp=\"0.02\" mass=\"1\"/>");

  // A listed wave without a case, or a sweep of no case at all, would run nothing.
  pl::Campaign c4 = pl::read_campaign_text(
      std::string(kHead) + "[sweep]\nwave = [\"A\", \"E\"]\ndp = [0.02]\n", "c.toml", d);
  EXPECT_THROW(pl::expand_sweep(c4), pl::CampaignError);
  c4.sweep.erase(c4.sweep.begin());
  for (auto& w : c4.waves) w.sph.reset();
  EXPECT_THROW(pl::expand_sweep(c4), pl::CampaignError);

  // A parameter that is in neither would change nothing: an error naming it.
  write(d / "case_A.xml", "<case dp=\"{dp}\"/>");
  pl::Campaign c3 = pl::read_campaign_text(
      std::string(kHead) + "[sweep]\nwave = [\"A\"]\ndp = [0.02]\nmass = [1]\n", "c.toml", d);
  pl::expand_sweep(c3);
  pl::resolve_profile(c3, pl::find_profile(c3, "quick"));
  try {
    pl::sweep_case_text(c3, c3.waves[0]);
    ADD_FAILURE() << "no error for {mass} missing";
  } catch (const pl::CampaignError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'sweep.mass': no {mass}"), std::string::npos)
        << e.what();
  }
}

TEST(PipelineSweep, EachPointHashesItsOwnInputsAndStaysUpToDate) {
  const fs::path d = fresh("hash");
  write(d / "case_A.xml", "<case dp=\"{dp}\"/>");
  write(d / "case_C_0.5.xml", "<case dp=\"{dp}\"/>");
  const std::string text =
      std::string(kHead) + "[sweep]\nwave = [\"A\", \"C\"]\ndp = [0.02, 0.01]\nlen = [0.5]\n";
  auto plan = [&](const std::string& version) {
    pl::Campaign c = pl::read_campaign_text(text, "c.toml", d);
    c.waves[0].sph->case_template = "case_A.xml";
    pl::expand_sweep(c);
    pl::resolve_profile(c, pl::find_profile(c, "quick"));
    pl::PipelineOptions o;
    o.out = d / "out";
    o.tool_version = version;
    pl::Context ctx;
    ctx.campaign = &c;
    ctx.options = &o;
    ctx.out = o.out;
    for (const auto& w : c.waves) ctx.waves.push_back({&w, {}, {}, {}});
    return pl::plan_sph_tasks(ctx);
  };
  // {len} is in no case of wave A: the sweep is over A and C, so A's points fail to plan.
  EXPECT_THROW(plan("1"), pl::CampaignError);
  write(d / "case_A.xml", "<case dp=\"{dp}\" len=\"{len}\"/>");
  const auto t1 = plan("1");
  ASSERT_EQ(t1.size(), 4u);
  std::set<std::string> hashes;
  for (const auto& t : t1) {
    hashes.insert(t.inputs);
    EXPECT_FALSE(t.up_to_date);
  }
  EXPECT_EQ(hashes.size(), 4u) << "every point its own hash";
  EXPECT_EQ(slurp(t1[0].case_file), "<case dp=\"0.02\" len=\"0.5\"/>");
  const auto again = plan("1");
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(again[i].inputs, t1[i].inputs);
  const auto other_version = plan("2");
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NE(other_version[i].inputs, t1[i].inputs);

  // Completed runs (stamp + outputs): up to date; a changed case reruns its wave's points only.
  for (const auto& t : t1) {
    fs::create_directories(t.dir);
    write(t.dir / "gauges.csv", "t [s]\n0\n");
    pl::write_stamp(
        t.stamp,
        {t.inputs, {{"particles", "1"}, {"wall_seconds", "1"}, {"t_end", "1"}, {"steps", "1"}}});
  }
  for (const auto& t : plan("1")) EXPECT_TRUE(t.up_to_date) << t.wave;
  write(d / "case_C_0.5.xml", "<case dp=\"{dp}\" visco=\"0.02\"/>");
  for (const auto& t : plan("1")) EXPECT_EQ(t.up_to_date, t.wave.rfind("A_", 0) == 0) << t.wave;
}

TEST(PipelineSlurm, HeaderFollowsTheCampaignAndTheFlags) {
  const auto c = pl::read_campaign_text(std::string(kHead) + R"([slurm]
partition = "cpu"
account = "lab"
time = "02:00:00"
mem = "4G"
signal_seconds = 300
checkpoint_minutes = 5
extra = ["--qos=normal", "--constraint=h100"]
)",
                                        "c.toml", fs::temp_directory_path());
  pl::SlurmSettings flags;
  flags.partition = "gpu";  // over the campaign's
  flags.gpus_per_task = -1;
  flags.extra = {"--exclusive"};
  pl::SlurmJob job;
  job.settings = pl::merge_slurm(c.slurm, flags, false, false);
  job.out = "/scratch/my sweep";
  job.wavetank = "/opt/wave tank/bin/wavetank";
  job.threads = 4;
  job.device = "cuda";
  job.array_limit = 2;
  job.name = "wavetank-sweep";
  std::vector<pl::SphTask> tasks(3);
  for (int i = 0; i < 3; ++i) {
    tasks[i].wave = "C_dp0.0" + std::to_string(i + 1);
    tasks[i].case_file = "/cases/it's " + std::to_string(i) + ".xml";
    tasks[i].dir = "/scratch/my sweep/sph/wave_" + tasks[i].wave;
    tasks[i].tmax = 12;
    tasks[i].inputs = "00000000000000a" + std::to_string(i);
    tasks[i].array_index = i == 1 ? -1 : (i == 0 ? 0 : 1);  // task 1 up to date: not listed
  }
  const std::string script = pl::sbatch_script(tasks, job);
  EXPECT_EQ(sbatch_lines(script), (std::vector<std::string>{
                                      "--job-name=wavetank-sweep",
                                      "--array=0-1%2",
                                      "--output=/scratch/my sweep/slurm/task_%a.log",
                                      "--open-mode=append",
                                      "--requeue",
                                      "--signal=B:USR1@300",
                                      "--ntasks=1",
                                      "--cpus-per-task=4",
                                      "--partition=gpu",
                                      "--account=lab",
                                      "--time=02:00:00",
                                      "--gpus-per-task=1",
                                      "--mem=4G",
                                      "--qos=normal",
                                      "--constraint=h100",
                                      "--exclusive",
                                  }));
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(script.find("--checkpoint-every 5 "), std::string::npos);
  EXPECT_NE(script.find("--threads 4 --device cuda"), std::string::npos);
  EXPECT_EQ(script.find(tasks[1].wave), std::string::npos) << "an up-to-date task is not listed";
  // bash reads it (syntax) and the quoted paths come back as they are.
  EXPECT_EQ(run_bash("bash -n /dev/stdin <<'EOF'\n" + script + "EOF\necho ok"), "ok\n|rc=0");
  const std::string probe = script.substr(0, script.find("echo \"wavetank: task")) +
                            "printf '%s|%s|%s\\n' \"$wavetank\" \"$case_file\" \"$dir\"\n";
  EXPECT_EQ(run_bash("SLURM_ARRAY_TASK_ID=1\n" + probe),
            "/opt/wave tank/bin/wavetank|/cases/it's 2.xml|/scratch/my sweep/sph/wave_C_dp0.03\n"
            "|rc=0");
  EXPECT_NE(run_bash("SLURM_ARRAY_TASK_ID=5\n" + probe).find("not a task of this job"),
            std::string::npos);

  // A CPU job: no GPUs, threads as CPUs, the cluster's defaults where nothing is given.
  pl::SlurmJob cpu;
  cpu.out = "/o";
  cpu.wavetank = "/w";
  cpu.threads = 2;
  EXPECT_EQ(
      sbatch_lines(pl::sbatch_script(tasks, cpu)),
      (std::vector<std::string>{"--job-name=wavetank", "--array=0-1",
                                "--output=/o/slurm/task_%a.log", "--open-mode=append", "--requeue",
                                "--signal=B:USR1@120", "--ntasks=1", "--cpus-per-task=2"}));
  // The report job: after the array, the same partition and account, --collect OUT.
  const std::string collect = pl::collect_script(job);
  EXPECT_EQ(sbatch_lines(collect),
            (std::vector<std::string>{"--job-name=wavetank-sweep-report",
                                      "--output=/scratch/my sweep/slurm/collect.log",
                                      "--open-mode=append", "--ntasks=1", "--cpus-per-task=1",
                                      "--partition=gpu", "--account=lab"}));
  EXPECT_NE(collect.find("pipeline --collect '/scratch/my sweep'"), std::string::npos);

  // A value that would break the header is refused.
  pl::SlurmJob bad = cpu;
  bad.settings.partition = "gpu\n#SBATCH --uid=0";
  EXPECT_THROW(pl::sbatch_script(tasks, bad), std::invalid_argument);
  bad = cpu;
  bad.settings.account = "a b";
  EXPECT_THROW(pl::sbatch_script(tasks, bad), std::invalid_argument);
  std::vector<pl::SphTask> none = tasks;
  for (auto& t : none) t.array_index = -1;
  EXPECT_THROW(pl::sbatch_script(none, cpu), std::invalid_argument);
}

TEST(PipelineLocalExecutor, ConcurrentRunsEqualSerialOnesAndAreNotRepeated) {
  // Two sweep points of the 2D flume (dp 0.02 m, 0.05 s, 1 thread each) run two at a time in
  // this process and one at a time: the same series (each run is deterministic on its own
  // OpenMP team; concurrent runs share no state), then both up to date.
  const fs::path d = fresh("local");
  std::ifstream in(fs::path(WAVETANK_SOURCE_DIR) / "data/flume2d/flume2d_waveC_dp0.01.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"dp=\"0.01\"", "dp=\"0.02\""},
           {"key=\"Visco\" value=\"0.01\"", "key=\"Visco\" value=\"{visco}\""}}) {
    const auto pos = xml.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    xml.replace(pos, from.size(), to);
  }
  write(d / "flume.xml", xml);
  write(d / "c.toml", R"(title = "local"
[flume]
depth = 0.13
gauge_x = 1.035
probe_z = -0.05
[profile.quick]
dp = "0.02"
tmax = 0.05
[sweep]
visco = [0.01, 0.02]
[[wave]]
name = "C"
period = 0.9
height = 0.0267
  [wave.sph]
  case = "flume.xml"
)");
  auto run = [&](const fs::path& out, int jobs) {
    pl::PipelineOptions o;
    o.out = out;
    o.threads = 1;
    o.jobs = jobs;
    o.tool_version = "test";
    return pl::run_pipeline(pl::read_campaign(d / "c.toml"), o);
  };
  auto state = [](const pl::PipelineResult& r, const std::string& name) {
    for (const auto& s : r.stages)
      if (s.name == name) return s;
    return pl::StageResult{name, pl::StageState::failed, "absent", 0.0};
  };
  const auto two = run(d / "two", 2);
  EXPECT_EQ(state(two, "sph runs").message, "2 run(s), 2 at a time");
  const auto one = run(d / "one", 1);
  for (const char* p : {"C_visco0.01", "C_visco0.02"}) {
    EXPECT_EQ(state(two, std::string("sph ") + p).state, pl::StageState::done) << p;
    const std::string dir = std::string("sph/wave_") + p;
    const std::string g2 = slurp(d / "two" / dir / "gauges.csv");
    EXPECT_GT(std::count(g2.begin(), g2.end(), '\n'), 2);
    EXPECT_EQ(g2, slurp(d / "one" / dir / "gauges.csv")) << p;
  }
  EXPECT_NE(slurp(d / "two/sph/wave_C_visco0.01/gauges.csv"),
            slurp(d / "two/sph/wave_C_visco0.02/gauges.csv"))
      << "the viscosity reaches the case";
  const auto again = run(d / "two", 2);
  EXPECT_EQ(state(again, "sph runs").message, "absent") << "nothing to run";
  for (const char* p : {"C_visco0.01", "C_visco0.02"})
    EXPECT_EQ(state(again, std::string("sph ") + p).state, pl::StageState::up_to_date) << p;
}
