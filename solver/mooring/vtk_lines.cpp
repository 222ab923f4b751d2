// LineVtkSeries (vtk_lines.hpp): the lines as VTK XML PolyData and a ParaView collection.
#include "wavetank/solver/mooring/vtk_lines.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <pugixml.hpp>

#include "vec3.hpp"

namespace wavetank::solver::mooring {

using namespace detail;

namespace {

// An ASCII DataArray with `values` separated by spaces.
template <class T>
void data_array(pugi::xml_node parent, const char* type, const char* name, int components,
                const std::vector<T>& values) {
  pugi::xml_node a = parent.append_child("DataArray");
  a.append_attribute("type") = type;
  a.append_attribute("Name") = name;
  if (components > 1) a.append_attribute("NumberOfComponents") = components;
  a.append_attribute("format") = "ascii";
  std::ostringstream os;
  os.precision(10);
  for (std::size_t i = 0; i < values.size(); ++i) os << (i ? " " : "") << values[i];
  a.text() = os.str().c_str();
}

void save(const pugi::xml_document& doc, const std::filesystem::path& file) {
  if (!doc.save_file(file.c_str(), "  "))
    throw std::runtime_error(fmt::format("mooring VTK: cannot write {}", file.string()));
}

}  // namespace

LineVtkSeries::LineVtkSeries(std::filesystem::path dir, std::string stem)
    : dir_(std::move(dir)), stem_(std::move(stem)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("mooring VTK: cannot create {}: {}", dir_.string(), ec.message()));
}

void write_lines_vtp(const std::filesystem::path& file, double t, const MooringSystem& m) {
  std::vector<double> points, tension, strain;
  std::vector<int> line_id, broken, node, connectivity, offsets;
  int first = 0;
  for (std::size_t i = 0; i < m.line_count(); ++i) {
    const Line& line = m.line(i);
    const auto& r = line.positions();
    for (std::size_t k = 0; k < r.size(); ++k) {
      points.insert(points.end(), r[k].begin(), r[k].end());
      node.push_back(int(k));
    }
    const double l = line.segment_length();
    for (int s = 0; s < line.segments(); ++s) {
      connectivity.push_back(first + s);
      connectivity.push_back(first + s + 1);
      offsets.push_back(int(connectivity.size()));
      const double ls = norm(r[std::size_t(s) + 1] - r[std::size_t(s)]);
      tension.push_back(m.broken(i) ? 0.0 : std::abs(line.segment_force()[std::size_t(s)]));
      strain.push_back((ls - l) / l);
      line_id.push_back(int(i));
      broken.push_back(m.broken(i) ? 1 : 0);
    }
    first += int(r.size());
  }
  pugi::xml_document doc;
  pugi::xml_node vtk = doc.append_child("VTKFile");
  vtk.append_attribute("type") = "PolyData";
  vtk.append_attribute("version") = "0.1";
  vtk.append_attribute("byte_order") = "LittleEndian";
  pugi::xml_node poly = vtk.append_child("PolyData");
  // The time also inside the file (ParaView's TimeValue field), for a file opened alone.
  data_array(poly.append_child("FieldData"), "Float64", "TimeValue", 1, std::vector<double>{t});
  pugi::xml_node piece = poly.append_child("Piece");
  piece.append_attribute("NumberOfPoints") = int(points.size() / 3);
  piece.append_attribute("NumberOfVerts") = 0;
  piece.append_attribute("NumberOfLines") = int(offsets.size());
  piece.append_attribute("NumberOfStrips") = 0;
  piece.append_attribute("NumberOfPolys") = 0;
  data_array(piece.append_child("Points"), "Float64", "Points", 3, points);
  data_array(piece.append_child("PointData"), "Int32", "node", 1, node);
  pugi::xml_node cells = piece.append_child("CellData");
  data_array(cells, "Float64", "tension", 1, tension);
  data_array(cells, "Float64", "strain", 1, strain);
  data_array(cells, "Int32", "line", 1, line_id);
  data_array(cells, "Int32", "broken", 1, broken);
  pugi::xml_node lines = piece.append_child("Lines");
  data_array(lines, "Int32", "connectivity", 1, connectivity);
  data_array(lines, "Int32", "offsets", 1, offsets);
  save(doc, file);
}

void LineVtkSeries::write(double t, const MooringSystem& m) {
  const std::string name = fmt::format("{}_{:04d}.vtp", stem_, files_.size());
  write_lines_vtp(dir_ / name, t, m);
  files_.push_back(dir_ / name);
  times_.push_back(t);

  pugi::xml_document pvd;
  pugi::xml_node root = pvd.append_child("VTKFile");
  root.append_attribute("type") = "Collection";
  root.append_attribute("version") = "0.1";
  pugi::xml_node coll = root.append_child("Collection");
  for (std::size_t k = 0; k < files_.size(); ++k) {
    pugi::xml_node d = coll.append_child("DataSet");
    d.append_attribute("timestep") = times_[k];
    d.append_attribute("part") = 0;
    d.append_attribute("file") = files_[k].filename().c_str();
  }
  save(pvd, collection());
}

}  // namespace wavetank::solver::mooring
