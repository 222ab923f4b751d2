// GenCase drawing commands -> lattice shapes (see geometry_reader.hpp). Two passes: the
// commands are interpreted into a list of shapes with their material, then the lattice is
// allocated over the union of the shapes' bounds and the shapes are drawn in order.
#include "geometry_reader.hpp"

#include <filesystem>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <fmt/core.h>

#include "stl_reader.hpp"

namespace wavetank::solver::detail {

namespace {

struct Op {
  Shape shape;
  std::uint8_t code = 0;
  std::string where;
};

enum class DrawMode { full, solid, face };

struct State {
  bool has_mk = false;
  bool is_void = false;
  Material mat;
  // GenCase v5.0.229 draws in solid mode until told otherwise: a <boxfill>solid</boxfill> box
  // with no <setdrawmode> gets its interior only (tests/solver/case/data/gencase).
  DrawMode mode = DrawMode::solid;
  bool draw_points = true;
  bool draw_shapes = true;
  /// Translation of the drawing matrix (<move>, accumulated; <matrixreset> clears it) [m].
  Vec3 offset{0.0, 0.0, 0.0};
};

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 mul(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(trim(item));
  return out;
}

class Interpreter {
 public:
  Interpreter(const XmlSource& src, ExpressionVars& vars, Geometry& g)
      : src_(src), vars_(vars), g_(g) {}

  void define_lists(pugi::xml_node commands) {
    for (pugi::xml_node l : commands.children("list")) {
      if (is_comment(l)) continue;
      lists_[src_.text(l, "name")] = l;
    }
  }

  void run(pugi::xml_node list, int depth) {
    if (depth > 32) src_.fail(list, "lists call each other more than 32 levels deep");
    for (pugi::xml_node c : list.children()) {
      if (is_comment(c)) continue;
      command(c, depth);
    }
  }

  std::vector<Op> ops;

 private:
  /// The codes of the palette so far of `kind` (void, bound or fluid) and mk (any when absent):
  /// a later code cannot be in the lattice yet when the redraw runs.
  CodeMask mask(const std::string& kind, std::optional<int> mk) const {
    CodeMask m{};
    if (kind == "void") {
      m[0] = true;
      return m;
    }
    for (std::size_t i = 1; i < g_.palette.size(); ++i)
      if (g_.palette[i].fluid == (kind == "fluid") &&
          (!mk || g_.palette[i].mk == static_cast<std::uint32_t>(*mk)))
        m[i] = true;
    return m;
  }

  std::uint8_t code() {
    if (state_.is_void) return 0;
    for (std::size_t i = 1; i < g_.palette.size(); ++i)
      if (g_.palette[i].fluid == state_.mat.fluid && g_.palette[i].mk == state_.mat.mk)
        return static_cast<std::uint8_t>(i);
    if (g_.palette.size() >= 256)
      throw std::invalid_argument("more than 255 distinct mk values in one case");
    g_.palette.push_back(state_.mat);
    return static_cast<std::uint8_t>(g_.palette.size() - 1);
  }

  void emit(pugi::xml_node n, Shape s, bool record_shape = true) {
    if (!state_.has_mk)
      src_.fail(n, "no <setmkbound>, <setmkfluid> or <setmkvoid> before this drawing command");
    if (record_shape && state_.draw_shapes) pending_shapes_.push_back(s);
    if (state_.draw_points) ops.push_back({std::move(s), code(), src_.where(n)});
  }

  /// A shape for the normals' geometry only (its particles are emitted separately).
  void emit_shape(const Shape& s) {
    if (state_.draw_shapes) pending_shapes_.push_back(s);
  }

  /// A position as written, moved by the drawing matrix.
  Vec3 pos(pugi::xml_node n) const { return add(src_.vec3(n, vars_), state_.offset); }

  std::vector<Vec3> points(pugi::xml_node n, const char* name = "point") {
    std::vector<Vec3> pts;
    for (pugi::xml_node p : n.children(name))
      if (!is_comment(p)) pts.push_back(pos(p));
    return pts;
  }

  /// <layers vdp="a,b,..."> as multiples of dp; none -> {0}.
  std::vector<double> layers(pugi::xml_node n) {
    const pugi::xml_node l = n.child("layers");
    if (!l) return {0.0};
    std::vector<double> v;
    for (const std::string& item : split(src_.text(l, "vdp"), ',')) {
      if (!item.empty() && item.back() == '*')
        src_.fail(l, "vdp", fmt::format("layer \"{}\": the '*' layer form is not supported", item));
      v.push_back(src_.eval(l, "vdp", item, vars_));
    }
    if (v.empty()) src_.fail(l, "vdp", "no layers given");
    return v;
  }

  /// <point> plus <size> or <endpoint>: the box corners, ordered.
  std::pair<Vec3, Vec3> box(pugi::xml_node n) {
    const Vec3 p = pos(src_.child(n, "point"));
    Vec3 q;
    if (const pugi::xml_node s = n.child("size"))
      q = add(p, src_.vec3(s, vars_));
    else if (const pugi::xml_node e = n.child("endpoint"))
      q = pos(e);
    else
      src_.fail(n, "needs <size> or <endpoint>");
    Vec3 lo, hi;
    for (std::size_t i = 0; i < 3; ++i) {
      lo[i] = std::min(p[i], q[i]);
      hi[i] = std::max(p[i], q[i]);
    }
    return {lo, hi};
  }

  void command(pugi::xml_node c, int depth) {
    const std::string name = c.name();
    if (name == "setmkbound" || name == "setmkfluid") {
      const int mk = src_.integer(c, "mk", vars_);
      if (mk < 0) src_.fail(c, "mk", "must be >= 0");
      state_.has_mk = true;
      state_.is_void = false;
      state_.mat = {name == "setmkfluid", static_cast<std::uint32_t>(mk)};
    } else if (name == "setmkvoid") {
      state_.has_mk = true;
      state_.is_void = true;
    } else if (name == "setdrawmode") {
      const std::string m = src_.text(c, "mode");
      if (m == "full")
        state_.mode = DrawMode::full;
      else if (m == "solid")
        state_.mode = DrawMode::solid;
      else if (m == "face")
        state_.mode = DrawMode::face;
      else
        src_.fail(c, "mode",
                  fmt::format("draw mode \"{}\" is not supported (full, solid, face)", m));
    } else if (name == "move") {
      // GenCase's drawing matrix, here its translations only: each <move> adds to the shift of
      // the positions drawn after it (GenCase v5.0.229: two moves of 0.5 m shift a box 1 m).
      state_.offset = add(state_.offset, src_.vec3(c, vars_));
    } else if (name == "redraw" || name == "redrawbox") {
      // The nodes of one mk take the current one (GenCase v5.0.229: <redraw mkfluid="0"/> after
      // <setmkbound mk="3"/> makes that fluid a boundary; with <setmkvoid/> it removes them).
      // Without mkfluid or mkbound GenCase redraws every node of the definition, void ones
      // too (DualSPHysics's others/GenCaseRedraw/Redraw.xml starts so, filling the whole box
      // with boundary before drawing into it). <redrawbox>: within its box (point, size).
      const bool f = static_cast<bool>(c.attribute("mkfluid"));
      const bool b = static_cast<bool>(c.attribute("mkbound"));
      if (f && b) src_.fail(c, "give one of mkfluid or mkbound (or neither: every node)");
      if (!state_.has_mk)
        src_.fail(
            c, fmt::format("no <setmkbound>, <setmkfluid> or <setmkvoid> before this <{}>", name));
      Redraw r;
      if (!f && !b) {
        r.from.fill(true);
      } else {
        const int mk = src_.integer(c, f ? "mkfluid" : "mkbound", vars_);
        if (mk < 0) src_.fail(c, f ? "mkfluid" : "mkbound", "must be >= 0");
        r.from = mask(f ? "fluid" : "bound", mk);
      }
      if (name == "redrawbox") {
        r.boxed = true;
        std::tie(r.lo, r.hi) = box(c);
      }
      if (state_.draw_points) ops.push_back({r, code(), src_.where(c)});
    } else if (name == "redrawnear" || name == "redrawnearbox") {
      // GenCase's growth of one kind of node next to another (lattice.hpp, RedrawNear):
      // targettp / bordertp void, bound or fluid, each with an optional mk (targetmk,
      // bordermk), `times` rounds (default 1).
      if (!state_.has_mk)
        src_.fail(
            c, fmt::format("no <setmkbound>, <setmkfluid> or <setmkvoid> before this <{}>", name));
      RedrawNear r;
      r.times = c.attribute("times") ? src_.integer(c, "times", vars_) : 1;
      if (r.times < 1 || r.times > 1000) src_.fail(c, "times", "expected 1 to 1000 rounds");
      auto kind_mask = [&](const char* tp, const char* mk) {
        const std::string kind = src_.text(c, tp);
        if (kind != "void" && kind != "bound" && kind != "fluid")
          src_.fail(c, tp, fmt::format("expected void, bound or fluid, got \"{}\"", kind));
        std::optional<int> m;
        if (c.attribute(mk)) {
          if (kind == "void") src_.fail(c, mk, "a void node has no mk");
          m = src_.integer(c, mk, vars_);
          if (*m < 0) src_.fail(c, mk, "must be >= 0");
        }
        return mask(kind, m);
      };
      r.target = kind_mask("targettp", "targetmk");
      r.border = kind_mask("bordertp", "bordermk");
      if (name == "redrawnearbox") {
        r.boxed = true;
        std::tie(r.lo, r.hi) = box(c);
      }
      if (state_.draw_points) ops.push_back({r, code(), src_.where(c)});
    } else if (name == "matrixreset") {
      state_.offset = {0.0, 0.0, 0.0};
    } else if (name == "setactive") {
      state_.draw_points = src_.boolean(c, "drawpoints", state_.draw_points);
      state_.draw_shapes = src_.boolean(c, "drawshapes", state_.draw_shapes);
    } else if (name == "setshapemode" || name == "resetdraw" || name == "debugout" ||
               name == "printf") {
      // Output of shapes / debugging only: no effect on the particles.
    } else if (name == "exportvar") {
      export_vars(c);
    } else if (name == "cellsout") {
      // GenCase's file of the cells its particles occupy (a check of the drawing, like
      // debugout): checked, not written; the particles are the same.
      if (src_.text(c, "file").empty()) src_.fail(c, "file", "expected a file name");
      for (const char* a : {"mkbound", "mkfluid"})
        if (c.attribute(a)) (void)src_.integer(c, a, vars_);
      if (!warned_cellsout_) {
        warned_cellsout_ = true;
        g_.warnings.push_back(src_.where(c) +
                              ": <cellsout>: GenCase's file of occupied cells is not written "
                              "(no effect on the particles)");
      }
    } else if (name == "setfrdrawmode") {
      if (src_.boolean(c, "auto", false) && !warned_freedraw_) {
        warned_freedraw_ = true;
        g_.warnings.push_back(src_.where(c) +
                              ": free-draw mode is drawn like any shape (later shapes overwrite "
                              "earlier ones)");
      }
    } else if (name == "newvarcte" || name == "newvar" || name == "setvar") {
      for (pugi::xml_attribute a : c.attributes()) {
        if (a.name()[0] == '_' || std::string(a.name()) == "comment") continue;
        std::string v = trim(a.value());
        if (!v.empty() && v[0] == '#') v = v.substr(1);
        if (name == "setvar" && vars_.find(a.name()) == vars_.end())
          src_.fail(c, a.name(), "setvar of a variable that was never defined");
        vars_[a.name()] = src_.eval(c, a.name(), "#" + v, vars_);
      }
    } else if (name == "runlist") {
      const std::string lname = src_.text(c, "name");
      const auto it = lists_.find(lname);
      if (it == lists_.end()) src_.fail(c, "name", fmt::format("no <list name=\"{}\">", lname));
      const int times = c.attribute("times") ? src_.integer(c, "times", vars_) : 1;
      for (int t = 0; t < times; ++t) {
        const State saved = state_;
        run(it->second, depth + 1);
        // A list's drawing state (setactive, draw mode) ends with it; its mk stays.
        const State inner = state_;
        state_ = saved;
        state_.has_mk = inner.has_mk;
        state_.is_void = inner.is_void;
        state_.mat = inner.mat;
        state_.offset = inner.offset;
      }
    } else if (name == "shapeout") {
      const std::string file = c.attribute("file").value();
      auto& set = g_.shape_sets[file];
      set.insert(set.end(), pending_shapes_.begin(), pending_shapes_.end());
      if (src_.boolean(c, "reset", true)) pending_shapes_.clear();
    } else if (name == "drawbox") {
      draw_box(c);
    } else if (name == "drawextrude") {
      draw_extrude(c);
    } else if (name == "drawline" || name == "drawlines") {
      const auto pts = points(c);
      if (pts.size() < 2 || (name == "drawline" && pts.size() != 2))
        src_.fail(c, name == "drawline" ? "needs exactly 2 <point>" : "needs at least 2 <point>");
      if (c.child("layers")) src_.fail(c.child("layers"), "<layers> are not supported on lines");
      for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        emit(c, Segment{pts[i], pts[i + 1], std::nullopt});
    } else if (name == "drawprism") {
      draw_prism(c);
    } else if (name == "drawbeach") {
      draw_beach(c);
    } else if (name == "drawfilestl") {
      draw_stl(c);
    } else if (name == "drawpoint") {
      emit(c, Point{pos(c)});
    } else if (name == "drawpoints") {
      const auto pts = points(c);
      if (pts.empty()) src_.fail(c, "needs at least 1 <point>");
      for (const Vec3& p : pts) emit(c, Point{p});
    } else if (name == "drawpolygon") {
      draw_polygon(c);
    } else if (name == "drawtriangle") {
      const auto pts = points(c);
      if (pts.size() != 3) src_.fail(c, "needs exactly 3 <point>");
      emit(c, Triangle{pts[0], pts[1], pts[2]});
    } else if (name == "drawsphere") {
      const double r = src_.number(c, "radius", vars_);
      const auto pts = points(c);
      if (pts.size() != 1) src_.fail(c, "needs exactly 1 <point> (the centre)");
      for (double v : layers(c)) {
        const double rr = r + v * g_.dp;
        if (rr <= 0) src_.fail(c, "radius", "radius plus layer offset is not positive");
        emit(c, Sphere{pts[0], rr, interior(), surface()});
      }
    } else if (name == "drawcylinder") {
      // mask: a number, the sum of 1 (the first point's cap), 2 (the second's) and 4 (the
      // tube), or a list of parts joined by | (1, 2, 3 the tube), as GenCase v5.0.229 reads it
      // (mask="3": both caps; mask="1 | 3": the first cap and the tube).
      unsigned mask = 0;
      if (c.attribute("mask")) {
        const std::string m = c.attribute("mask").value();
        if (m.find('|') != std::string::npos) {
          for (const std::string& part : split(m, '|')) {
            if (part == "1")
              mask |= 1u;
            else if (part == "2")
              mask |= 2u;
            else if (part == "3")
              mask |= 4u;
            else
              src_.fail(c, "mask",
                        fmt::format("part \"{}\": expected 1, 2 or 3 (first cap, second cap, tube)",
                                    part));
          }
        } else {
          const int v = src_.integer(c, "mask", vars_);
          if (v < 0 || v > 7)
            src_.fail(c, "mask", "expected 0 to 7 (1 first cap + 2 second cap + 4 tube)");
          mask = static_cast<unsigned>(v);
        }
      }
      const double r = src_.number(c, "radius", vars_);
      const auto pts = points(c);
      if (pts.size() != 2) src_.fail(c, "needs exactly 2 <point> (the axis ends)");
      for (double v : layers(c)) {
        const double rr = r + v * g_.dp;
        if (rr <= 0) src_.fail(c, "radius", "radius plus layer offset is not positive");
        emit(c, Cylinder{pts[0], pts[1], rr, interior(), surface(), mask});
      }
    } else if (name == "fillbox") {
      const pugi::xml_node mf = src_.child(c, "modefill");
      const std::string mode = trim(mf.text().get());
      if (mode != "void")
        src_.fail(mf, fmt::format("modefill \"{}\" is not supported (only void)", mode));
      if (state_.is_void) src_.fail(c, "filling with <setmkvoid> is not supported");
      const Vec3 seed = pos(c);
      const auto [lo, hi] = box(c);
      emit(c, FillBox{seed, lo, hi}, false);
    } else if (name == "list") {
      src_.fail(c, "<list> must be a child of <commands>");
    } else {
      src_.fail(c, "this GenCase command is not supported (see docs/case-format.md)");
    }
  }

  /// Draw modes (<setdrawmode>): solid draws a shape's interior, face its surface, full both.
  bool interior() const { return state_.mode != DrawMode::face; }
  bool surface() const { return state_.mode != DrawMode::solid; }

  void draw_box(pugi::xml_node c) {
    const pugi::xml_node bf = src_.child(c, "boxfill");
    const std::string fill = trim(bf.text().get());
    const auto [lo, hi] = box(c);
    unsigned faces = 0;
    bool solid = false;
    // "a | b" adds faces, "all ^ top" removes them (GenCase's boxfill syntax), left to right.
    std::vector<std::pair<char, std::string>> terms;
    {
      char op = '|';
      std::string cur;
      for (const char ch : fill + "|") {
        if (ch == '|' || ch == '^') {
          terms.emplace_back(op, trim(cur));
          cur.clear();
          op = ch;
        } else {
          cur += ch;
        }
      }
    }
    for (const auto& [op, f] : terms) {
      unsigned bits = 0;
      if (f == "solid") {
        if (op == '^') src_.fail(bf, "solid cannot be removed with ^");
        solid = true;
        continue;
      }
      if (f == "all")
        bits = 63u;
      else if (f == "bottom")
        bits = 1u;
      else if (f == "top")
        bits = 2u;
      else if (f == "left")
        bits = 4u;
      else if (f == "right")
        bits = 8u;
      else if (f == "front")
        bits = 16u;
      else if (f == "back")
        bits = 32u;
      else
        src_.fail(bf, fmt::format("unknown boxfill \"{}\" (solid, all, bottom, top, left, right, "
                                  "front, back, joined by | or removed with ^)",
                                  f));
      if (op == '^')
        faces &= ~bits;
      else
        faces |= bits;
    }
    if (solid && faces != 0) src_.fail(bf, "solid cannot be combined with faces");
    for (double v : layers(c)) {
      const double d = v * g_.dp;
      Vec3 l = lo, h = hi;
      // A layer moves the drawn faces outwards by d; a box's open side stays where it is (a
      // tank's walls in two layers keep their top: GenCase v5.0.229 draws 2050 nodes for
      // tests/solver/case/data/gencase/tank3d_layers.xml, 2122 with the walls one dp taller).
      // face bit -> (axis, end) as in BoxFaces.
      constexpr unsigned kLo[3] = {4u, 16u, 1u}, kHi[3] = {8u, 32u, 2u};
      for (std::size_t i = 0; i < 3; ++i) {
        if (g_.two_d && i == 1) continue;
        if (solid || (faces & kLo[i])) l[i] -= d;
        if (solid || (faces & kHi[i])) h[i] += d;
      }
      if (solid)
        emit(c, SolidBox{l, h, interior(), surface()});
      else
        emit(c, BoxFaces{l, h, faces});
    }
  }

  void draw_extrude(pugi::xml_node c) {
    const Vec3 e = src_.vec3(src_.child(c, "extrude"), vars_);
    const bool closed = src_.boolean(c, "closed", false);
    const auto pts = points(c);
    if (pts.size() < 2) src_.fail(c, "needs at least 2 <point>");
    if (norm(e) <= 0) src_.fail(src_.child(c, "extrude"), "extrusion vector is zero");
    const std::size_t nseg = closed ? pts.size() : pts.size() - 1;
    // Segment normals n_i = unit(d_i x e): the side of positive layers.
    std::vector<Vec3> nrm(nseg);
    for (std::size_t i = 0; i < nseg; ++i) {
      const Vec3 d = sub(pts[(i + 1) % pts.size()], pts[i]);
      const Vec3 n = cross(d, e);
      if (norm(n) <= 0) src_.fail(c, "a segment is parallel to the extrusion vector");
      nrm[i] = mul(n, 1.0 / norm(n));
    }
    // Layers one dp apart (sorted) make one wall: each face is drawn as a TriangleStack, which
    // leaves no hole between the layers' lattice nodes (lattice.hpp).
    std::vector<double> vdp = layers(c);
    std::vector<double> sorted = vdp;
    std::sort(sorted.begin(), sorted.end());
    bool wall = sorted.size() > 1;
    for (std::size_t i = 1; i < sorted.size(); ++i)
      wall = wall && std::abs(sorted[i] - sorted[i - 1] - 1.0) < 1e-9;
    // In 2D an extrusion along y is its polyline in the plane y = 0: drawn as GenCase draws
    // lines (lattice.hpp), each layer on its own (GenCase v5.0.229's 1:15.68 beach in five
    // layers: tests/solver/case/data/gencase).
    // In 3D likewise in every x-z plane of nodes it spans (GenCase v5.0.229: 349 nodes in
    // each of the 20 planes of a 3D flume's beach, as its polyline in 2D).
    const bool as_lines = std::abs(e[0]) < 1e-12 && std::abs(e[2]) < 1e-12;
    if (as_lines) wall = false;
    std::vector<TriangleStack> stacks(wall ? 2 * nseg : 0);
    for (double v : vdp) {
      const double off = v * g_.dp;
      // Offset polyline with mitred joins: the corner moves along the bisector so that both
      // adjacent segments are offset by `off`.
      std::vector<Vec3> q(pts.size());
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const bool has_prev = closed || i > 0;
        const bool has_next = closed || i + 1 < pts.size();
        Vec3 m;
        if (has_prev && has_next) {
          const Vec3& a = nrm[(i + nseg - 1) % nseg];
          const Vec3& b = nrm[i % nseg];
          const Vec3 s = add(a, b);
          const double k = dot(s, s) > 1e-12 ? 2.0 / dot(s, s) : 1.0;
          m = mul(s, k);
        } else {
          m = has_prev ? nrm[i - 1] : nrm[i];
        }
        q[i] = add(pts[i], mul(m, off));
      }
      for (std::size_t i = 0; i < nseg; ++i) {
        const Vec3& a = q[i];
        const Vec3& b = q[(i + 1) % q.size()];
        const Triangle t1{a, b, add(b, e)}, t2{a, add(b, e), add(a, e)};
        if (as_lines) {
          emit_shape(t1);  // the normals' geometry keeps the faces
          emit_shape(t2);
          Segment seg{{a[0], 0.0, a[2]}, {b[0], 0.0, b[2]}, std::nullopt};
          if (!g_.two_d)
            seg.y_range = std::pair{std::min(a[1], a[1] + e[1]), std::max(a[1], a[1] + e[1])};
          emit(c, seg, false);
        } else if (wall) {
          emit_shape(t1);  // the normals' geometry keeps each layer's faces
          emit_shape(t2);
          stacks[2 * i].layers.push_back(t1);
          stacks[2 * i + 1].layers.push_back(t2);
        } else {
          emit(c, t1);
          emit(c, t2);
        }
      }
    }
    for (TriangleStack& st : stacks) emit(c, std::move(st), false);
  }

  /// <drawprism mask>: GenCase v5.0.229 reads one number as the sum of 1 (the base polygon's
  /// face), 2 (the top's) and 4 << i (the side from point i to point i + 1), and a list joined
  /// by | as the faces' numbers, 1 the base, 2 the top, 3 + i side i (mask="4" and "3" the
  /// same side; tests/solver/case/data/gencase/prism2d_mask_*.xml). Any mask but 0 draws the
  /// prism as its faces, even one that names only faces it does not have.
  struct PrismMask {
    unsigned bits = 0;        ///< the faces left out
    bool faces_only = false;  ///< a mask other than 0 was given
  };
  PrismMask prism_mask(pugi::xml_node c, std::size_t sides) const {
    if (!c.attribute("mask")) return {};
    const std::string text = c.attribute("mask").value();
    if (sides > 29) src_.fail(c, "mask", "a mask on a prism of more than 29 sides");
    unsigned mask = 0;
    // Faces the prism does not have: ignored, as GenCase does, and said.
    auto beyond = [&](const std::string& which) {
      g_.warnings.push_back(src_.where(c, "mask") +
                            fmt::format(": {} of this {}-sided prism does not exist (ignored, "
                                        "as GenCase does)",
                                        which, sides));
    };
    if (text.find('|') == std::string::npos) {
      const int v = src_.integer(c, "mask", vars_);
      if (v < 0) src_.fail(c, "mask", "must be >= 0 (1 base + 2 top + 4 << i side i)");
      if (unsigned(v) >= (4u << sides)) beyond(fmt::format("a side of mask {}", v));
      return {unsigned(v) & ((4u << sides) - 1), v != 0};
    }
    for (const std::string& part : split(text, '|')) {
      char* end = nullptr;
      const long k = std::strtol(part.c_str(), &end, 10);
      if (part.empty() || *end != '\0' || k < 1 || k > 1000)
        src_.fail(c, "mask",
                  fmt::format("face \"{}\": expected 1 (base), 2 (top) or 3 to {} (the sides)",
                              part, sides + 2));
      if (k > long(sides + 2)) {
        beyond(fmt::format("face {}", k));
        continue;
      }
      mask |= k <= 2 ? unsigned(k) : (4u << (k - 3));
    }
    return {mask, true};
  }

  /// <drawprism>: 2n points, the base polygon then the top one in the same order (GenCase's  ///
  /// <drawprism>: 2n points, the base polygon then the top one in the same order (GenCase's
  /// template, doc/xml_format/GenCase_CaseTemplate.xml). In 3D a closed solid of two n-gons
  /// and n quadrilateral sides; in 2D a prism along y is its base polygon in the plane y = 0
  /// (GenCase v5.0.229 gives the same nodes as <drawpolygon> in full mode, its edges in face
  /// mode and the nodes inside the polygon in solid mode).
  void draw_prism(pugi::xml_node c) {
    const auto pts = points(c);
    if (pts.size() < 6 || pts.size() % 2 != 0)
      src_.fail(c, fmt::format("needs an even number of <point>, at least 6 (the base polygon, "
                               "then the top one); got {}",
                               pts.size()));
    if (c.child("layers")) src_.fail(c.child("layers"), "<layers> are not supported on prisms");
    const std::size_t m = pts.size() / 2;
    std::vector<Vec3> base(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(m));
    std::vector<Vec3> top(pts.begin() + static_cast<std::ptrdiff_t>(m), pts.end());
    // With a mask the prism is its faces, those not masked, in any draw mode (GenCase
    // v5.0.229: tests/solver/case/data/gencase/prism2d_mask_*.xml).
    const PrismMask pm = prism_mask(c, m);
    const bool faces_only = pm.faces_only;
    const unsigned* mask = &pm.bits;
    if (g_.two_d) {
      // The prism's section by the plane y = 0: each side edge cut where it crosses it (a prism
      // along y: its base polygon).
      std::vector<Vec3> section(m);
      for (std::size_t i = 0; i < m; ++i) {
        const double dy = top[i][1] - base[i][1];
        const double f = std::abs(dy) > 0 ? (0.0 - base[i][1]) / dy : -1.0;
        if (!(f >= -1e-12 && f <= 1 + 1e-12))
          src_.fail(c,
                    fmt::format("in 2D each base point and its top point must lie on either side "
                                "of the plane y = 0 (point {} and {} do not)",
                                i + 1, i + 1 + m));
        section[i] = add(base[i], mul(sub(top[i], base[i]), f));
        section[i][1] = 0.0;
      }
      if (faces_only) {
        FilledPolygonXZ poly{section};
        poly.fill = false;
        poly.mask = *mask;
        emit(c, std::move(poly));
      } else if (state_.mode == DrawMode::face) {
        for (std::size_t i = 0; i < m; ++i)
          emit(c, Segment{section[i], section[(i + 1) % m], std::nullopt});
      } else {
        FilledPolygonXZ poly{section, state_.mode == DrawMode::full, true};
        poly.strict = state_.mode == DrawMode::solid;
        emit(c, std::move(poly));
      }
      return;
    }
    // A prism along y (a beach across the flume): drawn in each x-z plane of nodes as the 2D
    // polygon, as GenCase does (GenCase v5.0.229: 781 nodes in each of the 21 planes of
    // tests/solver/case/data/gencase/piston3d_prism_beach.xml, as the same beach in 2D).
    bool along_y = true;
    for (std::size_t i = 0; i < m; ++i)
      along_y = along_y && std::abs(top[i][0] - base[i][0]) <= 1e-9 * (1 + std::abs(base[i][0])) &&
                std::abs(top[i][2] - base[i][2]) <= 1e-9 * (1 + std::abs(base[i][2])) &&
                std::abs((top[i][1] - base[i][1]) - (top[0][1] - base[0][1])) <= 1e-9;
    if (along_y && std::abs(top[0][1] - base[0][1]) > 0) {
      FilledPolygonXZ poly{base};
      poly.edges = faces_only || state_.mode != DrawMode::solid;
      poly.fill = !faces_only && state_.mode != DrawMode::face;
      poly.strict = state_.mode == DrawMode::solid;
      if (faces_only) {
        // The mask's 1 and 2 are the base's and the top's planes, whichever y each lies at.
        const bool base_first = base[0][1] <= top[0][1];
        const unsigned ends =
            base_first ? (*mask & 3u) : (((*mask & 1u) << 1) | ((*mask & 2u) >> 1));
        poly.mask = (*mask & ~3u) | ends;
      }
      poly.y_range = std::pair{std::min(base[0][1], top[0][1]), std::max(base[0][1], top[0][1])};
      for (std::size_t i = 0; i < m; ++i) {
        const std::size_t j = (i + 1) % m;
        emit_shape(Triangle{base[i], base[j], top[j]});
        emit_shape(Triangle{base[i], top[j], top[i]});
      }
      emit(c, std::move(poly), false);
      return;
    }
    if (faces_only)
      src_.fail(c, "mask",
                "a mask on a prism that does not extend along y is not supported (only prisms "
                "along y, whose sides GenCase numbers in the order of their points)");
    Polyhedron ph;
    ph.interior = interior();
    ph.surface = surface();
    for (std::size_t i = 1; i + 1 < m; ++i) {
      ph.faces.push_back({base[0], base[i], base[i + 1]});
      ph.faces.push_back({top[0], top[i], top[i + 1]});
    }
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t j = (i + 1) % m;
      ph.faces.push_back({base[i], base[j], top[j]});
      ph.faces.push_back({base[i], top[j], top[i]});
    }
    for (const Triangle& f : ph.faces) emit_shape(f);
    emit(c, std::move(ph), false);
  }

  /// <drawfilestl file="F.stl" [autofill="true"]> with <drawscale> and <drawmove>: the mesh's
  /// triangles (the nodes within 0.6 dp of them, whatever the draw mode, as GenCase v5.0.229
  /// does: 386 nodes for a unit cube at dp = 1/8 m) and, with autofill, the nodes inside it
  /// (729), those still void. Vertices are scaled, then moved, then shifted by <move>. The file is
  /// relative to the case's folder.
  void draw_stl(pugi::xml_node c) {
    const std::string file = src_.text(c, "file");
    std::filesystem::path path(file);
    if (path.is_relative()) path = std::filesystem::path(src_.name()).parent_path() / path;
    Vec3 scale{1.0, 1.0, 1.0}, shift{0.0, 0.0, 0.0};
    for (pugi::xml_node e : c.children()) {
      if (is_comment(e)) continue;
      const std::string k = e.name();
      if (k == "drawscale")
        scale = src_.vec3(e, vars_);
      else if (k == "drawmove")
        shift = add(shift, src_.vec3(e, vars_));
      else
        src_.fail(e, "not supported in <drawfilestl> (drawscale, drawmove)");
    }
    for (const char* a : {"advanced", "reverse"})
      if (src_.boolean(c, a, false)) src_.fail(c, a, "not supported");
    std::vector<Triangle> tris;
    try {
      tris = read_stl(path);
    } catch (const std::runtime_error& e) {
      src_.fail(c, "file", e.what());
    }
    auto place = [&](const Vec3& p) {
      return add(add(Vec3{p[0] * scale[0], p[1] * scale[1], p[2] * scale[2]}, shift),
                 state_.offset);
    };
    Polyhedron ph;
    ph.interior = src_.boolean(c, "autofill", false);
    ph.surface = true;
    // GenCase's autofill fills the void inside only: fluid drawn before stays (GenCase
    // v5.0.229, tests/solver/case/data/gencase/stl_cube_floating_autofill.xml).
    ph.interior_void_only = true;
    for (Triangle& t : tris) {
      t = {place(t.a), place(t.b), place(t.c)};
      emit_shape(t);
      ph.faces.push_back(t);
    }
    emit(c, std::move(ph), false);
  }

  /// <drawbeach [mask]>: the closed polygon of its points, all at one y, as the surface of a
  /// prism along y from y = 0 to that y: in each x-z node plane its edges, in the two end
  /// planes the filled polygon (GenCase v5.0.229: 2195 nodes in each end plane and 268 in each
  /// plane between for a 5.5 m beach at dp = 0.05 m, in every draw mode; in 2D the filled
  /// polygon). mask leaves parts out: 1 the plane y = 0 (in 2D the fill), 2 the other end
  /// plane, 4 << i the face of edge i.
  void draw_beach(pugi::xml_node c) {
    const auto pts = points(c);
    if (pts.size() < 3) src_.fail(c, "needs at least 3 <point>");
    if (c.child("layers")) src_.fail(c.child("layers"), "<layers> are not supported on beaches");
    for (const Vec3& p : pts)
      if (std::abs(p[1] - pts[0][1]) > 1e-12)
        src_.fail(c, "its points must share one y (the beach spans y = 0 to it)");
    unsigned mask = 0;
    if (c.attribute("mask")) {
      const int v = src_.integer(c, "mask", vars_);
      if (v < 0) src_.fail(c, "mask", "must be >= 0");
      mask = static_cast<unsigned>(v);
    }
    if (state_.mode == DrawMode::solid) {  // GenCase v5.0.229 draws no node of it then
      g_.warnings.push_back(src_.where(c) +
                            ": a <drawbeach> in draw mode solid has no nodes (as in GenCase); "
                            "draw it in mode full or face");
      return;
    }
    std::vector<Vec3> base = pts;
    FilledPolygonXZ poly{base};
    if (g_.two_d) {
      for (Vec3& p : poly.points) p[1] = 0.0;
      poly.fill = (mask & 1u) == 0;
      emit(c, std::move(poly));
      return;
    }
    poly.fill = false;
    poly.edges = true;
    poly.mask = mask;
    poly.y_range = std::pair{std::min(0.0, pts[0][1]), std::max(0.0, pts[0][1])};
    emit(c, std::move(poly));
  }

  void draw_polygon(pugi::xml_node c) {
    const auto pts = points(c);
    if (pts.size() < 3) src_.fail(c, "needs at least 3 <point>");
    if (c.child("layers")) src_.fail(c.child("layers"), "<layers> are not supported on polygons");
    if (g_.two_d) {
      if (state_.mode == DrawMode::face) {
        for (std::size_t i = 0; i < pts.size(); ++i)
          emit(c, Segment{pts[i], pts[(i + 1) % pts.size()], std::nullopt});
      } else {
        emit(c, FilledPolygonXZ{pts});
      }
    } else {
      for (std::size_t i = 1; i + 1 < pts.size(); ++i)
        emit(c, Triangle{pts[0], pts[i], pts[i + 1]});
    }
  }

  const XmlSource& src_;
  ExpressionVars& vars_;
  Geometry& g_;
  State state_;
  std::map<std::string, pugi::xml_node> lists_;
  std::vector<Shape> pending_shapes_;
  bool warned_freedraw_ = false;
  bool warned_cellsout_ = false;

  /// <exportvar vars="LIST">: GenCase passes the listed variables on to DualSPHysics's
  /// execution section (GenCase_CaseTemplate.xml: comma-separated names with * and ?
  /// wildcards, `all`, and a leading - to take one or all out). Every variable defined here is
  /// usable in the sections after the geometry already, exported or not, so the list is only
  /// checked: a name or pattern of letters, digits, _, * and ?, or all.
  void export_vars(pugi::xml_node c) {
    const std::string list = src_.text(c, "vars");
    if (trim(list).empty()) src_.fail(c, "vars", "expected a list of variable names");
    for (std::string item : split(list, ',')) {
      if (!item.empty() && item[0] == '-') item = trim(item.substr(1));
      const bool ok = !item.empty() && std::all_of(item.begin(), item.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '*' || ch == '?';
      });
      if (!ok)
        src_.fail(c, "vars",
                  fmt::format("\"{}\": expected a variable name or pattern (letters, digits, _, * "
                              "and ?), all, or one of them after -",
                              item));
    }
  }
};

}  // namespace

Geometry read_geometry(const XmlSource& src, pugi::xml_node geometry, ExpressionVars& vars) {
  Geometry g;
  g.palette.push_back({});  // code 0: void
  if (const pugi::xml_node pre = geometry.child("predefinition")) {
    for (pugi::xml_node c : pre.children()) {
      if (is_comment(c)) continue;
      const std::string n = c.name();
      if (n != "newvarcte" && n != "newvar")
        src.fail(c, "only <newvarcte> and <newvar> are supported in <predefinition>");
      for (pugi::xml_attribute a : c.attributes()) {
        if (a.name()[0] == '_' || std::string(a.name()) == "comment") continue;
        std::string v = trim(a.value());
        if (!v.empty() && v[0] == '#') v = v.substr(1);
        vars[a.name()] = src.eval(c, a.name(), "#" + v, vars);
      }
    }
  }
  const pugi::xml_node def = src.child(geometry, "definition");
  g.dp = src.number(def, "dp", vars);
  if (!(g.dp > 0)) src.fail(def, "dp", "must be > 0");
  vars["Dp"] = g.dp;
  g.point_min = src.vec3(src.child(def, "pointmin"), vars);
  g.point_max = src.vec3(src.child(def, "pointmax"), vars);
  for (std::size_t i = 0; i < 3; ++i)
    if (g.point_max[i] < g.point_min[i])
      src.fail(def.child("pointmax"), fmt::format("pointmax is below pointmin along {}", "xyz"[i]));
  g.two_d = g.point_min[1] == g.point_max[1];
  Vec3 anchor = g.point_min;
  if (const pugi::xml_node ref = def.child("pointref")) {
    const Vec3 r = src.vec3(ref, vars);
    for (std::size_t i = 0; i < 3; ++i) {
      if (g.two_d && i == 1) continue;
      anchor[i] = r[i] + std::ceil((g.point_min[i] - r[i]) / g.dp - 1e-6) * g.dp;
    }
  }
  // Nodes whose cell [x, x + dp] (from the anchor) lies within pointmax: floor((max - anchor) /
  // dp) per axis, so a node on pointmax itself is not generated (the seed's 3D flume, y from
  // -0.1 to 0.1 m at dp 0.002 m: GenCase made 6,833,500 particles, about 6,899,000 with the row
  // at y = 0.1 m) and neither is one less than dp below it (GenCase v5.0.229: 15 rows in y from
  // -0.08 to 0.08 m at dp 0.0105 m, data/buoy3d's CI case, not 16).
  IVec count{};
  for (std::size_t i = 0; i < 3; ++i) {
    const double n = std::floor((g.point_max[i] - anchor[i]) / g.dp + 1e-6);
    // The drawn geometry holds at most 4e9 nodes (Lattice::allocate): a box longer than that
    // along one axis is a mistake (and its count would overflow the node index).
    if (!(n <= 4.0e9))
      src.fail(def.child("pointmax"),
               fmt::format("pointmin to pointmax along {} spans {:.3g} nodes of dp = {} m; at "
                           "most 4e9 (a larger dp or a smaller box)",
                           "xyz"[i], n, g.dp));
    count[i] = std::max<std::int64_t>(1, static_cast<std::int64_t>(n));
  }
  if (g.two_d) count[1] = 1;
  g.lattice = std::make_unique<Lattice>(g.dp, anchor, count, g.two_d);
  // For roundposx/y/z() in the commands' expressions (expression.cpp).
  vars["__anchor_x"] = anchor[0];
  vars["__anchor_y"] = anchor[1];
  vars["__anchor_z"] = anchor[2];

  const pugi::xml_node commands = src.child(geometry, "commands");
  Interpreter in(src, vars, g);
  in.define_lists(commands);
  const pugi::xml_node mainlist = src.child(commands, "mainlist");
  for (pugi::xml_node c : commands.children())
    if (!is_comment(c) && std::string(c.name()) != "list" && std::string(c.name()) != "mainlist")
      src.fail(c, "unexpected element in <commands> (expected <list> or <mainlist>)");
  in.run(mainlist, 0);

  IBox all;
  for (const Op& op : in.ops) all = unite(all, g.lattice->bounds(op.shape));
  g.lattice->allocate(all);
  std::size_t last_shape = 0;  // one past the last op that is not a fill
  for (std::size_t i = 0; i < in.ops.size(); ++i)
    if (!std::holds_alternative<FillBox>(in.ops[i].shape)) last_shape = i + 1;
  for (std::size_t i = 0; i < in.ops.size(); ++i) {
    const Op& op = in.ops[i];
    g.lattice->set_fill_stops_on_leak(i >= last_shape);
    const std::int64_t n = g.lattice->draw(op.shape, op.code);
    // A fill that fills nothing, or whose fluid rests on nothing, is a mistake in the case (a
    // seed outside the tank): refused rather than warned (docs/bad-inputs.md).
    if (n < 0 && std::holds_alternative<FillBox>(op.shape))
      throw std::invalid_argument(
          op.where +
          ": the fill's seed point is not on a void node inside its box and the "
          "definition, so nothing is filled; expected a seed inside the tank, below "
          "the water line");
  }
  // Fluid resting on nothing once everything is drawn (a seed outside the tank, a tank open
  // below): refused. GenCase keeps it, bounded by the fill box; but a fill drawn before its
  // tank, or in a tank whose floor is the box's floor, rests on the tank and is accepted, as
  // in GenCase.
  for (const Op& op : in.ops) {
    const auto* f = std::get_if<FillBox>(&op.shape);
    if (!f || op.code == 0) continue;
    if (const auto leak = g.lattice->resting_on_nothing(*f, op.code)) {
      const Vec3 p = g.lattice->position(*leak);
      throw std::invalid_argument(fmt::format(
          "{}: the fill from its seed point leaks out of the tank: its fluid reaches the bottom "
          "of its box at x = {:g}, y = {:g}, z = {:g} m with no boundary below; expected a seed "
          "inside a tank closed below and on the sides up to the fill box's top",
          op.where, p[0], p[1], p[2]));
    }
  }
  return g;
}

}  // namespace wavetank::solver::detail
