// ParaView output of the lines read back with pugixml: the collection's physical times and
// files, and in each .vtp the nodes, one two-point polyline per segment and the segment
// tension and strain of the state written (against the line's own segment forces and the
// geometry of its nodes).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "helpers.hpp"
#include "wavetank/solver/mooring/vtk_lines.hpp"

namespace {

using namespace mooring_test;
namespace fs = std::filesystem;

std::vector<double> numbers(const pugi::xml_node& array) {
  std::istringstream is(array.text().get());
  std::vector<double> v;
  for (double x; is >> x;) v.push_back(x);
  return v;
}

pugi::xml_node array_named(const pugi::xml_node& parent, const std::string& name) {
  for (const pugi::xml_node a : parent.children("DataArray"))
    if (name == a.attribute("Name").value()) return a;
  return {};
}

TEST(MooringVtk, CollectionListsTheTimesAndEachFileTheSegmentsTensions) {
  // Two lines on one body: a taut one and a hanging one.
  mr::MooringConfig c =
      single_line(deep_env(), neutral_line(100.0, 1.0, 4), {0, 0, 0}, {1.02, 0.0, 0.0});
  mr::LineConfig hanging = c.lines[0];
  hanging.name = "line 1";
  hanging.props.segments = 6;
  hanging.props.mass_per_length *= 2.0;
  hanging.anchor = {0.0, 1.0, 0.0};
  hanging.fairlead = {0.8, 1.0, 0.0};
  c.lines.push_back(hanging);
  c.bodies[0].centre = {1.02, 0.0, 0.0};
  mr::MooringSystem sys(c);
  sys.relax();
  const fs::path dir = fs::path(::testing::TempDir()) / "mooring_vtk_test";
  fs::remove_all(dir);
  mr::LineVtkSeries vtk(dir);
  const std::vector<double> times{0.0, 0.25, 0.5};
  std::vector<std::vector<double>> written;  // per time: every segment's |T + C|
  for (double t : times) {
    if (t > 0.0) sys.step(t - 0.25, 0.25, rest_pose(c));
    std::vector<double> seg;
    for (std::size_t i = 0; i < sys.line_count(); ++i)
      for (double f : sys.line(i).segment_force()) seg.push_back(std::abs(f));
    written.push_back(seg);
    vtk.write(t, sys);
  }

  pugi::xml_document pvd;
  ASSERT_TRUE(pvd.load_file(vtk.collection().c_str()));
  const pugi::xml_node coll = pvd.child("VTKFile").child("Collection");
  EXPECT_STREQ(pvd.child("VTKFile").attribute("type").value(), "Collection");
  std::size_t k = 0;
  for (const pugi::xml_node d : coll.children("DataSet")) {
    ASSERT_LT(k, times.size());
    EXPECT_NEAR(d.attribute("timestep").as_double(-1.0), times[k], 1e-15);
    const fs::path file = dir / d.attribute("file").value();
    pugi::xml_document vtp;
    ASSERT_TRUE(vtp.load_file(file.c_str())) << file;
    const pugi::xml_node poly = vtp.child("VTKFile").child("PolyData");
    EXPECT_STREQ(vtp.child("VTKFile").attribute("type").value(), "PolyData");
    const auto tv = numbers(array_named(poly.child("FieldData"), "TimeValue"));
    ASSERT_EQ(tv.size(), 1u);
    EXPECT_NEAR(tv[0], times[k], 1e-12);
    const pugi::xml_node piece = poly.child("Piece");
    EXPECT_EQ(piece.attribute("NumberOfPoints").as_int(), 5 + 7);
    EXPECT_EQ(piece.attribute("NumberOfLines").as_int(), 4 + 6);
    const auto pts = numbers(array_named(piece.child("Points"), "Points"));
    ASSERT_EQ(pts.size(), 3u * 12u);
    const auto conn = numbers(array_named(piece.child("Lines"), "connectivity"));
    const auto offs = numbers(array_named(piece.child("Lines"), "offsets"));
    ASSERT_EQ(conn.size(), 20u);
    ASSERT_EQ(offs.size(), 10u);
    const pugi::xml_node cells = piece.child("CellData");
    const auto ten = numbers(array_named(cells, "tension"));
    const auto strain = numbers(array_named(cells, "strain"));
    const auto line = numbers(array_named(cells, "line"));
    ASSERT_EQ(ten.size(), 10u);
    ASSERT_EQ(strain.size(), 10u);
    ASSERT_EQ(line.size(), 10u);
    for (std::size_t s = 0; s < 10; ++s) {
      EXPECT_NEAR(ten[s], written[k][s], 1e-9 * (1.0 + written[k][s]));
      EXPECT_NEAR(offs[s], 2.0 * double(s + 1), 0.0);
      // The strain from the points the cell joins, and the line it belongs to.
      const auto a = std::size_t(conn[2 * s]), b = std::size_t(conn[2 * s + 1]);
      const double ls = std::hypot(pts[3 * b] - pts[3 * a], pts[3 * b + 1] - pts[3 * a + 1],
                                   pts[3 * b + 2] - pts[3 * a + 2]);
      const double l = s < 4 ? 0.25 : 1.0 / 6.0;
      EXPECT_NEAR(strain[s], (ls - l) / l, 1e-8);
      EXPECT_NEAR(line[s], s < 4 ? 0.0 : 1.0, 0.0);
    }
    // The taut line's strain is the imposed 2 %.
    EXPECT_NEAR(strain[0], 0.02, 1e-6);
    ++k;
  }
  EXPECT_EQ(k, times.size());
  fs::remove_all(dir);
}

}  // namespace
