// libFuzzer target: the case XML reader (read_case_text: XML, expressions, geometry, particle
// placement). Any input must give a Case or a std::invalid_argument / std::runtime_error with a
// message; a crash, another exception type or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "wavetank/solver/case/read_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const wavetank::solver::Case c = wavetank::solver::read_case_text(xml, "fuzz.xml");
    (void)wavetank::solver::estimate_dt(c);
    (void)wavetank::solver::count_by_mk(c);
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).empty()) std::abort();
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
