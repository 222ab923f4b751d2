// Boundary normals for mDBC: GenCase's <normals> (the vector from each boundary particle to
// the nearest point of the geometry saved by <shapeout>) and DualSPHysics's <initialize>
// boundnormal_set / boundnormal_plane / boundnormal_sphere (JSphInitialize: the vector from the
// particle to its orthogonal projection on the plane or sphere). Both give the vector from the
// particle to the boundary limit [m] (maxdisth and distanceh bound that distance); the case
// keeps twice it, the vector to the ghost node x_g = x_b + n (the boundary point mirrored
// through the limit, English et al. 2022), as DualSPHysics does once all normals are
// loaded (JSph::ConfigBoundNormals: "normals to point from boundary particle to ghost node
// (full distance)", boundnormal *= 2).
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "case_parts.hpp"

namespace wavetank::solver::detail {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 mul(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, sec. 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return add(a, mul(ab, d1 / (d1 - d3)));
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return add(a, mul(ac, d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return add(b, mul(sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denom = 1.0 / (va + vb + vc);
  return add(a, add(mul(ab, vb * denom), mul(ac, vc * denom)));
}

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = sub(b, a);
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(sub(p, a), ab) / l2, 0.0, 1.0) : 0.0;
  return add(a, mul(ab, t));
}

bool is_bound(ParticleKind k) { return k != ParticleKind::fluid; }

/// The user mkbound of particle i.
std::uint32_t mkbound_of(const Case& c, std::size_t i) {
  return c.particles.mk[i] - c.mk_bound_first;
}

bool selected(const std::vector<std::uint32_t>& mks, std::uint32_t mk) {
  return std::find(mks.begin(), mks.end(), mk) != mks.end();
}

void geometry_normals(ReaderContext& ctx, const Geometry& g, pugi::xml_node normals) {
  const XmlSource& src = ctx.src;
  Case& c = ctx.out;
  double distanceh = 2.0;
  if (const pugi::xml_node d = normals.child("distanceh"))
    distanceh = src.number(d, "value", ctx.vars);
  const pugi::xml_node gf = src.child(normals, "geometryfile");
  std::string file = src.text(gf, "file");
  // "[CaseName]_NAME_Actual.vtk" names the shapes saved by <shapeout file="NAME">.
  const std::string prefix = "[CaseName]_";
  std::string set = file;
  if (set.rfind(prefix, 0) == 0) set = set.substr(prefix.size());
  for (const char* suffix : {"_Actual.vtk", "_Dp.vtk", ".vtk"}) {
    const std::string s = suffix;
    if (set.size() > s.size() && set.compare(set.size() - s.size(), s.size(), s) == 0) {
      set = set.substr(0, set.size() - s.size());
      break;
    }
  }
  const auto it = g.shape_sets.find(set);
  if (it == g.shape_sets.end() || it->second.empty())
    src.fail(gf, "file",
             fmt::format("no shapes were saved as \"{}\" by a <shapeout file=\"{}\"> (external "
                         "geometry files are not supported)",
                         set, set));
  struct Tri {
    Vec3 a, b, c;
  };
  std::vector<Tri> tris;
  std::vector<Segment> segs;
  std::vector<Sphere> spheres;
  for (const Shape& s : it->second) {
    if (const auto* t = std::get_if<Triangle>(&s)) {
      tris.push_back({t->a, t->b, t->c});
    } else if (const auto* l = std::get_if<Segment>(&s)) {
      segs.push_back(*l);
    } else if (const auto* sp = std::get_if<Sphere>(&s)) {
      spheres.push_back(*sp);
    } else {
      src.fail(gf, "file",
               "normals from this kind of shape are not supported (extrusions, lines, triangles, "
               "spheres)");
    }
  }
  const double maxdist = distanceh * c.constants.h;
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    if (!is_bound(c.particles.kind[i])) continue;
    const Vec3& p = c.particles.position[i];
    double best = std::numeric_limits<double>::max();
    Vec3 q{};
    auto consider = [&](const Vec3& x) {
      const Vec3 d = sub(x, p);
      const double dd = dot(d, d);
      if (dd < best) {
        best = dd;
        q = x;
      }
    };
    for (const Tri& t : tris) consider(closest_on_triangle(p, t.a, t.b, t.c));
    for (const Segment& s : segs) {
      Vec3 a = s.a, b = s.b;
      if (c.two_d) a[1] = b[1] = p[1];
      consider(closest_on_segment(p, a, b));
    }
    for (const Sphere& s : spheres) {
      Vec3 ctr = s.centre;
      if (c.two_d) ctr[1] = p[1];
      const Vec3 d = sub(p, ctr);
      const double r = norm(d);
      if (r > 0) consider(add(ctr, mul(d, s.radius / r)));
    }
    if (best <= maxdist * maxdist) c.particles.normal[i] = sub(q, p);
  }
}

void initialize_normals(ReaderContext& ctx, pugi::xml_node init) {
  const XmlSource& src = ctx.src;
  Case& c = ctx.out;
  for (pugi::xml_node op : init.children()) {
    if (is_comment(op)) continue;
    const std::string name = op.name();
    if (name != "boundnormal_set" && name != "boundnormal_plane" && name != "boundnormal_sphere")
      src.fail(op,
               "initialize operation not supported (boundnormal_set, boundnormal_plane, "
               "boundnormal_sphere)");
    if (op.child("onlypos")) src.fail(op.child("onlypos"), "<onlypos> filters are not supported");
    const std::vector<std::uint32_t> mks = parse_mk_list(src, op, "mkbound");
    double maxdisth = 2.0;
    if (const pugi::xml_node m = op.child("maxdisth")) maxdisth = src.number(m, "v", ctx.vars);
    const double maxdist =
        maxdisth > 0 ? maxdisth * c.constants.h : std::numeric_limits<double>::max();
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
      if (is_bound(c.particles.kind[i]) && selected(mks, mkbound_of(c, i))) idx.push_back(i);
    if (idx.empty()) src.fail(op, "mkbound", "no boundary particles have this mkbound");
    if (name == "boundnormal_set") {
      const Vec3 n = src.vec3(src.child(op, "normal"), ctx.vars);
      for (std::size_t i : idx) c.particles.normal[i] = n;
    } else if (name == "boundnormal_plane") {
      Vec3 n = src.vec3(src.child(op, "normal"), ctx.vars);
      const double ln = norm(n);
      if (ln <= 0) src.fail(op.child("normal"), "normal is zero");
      n = mul(n, 1.0 / ln);
      const pugi::xml_node pt = src.child(op, "point");
      Vec3 point;
      if (src.boolean(pt, "auto", false)) {
        // The outermost particle along the normal plus limitdist * dp (default 0.5 dp).
        double limitdist = 0.5;
        if (const pugi::xml_node l = op.child("limitdist"))
          limitdist = src.number(l, "vdp", ctx.vars);
        double far = -std::numeric_limits<double>::max();
        for (std::size_t i : idx) far = std::max(far, dot(c.particles.position[i], n));
        point = mul(n, far + limitdist * c.dp);
      } else {
        point = src.vec3(pt, ctx.vars);
      }
      for (std::size_t i : idx) {
        const Vec3& p = c.particles.position[i];
        const Vec3 v = mul(n, dot(sub(point, p), n));  // to the orthogonal projection
        c.particles.normal[i] = norm(v) < maxdist ? v : Vec3{0, 0, 0};
      }
    } else {
      const Vec3 ctr = src.vec3(src.child(op, "center"), ctx.vars);
      const double r = src.number(src.child(op, "radius"), "v", ctx.vars);
      const pugi::xml_node in = src.child(op, "inside");
      const bool inside = src.boolean(in, "v", true);
      for (std::size_t i : idx) {
        const Vec3& p = c.particles.position[i];
        const double dist = norm(sub(p, ctr));
        const double dissurf = r - dist;  // inside: +, outside: -
        Vec3 v{0, 0, 0};
        if (dist > 0 && ((inside && dissurf > 0 && dissurf <= maxdist) ||
                         (!inside && dissurf < 0 && -dissurf <= maxdist)))
          v = sub(add(ctr, mul(sub(p, ctr), r / dist)), p);
        c.particles.normal[i] = v;
      }
    }
  }
}

}  // namespace

void compute_normals(ReaderContext& ctx, const Geometry& g, pugi::xml_node normals,
                     pugi::xml_node initialize) {
  if (normals) geometry_normals(ctx, g, normals);
  if (initialize) initialize_normals(ctx, initialize);
  // From the vectors to the boundary limit to the vectors to the ghost nodes (see the file
  // comment): without this the ghost node of every layer of a wall sits on the limit itself.
  for (Vec3& n : ctx.out.particles.normal) n = mul(n, 2.0);
}

}  // namespace wavetank::solver::detail
