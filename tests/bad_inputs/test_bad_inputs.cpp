// The bad-input catalogue: every row of catalogue.tsv runs `wavetank ARGS` on a small broken
// file of files/ and checks what a user must get back: the exit code written in the
// row (1 input error, 2 usage error), each expected piece of the message on stderr (the file,
// line, element or flag, and what was expected), no crash, and no output file left behind that
// could pass for a result. The expectations are written from the input (where the mistake is,
// what the format requires), not copied from the program's output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;

struct Row {
  std::string id;
  std::string needs;  ///< "-", "tracking" or "pipeline"
  int exit_code = 1;
  std::string args;                   ///< @/ = files/, OUT = a fresh output folder
  std::vector<std::string> expected;  ///< substrings of stderr
};

std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t b = 0;
  for (;;) {
    const std::size_t e = s.find(sep, b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) return out;
    b = e + sep.size();
  }
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

bool available(const std::string& needs) {
  if (needs == "-") return true;
#ifdef WAVETANK_HAVE_TRACKING
  if (needs == "tracking") return true;
#endif
#ifdef WAVETANK_HAVE_PIPELINE_CLI
  if (needs == "pipeline") return true;
#endif
  return false;
}

std::vector<Row> load_catalogue(bool only_available) {
  std::ifstream in(fs::path(WAVETANK_BAD_INPUTS) / "catalogue.tsv");
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto f = split(line, "\t");
    if (f.size() != 5) throw std::runtime_error("catalogue.tsv: 5 tab-separated fields: " + line);
    Row r{f[0], f[1], std::stoi(f[2]), f[3], split(f[4], " && ")};
    if (!only_available || available(r.needs)) rows.push_back(r);
  }
  return rows;
}

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  return out;
}

// gtest prints the row by its id, not as bytes.
void PrintTo(const Row& r, std::ostream* os) { *os << r.id; }

class BadInput : public ::testing::TestWithParam<Row> {};

TEST_P(BadInput, RefusedClearly) {
  const Row& r = GetParam();
  const fs::path out = fs::temp_directory_path() / ("wavetank-bad-" + r.id);
  fs::remove_all(out);
  std::string args = replace_all(r.args, "@/", std::string(WAVETANK_BAD_INPUTS) + "/files/");
  args = replace_all(args, "OUT", out.string());
  const auto res = wavetank::test::run_cli(args);
  EXPECT_EQ(res.exit_code, r.exit_code) << "wavetank " << args << "\nstderr: " << res.err;
  EXPECT_LT(res.exit_code, 128) << "killed by a signal: " << res.err;
  for (const std::string& piece : r.expected)
    EXPECT_NE(res.err.find(piece), std::string::npos)
        << "message lacks \"" << piece << "\"\nstderr: " << res.err;
  EXPECT_EQ(res.err.find("terminate called"), std::string::npos) << res.err;
  const auto left = files_under(out);
  EXPECT_TRUE(left.empty()) << "output left behind, e.g. " << left.front();
  fs::remove_all(out);
}

std::string row_name(const ::testing::TestParamInfo<Row>& info) { return info.param.id; }

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(load_catalogue(true)), row_name);

// The catalogue is the table of docs/bad-inputs.md: every row must appear there, and every
// file of files/ must be used by some row (no dead cases).
TEST(BadInputCatalogue, DocumentedAndComplete) {
  const auto rows = load_catalogue(false);
  EXPECT_GE(rows.size(), 40u);
  std::ifstream doc(fs::path(WAVETANK_SOURCE_DIR) / "docs/bad-inputs.md");
  std::stringstream ss;
  ss << doc.rdbuf();
  const std::string text = ss.str();
  std::string all_args;
  for (const Row& r : rows) {
    EXPECT_NE(text.find("`" + r.id + "`"), std::string::npos) << r.id << " not in the docs";
    all_args += r.args + " ";
  }
  for (const auto& e : fs::directory_iterator(fs::path(WAVETANK_BAD_INPUTS) / "files")) {
    const std::string name = e.path().filename().string();
    EXPECT_NE(all_args.find("@/" + name), std::string::npos) << name << " is used by no row";
  }
}

}  // namespace
