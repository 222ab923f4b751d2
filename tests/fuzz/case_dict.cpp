// Writes the libFuzzer dictionary of fuzz_case_xml: the hand-written entries of
// tests/fuzz/fuzz_case_xml.dict, then, from the reader's <parameter> table
// (solver/case/parameter_table.hpp), every key and alias and a whole <parameter> element for its
// default and for each code's values (refused ones included: they reach the error paths).
//   wavetank_case_dict HANDWRITTEN.dict OUT.dict
// Exits 1, naming the entry, when an entry is longer than libFuzzer takes (64 bytes,
// FuzzerDictionary.h's Word) or malformed, so that a bad dictionary fails the build instead of
// being dropped by the fuzzer at start.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "case/parameter_table.hpp"

namespace {

constexpr std::size_t kMaxEntry = 64;

/// A dictionary entry "..." with libFuzzer's escapes (\\, \" and \xNN).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c < 0x20 || c > 0x7e) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned char>(c));
      out += hex;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// The bytes of a dictionary line's entry (name="..." or "..."), or false when it has none.
bool entry_bytes(const std::string& line, std::string& bytes) {
  const std::size_t b = line.find('"');
  const std::size_t e = line.rfind('"');
  if (b == std::string::npos || e == b) return false;
  bytes.clear();
  for (std::size_t i = b + 1; i < e; ++i) {
    if (line[i] != '\\') {
      bytes += line[i];
    } else if (i + 1 < e && (line[i + 1] == '\\' || line[i + 1] == '"')) {
      bytes += line[++i];
    } else if (i + 3 < e && line[i + 1] == 'x') {
      bytes += static_cast<char>(std::stoi(line.substr(i + 2, 2), nullptr, 16));
      i += 3;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: wavetank_case_dict HANDWRITTEN.dict OUT.dict\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "wavetank_case_dict: cannot open " << argv[1] << "\n";
    return 1;
  }
  std::vector<std::string> lines;
  std::set<std::string> entries;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    lines.push_back(line);
    if (line.empty() || line[0] == '#') continue;
    std::string bytes;
    if (!entry_bytes(line, bytes) || bytes.empty() || bytes.size() > kMaxEntry) {
      std::cerr << argv[1] << ":" << n << ": expected a \"quoted\" entry of 1 to " << kMaxEntry
                << " bytes: " << line << "\n";
      return 1;
    }
    entries.insert(bytes);
  }
  lines.push_back("# From the <parameter> table (solver/case/parameter_table.cpp):");
  auto add = [&](const std::string& bytes) {
    if (bytes.size() > kMaxEntry) {
      std::cerr << "wavetank_case_dict: entry over " << kMaxEntry << " bytes: " << bytes << "\n";
      return false;
    }
    if (entries.insert(bytes).second) lines.push_back(quoted(bytes));
    return true;
  };
  bool ok = true;
  using wavetank::solver::detail::ParameterType;
  for (const auto& s : wavetank::solver::detail::parameter_table()) {
    std::vector<std::string> values;
    if (s.default_text != "-") values.emplace_back(s.default_text);
    for (const auto& c : s.choices) values.push_back(std::to_string(c.code));
    if (values.empty()) values.emplace_back(s.type == ParameterType::refused ? "0" : "0.5");
    for (std::string_view key : {s.key, s.alias}) {
      if (key.empty()) continue;
      const std::string k = std::string(key) + (s.prefix ? "Xmin" : "");
      ok = add(k) && ok;
      for (const std::string& v : values)
        ok = add("<parameter key=\"" + k + "\" value=\"" + v + "\" />") && ok;
    }
  }
  if (!ok) return 1;
  std::ofstream out(argv[2]);
  for (const std::string& l : lines) out << l << "\n";
  if (!out) {
    std::cerr << "wavetank_case_dict: cannot write " << argv[2] << "\n";
    return 1;
  }
  return 0;
}
