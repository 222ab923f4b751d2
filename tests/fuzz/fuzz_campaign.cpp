// libFuzzer target: the TOML campaign reader of `wavetank pipeline` (pipeline/src/campaign.cpp,
// toml++ underneath). Any input must give a Campaign or a CampaignError / std::runtime_error /
// std::invalid_argument with a message; a crash, another exception or a sanitizer report is a
// finding. Paths resolve against the seed corpus folder's parent, so that "missing file" paths
// are exercised too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "wavetank/pipeline/campaign.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)wavetank::pipeline::read_campaign_text(text, "fuzz.toml", WAVETANK_FUZZ_CAMPAIGN_BASE);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).empty()) std::abort();
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
