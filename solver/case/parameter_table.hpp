// The <parameter> keys of a DualSPHysics case (<execution><parameters>), declared once: key,
// type, default, allowed values or range, unit and meaning. The reader (case_parameters.cpp)
// parses, checks and stores each key through its entry; the unit tests hold docs/case-format.md's
// table and Parameters' member defaults to it; the fuzz dictionary of the case reader is written
// from it (tests/fuzz/case_dict.cpp). Meanings and codes: DualSPHysics's
// doc/xml_format/_FmtXML__Parameters.xml and JSph::LoadConfigParameters (v5.4).
// Private to the case reader and its tests; needs no XML library.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "wavetank/solver/case/case.hpp"

namespace wavetank::solver::detail {

struct ParameterInput;  // one <parameter> being read (case_parts.hpp)

enum class ParameterType {
  real,     ///< a number or #expression, checked against [lo, hi]
  code,     ///< a DualSPHysics integer code, one of `choices`
  flag,     ///< true/false/1/0
  text,     ///< a word; only the default is accepted
  refused,  ///< a known key of a feature that is not supported: any value is an error
  ignored,  ///< accepted, its value not read: no effect in this solver
};

/// One value of a code: what it means, what is stored for it, or why it is refused.
struct ParameterChoice {
  int code = 0;                   ///< the value in the XML
  std::string_view label;         ///< its meaning, as error messages and docs name it
  int stored = 0;                 ///< the enum (or bool) value stored for it
  std::string_view refusal = {};  ///< non-empty: a known value that is refused, and why
};

struct ParameterSpec {
  std::string_view key;
  ParameterType type = ParameterType::real;
  /// The value used when the key is absent, as written in the XML; "-" where absence means
  /// "off" or the value is not read (ignored keys, the periodic increments).
  std::string_view default_text = "-";
  std::string_view unit = "-";  ///< SI unit of a real; "-" dimensionless or none
  std::string_view doc;         ///< one line: what it does here
  std::string_view alias = {};  ///< an older spelling read the same way
  bool prefix = false;          ///< matches every key that starts with `key`
  // real: the allowed closed or open interval.
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  /// real: replaces "must be ..." when the value is outside [lo, hi] (a feature that is off);
  /// text, refused: the error for any other value.
  std::string_view refusal = {};
  /// real: out of range is reported against <parameters> once the block is read, the key's own
  /// line in the message (TimeMax, TimeOut: where the reader has always reported them, and
  /// tests/bad_inputs/catalogue.tsv expects them).
  bool checked_after_block = false;
  std::span<const ParameterChoice> choices = {};  ///< code: the known values
  // Where the value goes; none: read and checked only.
  double Parameters::*real_member = nullptr;
  bool Parameters::*flag_member = nullptr;
  void (*store_code)(Parameters&, int) = nullptr;  ///< code: stores a choice's `stored`
  int (*load_code)(const Parameters&) = nullptr;   ///< code: the stored value, for the tests
  /// Runs after the value was parsed, checked and stored: keys that set several fields, keep
  /// state across keys or warn.
  void (*custom)(ParameterInput&) = nullptr;

  bool matches(std::string_view k) const {
    return prefix ? k.substr(0, key.size()) == key : (k == key || (!alias.empty() && k == alias));
  }
  bool in_range(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// code: the choice of a value, or null when the value is unknown.
  const ParameterChoice* choice(int code) const;
};

/// Every supported, refused or ignored key, in the order of docs/case-format.md.
std::span<const ParameterSpec> parameter_table();
/// The entry for a key (its alias, or a prefix entry), or null.
const ParameterSpec* find_parameter(std::string_view key);
/// The table's default of every stored key into p (what the reader starts from).
void apply_parameter_defaults(Parameters& p);
/// A real's range ("> 0 s", "in [0, 1]", "any"), or a code's accepted values ("1 (DBC) or 2
/// (mDBC)"), as error messages say what was expected.
std::string describe_allowed(const ParameterSpec& s);

}  // namespace wavetank::solver::detail
