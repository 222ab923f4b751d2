// libFuzzer target: the generic CSV reader (analysis/src/read_csv.cpp) with delimiter and
// units-row detection. The first byte picks the options so that the explicit paths are
// fuzzed too. Any input must give a TimeSeries or a std::runtime_error / std::invalid_argument.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "wavetank/analysis/readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using wavetank::analysis::CsvOptions;
  CsvOptions o;
  const std::uint8_t pick = data[0];
  const char delims[] = {0, ',', ';', '\t'};
  o.delimiter = delims[pick & 3u];
  o.units_row = (pick >> 2 & 3u) == 1   ? CsvOptions::UnitsRow::present
                : (pick >> 2 & 3u) == 2 ? CsvOptions::UnitsRow::absent
                                        : CsvOptions::UnitsRow::detect;
  if (pick & 16u) o.time_column = "1";
  if (pick & 32u) o.columns = {"eta", "2"};
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    (void)wavetank::analysis::read_csv_text("fuzz.csv", text, o);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
