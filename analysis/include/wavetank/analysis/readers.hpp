// Readers of time-series files into TimeSeries: generic CSV, DualSPHysics outputs and the
// wavemaker acquisition .dat. Every malformed input (ragged row, non-numeric cell, time not
// increasing, NaN/inf, empty file) is a std::runtime_error "FILE:LINE:COLUMN: what", never a
// silently skipped row. Formats are documented in docs/analysis.md; samples in
// tests/data/analysis/.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "wavetank/analysis/series.hpp"

namespace wavetank::analysis {

/// Options of the generic CSV reader.
struct CsvOptions {
  char delimiter = 0;  ///< ',', ';' or '\t'; 0 = detected from the header line
  /// Time column by name or zero-based index; empty = a column named "time" or "t" (any case,
  /// unit stripped), else the first column.
  std::string time_column;
  /// Channels to keep, by name or zero-based column index; empty = every other column.
  std::vector<std::string> columns;
  enum class UnitsRow { detect, present, absent };
  /// A second header line with one unit per column: detected when every cell of the line after
  /// the header is non-numeric.
  UnitsRow units_row = UnitsRow::detect;
  double time_scale = 1.0;  ///< multiplies the time column to give seconds (e.g. 1e-3 for ms)
  /// ',' is the decimal mark (spreadsheets of Spanish or German locale); the delimiter must
  /// then be ';' or a tab.
  bool decimal_comma = false;
};

/// Reads a delimited text file with one header line ("name" or "name [unit]" cells). Lines
/// whose first non-blank character is '#' are comments, skipped wherever they are. Columns
/// that are not read (neither the time nor an asked-for channel) may hold text (a tracker's
/// status and method); with no columns asked for, a column whose first row is text is left
/// out, with a note.
TimeSeries read_csv(const std::string& path, const CsvOptions& options = {});
/// The same from text in memory; `name` is used in messages.
TimeSeries read_csv_text(const std::string& name, const std::string& text,
                         const CsvOptions& options = {});

/// The DualSPHysics output files this reader knows (see docs/analysis.md for each layout).
enum class DsphKind {
  detect,                 ///< from the header
  measuretool_elevation,  ///< MeasureTool -elevation: 3 PosX/PosY/PosZ lines, Part;Time
                          ///< [s];Elevation_i [m]
  measuretool_velocity,   ///< MeasureTool -vars:vel: Pos lines, Part;Time [s];Vel_i.x [m/s]...
  gauge_swl,         ///< GaugesSWL_<name>.csv: time [s];swlx [m];swly [m];swlz [m];pos0...;pos2...
  gauge_vel,         ///< GaugesVel_<name>.csv: time [s];velx [m/s];vely;velz;posx;posy;posz
  gauge_maxz,        ///< GaugesMaxZ_<name>.csv: time [s];zmax [m];posx;posy;posz
  floating_info,     ///< FloatingInfo: Part;Time [s];Fvel.x [m/s];...;Center.x [m];...
  chrono_exchange,   ///< ChronoExchange_mkbound_<mk>.csv: nstep;time [s];dt [s];predictor;...
  moordyn_tension,   ///< MoorDynPlus_tension.csv: time [s];dt [s];Anchor_L0 [N];Fairlead_L0 [N]...
  generic_semicolon  ///< any other ';' table with a time [s] column
};

/// Name of a kind ("measuretool_elevation", ...).
std::string to_string(DsphKind kind);

/// Reads a DualSPHysics CSV output. Columns of bookkeeping (Part, nstep, dt, predictor) are not
/// channels; MeasureTool point positions go to Channel::position. The no-data sentinel
/// -3.40282e+38 is an error naming the line and column.
TimeSeries read_dualsphysics(const std::string& path, DsphKind kind = DsphKind::detect);
TimeSeries read_dualsphysics_text(const std::string& name, const std::string& text,
                                  DsphKind kind = DsphKind::detect);

/// One column of a wavemaker .dat: which whitespace-separated field and what it is.
struct DatColumn {
  std::size_t index = 0;  ///< zero-based field number
  std::string name;       ///< channel name ("paddle", "eta")
  std::string unit;       ///< unit of the file's numbers ("m", "cm", "V")
  double scale = 1.0;     ///< multiplies the value (e.g. 0.01 for cm -> m; then give unit "m")
};

/// Options of the wavemaker acquisition .dat reader.
struct DatOptions {
  std::size_t time_index = 0;      ///< zero-based field of the time
  double time_scale = 1.0;         ///< multiplies the time field to give seconds
  std::vector<DatColumn> columns;  ///< the explicit mapping; must not be empty
  enum class Decimal { detect, point, comma };
  /// Decimal mark: detect = comma when a data field holds a ',' and none holds a '.'.
  Decimal decimal = Decimal::detect;
};

/// Reads the wavemaker acquisition .dat: whitespace-separated numbers, optional header lines
/// before the first numeric line (reported in notes), then every line a data row.
TimeSeries read_wavemaker_dat(const std::string& path, const DatOptions& options);
TimeSeries read_wavemaker_dat_text(const std::string& name, const std::string& text,
                                   const DatOptions& options);

/// Parses "time=0,paddle=1:m,eta=2:cm*0.01" into DatOptions (field=index[:unit][*scale]); the
/// key "time" sets the time field. Throws std::invalid_argument naming the bad item.
DatOptions parse_dat_mapping(const std::string& text);

/// Format chosen by read_series.
enum class FileFormat { detect, csv, dualsphysics, dat };

/// Reads any of the above: detect = .dat by extension, DualSPHysics by its header, else CSV.
TimeSeries read_series(const std::string& path, FileFormat format = FileFormat::detect,
                       const CsvOptions& csv = {}, const DatOptions& dat = {});

}  // namespace wavetank::analysis
