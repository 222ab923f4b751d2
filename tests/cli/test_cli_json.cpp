// Every `--json` output of `wavetank` follows docs/json.md: a "schema_version", a "units"
// object giving the unit of every numeric key (by key name, "1" for a dimensionless number or
// a count), keys that are identifiers (no spaces or prose), and no NaN (JSON has none: null).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "run_cli.hpp"

using wavetank::test::run_cli;

namespace {

const std::string kData = std::string(WAVETANK_SOURCE_DIR) + "/data/";

// Walks `j`: every key must be an identifier; every number must have a unit, under its dotted
// path (objects' keys; arrays are transparent) or, failing that, its key (docs/json.md).
void check_keys(const nlohmann::json& j, const std::string& path, const std::string& key,
                const nlohmann::json& units, std::set<std::string>& bad_keys,
                std::set<std::string>& no_unit) {
  static const std::regex ident("[A-Za-z_][A-Za-z0-9_]*");
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!std::regex_match(it.key(), ident)) bad_keys.insert(it.key());
      if (path.empty() && it.key() == "units") continue;
      check_keys(it.value(), path.empty() ? it.key() : path + "." + it.key(), it.key(), units,
                 bad_keys, no_unit);
    }
  } else if (j.is_array()) {
    for (const auto& v : j) check_keys(v, path, key, units, bad_keys, no_unit);
  } else if (j.is_number() && path != "schema_version") {
    const bool by_path = units.contains(path) && units[path].is_string();
    const bool by_key = units.contains(key) && units[key].is_string();
    if (!by_path && !by_key) no_unit.insert(path);
  }
}

void expect_schema(const std::string& args) {
  const auto r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << args << "\n" << r.out;
  ASSERT_TRUE(j.is_object()) << args;
  ASSERT_TRUE(j.contains("schema_version")) << args;
  EXPECT_EQ(j["schema_version"].get<int>(), 1) << args;
  ASSERT_TRUE(j.contains("units") && j["units"].is_object()) << args;
  for (auto it = j["units"].begin(); it != j["units"].end(); ++it)
    EXPECT_TRUE(it.value().is_string()) << args << ": units." << it.key();
  std::set<std::string> bad_keys, no_unit;
  check_keys(j, "", "", j["units"], bad_keys, no_unit);
  for (const auto& k : bad_keys) ADD_FAILURE() << args << ": key '" << k << "' is no identifier";
  for (const auto& k : no_unit) ADD_FAILURE() << args << ": number '" << k << "' has no unit";
}

std::string temp(const std::string& name) {
  const auto d = std::filesystem::path(::testing::TempDir()) / "wavetank-json";
  std::filesystem::create_directories(d);
  return (d / name).string();
}

}  // namespace

TEST(CliJson, Wave) {
  expect_schema("wave --depth 0.13 --period 0.9 --stroke 0.03 --at 1.035,-0.05 --json");
  expect_schema(
      "wave --depth 0.13 --period 0.7 --stroke 0.035 --at 1.035,-0.05 --theory stream "
      "--json");
}

TEST(CliJson, Sphere) {
  expect_schema("sphere --radius 0.030795 --mass 0.06078 --json");
  expect_schema("sphere --radius 0.030795 --mass 0.06078 --release 0.02 --json");
}

// `case --json` lists the force and mesh gauges (name; the boundary or the grid's points): a
// copy of the 2D flume with one of each, whose mesh of 0.1 m every 0.05 m along x and 0.1 m
// every 0.1 m along z holds 3 x 2 points (JMeshData: floor((length + 0.01 distpt) / distpt) + 1).
TEST(CliJson, CaseListsForceAndMeshGauges) {
  std::ifstream in(kData + "flume2d/flume2d_waveC_dp0.01.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const std::string close = "</gauges>";
  const auto at = xml.find(close);
  ASSERT_NE(at, std::string::npos);
  xml.insert(at, R"(<force name="Paddle"><target mkbound="10" /></force>
      <mesh name="Column"><point x="1.0" y="0" z="-0.1" /><vec1 x="1" y="0" z="0" />
      <vec3 x="0" y="0" z="1" /><size1 length="0.1" distpt="0.05" />
      <size3 length="0.1" distpt="0.1" /><outputdata value="vel" /></mesh>)");
  const std::string path = temp("flume_with_gauges.xml");
  std::ofstream(path) << xml;
  expect_schema("case " + path + " --json");
  const auto r = run_cli("case " + path + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["force_gauges"].size(), 1u);
  EXPECT_EQ(j["force_gauges"][0]["name"], "Paddle");
  EXPECT_EQ(j["force_gauges"][0]["mkbound"].get<int>(), 10);
  ASSERT_EQ(j["mesh_gauges"].size(), 1u);
  EXPECT_EQ(j["mesh_gauges"][0]["name"], "Column");
  EXPECT_EQ(j["mesh_gauges"][0]["points"].get<int>(), 6);
  const auto text = run_cli("case " + path);
  EXPECT_NE(text.out.find("force gauge Paddle"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("mesh gauge  Column: 3 x 1 x 2 points"), std::string::npos) << text.out;
}

TEST(CliJson, CaseRunAndBench) {
  const std::string flume = kData + "flume2d/flume2d_waveC_dp0.01.xml";
  expect_schema("case " + flume + " --json");
  expect_schema("run " + flume + " -o " + temp("run") + " --tmax 0.01 --no-snapshots --json");
  expect_schema("bench --case " + flume + " --steps 2 --warmup 0 --json");
}

// `bench --case A --case B`: one result per case, each with its pair census. The bounds are
// the continuum's neighbour counts inside 2h (pi (2h/dp)^2 in 2D, 4/3 pi (2h/dp)^3 in 3D),
// which the particles near a free surface or a wall lower; a pair's time times the pairs of
// a particle's step is the particle-step's time.
TEST(CliJson, BenchTakesSeveralCasesAndCountsTheirPairs) {
  const std::string flume = kData + "flume2d/flume2d_waveC_dp0.01.xml";
  const std::string tank = kData + "decay/decay_ci.xml";
  const auto r =
      run_cli("bench --case " + flume + " --case " + tank + " --steps 2 --warmup 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["results"].size(), 2u);
  const double pi = 3.14159265358979;
  for (const auto& res : j["results"]) {
    const bool two_d = res["dimensions"].get<int>() == 2;
    const double s = 2.0 * res["h_over_dp"].get<double>();
    const double continuum = two_d ? pi * s * s : 4.0 / 3.0 * pi * s * s * s;
    const double nb = res["neighbours_per_particle"].get<double>();
    EXPECT_GT(nb, 0.5 * continuum) << res["case"];
    EXPECT_LT(nb, continuum) << res["case"];
    EXPECT_GE(res["candidates_per_particle"].get<double>(), nb + 1.0) << res["case"];
    EXPECT_EQ(res["census_sampled"].get<std::size_t>(), res["particles"].get<std::size_t>());
    const double per_step =
        res["ns_per_neighbour_pair"].get<double>() * nb * res["passes_per_step"].get<double>();
    EXPECT_NEAR(per_step, res["ns_per_particle_step"].get<double>(),
                1e-9 * res["ns_per_particle_step"].get<double>());
  }
  EXPECT_NE(j["results"][0]["case"], j["results"][1]["case"]);
}

TEST(CliJson, Analysis) {
  const std::string g = kData + "flume2d/recorded/waveC_dp0.005/gauges.csv";
  expect_schema("spectrum " + g + " --column 1 --period 0.9 --json");
  expect_schema("reflection " + g +
                " --columns 3,5,7 --gauges 0.5,0.6,0.7 --depth 0.13 --period 0.9 --window 4,12 "
                "--json");
  const std::string d = kData + "decay/recorded/decay_ci/bodies.csv";
  expect_schema("decay " + d +
                " --column 'z(mk50) [m]' --sphere-radius 0.030795 --mass 0.06078 --json");
  expect_schema("compare " + g + ":1 " + g + ":3 --period 0.9 --window 4,12 --json");
}

TEST(CliJson, Mooring) {
  expect_schema("mooring " + kData + "seed/nanociem_moored_waveC.xml --motion " + kData +
                "mooring/moored_waveC_motion.csv -o " + temp("moor") + " --tmax 0.2 --json");
}

#ifdef WAVETANK_HAVE_TRACKING
TEST(CliJson, TrackingCommands) {
  const std::string clip = temp("clip.mp4");
  expect_schema("synth-video -o " + clip + " --duration 0.4 --json");
  expect_schema("track " + kData +
                "tracking/nanociem_waveC_synthetic.mp4 --diameter 0.06159 --rest 0,0.9 "
                "--max-frames 40 -o " +
                temp("traj.csv") + " --json");
  expect_schema("calibrate -o " + temp("cal.toml") + " --two-points 0,0,100,0 --length 0.1 --json");
}
#endif
