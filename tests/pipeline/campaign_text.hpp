// Campaign texts shared by the pipeline tests: the reader's message for a campaign text ("" when
// it reads), the smallest campaign that reads, and a campaign run end to end into a folder.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "wavetank/analysis/report.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/pipeline.hpp"

namespace wavetank::pipeline::test {

/// One regular wave in a flume, nothing else: 9 lines.
inline constexpr const char* kMinimalCampaign = R"(title = "t"
[flume]
depth = 0.13
gauge_x = 1.035
probe_z = -0.05
[[wave]]
name = "C"
period = 0.9
stroke = 0.03
)";

inline std::string campaign_error(const std::string& text) {
  try {
    read_campaign_text(text, "c.toml", std::filesystem::temp_directory_path());
  } catch (const CampaignError& e) {
    return e.what();
  }
  return "";
}

/// Writes `text` to DIR/campaign.toml, runs it into DIR/out (gnuplot as found), expects no
/// stage to fail and returns its summary.json.
inline nlohmann::json run_campaign(const std::filesystem::path& dir, const std::string& text) {
  std::ofstream(dir / "campaign.toml") << text;
  PipelineOptions o;
  o.out = dir / "out";
  o.tool_version = "test";
  o.gnuplot = analysis::default_gnuplot();
  const auto r = run_pipeline(read_campaign(dir / "campaign.toml"), o);
  for (const auto& s : r.stages)
    EXPECT_NE(s.state, StageState::failed) << s.name << ": " << s.message;
  return nlohmann::json::parse(std::ifstream(r.summary));
}

}  // namespace wavetank::pipeline::test
