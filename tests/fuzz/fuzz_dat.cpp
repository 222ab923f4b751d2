// libFuzzer target: the wavemaker acquisition .dat reader and its column mapping
// (analysis/src/read_dat.cpp). The input is "MAPPING\nFILE": the first line goes to
// parse_dat_mapping (a fixed mapping when it does not parse), the rest to
// read_wavemaker_dat_text. Any input must give a TimeSeries or a std::runtime_error /
// std::invalid_argument.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "wavetank/analysis/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wavetank::analysis;
  const std::string all(reinterpret_cast<const char*>(data), size);
  const std::size_t nl = all.find('\n');
  const std::string mapping = nl == std::string::npos ? all : all.substr(0, nl);
  const std::string text = nl == std::string::npos ? std::string() : all.substr(nl + 1);
  DatOptions o;
  try {
    o = parse_dat_mapping(mapping);
  } catch (const std::invalid_argument&) {
    o = parse_dat_mapping("time=0,paddle=1:m,eta=2:cm*0.01");
  }
  try {
    (void)read_wavemaker_dat_text("fuzz.dat", text, o);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
