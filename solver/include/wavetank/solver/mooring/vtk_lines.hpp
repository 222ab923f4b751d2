// ParaView output of the mooring lines: one VTK XML PolyData file (.vtp, ASCII) per output
// time with every line as a polyline through its nodes, the segments' axial force and strain
// as cell data, and a ParaView collection (.pvd) that lists the files with their physical
// times (VTK file formats, "VTK XML Formats" and "ParaView Data (PVD)", Kitware).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "wavetank/solver/mooring/mooring_system.hpp"

namespace wavetank::solver::mooring {

/// Writes the lines of `m` at time t [s] as one VTK XML PolyData file `file` (the layout
/// below). Throws std::runtime_error naming the file if the write fails.
void write_lines_vtp(const std::filesystem::path& file, double t, const MooringSystem& m);

/// The lines of a system at a series of times: DIR/STEM_NNNN.vtp and DIR/STEM.pvd.
///
/// Each .vtp holds the nodes of every line as points (in line order, anchor to fairlead) and
/// each segment as a polyline cell of two points, so that ParaView colours every segment by
/// its own values; cell data: `tension` [N] the segment's axial force |EA strain + BA strain rate|
/// (MoorDyn's segment tension, 0 on a broken line), `strain` [-] (l_s - l)/l, `line` [-] the line's
/// index and `broken` [-] 1 on a broken line; point data `node` [-] the node's index in its line.
class LineVtkSeries {
 public:
  /// Creates DIR if needed. Throws std::runtime_error if it cannot.
  LineVtkSeries(std::filesystem::path dir, std::string stem = "moorings");
  /// Writes the lines at time t [s] as the next file and rewrites the .pvd with every file so
  /// far. Throws std::runtime_error naming the file if a write fails.
  void write(double t, const MooringSystem& m);
  const std::vector<std::filesystem::path>& files() const { return files_; }
  std::filesystem::path collection() const { return dir_ / (stem_ + ".pvd"); }

 private:
  std::filesystem::path dir_;
  std::string stem_;
  std::vector<std::filesystem::path> files_;
  std::vector<double> times_;
};

}  // namespace wavetank::solver::mooring
