// Reports: figures drawn by gnuplot (SVG and PNG, each with its data CSV and .gp script beside
// it so it can be re-drawn) and one self-contained HTML page with the SVGs inlined.
//
//   Report{"Reflection"}.add_section("Result", "K_R = 0.05").add_figure(fig).add_table(t)
//       .write("out/report", {.gnuplot = default_gnuplot()});
//
// The library runs gnuplot as a child process (its output goes to NAME.log beside the figure);
// it prints nothing itself.
#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace wavetank::analysis {

/// One plotted curve.
struct Curve {
  Curve() = default;
  Curve(std::string label_, std::vector<double> x_, std::vector<double> y_,
        std::string style_ = "lines")
      : label(std::move(label_)), x(std::move(x_)), y(std::move(y_)), style(std::move(style_)) {}
  std::string label;            ///< legend entry
  std::vector<double> x, y;     ///< same length
  std::string style = "lines";  ///< gnuplot style: "lines", "points", "linespoints", "impulses"
  /// Colour "#rrggbb", or "" for gnuplot's next colour. A report that draws the same kind of
  /// record in several figures gives it one colour everywhere (the pipeline's roles).
  std::string color;
  int dash = 1;  ///< gnuplot dash type: 1 solid, 2 dashed, 3 short dashes, 4 dot-dash
};

/// One figure: axes with labels naming quantity and unit, and curves.
struct Figure {
  std::string name;  ///< file stem: letters, digits, '_' and '-' only
  std::string title;
  std::string xlabel;  ///< e.g. "t [s]"
  std::string ylabel;  ///< e.g. "eta [m]"
  std::vector<Curve> curves;
  bool logy = false;  ///< logarithmic y axis
  int width = 900;    ///< [px]
  int height = 420;   ///< [px]
  Figure& add(Curve c) {
    curves.push_back(std::move(c));
    return *this;
  }
};

/// A table of text cells (numbers already formatted by the caller).
struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct ReportOptions {
  std::string gnuplot;  ///< path of the gnuplot executable (see default_gnuplot())
};

/// Path of gnuplot found at configure time (CMake's GNUPLOT_EXECUTABLE), or "" when none.
std::string default_gnuplot();

/// The files of one rendered figure.
struct FigureFiles {
  std::filesystem::path csv, script, svg, png;
};

/// Writes NAME.csv (columns "xlabel (label),ylabel (label)" per curve), NAME.gp and runs
/// gnuplot in `dir` to make NAME.svg and NAME.png. Throws std::runtime_error naming gnuplot and
/// its log when it fails, std::invalid_argument for a bad name or curve.
FigureFiles render_figure(const Figure& fig, const std::filesystem::path& dir,
                          const std::string& gnuplot);

/// What Report::write produced.
struct WrittenReport {
  std::filesystem::path html;
  std::vector<FigureFiles> figures;
};

class Report {
 public:
  explicit Report(std::string title) : title_(std::move(title)) {}
  /// A new section: a heading and an optional paragraph (plain text, escaped).
  Report& add_section(std::string heading, std::string text = "");
  Report& add_paragraph(std::string text);
  Report& add_figure(Figure fig);
  Report& add_table(Table table);
  /// A list of notes (warnings, validity checks), one bullet each.
  Report& add_list(std::vector<std::string> items);
  /// Writes DIR/index.html and DIR/figures/<name>.{csv,gp,svg,png}.
  WrittenReport write(const std::filesystem::path& dir, const ReportOptions& options) const;

 private:
  struct Heading {
    std::string text;
  };
  struct Paragraph {
    std::string text;
  };
  struct List {
    std::vector<std::string> items;
  };
  using Block = std::variant<Heading, Paragraph, Figure, Table, List>;
  std::string title_;
  std::vector<Block> blocks_;
};

/// HTML-escapes &, <, >, ".
std::string html_escape(const std::string& s);

}  // namespace wavetank::analysis
