// GenCase's particle placement: nodes of a Cartesian lattice of spacing dp anchored at the
// definition's pointmin (or <pointref>), limited to the definition's box; shapes mark nodes with
// a material code, later shapes overwriting earlier ones, and a fill floods void nodes.
// Placement rules (measured on GenCase v5.0.229's outputs, tests/solver/case/data/gencase;
// positions below are in lattice units r = (x - anchor) / dp, computed in double precision,
// and R(r) = floor(r + 1/2), the nearest node with halves rounded up, as GenCase does):
//  - a box [a, b] spans the nodes R(a)..R(b) on each axis: an edge exactly halfway between two
//    node rows takes the upper row on both ends; its "full" drawing is that span, "solid" the
//    nodes strictly inside it, "face" the nodes on its border;
//  - a line marks, along its dominant axis, every node whose cell the segment between its
//    rounded end points crosses (both rows where it passes between them, a 4-connected line
//    in 2D, which a 6-connected flood cannot cross); a face marks the nearest node along its
//    dominant axis (a digital "naive" plane); in 2D a face containing y is drawn as its line;
//  - a fill box [a, b] limits the flood to the nodes strictly inside R(a)..R(b).
// Private to the case reader.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "wavetank/solver/case/case.hpp"

namespace wavetank::solver::detail {

using IVec = std::array<std::int64_t, 3>;

/// Inclusive index box.
struct IBox {
  IVec lo{0, 0, 0}, hi{-1, -1, -1};
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
};
IBox unite(const IBox& a, const IBox& b);
IBox intersect(const IBox& a, const IBox& b);

// Primitive shapes in metres.
/// A box drawn with <boxfill>solid</boxfill>: its interior (draw mode solid), its border
/// (face) or both (full).
struct SolidBox {
  Vec3 lo, hi;
  bool interior = true;
  bool surface = true;
};
/// Faces of an axis-aligned box: bit 0 bottom (z min), 1 top, 2 left (x min), 3 right, 4 front
/// (y min), 5 back (y max).
struct BoxFaces {
  Vec3 lo, hi;
  unsigned faces = 0;
};
struct Triangle {
  Vec3 a, b, c;
};
/// One face of a wall drawn in consecutive layers one dp apart (<drawextrude> with <layers>
/// "0,-1,-2,..."): the same triangle offset along its normal per layer. Each layer marks its
/// nodes as a Triangle does; then, in each column along the triangle's dominant axis, the
/// nodes between the layers' nodes are marked too. A layer offset by one dp normal to a slope
/// moves by dp / cos(angle) along the column, so rounding each layer to the lattice alone
/// leaves a hole inside the wall now and then (every 0.4 m on the seed's 1:9.9 beach, where
/// the 3D flume at dp = 0.005 m lost fluid through the bottom).
struct TriangleStack {
  std::vector<Triangle> layers;
};
struct Segment {
  Vec3 a, b;
  /// 3D: drawn in every x-z plane of nodes R(y0)..R(y1) [m] (an extrusion along y), with the
  /// ends' x and z; none: the segment itself.
  std::optional<std::pair<double, double>> y_range = std::nullopt;
};
/// A planar polygon in the x-z plane (2D), filled.
struct FilledPolygonXZ {
  std::vector<Vec3> points;
  bool edges = true;  ///< also its edges drawn as lines (false: the nodes inside only)
  bool fill = true;   ///< the nodes inside (false: its edges only)
  /// fill: only the nodes strictly inside, none on an edge (a prism in draw mode solid: GenCase
  /// v5.0.229 gives 57 nodes for tests/solver/case/data/gencase/prism2d_beach_solid.xml).
  bool strict = false;
  /// 3D: drawn in every x-z plane of nodes R(y0)..R(y1) [m] (a prism along y); none: the plane
  /// of its first point.
  std::optional<std::pair<double, double>> y_range = std::nullopt;
  /// Parts left out with a y_range (<drawbeach mask>): 1 the plane at y0, 2 the one at y1,
  /// 4 << i the face of edge i (from point i to point i + 1).
  unsigned mask = 0;
};
/// Draw mode solid marks the nodes within the radius (interior), face the nodes within half a
/// dp of the surface (surface), full both.
struct Sphere {
  Vec3 centre;
  double radius = 0.0;
  bool interior = true;
  bool surface = false;
};
struct Cylinder {
  Vec3 a, b;
  double radius = 0.0;
  bool interior = true;
  bool surface = false;
  /// Parts left out (<drawcylinder mask>): 1 the cap at a, 2 the cap at b, 4 the tube; a
  /// masked cylinder is drawn as its other surfaces only, in every draw mode (GenCase v5.0.229).
  unsigned mask = 0;
};
/// A closed solid bounded by triangles (<drawprism> in 3D): draw mode solid marks the nodes
/// inside it (parity of the crossings of a ray along +z), face the nodes within 0.6 dp of a
/// bounding triangle, full both.
struct Polyhedron {
  std::vector<Triangle> faces;
  bool interior = true;
  bool surface = true;
  bool interior_void_only = false;  ///< the inside marks void nodes only (STL autofill)
};
/// The codes a redraw acts on: from[c] for code c (0: void).
using CodeMask = std::array<bool, 256>;
/// GenCase's <redraw> and <redrawbox>: every node whose code is in `from` takes the current
/// code; with a box, only the nodes strictly between the box's nearest nodes on each axis (y
/// aside in 2D), as GenCase v5.0.229 selects them (tests/solver/case/data/gencase).
struct Redraw {
  CodeMask from{};
  bool boxed = false;
  Vec3 lo{}, hi{};
};
/// GenCase's <redrawnear> and <redrawnearbox>: `times` rounds, each giving the current code to
/// every node in `target` with a neighbour (the 8 around it in 2D, 26 in 3D) in `border` at the
/// round's start, so a border of the current code grows a layer a round (GenCase v5.0.229);
/// with a box, only its nodes as Redraw's are targets.
struct RedrawNear {
  CodeMask target{}, border{};
  int times = 1;
  bool boxed = false;
  Vec3 lo{}, hi{};
};
/// One node: the nearest to the point (<drawpoint>).
struct Point {
  Vec3 p;
};
struct FillBox {
  Vec3 seed;
  Vec3 lo, hi;
};
using Shape = std::variant<SolidBox, BoxFaces, Triangle, TriangleStack, Segment, FilledPolygonXZ,
                           Sphere, Cylinder, FillBox, Point, Polyhedron, Redraw, RedrawNear>;

class Lattice {
 public:
  /// dp [m]; anchor: position of node (0,0,0) [m]; count: nodes per axis inside the
  /// definition's box (count[1] == 1 in 2D).
  Lattice(double dp, Vec3 anchor, IVec count, bool two_d);

  /// The nodes a shape may touch, clipped to the definition (conservative).
  IBox bounds(const Shape& s) const;
  /// Allocates storage for `box` (clipped to the definition); call once before draw().
  void allocate(const IBox& box);
  /// Marks the shape's nodes with `code` (1..255; 0 is void). For a fill, returns how many
  /// nodes were filled; -1 when its seed node is outside the box/definition or not void.
  std::int64_t draw(const Shape& s, std::uint8_t code);
  /// After every shape: a node of `code` in the bottom row of the fill's box with nothing drawn
  /// anywhere below it, i.e. fluid resting on nothing, the one nearest to the seed's column;
  /// nullopt when all of them stand on something. GenCase bounds the flood by the box and
  /// keeps such fluid; a shape drawn after the fill (its tank) may close it from below, so
  /// this is asked once everything is drawn. The flood stays inside the box, whose nodes are
  /// allocated anyway, so its cost is bounded by the box's.
  std::optional<IVec> resting_on_nothing(const FillBox& f, std::uint8_t code) const;
  /// A fill drawn after every other shape cannot be closed from below any more: its flood stops
  /// at the first node resting on nothing (the reader then refuses the case), so that a seed
  /// outside a large tank costs no more than the tank (12 s under the sanitizers for a 6 m box
  /// at dp 6 mm otherwise, a fuzzing timeout).
  void set_fill_stops_on_leak(bool on) { fill_stops_on_leak_ = on; }

  std::uint8_t at(const IVec& n) const;
  Vec3 position(const IVec& n) const;
  const IBox& region() const { return region_; }
  const IBox& definition() const { return definition_; }
  bool two_d() const { return two_d_; }
  double dp() const { return dp_; }
  /// Calls f(IVec, code) for every non-void node, x fastest, then y, then z.
  template <class F>
  void for_each(F&& f) const {
    if (region_.empty()) return;
    IVec n{};
    std::size_t idx = 0;
    for (n[2] = region_.lo[2]; n[2] <= region_.hi[2]; ++n[2])
      for (n[1] = region_.lo[1]; n[1] <= region_.hi[1]; ++n[1])
        for (n[0] = region_.lo[0]; n[0] <= region_.hi[0]; ++n[0], ++idx)
          if (cells_[idx] != 0) f(n, cells_[idx]);
  }

 private:
  double rel(double x, int axis) const {
    return (x - anchor_[static_cast<std::size_t>(axis)]) / dp_;
  }
  bool inside(const IVec& n) const;
  std::size_t index(const IVec& n) const;
  void set(const IVec& n, std::uint8_t code);

  void draw_solid_box(const SolidBox& b, std::uint8_t code);
  void draw_faces(const BoxFaces& b, std::uint8_t code);
  /// The nodes of one column of a triangle stack: (u, v) of the column -> lowest and highest
  /// node marked along the dominant axis w.
  struct ColumnSpans {
    std::size_t w = 0;
    std::map<std::pair<std::int64_t, std::int64_t>, std::pair<std::int64_t, std::int64_t>> span;
  };
  void draw_triangle(const Triangle& t, std::uint8_t code, ColumnSpans* spans = nullptr);
  void draw_triangle_stack(const TriangleStack& t, std::uint8_t code);
  void draw_segment(const Segment& s, std::uint8_t code);
  void draw_polygon(const FilledPolygonXZ& p, std::uint8_t code);
  void draw_sphere(const Sphere& s, std::uint8_t code);
  void draw_cylinder(const Cylinder& c, std::uint8_t code);
  void draw_point(const Point& p, std::uint8_t code);
  void redraw(const Redraw& r, std::uint8_t code);
  void redraw_near(const RedrawNear& r, std::uint8_t code);
  /// Whether node n is strictly inside the span of the box [lo, hi] (y aside in 2D).
  bool strictly_inside(const IBox& span, const IVec& n) const;
  void draw_polyhedron(const Polyhedron& p, std::uint8_t code);
  /// R(lo)..R(hi) per axis (the rule of lattice.hpp), unclipped.
  IBox box_span(const Vec3& lo, const Vec3& hi) const;
  std::int64_t fill(const FillBox& f, std::uint8_t code);
  /// The nodes a fill may flood (lattice.hpp), clipped to the region.
  IBox fill_limits(const FillBox& f) const;

  double dp_;
  Vec3 anchor_;
  bool two_d_;
  IBox definition_;
  IBox region_;
  std::array<std::size_t, 3> size_{};
  std::vector<std::uint8_t> cells_;
  bool fill_stops_on_leak_ = false;
};

}  // namespace wavetank::solver::detail
