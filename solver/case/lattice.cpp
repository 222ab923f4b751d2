// Lattice: GenCase-compatible node marking for boxes, faces, lines, polygons, spheres,
// cylinders and void fills (rules in lattice.hpp).
#include "lattice.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wavetank::solver::detail {

namespace {

constexpr double kEps = 1e-6;  // [lattice units] tolerance of the placement rules
// [lattice units] how far from a sphere's or cylinder's surface a node is still on it (draw
// mode face): GenCase v5.0.229 marks 266 nodes on a sphere of radius 4 dp (the nodes within
// 0.6 dp of it: 210 within 0.5 dp, 314 within 0.7 dp), 32 on a circle of radius 4 dp, and
// 362 on a cylinder of radius 4 dp and length 8 dp (tests/solver/case/data/gencase); a line
// takes the same reach.
constexpr double kSurface = 0.6;

/// An integral lattice coordinate as a node index, saturated at +-2^52 nodes: far outside any
/// definition (the reader allows at most 4e9 nodes an axis), so a shape drawn at 1e60 m is
/// clipped away like any shape outside the box, where the plain conversion would overflow.
std::int64_t node(double v) {
  constexpr double kLimit = 4503599627370496.0;                   // 2^52
  if (!(v > -kLimit)) return -static_cast<std::int64_t>(kLimit);  // and NaN
  if (v > kLimit) return static_cast<std::int64_t>(kLimit);
  return static_cast<std::int64_t>(v);
}
// Conservative node ranges of a shape's cells (triangles, polygons): every node whose cell
// [r - 1/2, r + 1/2] overlaps [a, b].
std::int64_t lo_draw(double a) { return node(std::ceil(a - 0.5 - kEps)); }
std::int64_t hi_draw(double b) { return node(std::floor(b + 0.5 + kEps)); }
/// GenCase's nearest node R(r) = floor(r + 1/2) (lattice.hpp), without tolerance: a box edge
/// at x = 0.005 m over nodes 0.01 m apart anchored at -0.5 m, (0.005 + 0.5) / 0.01 =
/// 50.49999999999999 in double precision, takes node 50 in GenCase v5.0.229 as here.
std::int64_t nearest(double x) { return node(std::floor(x + 0.5)); }

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

IBox unite(const IBox& a, const IBox& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  IBox r;
  for (std::size_t i = 0; i < 3; ++i) {
    r.lo[i] = std::min(a.lo[i], b.lo[i]);
    r.hi[i] = std::max(a.hi[i], b.hi[i]);
  }
  return r;
}

IBox intersect(const IBox& a, const IBox& b) {
  IBox r;
  for (std::size_t i = 0; i < 3; ++i) {
    r.lo[i] = std::max(a.lo[i], b.lo[i]);
    r.hi[i] = std::min(a.hi[i], b.hi[i]);
  }
  return r;
}

Lattice::Lattice(double dp, Vec3 anchor, IVec count, bool two_d)
    : dp_(dp), anchor_(anchor), two_d_(two_d) {
  definition_.lo = {0, 0, 0};
  definition_.hi = {count[0] - 1, count[1] - 1, count[2] - 1};
}

IBox Lattice::bounds(const Shape& shape) const {
  IBox b;
  auto points_box = [&](const std::vector<Vec3>& pts, double pad) {
    IBox r;
    for (std::size_t i = 0; i < 3; ++i) {
      double lo = 1e300, hi = -1e300;
      for (const Vec3& p : pts) {
        lo = std::min(lo, rel(p[i], static_cast<int>(i)));
        hi = std::max(hi, rel(p[i], static_cast<int>(i)));
      }
      r.lo[i] = node(std::floor(lo - pad)) - 1;
      r.hi[i] = node(std::ceil(hi + pad)) + 1;
    }
    return r;
  };
  std::visit(Overloaded{
                 [&](const SolidBox& s) {
                   b = points_box({s.lo, s.hi}, 0.0);
                 },
                 [&](const BoxFaces& s) {
                   b = points_box({s.lo, s.hi}, 0.0);
                 },
                 [&](const Triangle& s) {
                   b = points_box({s.a, s.b, s.c}, 0.0);
                 },
                 [&](const TriangleStack& s) {
                   std::vector<Vec3> pts;
                   for (const Triangle& t : s.layers) pts.insert(pts.end(), {t.a, t.b, t.c});
                   b = points_box(pts, 0.0);
                 },
                 [&](const Segment& s) {
                   b = points_box({s.a, s.b}, 0.0);
                   if (s.y_range) {
                     b.lo[1] = node(std::floor(rel(s.y_range->first, 1))) - 1;
                     b.hi[1] = node(std::ceil(rel(s.y_range->second, 1))) + 1;
                   }
                 },
                 [&](const FilledPolygonXZ& s) {
                   b = points_box(s.points, 0.0);
                   if (s.y_range) {
                     b.lo[1] = node(std::floor(rel(s.y_range->first, 1))) - 1;
                     b.hi[1] = node(std::ceil(rel(s.y_range->second, 1))) + 1;
                   }
                 },
                 [&](const Sphere& s) { b = points_box({s.centre}, s.radius / dp_ + 1.0); },
                 [&](const Cylinder& s) {
                   b = points_box({s.a, s.b}, s.radius / dp_ + 1.0);
                 },
                 [&](const FillBox& s) {
                   b = points_box({s.lo, s.hi}, 0.0);
                 },
                 [&](const Point& s) { b = points_box({s.p}, 0.0); },
                 // Void nodes anywhere may be redrawn: then the whole definition.
                 [&](const Redraw& s) {
                   b = s.boxed ? points_box({s.lo, s.hi}, 0.0) : s.from[0] ? definition_ : IBox{};
                 },
                 [&](const RedrawNear& s) {
                   b = s.boxed ? points_box({s.lo, s.hi}, 0.0) : s.target[0] ? definition_ : IBox{};
                 },
                 [&](const Polyhedron& s) {
                   std::vector<Vec3> pts;
                   for (const Triangle& t : s.faces) pts.insert(pts.end(), {t.a, t.b, t.c});
                   b = points_box(pts, 1.0);
                 },
             },
             shape);
  if (two_d_) {
    b.lo[1] = 0;
    b.hi[1] = 0;
  }
  return intersect(b, definition_);
}

void Lattice::allocate(const IBox& box) {
  region_ = intersect(box, definition_);
  if (region_.empty()) {
    cells_.clear();
    return;
  }
  for (std::size_t i = 0; i < 3; ++i)
    size_[i] = static_cast<std::size_t>(region_.hi[i] - region_.lo[i] + 1);
  const double total =
      static_cast<double>(size_[0]) * static_cast<double>(size_[1]) * static_cast<double>(size_[2]);
  if (total > 4.0e9)
    throw std::invalid_argument(
        "the drawn geometry spans more than 4e9 lattice nodes; use a "
        "larger dp or a smaller definition box");
  cells_.assign(size_[0] * size_[1] * size_[2], 0);
}

bool Lattice::inside(const IVec& n) const {
  for (std::size_t i = 0; i < 3; ++i)
    if (n[i] < region_.lo[i] || n[i] > region_.hi[i]) return false;
  return true;
}

std::size_t Lattice::index(const IVec& n) const {
  return static_cast<std::size_t>(n[0] - region_.lo[0]) +
         size_[0] * (static_cast<std::size_t>(n[1] - region_.lo[1]) +
                     size_[1] * static_cast<std::size_t>(n[2] - region_.lo[2]));
}

void Lattice::set(const IVec& n, std::uint8_t code) {
  if (inside(n)) cells_[index(n)] = code;
}

std::uint8_t Lattice::at(const IVec& n) const { return inside(n) ? cells_[index(n)] : 0; }

Vec3 Lattice::position(const IVec& n) const {
  return {anchor_[0] + static_cast<double>(n[0]) * dp_,
          anchor_[1] + static_cast<double>(n[1]) * dp_,
          anchor_[2] + static_cast<double>(n[2]) * dp_};
}

std::int64_t Lattice::draw(const Shape& shape, std::uint8_t code) {
  if (region_.empty()) return 0;
  std::int64_t filled = 0;
  std::visit(Overloaded{
                 [&](const SolidBox& s) { draw_solid_box(s, code); },
                 [&](const BoxFaces& s) { draw_faces(s, code); },
                 [&](const Triangle& s) { draw_triangle(s, code); },
                 [&](const TriangleStack& s) { draw_triangle_stack(s, code); },
                 [&](const Segment& s) { draw_segment(s, code); },
                 [&](const FilledPolygonXZ& s) { draw_polygon(s, code); },
                 [&](const Sphere& s) { draw_sphere(s, code); },
                 [&](const Cylinder& s) { draw_cylinder(s, code); },
                 [&](const FillBox& s) { filled = fill(s, code); },
                 [&](const Point& s) { draw_point(s, code); },
                 [&](const Polyhedron& s) { draw_polyhedron(s, code); },
                 [&](const Redraw& s) { redraw(s, code); },
                 [&](const RedrawNear& s) { redraw_near(s, code); },
             },
             shape);
  return filled;
}

bool Lattice::strictly_inside(const IBox& span, const IVec& n) const {
  for (std::size_t i = 0; i < 3; ++i) {
    if (two_d_ && i == 1) continue;
    if (n[i] <= span.lo[i] || n[i] >= span.hi[i]) return false;
  }
  return true;
}

void Lattice::redraw(const Redraw& r, std::uint8_t code) {
  if (cells_.empty()) return;
  const IBox span = r.boxed ? box_span(r.lo, r.hi) : IBox{};
  IVec n{};
  for (n[2] = region_.lo[2]; n[2] <= region_.hi[2]; ++n[2])
    for (n[1] = region_.lo[1]; n[1] <= region_.hi[1]; ++n[1])
      for (n[0] = region_.lo[0]; n[0] <= region_.hi[0]; ++n[0]) {
        std::uint8_t& c = cells_[index(n)];
        if (r.from[c] && (!r.boxed || strictly_inside(span, n))) c = code;
      }
}

void Lattice::redraw_near(const RedrawNear& r, std::uint8_t code) {
  if (cells_.empty()) return;
  const IBox span = r.boxed ? box_span(r.lo, r.hi) : IBox{};
  const int dy = two_d_ ? 0 : 1;
  auto node_of = [&](std::size_t k) {
    return IVec{region_.lo[0] + static_cast<int>(k % size_[0]),
                region_.lo[1] + static_cast<int>((k / size_[0]) % size_[1]),
                region_.lo[2] + static_cast<int>(k / (size_[0] * size_[1]))};
  };
  // Calls fn(k) for each neighbour k of node n inside the region.
  auto neighbours = [&](const IVec& n, auto&& fn) {
    for (int a = -1; a <= 1; ++a)
      for (int b = -dy; b <= dy; ++b)
        for (int c = -1; c <= 1; ++c) {
          if (a == 0 && b == 0 && c == 0) continue;
          const IVec m{n[0] + a, n[1] + b, n[2] + c};
          if (inside(m)) fn(index(m));
        }
  };
  auto takes = [&](std::size_t k) {
    const std::uint8_t c = cells_[k];
    if (!r.target[c] || c == code) return false;
    const IVec n = node_of(k);
    if (r.boxed && !strictly_inside(span, n)) return false;
    bool near = false;
    neighbours(n, [&](std::size_t m) { near = near || r.border[cells_[m]]; });
    return near;
  };
  // The first round looks at every node; a later one only at the neighbours of the nodes the
  // round before changed, the only ones whose neighbourhood changed (each other target next
  // to a border was changed already). So the cost is a scan plus the changed nodes' rings.
  std::vector<std::size_t> hit, next;
  for (std::size_t k = 0; k < cells_.size(); ++k)
    if (takes(k)) hit.push_back(k);
  for (int round = 1; !hit.empty(); ++round) {
    for (std::size_t k : hit) cells_[k] = code;
    if (round == r.times) break;
    next.clear();
    for (std::size_t k : hit) neighbours(node_of(k), [&](std::size_t m) { next.push_back(m); });
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    hit.clear();
    for (std::size_t k : next)
      if (takes(k)) hit.push_back(k);
  }
}

IBox Lattice::box_span(const Vec3& lo, const Vec3& hi) const {
  IBox r;
  for (std::size_t i = 0; i < 3; ++i) {
    r.lo[i] = nearest(rel(lo[i], static_cast<int>(i)));
    r.hi[i] = nearest(rel(hi[i], static_cast<int>(i)));
  }
  if (two_d_) r.lo[1] = r.hi[1] = 0;
  return r;
}

void Lattice::draw_solid_box(const SolidBox& b, std::uint8_t code) {
  const IBox span = box_span(b.lo, b.hi);
  const IBox r = intersect(span, region_);
  if (r.empty()) return;
  // Interior: strictly inside the span on every axis that has an extent (not y in 2D).
  auto inside = [&](const IVec& n) {  // strictly inside the span
    for (std::size_t i = 0; i < 3; ++i) {
      if (two_d_ && i == 1) continue;
      if (n[i] <= span.lo[i] || n[i] >= span.hi[i]) return false;
    }
    return true;
  };
  // GenCase v5.0.229 also counts two vertical edges of a 3D box in its solid mode, (x min,
  // y max) and (x max, y min), between the top and the bottom (they stay in face mode too):
  // 1336 nodes in solid mode for a 17 x 13 x 10 box, not 1320, and 890 in face mode
  // (tests/solver/case/data/gencase/box3d_mode_*.xml).
  auto edge = [&](const IVec& n) {
    return !two_d_ && n[2] > span.lo[2] && n[2] < span.hi[2] &&
           ((n[0] == span.lo[0] && n[1] == span.hi[1]) ||
            (n[0] == span.hi[0] && n[1] == span.lo[1]));
  };
  auto interior = [&](const IVec& n) { return inside(n) || edge(n); };
  IVec n{};
  for (n[2] = r.lo[2]; n[2] <= r.hi[2]; ++n[2])
    for (n[1] = r.lo[1]; n[1] <= r.hi[1]; ++n[1])
      for (n[0] = r.lo[0]; n[0] <= r.hi[0]; ++n[0])
        if ((b.interior && interior(n)) || (b.surface && !inside(n))) cells_[index(n)] = code;
}

namespace {

/// Squared distance from p to the triangle (a, b, c) (Ericson, Real-Time Collision Detection,
/// 2005, sec. 5.1.5, closest point on a triangle).
double dist2_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  auto sub = [](const Vec3& u, const Vec3& v) {
    return Vec3{u[0] - v[0], u[1] - v[1], u[2] - v[2]};
  };
  auto dot = [](const Vec3& u, const Vec3& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  auto d2 = [&](const Vec3& q) {
    const Vec3 r = sub(p, q);
    return dot(r, r);
  };
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2a = dot(ac, ap);
  if (d1 <= 0 && d2a <= 0) return d2(a);
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return d2(b);
  const double vc = d1 * d4 - d3 * d2a;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return d2({a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]});
  }
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return d2(c);
  const double vb = d5 * d2a - d1 * d6;
  if (vb <= 0 && d2a >= 0 && d6 <= 0) {
    const double w = d2a / (d2a - d6);
    return d2({a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]});
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return d2({b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2])});
  }
  const double den = 1.0 / (va + vb + vc);
  const double v = vb * den, w = vc * den;
  return d2(
      {a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w});
}

}  // namespace

void Lattice::draw_polyhedron(const Polyhedron& ph, std::uint8_t code) {
  // In lattice units.
  std::vector<Triangle> t;
  for (const Triangle& f : ph.faces) {
    Triangle q;
    for (int k = 0; k < 3; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      q.a[kk] = rel(f.a[kk], k);
      q.b[kk] = rel(f.b[kk], k);
      q.c[kk] = rel(f.c[kk], k);
    }
    t.push_back(q);
  }
  const IBox box = intersect(bounds(ph), region_);
  if (box.empty()) return;
  IVec n{};
  std::vector<double> zs;
  for (n[1] = box.lo[1]; n[1] <= box.hi[1]; ++n[1])
    for (n[0] = box.lo[0]; n[0] <= box.hi[0]; ++n[0]) {
      // Crossings of the column (x, y) with the faces: inside between pairs.
      zs.clear();
      const double x = static_cast<double>(n[0]), y = static_cast<double>(n[1]);
      if (ph.interior)
        for (const Triangle& q : t) {
          const double det =
              (q.b[0] - q.a[0]) * (q.c[1] - q.a[1]) - (q.c[0] - q.a[0]) * (q.b[1] - q.a[1]);
          if (std::abs(det) < 1e-12) continue;  // a face parallel to the column
          const double u =
              ((x - q.a[0]) * (q.c[1] - q.a[1]) - (q.c[0] - q.a[0]) * (y - q.a[1])) / det;
          const double v =
              ((q.b[0] - q.a[0]) * (y - q.a[1]) - (x - q.a[0]) * (q.b[1] - q.a[1])) / det;
          // Half-open edges so that a column through a shared edge counts it once.
          if (u < -1e-12 || v < -1e-12 || u + v > 1.0 + 1e-12) continue;
          zs.push_back(q.a[2] + u * (q.b[2] - q.a[2]) + v * (q.c[2] - q.a[2]));
        }
      std::sort(zs.begin(), zs.end());
      zs.erase(std::unique(zs.begin(), zs.end(),
                           [](double a, double b) { return std::abs(a - b) < 1e-9; }),
               zs.end());
      for (n[2] = box.lo[2]; n[2] <= box.hi[2]; ++n[2]) {
        const double z = static_cast<double>(n[2]);
        bool in = false;
        if (ph.interior && zs.size() >= 2)
          for (std::size_t k = 0; k + 1 < zs.size(); k += 2)
            in = in || (z > zs[k] + kEps && z < zs[k + 1] - kEps);
        bool on = false;
        if (ph.surface)
          for (const Triangle& q : t)
            if (dist2_triangle({x, y, z}, q.a, q.b, q.c) <= kSurface * kSurface + 1e-9) {
              on = true;
              break;
            }
        std::uint8_t& cell = cells_[index(n)];
        if (on || (in && !(ph.interior_void_only && cell != 0))) cell = code;
      }
    }
}

void Lattice::draw_point(const Point& p, std::uint8_t code) {
  IVec n{nearest(rel(p.p[0], 0)), two_d_ ? 0 : nearest(rel(p.p[1], 1)), nearest(rel(p.p[2], 2))};
  set(n, code);
}

void Lattice::draw_faces(const BoxFaces& b, std::uint8_t code) {
  // face bit -> (axis, which end)
  const std::array<std::pair<int, int>, 6> faces = {
      {{2, 0}, {2, 1}, {0, 0}, {0, 1}, {1, 0}, {1, 1}}};
  for (std::size_t f = 0; f < 6; ++f) {
    if ((b.faces & (1u << f)) == 0) continue;
    const auto axis = static_cast<std::size_t>(faces[f].first);
    IBox r = box_span(b.lo, b.hi);
    const double c = faces[f].second == 0 ? b.lo[axis] : b.hi[axis];
    r.lo[axis] = r.hi[axis] = nearest(rel(c, static_cast<int>(axis)));
    r = intersect(r, region_);
    if (r.empty()) continue;
    IVec n{};
    for (n[2] = r.lo[2]; n[2] <= r.hi[2]; ++n[2])
      for (n[1] = r.lo[1]; n[1] <= r.hi[1]; ++n[1])
        for (n[0] = r.lo[0]; n[0] <= r.hi[0]; ++n[0]) cells_[index(n)] = code;
  }
}

void Lattice::draw_triangle_stack(const TriangleStack& t, std::uint8_t code) {
  if (!two_d_) {
    draw_polyhedron(Polyhedron{t.layers, false, true}, code);
    return;
  }
  ColumnSpans spans;
  for (const Triangle& layer : t.layers) draw_triangle(layer, code, &spans);
  const std::size_t w = spans.w, u = (w + 1) % 3, v = (w + 2) % 3;
  for (const auto& [uv, range] : spans.span) {
    IVec n{};
    n[u] = uv.first;
    n[v] = uv.second;
    for (n[w] = range.first + 1; n[w] < range.second; ++n[w]) set(n, code);
  }
}

void Lattice::draw_triangle(const Triangle& t, std::uint8_t code, ColumnSpans* spans) {
  if (!two_d_ && !spans) {
    draw_polyhedron(Polyhedron{{t}, false, true}, code);
    return;
  }
  Vec3 p[3];
  for (int i = 0; i < 3; ++i) {
    const Vec3& src = i == 0 ? t.a : (i == 1 ? t.b : t.c);
    for (int k = 0; k < 3; ++k)
      p[i][static_cast<std::size_t>(k)] = rel(src[static_cast<std::size_t>(k)], k);
  }
  const Vec3 e1{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
  const Vec3 e2{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
  const Vec3 nrm{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                 e1[0] * e2[1] - e1[1] * e2[0]};
  std::size_t w = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(nrm[i]) > std::abs(nrm[w])) w = i;
  if (std::abs(nrm[w]) < 1e-12) {  // degenerate: draw its edges
    draw_segment({t.a, t.b}, code);
    draw_segment({t.b, t.c}, code);
    return;
  }
  const std::size_t u = (w + 1) % 3, v = (w + 2) % 3;
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (const Vec3& q : p) {
    umin = std::min(umin, q[u]);
    umax = std::max(umax, q[u]);
    vmin = std::min(vmin, q[v]);
    vmax = std::max(vmax, q[v]);
  }
  // Edge half-planes in (u, v), oriented so that the triangle is on the negative side.
  struct Edge {
    double mu, mv, c;
  } edges[3];
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % 3];
    const Vec3& o = p[(i + 2) % 3];
    double mu = b[v] - a[v], mv = -(b[u] - a[u]);
    if (mu * (o[u] - a[u]) + mv * (o[v] - a[v]) > 0) {
      mu = -mu;
      mv = -mv;
    }
    edges[i] = {mu, mv, mu * a[u] + mv * a[v]};
  }
  const std::int64_t p0 = std::max(lo_draw(umin), region_.lo[u]);
  const std::int64_t p1 = std::min(hi_draw(umax), region_.hi[u]);
  const std::int64_t q0 = std::max(lo_draw(vmin), region_.lo[v]);
  const std::int64_t q1 = std::min(hi_draw(vmax), region_.hi[v]);
  for (std::int64_t pu = p0; pu <= p1; ++pu) {
    for (std::int64_t qv = q0; qv <= q1; ++qv) {
      const double cu = static_cast<double>(pu), cv = static_cast<double>(qv);
      bool overlap = true;
      for (const Edge& e : edges) {
        const double d = e.mu * cu + e.mv * cv - e.c - 0.5 * (std::abs(e.mu) + std::abs(e.mv));
        if (d > kEps * std::hypot(e.mu, e.mv)) {
          overlap = false;
          break;
        }
      }
      if (!overlap) continue;
      const double ww = p[0][w] - (nrm[u] * (cu - p[0][u]) + nrm[v] * (cv - p[0][v])) / nrm[w];
      IVec n{};
      n[u] = pu;
      n[v] = qv;
      n[w] = nearest(ww);
      set(n, code);
      if (spans) {
        spans->w = w;
        const auto [it, fresh] = spans->span.try_emplace({pu, qv}, n[w], n[w]);
        if (!fresh) {
          it->second.first = std::min(it->second.first, n[w]);
          it->second.second = std::max(it->second.second, n[w]);
        }
      }
    }
  }
}

void Lattice::draw_segment(const Segment& s, std::uint8_t code) {
  if (s.y_range && !two_d_) {  // the line in each node plane (GenCase draws extrusions so)
    const std::int64_t j0 = std::max(nearest(rel(s.y_range->first, 1)), region_.lo[1]);
    const std::int64_t j1 = std::min(nearest(rel(s.y_range->second, 1)), region_.hi[1]);
    for (std::int64_t j = j0; j <= j1; ++j) {
      const double y = anchor_[1] + static_cast<double>(j) * dp_;
      draw_segment(Segment{{s.a[0], y, s.a[2]}, {s.b[0], y, s.b[2]}, std::nullopt}, code);
    }
    return;
  }
  // GenCase draws the line between the nodes nearest to its ends and marks, in each lattice
  // column t of its dominant axis between those ends, every node within 0.6 dp of it
  // (perpendicular distance): both rows where it passes between them. Measured on GenCase
  // v5.0.229 (tests/solver/case/data/gencase): a 1:15.7 slope doubles the 3 or 4 columns
  // where its height is within 0.1 dp of halfway between two rows (0.596 dp from a node
  // marked, 0.617 dp not); a 1:8 slope from (0, 0) to (16, 2) doubles columns 4 and 12 only;
  // a 45 degree line marks its diagonal nodes only (the others 0.707 dp away).
  constexpr double kReach = kSurface;
  IVec a{}, b{};
  for (std::size_t k = 0; k < 3; ++k) {
    a[k] = nearest(rel(s.a[k], static_cast<int>(k)));
    b[k] = nearest(rel(s.b[k], static_cast<int>(k)));
  }
  if (two_d_) a[1] = b[1] = 0;
  std::size_t d = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(b[i] - a[i]) > std::abs(b[d] - a[d])) d = i;
  const std::int64_t len = b[d] - a[d];
  if (len == 0) {  // both ends on one node
    set(a, code);
    return;
  }
  Vec3 dir{};
  double dn = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    dir[i] = static_cast<double>(b[i] - a[i]);
    dn += dir[i] * dir[i];
  }
  dn = std::sqrt(dn);
  for (double& x : dir) x /= dn;
  const std::int64_t t0 = std::max(std::min(a[d], b[d]), region_.lo[d]);
  const std::int64_t t1 = std::min(std::max(a[d], b[d]), region_.hi[d]);
  for (std::int64_t t = t0; t <= t1; ++t) {
    // The line's position in this column, and the candidate rows around it on the other axes.
    const double f = static_cast<double>(t - a[d]) / static_cast<double>(len);
    std::array<std::pair<std::int64_t, std::int64_t>, 3> rr{};
    for (std::size_t i = 0; i < 3; ++i) {
      const double c = static_cast<double>(a[i]) + f * static_cast<double>(b[i] - a[i]);
      rr[i] = i == d ? std::pair{t, t} : std::pair{node(std::floor(c)) - 1, node(std::ceil(c)) + 1};
    }
    if (two_d_) rr[1] = {0, 0};
    IVec n{};
    for (n[2] = rr[2].first; n[2] <= rr[2].second; ++n[2])
      for (n[1] = rr[1].first; n[1] <= rr[1].second; ++n[1])
        for (n[0] = rr[0].first; n[0] <= rr[0].second; ++n[0]) {
          Vec3 v{};
          double along = 0.0, dist2 = 0.0;
          for (std::size_t i = 0; i < 3; ++i) {
            v[i] = static_cast<double>(n[i] - a[i]);
            along += v[i] * dir[i];
          }
          for (std::size_t i = 0; i < 3; ++i) {
            const double r = v[i] - along * dir[i];
            dist2 += r * r;
          }
          if (dist2 <= kReach * kReach + 1e-9) set(n, code);
        }
  }
}

void Lattice::draw_polygon(const FilledPolygonXZ& poly, std::uint8_t code) {
  const std::size_t m = poly.points.size();
  std::vector<std::array<double, 2>> q(m);
  double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
  for (std::size_t i = 0; i < m; ++i) {
    q[i] = {rel(poly.points[i][0], 0), rel(poly.points[i][2], 2)};
    xmin = std::min(xmin, q[i][0]);
    xmax = std::max(xmax, q[i][0]);
    zmin = std::min(zmin, q[i][1]);
    zmax = std::max(zmax, q[i][1]);
  }
  std::int64_t j0 = two_d_ ? 0 : nearest(rel(poly.points[0][1], 1)), j1 = j0;
  if (poly.y_range && !two_d_) {
    j0 = nearest(rel(poly.y_range->first, 1));
    j1 = nearest(rel(poly.y_range->second, 1));
  }
  // A prism's end planes are faces too: filled in face mode.
  const std::int64_t cap0 = j0, cap1 = j1;
  if (poly.y_range && !two_d_) {
    j0 = std::max(j0, region_.lo[1]);
    j1 = std::min(j1, region_.hi[1]);
  }
  for (std::int64_t j = j0; j <= j1; ++j) {
    const bool cap = poly.y_range &&
                     ((j == cap0 && (poly.mask & 1u) == 0) || (j == cap1 && (poly.mask & 2u) == 0));
    if (!poly.fill && !cap) continue;
    for (std::int64_t k = std::max(lo_draw(zmin), region_.lo[2]);
         k <= std::min(hi_draw(zmax), region_.hi[2]); ++k) {
      for (std::int64_t i = std::max(lo_draw(xmin), region_.lo[0]);
           i <= std::min(hi_draw(xmax), region_.hi[0]); ++i) {
        const double x = static_cast<double>(i), z = static_cast<double>(k);
        bool in = false;  // even-odd rule
        for (std::size_t a = 0, b = m - 1; a < m; b = a++) {
          if ((q[a][1] > z) != (q[b][1] > z) &&
              x < (q[b][0] - q[a][0]) * (z - q[a][1]) / (q[b][1] - q[a][1]) + q[a][0])
            in = !in;
        }
        if (in && poly.strict) {
          for (std::size_t a = 0, b = m - 1; a < m && in; b = a++) {
            // On the edge b-a: collinear with it (cross product) and between its ends.
            const double ex = q[a][0] - q[b][0], ez = q[a][1] - q[b][1];
            const double px = x - q[b][0], pz = z - q[b][1];
            const double len2 = ex * ex + ez * ez, along = px * ex + pz * ez;
            if (std::abs(px * ez - pz * ex) <= 1e-9 * std::sqrt(len2) && along >= 0 &&
                along <= len2)
              in = false;
          }
        }
        if (in) set({i, j, k}, code);
      }
    }
  }
  if (poly.edges)
    for (std::int64_t j = j0; j <= j1; ++j) {
      const double y = anchor_[1] + static_cast<double>(j) * dp_;
      for (std::size_t a = 0; a < m; ++a) {
        if (a + 2 < 32 && (poly.mask & (4u << a)) != 0) continue;
        Vec3 pa = poly.points[a], pb = poly.points[(a + 1) % m];
        pa[1] = pb[1] = y;
        draw_segment({pa, pb}, code);
      }
    }
}

void Lattice::draw_sphere(const Sphere& s, std::uint8_t code) {
  // GenCase centres the sphere on the node nearest to its centre: a sphere of radius 2.58 dp
  // centred halfway between two nodes gets 81 nodes in solid mode (those within 2.58 dp of a
  // node), not 70 (GenCase v5.0.229, tests/solver/case/data/gencase).
  const Vec3 c{static_cast<double>(nearest(rel(s.centre[0], 0))),
               two_d_ ? 0.0 : static_cast<double>(nearest(rel(s.centre[1], 1))),
               static_cast<double>(nearest(rel(s.centre[2], 2)))};
  const double r = s.radius / dp_;
  const IBox box = intersect(bounds(s), region_);
  IVec n{};
  for (n[2] = box.lo[2]; n[2] <= box.hi[2]; ++n[2])
    for (n[1] = box.lo[1]; n[1] <= box.hi[1]; ++n[1])
      for (n[0] = box.lo[0]; n[0] <= box.hi[0]; ++n[0]) {
        const double dx = static_cast<double>(n[0]) - c[0];
        const double dy = two_d_ ? 0.0 : static_cast<double>(n[1]) - c[1];
        const double dz = static_cast<double>(n[2]) - c[2];
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        if ((s.interior && d <= r + kEps) || (s.surface && std::abs(d - r) <= kSurface + kEps))
          cells_[index(n)] = code;
      }
}

void Lattice::draw_cylinder(const Cylinder& cy, std::uint8_t code) {
  // The axis's ends on their nearest nodes, as for a sphere's centre (a disc of radius 2.58 dp
  // centred halfway between nodes: 21 nodes a layer in GenCase v5.0.229, those of a disc
  // centred on a node).
  auto snap = [&](const Vec3& p) {
    // In 2D the y of the ends stays as written: a cylinder along y is a disc in the plane.
    return Vec3{static_cast<double>(nearest(rel(p[0], 0))),
                two_d_ ? rel(p[1], 1) : static_cast<double>(nearest(rel(p[1], 1))),
                static_cast<double>(nearest(rel(p[2], 2)))};
  };
  const Vec3 a = snap(cy.a), b = snap(cy.b);
  Vec3 ax{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double len = std::sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
  if (len < 1e-12) return;
  for (double& x : ax) x /= len;
  const double r = cy.radius / dp_;
  const IBox box = intersect(bounds(cy), region_);
  IVec n{};
  for (n[2] = box.lo[2]; n[2] <= box.hi[2]; ++n[2])
    for (n[1] = box.lo[1]; n[1] <= box.hi[1]; ++n[1])
      for (n[0] = box.lo[0]; n[0] <= box.hi[0]; ++n[0]) {
        const Vec3 d{static_cast<double>(n[0]) - a[0], static_cast<double>(n[1]) - a[1],
                     static_cast<double>(n[2]) - a[2]};
        const double s = d[0] * ax[0] + d[1] * ax[1] + d[2] * ax[2];
        const double rx = d[0] - s * ax[0], ry = d[1] - s * ax[1], rz = d[2] - s * ax[2];
        const double radial = std::sqrt(rx * rx + ry * ry + rz * rz);
        const bool within = s >= -kEps && s <= len + kEps && radial <= r + kEps;
        // The tube: within 0.6 dp of the mantle, along the axis to 0.6 dp past the caps; a cap:
        // its disc within 0.6 dp of its plane (GenCase v5.0.229: 362 nodes on a cylinder of
        // radius 4 dp and length 8 dp, 325 without one cap, 288 without both, 98 for the caps
        // alone, tests/solver/case/data/gencase/cylinder3d_mask*.xml).
        const bool tube = (cy.mask & 4u) == 0 && std::abs(radial - r) <= kSurface + kEps &&
                          s >= -kSurface - kEps && s <= len + kSurface + kEps;
        const bool cap_a =
            (cy.mask & 1u) == 0 && std::abs(s) <= kSurface + kEps && radial <= r + kEps;
        const bool cap_b =
            (cy.mask & 2u) == 0 && std::abs(s - len) <= kSurface + kEps && radial <= r + kEps;
        const bool surface = tube || cap_a || cap_b;
        const bool inner = cy.mask == 0 && within;
        if ((cy.interior && inner) || ((cy.surface || cy.mask != 0) && surface))
          cells_[index(n)] = code;
      }
}

IBox Lattice::fill_limits(const FillBox& f) const {
  // The nodes strictly inside the box's span R(lo)..R(hi) (lattice.hpp).
  IBox lim = box_span(f.lo, f.hi);
  for (std::size_t i = 0; i < 3; ++i) {
    if (two_d_ && i == 1) continue;
    ++lim.lo[i];
    --lim.hi[i];
  }
  return intersect(lim, region_);
}

std::optional<IVec> Lattice::resting_on_nothing(const FillBox& f, std::uint8_t code) const {
  const IBox lim = fill_limits(f);
  if (lim.empty()) return std::nullopt;
  const double sx = rel(f.seed[0], 0), sy = two_d_ ? 0.0 : rel(f.seed[1], 1);
  std::optional<IVec> best;
  double best_d = 0.0;
  IVec n{};
  n[2] = lim.lo[2];
  for (n[1] = lim.lo[1]; n[1] <= lim.hi[1]; ++n[1])
    for (n[0] = lim.lo[0]; n[0] <= lim.hi[0]; ++n[0]) {
      if (at(n) != code) continue;
      // Nothing anywhere below it in its column: a gap of void rows above a floor (a fill box
      // drawn a little inside its tank) is not a leak.
      IVec below = n;
      bool held = false;
      for (below[2] = n[2] - 1; below[2] >= region_.lo[2] && !held; --below[2])
        held = at(below) != 0;
      if (held) continue;
      const double d = std::hypot(static_cast<double>(n[0]) - sx, static_cast<double>(n[1]) - sy);
      if (!best || d < best_d) {
        best = n;
        best_d = d;
      }
    }
  return best;
}

std::int64_t Lattice::fill(const FillBox& f, std::uint8_t code) {
  const IBox lim = fill_limits(f);
  IVec seed{nearest(rel(f.seed[0], 0)), two_d_ ? 0 : nearest(rel(f.seed[1], 1)),
            nearest(rel(f.seed[2], 2))};
  auto in_lim = [&](const IVec& n) {
    for (std::size_t i = 0; i < 3; ++i)
      if (n[i] < lim.lo[i] || n[i] > lim.hi[i]) return false;
    return true;
  };
  if (lim.empty() || !in_lim(seed) || cells_[index(seed)] != 0) return -1;
  std::int64_t count = 0;
  std::vector<IVec> stack{seed};
  cells_[index(seed)] = code;
  while (!stack.empty()) {
    const IVec n = stack.back();
    stack.pop_back();
    ++count;
    if (fill_stops_on_leak_ && n[2] == lim.lo[2]) {
      IVec below = n;
      bool held = false;
      for (below[2] = n[2] - 1; below[2] >= region_.lo[2] && !held; --below[2])
        held = at(below) != 0;
      if (!held) return count;  // resting_on_nothing() reports it
    }
    for (std::size_t axis = 0; axis < 3; ++axis) {
      for (int dir = -1; dir <= 1; dir += 2) {
        IVec m = n;
        m[axis] += dir;
        if (!in_lim(m)) continue;
        std::uint8_t& c = cells_[index(m)];
        if (c != 0) continue;
        c = code;
        stack.push_back(m);
      }
    }
  }
  return count;
}

}  // namespace wavetank::solver::detail
