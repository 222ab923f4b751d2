// The campaign reader's message for a campaign text ("" when it reads), shared by the pipeline
// tests of its refusals.
#pragma once

#include <filesystem>
#include <string>

#include "wavetank/pipeline/campaign.hpp"

namespace wavetank::pipeline::test {

inline std::string campaign_error(const std::string& text) {
  try {
    read_campaign_text(text, "c.toml", std::filesystem::temp_directory_path());
  } catch (const CampaignError& e) {
    return e.what();
  }
  return "";
}

}  // namespace wavetank::pipeline::test
