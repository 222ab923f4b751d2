// docs/case-format.md's <parameter> table against the reader's table
// (solver/case/parameter_table.hpp): every key of the doc is in the code and every key of the
// code is in the doc once, with the same type, default, allowed values and unit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "case/parameter_table.hpp"

namespace wavetank::solver::test {
namespace {

using detail::ParameterSpec;
using detail::ParameterType;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

/// The cells of a Markdown table row "| a | b |".
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::size_t b = row.find('|') + 1;
  for (std::size_t e = row.find('|', b); e != std::string::npos; e = row.find('|', b)) {
    out.push_back(trim(row.substr(b, e - b)));
    b = e + 1;
  }
  return out;
}

/// The `quoted` names of a cell.
std::vector<std::string> code_spans(const std::string& cell) {
  std::vector<std::string> out;
  for (std::size_t b = cell.find('`'); b != std::string::npos; b = cell.find('`', b)) {
    const std::size_t e = cell.find('`', b + 1);
    if (e == std::string::npos) break;
    out.push_back(cell.substr(b + 1, e - b - 1));
    b = e + 1;
  }
  return out;
}

std::string without_backticks(std::string s) {
  std::erase(s, '`');
  return s;
}

const char* type_name(ParameterType t) {
  switch (t) {
    case ParameterType::real:
      return "real";
    case ParameterType::code:
      return "code";
    case ParameterType::flag:
      return "flag";
    case ParameterType::text:
      return "text";
    case ParameterType::refused:
      return "refused";
    case ParameterType::ignored:
      return "ignored";
  }
  return "?";
}

struct DocRow {
  int line = 0;
  std::map<std::string, std::string> cell;  ///< by column name
};

/// The rows of the table under "### parameters", keyed by each name of their key cell
/// (a prefix key is written `Key*`).
std::map<std::string, std::vector<DocRow>> doc_rows() {
  const std::filesystem::path doc =
      std::filesystem::path(WAVETANK_SOURCE_DIR) / "docs" / "case-format.md";
  std::ifstream in(doc);
  EXPECT_TRUE(in) << "cannot open " << doc;
  std::string line;
  int n = 0;
  while (std::getline(in, line) && (++n, line != "### parameters")) {
  }
  std::vector<std::string> header;
  std::map<std::string, std::vector<DocRow>> rows;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() && header.empty()) continue;
    if (line.rfind("|", 0) != 0) {
      if (!header.empty()) break;  // the end of the table
      continue;
    }
    const std::vector<std::string> c = cells(line);
    if (header.empty()) {
      header = c;
      continue;
    }
    if (c.front().rfind("---", 0) == 0) continue;
    EXPECT_EQ(c.size(), header.size()) << "case-format.md:" << n << ": " << line;
    DocRow r;
    r.line = n;
    for (std::size_t i = 0; i < c.size() && i < header.size(); ++i) r.cell[header[i]] = c[i];
    for (const std::string& name : code_spans(r.cell["key"])) rows[name].push_back(r);
  }
  EXPECT_FALSE(rows.empty()) << "no table under \"### parameters\" in " << doc;
  return rows;
}

/// The name the doc gives an entry's key.
std::string doc_name(const ParameterSpec& s, std::string_view key) {
  return std::string(key) + (s.prefix ? "*" : "");
}

TEST(ParameterDoc, EveryDocKeyIsInTheTableWithItsDefault) {
  for (const auto& [name, rows] : doc_rows()) {
    const bool prefix = !name.empty() && name.back() == '*';
    const std::string key = prefix ? name.substr(0, name.size() - 1) : name;
    const ParameterSpec* s = detail::find_parameter(key);
    if (s == nullptr) {
      ADD_FAILURE() << "case-format.md:" << rows[0].line << ": " << name
                    << " is not in solver/case/parameter_table.cpp";
      continue;
    }
    EXPECT_EQ(s->prefix, prefix) << name;
    for (const DocRow& r : rows) {
      const auto at = [&](const char* col) { return r.cell.count(col) ? r.cell.at(col) : ""; };
      const std::string where = "case-format.md:" + std::to_string(r.line) + ": " + name;
      EXPECT_EQ(without_backticks(at("default")), s->default_text) << where;
      EXPECT_EQ(without_backticks(at("unit")), s->unit) << where;
      EXPECT_EQ(at("type"), type_name(s->type)) << where;
      EXPECT_NE(without_backticks(at("allowed")).find(detail::describe_allowed(*s)),
                std::string::npos)
          << where << ": the allowed values should say " << detail::describe_allowed(*s);
    }
  }
}

TEST(ParameterDoc, EveryTableKeyIsInTheDocOnce) {
  const auto rows = doc_rows();
  for (const ParameterSpec& s : detail::parameter_table())
    for (std::string_view key : {s.key, s.alias}) {
      if (key.empty()) continue;
      const auto it = rows.find(doc_name(s, key));
      if (it == rows.end()) {
        ADD_FAILURE() << doc_name(s, key) << " is missing from docs/case-format.md's table";
        continue;
      }
      EXPECT_EQ(it->second.size(), 1u) << doc_name(s, key) << " has several rows";
    }
}

}  // namespace
}  // namespace wavetank::solver::test
