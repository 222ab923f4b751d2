// Report writer: gnuplot figures (CSV + script + SVG + PNG) and a self-contained HTML page.
#include "wavetank/analysis/report.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>

namespace wavetank::analysis {

namespace fs = std::filesystem;

std::string default_gnuplot() {
#ifdef WAVETANK_GNUPLOT_EXECUTABLE
  return WAVETANK_GNUPLOT_EXECUTABLE;
#else
  return "";
#endif
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

namespace {
std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

/// A gnuplot single-quoted string.
std::string gp_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
  return o + "'";
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The <svg ...>...</svg> element of a gnuplot SVG file (no XML prolog or doctype).
std::string svg_element(const fs::path& p) {
  const std::string s = read_file(p);
  const auto b = s.find("<svg");
  const auto e = s.rfind("</svg>");
  if (b == std::string::npos || e == std::string::npos)
    throw std::runtime_error("report: '" + p.string() + "' holds no <svg> element");
  return s.substr(b, e + 6 - b);
}
}  // namespace

FigureFiles render_figure(const Figure& fig, const fs::path& dir, const std::string& gnuplot) {
  if (fig.name.empty() ||
      fig.name.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos)
    throw std::invalid_argument("figure name '" + fig.name + "': use letters, digits, '_' and '-'");
  if (fig.curves.empty()) throw std::invalid_argument("figure '" + fig.name + "' has no curve");
  std::size_t rows = 0;
  for (const auto& c : fig.curves) {
    if (c.x.size() != c.y.size())
      throw std::invalid_argument("figure '" + fig.name + "', curve '" + c.label +
                                  "': " + std::to_string(c.x.size()) + " x for " +
                                  std::to_string(c.y.size()) + " y");
    rows = std::max(rows, c.x.size());
    if (!c.color.empty() &&
        (c.color.size() != 7 || c.color[0] != '#' ||
         c.color.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos))
      throw std::invalid_argument("figure '" + fig.name + "', curve '" + c.label + "': colour '" +
                                  c.color + "' is not #rrggbb");
    if (c.dash < 1 || c.dash > 5)
      throw std::invalid_argument("figure '" + fig.name + "', curve '" + c.label + "': dash type " +
                                  std::to_string(c.dash) + " is not 1 to 5");
  }
  if (gnuplot.empty())
    throw std::runtime_error(
        "report: no gnuplot executable (install gnuplot-nox, or give its path)");
  fs::create_directories(dir);
  FigureFiles f{dir / (fig.name + ".csv"), dir / (fig.name + ".gp"), dir / (fig.name + ".svg"),
                dir / (fig.name + ".png")};
  {
    std::ofstream csv(f.csv);
    if (!csv) throw std::runtime_error("report: cannot write '" + f.csv.string() + "'");
    csv.precision(10);
    for (std::size_t c = 0; c < fig.curves.size(); ++c) {
      if (c) csv << ',';
      csv << csv_cell(fig.xlabel + " (" + fig.curves[c].label + ")") << ','
          << csv_cell(fig.ylabel + " (" + fig.curves[c].label + ")");
    }
    csv << '\n';
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < fig.curves.size(); ++c) {
        if (c) csv << ',';
        if (r < fig.curves[c].x.size())
          csv << fig.curves[c].x[r] << ',' << fig.curves[c].y[r];
        else
          csv << ',';
      }
      csv << '\n';
    }
  }
  {
    std::ofstream gp(f.script);
    if (!gp) throw std::runtime_error("report: cannot write '" + f.script.string() + "'");
    gp << "# Re-draw with: gnuplot " << fig.name << ".gp (in this folder)\n"
       << "set datafile separator comma\nset datafile columnheaders\n"
       << "set title " << gp_quote(fig.title) << " noenhanced\n"
       << "set xlabel " << gp_quote(fig.xlabel) << " noenhanced\n"
       << "set ylabel " << gp_quote(fig.ylabel)
       << " noenhanced\n"
       // The key inside the axes (opaque, so that it hides no curve behind it): the plot keeps
       // the figure's full width.
       << "set grid\nset key inside right top opaque box noenhanced samplen 2\n"
       // Headroom above the data for the key's lines, so that it covers none of the curves.
       << fmt::format("set offsets 0, 0, graph {:.2f}, 0\n",
                      0.06 + 0.075 * static_cast<double>(fig.curves.size()))
       << (fig.logy ? "set logscale y\nset format y '%.0e'\n" : "")
       << fmt::format("set terminal svg size {},{} dynamic font 'sans,12' background '#ffffff'\n",
                      fig.width, fig.height)
       << "set output " << gp_quote(fig.name + ".svg") << "\nplot ";
    for (std::size_t c = 0; c < fig.curves.size(); ++c) {
      if (c) gp << ", \\\n     ";
      gp << (c ? "''" : gp_quote(fig.name + ".csv"))
         << fmt::format(" using {}:{}", 2 * c + 1, 2 * c + 2) << " with " << fig.curves[c].style
         << " lw 1.5";
      if (!fig.curves[c].color.empty()) gp << " lc rgb " << gp_quote(fig.curves[c].color);
      if (fig.curves[c].dash != 1) gp << " dt " << fig.curves[c].dash;
      gp << " title " << gp_quote(fig.curves[c].label);
    }
    gp << "\n"
       << fmt::format("set terminal pngcairo size {},{} font 'sans,10' background '#ffffff'\n",
                      fig.width, fig.height)
       << "set output " << gp_quote(fig.name + ".png") << "\nreplot\nunset output\n";
  }
  const fs::path log = dir / (fig.name + ".log");
  const std::string cmd = "cd " + shell_quote(dir.string()) + " && " + shell_quote(gnuplot) + " " +
                          shell_quote(fig.name + ".gp") + " > " +
                          shell_quote(log.filename().string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0 || !fs::exists(f.svg) || !fs::exists(f.png)) {
    throw std::runtime_error("report: gnuplot ('" + gnuplot + "') failed on '" + f.script.string() +
                             "' (status " + std::to_string(rc) + "): " + read_file(log));
  }
  return f;
}

Report& Report::add_section(std::string heading, std::string text) {
  blocks_.emplace_back(Heading{std::move(heading)});
  if (!text.empty()) blocks_.emplace_back(Paragraph{std::move(text)});
  return *this;
}
Report& Report::add_paragraph(std::string text) {
  blocks_.emplace_back(Paragraph{std::move(text)});
  return *this;
}
Report& Report::add_figure(Figure fig) {
  blocks_.emplace_back(std::move(fig));
  return *this;
}
Report& Report::add_table(Table table) {
  blocks_.emplace_back(std::move(table));
  return *this;
}
Report& Report::add_list(std::vector<std::string> items) {
  blocks_.emplace_back(List{std::move(items)});
  return *this;
}

WrittenReport Report::write(const fs::path& dir, const ReportOptions& options) const {
  WrittenReport out;
  fs::create_directories(dir / "figures");
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << html_escape(title_) << "</title>\n<style>\n"
    << "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}\n"
    << "figure{margin:1.5em 0}figure svg{width:100%;height:auto;display:block}\n"
    << "figcaption{font-size:.9em;color:#555}\n"
    << ".table{overflow-x:auto;max-width:100%}table{border-collapse:collapse;margin:1em 0;"
       "font-size:.9em}\n"
    << "td,th{border:1px solid #bbb;padding:.2em .45em;text-align:right}th{background:#eee}\n"
    << "td:first-child{text-align:left}\n"
    << "caption{text-align:left;font-weight:bold;padding:.3em 0}\n</style>\n</head>\n<body>\n<h1>"
    << html_escape(title_) << "</h1>\n";
  for (const auto& b : blocks_) {
    if (const auto* hd = std::get_if<Heading>(&b)) {
      h << "<h2>" << html_escape(hd->text) << "</h2>\n";
    } else if (const auto* p = std::get_if<Paragraph>(&b)) {
      h << "<p>" << html_escape(p->text) << "</p>\n";
    } else if (const auto* l = std::get_if<List>(&b)) {
      h << "<ul>\n";
      for (const auto& i : l->items) h << "<li>" << html_escape(i) << "</li>\n";
      h << "</ul>\n";
    } else if (const auto* t = std::get_if<Table>(&b)) {
      h << "<div class=\"table\"><table>\n<caption>" << html_escape(t->caption)
        << "</caption>\n<tr>";
      for (const auto& c : t->header) h << "<th>" << html_escape(c) << "</th>";
      h << "</tr>\n";
      for (const auto& r : t->rows) {
        h << "<tr>";
        for (const auto& c : r) h << "<td>" << html_escape(c) << "</td>";
        h << "</tr>\n";
      }
      h << "</table></div>\n";
    } else if (const auto* f = std::get_if<Figure>(&b)) {
      const FigureFiles ff = render_figure(*f, dir / "figures", options.gnuplot);
      out.figures.push_back(ff);
      const std::string n = html_escape(f->name);
      h << "<figure id=\"fig-" << n << "\">\n"
        << svg_element(ff.svg) << "\n<figcaption>" << html_escape(f->title)
        << " &mdash; <a href=\"figures/" << n << ".png\">PNG</a> &middot; "
        << "<a href=\"figures/" << n << ".csv\">data</a> &middot; <a href=\"figures/" << n
        << ".gp\">gnuplot script</a></figcaption>\n</figure>\n";
    }
  }
  h << "</body>\n</html>\n";
  out.html = dir / "index.html";
  std::ofstream html(out.html);
  if (!html) throw std::runtime_error("report: cannot write '" + out.html.string() + "'");
  html << h.str();
  return out;
}

}  // namespace wavetank::analysis
