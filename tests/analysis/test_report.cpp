// The report writer: figure files (CSV, script, SVG, PNG) beside a self-contained HTML page,
// and the page opened in headless Chromium: the screenshot shows the plotted curves (coloured
// pixels), which a page without figures does not. Skips cleanly without gnuplot or Chromium.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "png_decode.hpp"
#include "wavetank/analysis/report.hpp"

namespace an = wavetank::analysis;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("wavetank_test_report_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string chromium() {
  if (const char* c = std::getenv("WAVETANK_CHROMIUM")) return c;
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(c)) return c;
  return "";
}

an::Report sample_report(bool with_figures) {
  an::Report r("Sample report");
  r.add_section("Free surface", "A 0.9 s wave & its spectrum <checked>.");
  if (with_figures) {
    an::Figure f{"eta", "Free surface at the gauge", "t [s]", "eta [m]", {}};
    an::Curve a{"measured", {}, {}}, b{"theory", {}, {}};
    for (int i = 0; i <= 400; ++i) {
      const double t = i * 0.01;
      a.x.push_back(t);
      a.y.push_back(0.013 * std::cos(2 * M_PI * t / 0.9));
      if (i % 4 == 0) {
        b.x.push_back(t);
        b.y.push_back(0.012 * std::cos(2 * M_PI * t / 0.9 - 0.2));
      }
    }
    f.add(a).add(b);
    r.add_figure(f);
    an::Figure s{"psd",
                 "Spectrum",
                 "f [Hz]",
                 "S [m^2/Hz]",
                 {{"psd", {0.5, 1.0, 1.1, 1.5}, {1e-6, 1e-3, 2e-4, 1e-7}, "linespoints"}}};
    s.logy = true;
    r.add_figure(s);
  }
  r.add_table({"Results", {"quantity", "value"}, {{"H [m]", "0.026"}, {"T [s]", "0.9"}}});
  r.add_list({"note one", "note two"});
  return r;
}

/// Screenshot of `html` by headless Chromium; returns the PNG path.
fs::path screenshot(const fs::path& html, const fs::path& dir) {
  const fs::path shot = dir / "shot.png";
  const fs::path profile = dir / "profile";
  const std::string cmd =
      "timeout 120 " + chromium() +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --user-data-dir=" +
      profile.string() + " --screenshot=" + shot.string() + " --window-size=1000,1800 file://" +
      fs::absolute(html).string() + " > " + (dir / "chromium.log").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << slurp(dir / "chromium.log");
  return shot;
}
}  // namespace

TEST(Report, FiguresBesideSelfContainedPage) {
  const std::string gp = an::default_gnuplot();
  if (gp.empty()) GTEST_SKIP() << "gnuplot not found at configure time";
  const auto dir = fresh_dir("files");
  const auto w = sample_report(true).write(dir, {gp});
  ASSERT_EQ(w.figures.size(), 2u);
  for (const auto& f : w.figures) {
    for (const auto& p : {f.csv, f.script, f.svg, f.png}) EXPECT_TRUE(fs::exists(p)) << p;
    // The PNG gnuplot drew is not blank: the curves are coloured.
    EXPECT_GT(wavetank::test::coloured_pixels(wavetank::test::read_png(f.png.string())), 200u)
        << f.png;
  }
  // The data CSV has a header naming quantity, unit and curve, and one row per sample.
  const std::string csv = slurp(w.figures[0].csv);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t [s] (measured),eta [m] (measured),t [s] (theory),eta [m] (theory)");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 402);
  const std::string html = slurp(w.html);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);  // SVG inlined without its prolog
  std::size_t svgs = 0;
  for (auto p = html.find("<svg"); p != std::string::npos; p = html.find("<svg", p + 1)) ++svgs;
  EXPECT_EQ(svgs, 2u);
  EXPECT_NE(html.find("&amp; its spectrum &lt;checked&gt;"), std::string::npos);  // escaped text
  EXPECT_EQ(html.find("src="), std::string::npos);  // nothing to fetch: self-contained
  // The script re-draws the figure by itself.
  fs::remove(w.figures[0].svg);
  const std::string redraw =
      "cd " + w.figures[0].script.parent_path().string() + " && " + gp + " eta.gp";
  EXPECT_EQ(std::system(redraw.c_str()), 0);
  EXPECT_TRUE(fs::exists(w.figures[0].svg));
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(Report, RendersInHeadlessChromium) {
  const std::string gp = an::default_gnuplot();
  if (gp.empty()) GTEST_SKIP() << "gnuplot not found at configure time";
  if (chromium().empty())
    GTEST_SKIP() << "chromium not installed (scripts/install-deps.sh installs it)";
  const auto dir = fresh_dir("chromium");
  const auto with = sample_report(true).write(dir / "with", {gp});
  const auto without = sample_report(false).write(dir / "without", {gp});
  const auto shot = wavetank::test::read_png(screenshot(with.html, dir / "with").string());
  EXPECT_EQ(shot.width, 1000u);
  const std::size_t coloured = wavetank::test::coloured_pixels(shot);
  // Control: the same page without figures has (almost) no coloured pixels.
  const auto control = wavetank::test::read_png(screenshot(without.html, dir / "without").string());
  const std::size_t background = wavetank::test::coloured_pixels(control);
  EXPECT_GT(coloured, 2000u) << "the figures did not render";
  EXPECT_LT(background, 200u);
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(Report, BadInputsAreErrors) {
  an::Figure f{"bad name", "t", "x", "y", {{"c", {1, 2}, {1, 2}, "lines"}}};
  EXPECT_THROW(an::render_figure(f, fs::temp_directory_path(), "gnuplot"), std::invalid_argument);
  f.name = "ok";
  f.curves[0].y.pop_back();
  EXPECT_THROW(an::render_figure(f, fs::temp_directory_path(), "gnuplot"), std::invalid_argument);
  f.curves[0].y.push_back(2);
  EXPECT_THROW(an::render_figure(f, fs::temp_directory_path() / "wt_nognuplot", ""),
               std::runtime_error);
  EXPECT_THROW(
      an::render_figure(f, fs::temp_directory_path() / "wt_nognuplot", "/nonexistent/gnuplot"),
      std::runtime_error);
}

TEST(Report, CurveColoursAndDashesReachTheSvg) {
  if (an::default_gnuplot().empty()) GTEST_SKIP() << "no gnuplot";
  const auto dir = fresh_dir("colours");
  an::Figure f{"col", "Colours", "t [s]", "x [m]", {}};
  an::Curve a{"blue", {0, 1, 2}, {0, 1, 0}}, b{"vermillion dashed", {0, 1, 2}, {1, 0, 1}};
  a.color = "#0072B2";
  b.color = "#D55E00";
  b.dash = 2;
  f.add(a).add(b);
  const auto files = an::render_figure(f, dir, an::default_gnuplot());
  // gnuplot writes each curve's stroke as rgb(R, G, B) in the SVG: 0x0072B2 = (0, 114, 178),
  // 0xD55E00 = (213, 94, 0).
  const std::string svg = slurp(files.svg);
  EXPECT_NE(svg.find("rgb(  0, 114, 178)"), std::string::npos);
  EXPECT_NE(svg.find("rgb(213,  94,   0)"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  a.color = "blue";
  an::Figure g{"bad", "t", "x", "y", {a}};
  EXPECT_THROW(an::render_figure(g, dir, an::default_gnuplot()), std::invalid_argument);
  g.curves[0].color = "#00FF00";
  g.curves[0].dash = 9;
  EXPECT_THROW(an::render_figure(g, dir, an::default_gnuplot()), std::invalid_argument);
}
