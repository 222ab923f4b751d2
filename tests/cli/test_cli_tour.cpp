// The README's tour, line by line, as a user pastes it into a fresh build: every file it names
// is bundled, and every line that takes a few seconds runs and exits 0. The long lines (SPH runs
// of 30 s and more, the GPU's, the campaign, the benchmark) are not run here: their cases and
// inputs must exist all the same, and their commands are run by their own tests.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = WAVETANK_SOURCE_DIR;

// The logical lines of the README's "A tour" block: continuations joined, comments dropped.
std::vector<std::string> tour_lines() {
  std::ifstream in(kSource / "README.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string readme = ss.str();
  const auto at = readme.find("## A tour");
  EXPECT_NE(at, std::string::npos) << "README.md has no '## A tour'";
  const auto open = readme.find("```sh\n", at);
  const auto close = readme.find("\n```", open + 6);
  std::istringstream block(readme.substr(open + 6, close - open - 6));
  std::vector<std::string> out;
  std::string line, cur;
  static const std::regex comment(R"(\s+#.*$)");
  while (std::getline(block, line)) {
    cur += (cur.empty() ? "" : " ") + line;
    if (!cur.empty() && cur.back() == '\\') {
      cur.pop_back();
      continue;
    }
    std::string c = std::regex_replace(cur, comment, "");
    cur.clear();
    c.erase(0, c.find_first_not_of(' '));
    if (!c.empty() && c[0] != '#') out.push_back(c);
  }
  return out;
}

// Lines not run here, and why.
const std::vector<std::pair<std::string, std::string>> kNotRun = {
    {"--device cuda", "needs a GPU (tests/solver/gpu)"},
    {"$wt pipeline", "minutes (tests/pipeline's end-to-end test)"},
    {"$wt bench", "a benchmark (bench/)"},
    {"$wt run data/flume2d/", "30 s of SPH (tests/cli/test_cli_resume runs the case)"},
    {"$wt run data/decay/decay_ci.xml", "2 min of SPH (its recorded output is read next)"},
    {"-o moored ", "6.8 M particles, 100 s"},
};

int run_sh(const fs::path& dir, const std::string& script, std::string& err) {
  std::ofstream(dir / "line.sh") << script << '\n';
  const std::string cmd = "cd '" + dir.string() + "' && sh line.sh >out.txt 2>err.txt </dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream e(dir / "err.txt");
  std::stringstream ss;
  ss << e.rdbuf();
  err = ss.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

TEST(CliTour, EveryFileTheTourNamesIsBundled) {
  static const std::regex path(R"((data/[A-Za-z0-9_./-]+))");
  int checked = 0;
  for (const auto& line : tour_lines())
    for (std::sregex_iterator it(line.begin(), line.end(), path), end; it != end; ++it) {
      const std::string p = (*it)[1];
      EXPECT_TRUE(fs::exists(kSource / p)) << p << " (in: " << line << ")";
      ++checked;
    }
  EXPECT_GT(checked, 10);
}

TEST(CliTour, EveryShortLineRunsFromAFreshFolder) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("wavetank-tour-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_directory_symlink(kSource / "data", dir / "data");
  std::string vars = std::string("wt='") + WAVETANK_EXE + "'\n";
  int ran = 0;
  for (const auto& line : tour_lines()) {
    if (std::regex_match(line, std::regex(R"(^\w+=\S+$)"))) {
      if (line.rfind("wt=", 0) != 0) vars += line + "\n";  // wt is the built executable
      continue;
    }
    bool skip = false;
    for (const auto& [pattern, why] : kNotRun)
      skip = skip || line.find(pattern) != std::string::npos;
#ifndef WAVETANK_HAVE_TRACKING
    skip = skip || line.find("$wt track") == 0 || line.find("$wt synth-video") == 0 ||
           line.find("traj.csv") != std::string::npos;  // the analyses of track's output
#endif
    if (skip) continue;
    std::string err;
    EXPECT_EQ(run_sh(dir, vars + line, err), 0) << line << "\n" << err;
    ++ran;
  }
  EXPECT_GE(ran, 12);
  fs::remove_all(dir);
}
