// The campaign reader: a valid file with every section, and each kind of mistake reported with
// the file, line, key and what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "campaign_text.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/stamp.hpp"

namespace pl = wavetank::pipeline;
namespace fs = std::filesystem;

namespace {

const char* kMinimal = pl::test::kMinimalCampaign;

std::string error_of(const std::string& text) { return pl::test::campaign_error(text); }

}  // namespace

TEST(PipelineCampaign, ReadsTheBundledNanociemCampaign) {
  const auto c = pl::read_campaign(fs::path(WAVETANK_SOURCE_DIR) / "data/nanociem/campaign.toml");
  ASSERT_EQ(c.waves.size(), 3u);
  EXPECT_EQ(c.waves[2].name, "C");
  ASSERT_TRUE(c.waves[2].stroke.has_value());
  EXPECT_NEAR(*c.waves[2].stroke, 0.030, 1e-12);
  ASSERT_TRUE(c.waves[2].experiment.has_value());
  EXPECT_TRUE(c.waves[2].experiment->synthetic);
  EXPECT_EQ(c.flume.reflection_gauges.size(), c.waves[2].experiment->reflection_columns.size());
  ASSERT_TRUE(c.decay.has_value());
  EXPECT_NEAR(c.decay->experiment_period, 0.334, 1e-12);
  // The decay test's SPH record is our own run; only its experiment is a stand-in.
  EXPECT_FALSE(c.decay->synthetic);
  EXPECT_TRUE(c.decay->experiment_synthetic);
  EXPECT_EQ(c.decay->mk, 50);
  EXPECT_NEAR(c.decay->release, 0.02, 1e-12);  // seed sec. 6.3: 2 cm above equilibrium
  EXPECT_TRUE(std::filesystem::exists(c.decay->sph_bodies)) << c.decay->sph_bodies;
  // Beside it, the same buoy released in the flume's own geometry.
  ASSERT_EQ(c.decay->more_sph.size(), 1u);
  EXPECT_EQ(c.decay->more_sph[0].mk, 50);
  EXPECT_TRUE(std::filesystem::exists(c.decay->more_sph[0].bodies)) << c.decay->more_sph[0].bodies;
  // The moored buoy under every wave: our 3D GPU runs (mk 15, the seed's), synthetic
  // experiments.
  for (const auto& w : c.waves) {
    ASSERT_TRUE(w.moored_buoy.has_value()) << w.name;
    EXPECT_FALSE(w.moored_buoy->synthetic) << w.name;
    EXPECT_TRUE(w.moored_buoy->experiment_synthetic) << w.name;
    EXPECT_EQ(w.moored_buoy->mk, 15) << w.name;
    EXPECT_NE(w.moored_buoy->sph_about.find("mDBC"), std::string::npos) << w.name;
    EXPECT_NE(w.moored_buoy->sph_bodies.string().find("nopen"), std::string::npos) << w.name;
    EXPECT_TRUE(std::filesystem::exists(w.moored_buoy->sph_bodies)) << w.moored_buoy->sph_bodies;
    EXPECT_TRUE(std::filesystem::exists(w.moored_buoy->sph_mooring)) << w.moored_buoy->sph_mooring;
    // Its first record at dp 0.0065 with its gauges, and beside it the DBC record at the same
    // dp: shown in the table of SPH records, without a dp (not part of the convergence).
    EXPECT_EQ(w.moored_buoy->sph_label, "mDBC, dp 0.0065") << w.name;
    ASSERT_TRUE(w.moored_buoy->sph_dp.has_value()) << w.name;
    EXPECT_NEAR(*w.moored_buoy->sph_dp, 0.0065, 1e-15) << w.name;
    EXPECT_EQ(w.moored_buoy->sph_gauges, w.sph3d_gauges) << w.name;
    ASSERT_EQ(w.moored_buoy->more_sph.size(), 1u) << w.name;
    const auto& dbc = w.moored_buoy->more_sph[0];
    EXPECT_EQ(dbc.label, "DBC, dp 0.0065") << w.name;
    EXPECT_FALSE(dbc.dp.has_value()) << w.name;
    EXPECT_EQ(dbc.mk, 15) << w.name;
    EXPECT_NE(dbc.sph_bodies.string().find("moored_wave" + w.name + "_dp0.0065_dbc_gpu"),
              std::string::npos)
        << dbc.sph_bodies;
    EXPECT_TRUE(fs::exists(dbc.sph_bodies)) << dbc.sph_bodies;
    EXPECT_TRUE(fs::exists(dbc.sph_mooring)) << dbc.sph_mooring;
    EXPECT_NE(dbc.sph_about.find("DBC instead of the seed's mDBC"), std::string::npos) << w.name;
  }
  EXPECT_NEAR(c.buoy.moored_x, 0.925, 1e-12);  // over the anchor, REFERENCE.md sec. 6.5
  // The 3D flume's gauges for its reflection, every wave: our mDBC runs of the moored buoy.
  for (const auto& w : c.waves) {
    EXPECT_TRUE(fs::exists(w.sph3d_gauges)) << w.name;
    EXPECT_NE(w.sph3d_about.find("mDBC"), std::string::npos) << w.name;
  }
  // The free buoy under every wave: our 3D GPU runs, no experiment record.
  for (const auto& w : c.waves) {
    ASSERT_TRUE(w.free_buoy.has_value()) << w.name;
    EXPECT_FALSE(w.free_buoy->synthetic) << w.name;
    EXPECT_EQ(w.free_buoy->mk, 15) << w.name;
    EXPECT_NE(w.free_buoy->sph_about.find("free_wave" + w.name), std::string::npos) << w.name;
    EXPECT_TRUE(std::filesystem::exists(w.free_buoy->sph_bodies)) << w.free_buoy->sph_bodies;
  }
  pl::Campaign r = c;
  pl::resolve_profile(r, pl::find_profile(r, "quick"));
  // quick runs only wave C's SPH; A and B say why they have none.
  EXPECT_FALSE(r.waves[0].sph.has_value());
  EXPECT_NE(r.waves[0].sph_skipped.find("quick"), std::string::npos);
  ASSERT_TRUE(r.waves[2].sph.has_value());
  EXPECT_EQ(r.waves[2].sph->case_file.filename(), "flume2d_waveC_dp0.01.xml");
  EXPECT_TRUE(fs::exists(r.waves[2].sph->case_file));
  ASSERT_TRUE(r.waves[2].sph->tmax.has_value());
  EXPECT_NEAR(*r.waves[2].sph->tmax, 4.0, 1e-12);
  pl::Campaign f = c;
  pl::resolve_profile(f, pl::find_profile(f, "fine"));
  ASSERT_TRUE(f.waves[0].sph.has_value());
  EXPECT_EQ(f.waves[0].sph->case_file.filename(), "flume2d_waveA_dp0.002.xml");
  EXPECT_THROW(pl::find_profile(c, "nonesuch"), pl::CampaignError);
}

TEST(PipelineCampaign, MinimalFileReads) {
  const auto c = pl::read_campaign_text(kMinimal, "c.toml", fs::temp_directory_path());
  EXPECT_NEAR(c.flume.depth, 0.13, 1e-12);
  EXPECT_FALSE(c.waves[0].sph.has_value());
}

TEST(PipelineCampaign, ErrorsNameFileLineKeyAndExpectation) {
  // An unknown key: its line (9) and the keys that are allowed.
  std::string e = error_of(std::string(kMinimal) + "colour = \"red\"\n");
  EXPECT_NE(e.find("c.toml:10:"), std::string::npos) << e;
  EXPECT_NE(e.find("wave[0].colour"), std::string::npos) << e;
  EXPECT_NE(e.find("expected one of"), std::string::npos) << e;
  // A string where a number belongs.
  std::string bad = kMinimal;
  bad.replace(bad.find("depth = 0.13"), 12, "depth = \"deep\"");
  e = error_of(bad);
  EXPECT_NE(e.find("c.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("flume.depth"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  // Out of range.
  bad = kMinimal;
  bad.replace(bad.find("probe_z = -0.05"), 15, "probe_z = 0.5");
  e = error_of(bad);
  EXPECT_NE(e.find("flume.probe_z"), std::string::npos) << e;
  EXPECT_NE(e.find("got 0.5"), std::string::npos) << e;
  // Both stroke and height.
  e = error_of(std::string(kMinimal) + "height = 0.02\n");
  EXPECT_NE(e.find("exactly one of stroke and height"), std::string::npos) << e;
  // A missing file.
  e = error_of(std::string(kMinimal) + "[wave.experiment]\ndat = \"nonexistent.dat\"\n");
  EXPECT_NE(e.find("c.toml:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("file not found"), std::string::npos) << e;
  // Not TOML at all.
  e = error_of("title = \n");
  EXPECT_NE(e.find("c.toml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("not valid TOML"), std::string::npos) << e;
  // A further decay record without its bodies.csv: the table's index and the key.
  e = error_of(std::string(kMinimal) + "[decay]\n[[decay.sph_run]]\nmk = 50\n");
  EXPECT_NE(e.find("decay.sph_run[0].bodies"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
  // A description of a 3D run without its gauges.
  e = error_of(std::string(kMinimal) + "sph3d_about = \"3D\"\n");
  EXPECT_NE(e.find("wave[0].sph3d_about"), std::string::npos) << e;
  EXPECT_NE(e.find("needs sph3d_gauges"), std::string::npos) << e;
  // No waves.
  e = error_of("title = \"t\"\n[flume]\ndepth = 0.1\ngauge_x = 1\nprobe_z = -0.01\n");
  EXPECT_NE(e.find("wave"), std::string::npos) << e;
}

TEST(PipelineStamp, HashFollowsContentAndStampsRoundTrip) {
  const fs::path d = fs::temp_directory_path() / ("wt_stamp_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "a") << "abc";
  // FNV-1a 64 of "abc" (published test vector, draft-eastlake-fnv): e71fa2190541574b.
  EXPECT_EQ(pl::hex(pl::hash_file(d / "a")), "e71fa2190541574b");
  std::ofstream(d / "a") << "abd";
  EXPECT_NE(pl::hex(pl::hash_file(d / "a")), "e71fa2190541574b");
  pl::write_stamp(d / "s" / "x.stamp", {"0123", {{"particles", "4992"}}});
  const auto s = pl::read_stamp(d / "s" / "x.stamp");
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->inputs, "0123");
  EXPECT_EQ(s->values.at("particles"), "4992");
  EXPECT_FALSE(pl::read_stamp(d / "none.stamp").has_value());
  fs::remove_all(d);
}
