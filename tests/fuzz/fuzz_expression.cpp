// libFuzzer target: GenCase "#" expressions (solver/case/expression.cpp). Any input must give a
// finite value or an ExpressionError; anything else (crash, other exception, sanitizer report,
// non-finite result) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "wavetank/solver/case/expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Deep nesting is bounded by the evaluator itself; keep inputs to expression length.
  if (size > 4096) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const wavetank::solver::ExpressionVars vars{{"Dp", 0.01}, {"H", 0.35}, {"L", 2.5}};
  try {
    const double v = wavetank::solver::evaluate_expression(text, vars);
    if (!std::isfinite(v)) std::abort();  // the contract: non-finite results are errors
  } catch (const wavetank::solver::ExpressionError&) {
  }
  return 0;
}
