// libFuzzer target: the DualSPHysics output reader (analysis/src/read_dualsphysics.cpp) with
// header detection. Any input must give a TimeSeries or a std::runtime_error /
// std::invalid_argument.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "wavetank/analysis/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)wavetank::analysis::read_dualsphysics_text("fuzz.csv", text);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
