// <motion>, <special> (wavepaddles, damping, gauges) and the motion files of a case.
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/core.h>

#include "case_parts.hpp"

namespace wavetank::solver::detail {

namespace {

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

/// Checks that every (non-comment) child of n is one of `allowed`.
void only_children(const XmlSource& src, pugi::xml_node n, const std::set<std::string>& allowed,
                   const std::string& what) {
  for (pugi::xml_node c : n.children()) {
    if (is_comment(c)) continue;
    if (!allowed.count(c.name())) src.fail(c, fmt::format("not supported in {}", what));
  }
}

Motion* motion_of(Case& out, std::uint32_t mkbound) {
  for (Motion& m : out.motions)
    if (m.mkbound == mkbound) return &m;
  return nullptr;
}

void read_piston(ReaderContext& ctx, pugi::xml_node p) {
  const XmlSource& src = ctx.src;
  only_children(
      src, p,
      {"mkbound", "start", "duration", "depth", "pistondir", "waveorder", "waveheight",
       "waveperiod", "gainstroke", "phase", "ramp", "savemotion", "usefiledata", "awas_zsurf"},
      "<piston>");
  const int mk = src.integer(src.child(p, "mkbound"), "value", ctx.vars);
  Motion* m = mk >= 0 ? motion_of(ctx.out, static_cast<std::uint32_t>(mk)) : nullptr;
  if (m == nullptr)
    src.fail(src.child(p, "mkbound"), "value",
             fmt::format("mkbound {} has no <objreal> in <motion> (DualSPHysics needs the paddle "
                         "to be a moving boundary, e.g. with <mvnull>)",
                         mk));
  auto num = [&](const char* name, std::optional<double> def) {
    const pugi::xml_node n = p.child(name);
    if (!n) {
      if (!def) src.fail(p, fmt::format("missing <{}>", name));
      return *def;
    }
    return src.number(n, "value", ctx.vars);
  };
  m->start = num("start", 0.0);
  const double dur = num("duration", 0.0);
  m->duration = dur > 0 ? dur : -1.0;
  m->depth = num("depth", std::nullopt);
  if (!(m->depth > 0)) src.fail(p.child("depth"), "value", "depth must be > 0");
  if (const pugi::xml_node d = p.child("pistondir")) m->piston_dir = src.vec3(d, ctx.vars);
  const double gain = num("gainstroke", 1.0);
  if (gain != 1.0)
    src.fail(p.child("gainstroke"), "value", "gainstroke other than 1 is not supported");
  for (pugi::xml_node s : p.children("savemotion"))
    ctx.out.warnings.push_back(src.where(s) + ": savemotion output is not written (ignored)");
  const pugi::xml_node awas = p.child("awas_zsurf");
  if (const pugi::xml_node f = p.child("usefiledata"); f && !is_comment(f)) {
    if (awas)
      src.fail(awas,
               "AWAS with <usefiledata> is not supported: a measured paddle series has no "
               "target elevation to absorb against");
    // A measured paddle series: time and displacement along pistondir.
    m->type = Motion::Type::file;
    Motion tmp;
    read_motion_file(src, f, ctx.base_dir / src.text(f, "file"), 0, {1, -1, -1}, tmp);
    m->file = tmp.file;
    m->file_time = tmp.file_time;
    m->file_displacement.clear();
    for (const Vec3& v : tmp.file_displacement)
      m->file_displacement.push_back(
          {v[0] * m->piston_dir[0], v[0] * m->piston_dir[1], v[0] * m->piston_dir[2]});
    return;
  }
  m->type = Motion::Type::piston_wave;
  m->wave_order = static_cast<int>(num("waveorder", 1.0));
  if (m->wave_order != 1 && m->wave_order != 2)
    src.fail(p.child("waveorder"), "value", "waveorder must be 1 or 2");
  m->wave_height = num("waveheight", std::nullopt);
  m->wave_period = num("waveperiod", std::nullopt);
  if (!(m->wave_height > 0)) src.fail(p.child("waveheight"), "value", "must be > 0");
  if (!(m->wave_period > 0)) src.fail(p.child("waveperiod"), "value", "must be > 0");
  m->wave_phase = num("phase", 0.0) * std::numbers::pi;  // given in units of pi
  m->ramp = num("ramp", 0.0);
  if (awas) read_awas(ctx, awas, *m, m->wave_period, m->ramp * m->wave_period);
}

/// The lower-case, space-free items of a comma list ("vel, Zsurf" -> vel, zsurf).
std::vector<std::string> lower_items(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : text + ",") {
    if (ch == ' ' || ch == '\t') continue;
    if (ch == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += char(std::tolower(static_cast<unsigned char>(ch)));
    }
  }
  return out;
}

/// A <mesh> gauge (DualSPHysics JGaugeSystem::ReadXml and JMeshData::MakeMeshPt).
MeshGauge read_mesh_gauge(ReaderContext& ctx, pugi::xml_node n, std::string name) {
  const XmlSource& src = ctx.src;
  only_children(src, n, {"point",       "vec1",      "vec2",        "vec3",      "size1",
                         "size2",       "size3",     "dirdat",      "masslimit", "outputdata",
                         "outputfmt",   "output",    "buffersize",  "kclimit",   "kcdummy",
                         "savevtkpart", "computedt", "computetime", "outputdt",  "outputtime"},
                "<mesh>");
  MeshGauge m;
  m.name = std::move(name);
  m.where = src.where(n);
  m.point = src.vec3(src.child(n, "point"), ctx.vars);
  static const char* const kVec[3] = {"vec1", "vec2", "vec3"};
  static const char* const kSize[3] = {"size1", "size2", "size3"};
  for (int a = 0; a < 3; ++a) {
    const pugi::xml_node v = n.child(kVec[a]);
    const Vec3 vec = v ? src.vec3(v, ctx.vars) : Vec3{0.0, 0.0, 0.0};
    const double norm = std::sqrt(vec[0] * vec[0] + vec[1] * vec[1] + vec[2] * vec[2]);
    if (!(norm > 0.0)) continue;  // "use 0,0,0 to ignore"
    const pugi::xml_node sz = src.child(n, kSize[a]);
    const double length = src.number(sz, "length", ctx.vars);
    const double dist = src.number(sz, "distpt", ctx.vars);
    if (!(length >= 0.0)) src.fail(sz, "length", "must be >= 0");
    if (!(dist > 0.0)) src.fail(sz, "distpt", "must be > 0");
    if (length < dist) continue;  // one point along this axis (MakeMeshPt)
    const double count = std::floor((length + dist * 0.01) / dist) + 1.0;
    if (count > 1e6) src.fail(sz, "distpt", fmt::format("{} points along one axis", count));
    // In 2D the gauges measure in the x-z plane: an axis leaving it would repeat its points.
    if (ctx.out.two_d && vec[1] != 0.0)
      src.fail(v, "y",
               "a 2D case's mesh axis with more than one point must lie in the x-z plane (y = 0)");
    m.n[a] = unsigned(count);
    for (int c = 0; c < 3; ++c) m.step[a][c] = vec[c] / norm * dist;
  }
  if (double(m.n[0]) * m.n[1] * m.n[2] > 4e6)
    src.fail(n, fmt::format("{} x {} x {} points: more than 4 million", m.n[0], m.n[1], m.n[2]));
  if (const pugi::xml_node d = n.child("dirdat")) {
    const Vec3 v = src.vec3(d, ctx.vars);
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(norm > 0.0)) src.fail(d, "the direction is the zero vector");
    for (int c = 0; c < 3; ++c) m.dirdat[c] = v[c] / norm;
  }
  const pugi::xml_node od = src.child(n, "outputdata");
  const std::vector<std::string> items = lower_items(src.text(od, "value"));
  if (items.empty()) src.fail(od, "value", "no output data requested (vel, veldir, rhop, zsurf)");
  for (const std::string& it : items) {
    if (it == "vel")
      m.vel = true;
    else if (it == "veldir")
      m.veldir = true;
    else if (it == "rhop")
      m.rhop = true;
    else if (it == "zsurf")
      m.zsurf = true;
    else
      src.fail(od, "value", fmt::format("unknown output data '{}' (vel, veldir, rhop, zsurf)", it));
  }
  if (m.zsurf && m.n[2] < 2)
    src.fail(od, "value",
             "zsurf needs a third axis of at least 2 points (<vec3> and <size3>): the free "
             "surface is searched along it");
  if (const pugi::xml_node f = n.child("outputfmt")) {
    for (const std::string& it : lower_items(src.text(f, "value"))) {
      if (it == "csv") continue;
      if (it == "bin")
        src.fail(f, "value", "outputfmt bin (DualSPHysics's .mbi4 binary) is not written; use csv");
      src.fail(f, "value", fmt::format("unknown output format '{}' (csv)", it));
    }
  }
  if (const pugi::xml_node b = n.child("buffersize")) {
    // Rows are written at each output time: the buffer of DualSPHysics does not change them.
    if (src.number(b, "value", ctx.vars) < 0) src.fail(b, "value", "must be >= 0");
  }
  // "NONE" (any case) switches the correction off (kclimit) or keeps the raw sums (kcdummy).
  auto none = [&](pugi::xml_node k) {
    const std::vector<std::string> v = lower_items(src.text(k, "value"));
    return v.size() == 1 && v[0] == "none";
  };
  if (const pugi::xml_node k = n.child("kclimit")) {
    if (none(k)) {
      m.kc_limit = -1.0;
    } else {
      m.kc_limit = src.number(k, "value", ctx.vars);
      if (!(m.kc_limit >= 0.0)) src.fail(k, "value", "must be >= 0 or NONE");
    }
  }
  if (const pugi::xml_node k = n.child("kcdummy")) {
    if (none(k))
      m.kc_dummy.reset();
    else
      m.kc_dummy = src.number(k, "value", ctx.vars);
  }
  if (const pugi::xml_node ml = n.child("masslimit")) {
    if (ml.attribute("value")) {
      m.mass_limit = src.number(ml, "value", ctx.vars);
      if (!(m.mass_limit > 0.0)) src.fail(ml, "value", "must be > 0");
    } else {
      const double coef = src.number(ml, "coef", ctx.vars);
      if (!(coef > 0.0)) src.fail(ml, "coef", "must be > 0");
      m.mass_limit = -coef;  // resolved once the particle mass is known
    }
  }
  return m;
}

void read_gauges(ReaderContext& ctx, pugi::xml_node gauges) {
  const XmlSource& src = ctx.src;
  Gauge defaults;
  // Read (and checked) as DualSPHysics's JGaugeSystem defines them, but not applied: the runs
  // measure every gauge after every step (the peaks of each output interval) and write them
  // every TimeOut in gauges.csv. Said once per element rather than dropped silently.
  auto timing = [&](pugi::xml_node n, Gauge& g) {
    // Force and mesh gauges apply computedt and computetime (their own or <default>'s);
    // swl, velocity and maxz are measured after every step.
    const std::string kind = n.name();
    const bool applied = kind == "force" || kind == "mesh";
    const char* why =
        kind == "default"
            ? ": this timing is not applied to swl, velocity and maxz gauges (measured after "
              "every step, written every TimeOut in gauges.csv); force and mesh gauges apply it"
            : ": gauges are measured after every step and written every TimeOut (gauges.csv); "
              "this timing is not applied (ignored)";
    if (const pugi::xml_node c = n.child("computedt")) {
      g.time_out = src.number(c, "value", ctx.vars);
      if (!(g.time_out >= 0.0)) src.fail(c, "value", "must be >= 0 (0: every step)");
      if (!applied) ctx.out.warnings.push_back(src.where(c) + why);
    }
    if (const pugi::xml_node c = n.child("computetime")) {
      if (auto s = src.opt_number(c, "start", ctx.vars)) g.time_start = *s;
      if (auto e = src.opt_number(c, "end", ctx.vars)) g.time_end = *e;
      if (g.time_end >= 0.0 && g.time_end < g.time_start) src.fail(c, "end", "is before start");
      if (!applied) ctx.out.warnings.push_back(src.where(c) + why);
    }
    // Written when measured (DualSPHysics's default outputdt: every measurement).
    const char* out_why = applied
                              ? ": force and mesh gauges are written when measured (computedt); "
                                "this output timing is not applied (ignored)"
                              : why;
    for (const char* o : {"outputdt", "outputtime"})
      if (const pugi::xml_node c = n.child(o)) ctx.out.warnings.push_back(src.where(c) + out_why);
    if (const pugi::xml_node o = n.child("output"); o && !src.boolean(o, "value", true))
      ctx.out.warnings.push_back(src.where(o) +
                                 ": output false: the gauges' CSV files are written all the same "
                                 "(ignored)");
    // The VTK files of DualSPHysics's gauges (gaugesvtks/): not written, the CSV files are.
    if (const pugi::xml_node v = n.child("savevtkpart"); v && src.boolean(v, "value", false))
      ctx.out.warnings.push_back(src.where(v) +
                                 ": savevtkpart: the gauges' VTK files are not written (ignored; "
                                 "their CSV files are)");
  };
  std::set<std::string> names;  // of the force and mesh gauges: they name output files
  auto file_name = [&](pugi::xml_node n) {
    const std::string name = src.text(n, "name");
    if (name.empty() || name.find_first_of("/\\:*?\"<>| ") != std::string::npos)
      src.fail(n, "name", "must be a non-empty name usable in a file name (no spaces, / or \\)");
    if (!names.insert(name).second)
      src.fail(n, "name", fmt::format("a second force or mesh gauge named '{}'", name));
    return name;
  };
  for (pugi::xml_node n : gauges.children()) {
    if (is_comment(n)) continue;
    const std::string kind = n.name();
    if (kind == "default") {
      timing(n, defaults);
      continue;
    }
    if (n.attribute("active") && !src.boolean(n, "active", true)) continue;  // switched off
    Gauge g = defaults;
    g.name = n.attribute("name") ? n.attribute("name").value() : "";
    timing(n, g);
    if (kind == "force") {
      only_children(
          src, n,
          {"target", "savevtkpart", "output", "computedt", "computetime", "outputdt", "outputtime"},
          "<force>");
      ForceGauge f;
      f.name = file_name(n);
      const pugi::xml_node t = src.child(n, "target");
      const int mk = src.integer(t, "mkbound", ctx.vars);
      if (mk < 0) src.fail(t, "mkbound", "must be >= 0");
      f.mkbound = std::uint32_t(mk);
      f.where = src.where(t, "mkbound");
      f.timing = {g.time_out, g.time_start, g.time_end};
      ctx.out.force_gauges.push_back(f);
      continue;
    }
    if (kind == "mesh") {
      MeshGauge m = read_mesh_gauge(ctx, n, file_name(n));
      m.timing = {g.time_out, g.time_start, g.time_end};
      ctx.out.mesh_gauges.push_back(m);
      continue;
    }
    if (kind == "velocity") {
      g.type = Gauge::Type::velocity;
      g.point0 = g.point2 = src.vec3(src.child(n, "point"), ctx.vars);
    } else if (kind == "swl") {
      g.type = Gauge::Type::swl;
      g.point0 = src.vec3(src.child(n, "point0"), ctx.vars);
      g.point2 = src.vec3(src.child(n, "point2"), ctx.vars);
      const pugi::xml_node pdp = src.child(n, "pointdp");
      if (pdp.attribute("value"))
        g.dp_search = src.number(pdp, "value", ctx.vars);
      else
        g.dp_search = -src.number(pdp, "coefdp", ctx.vars);  // resolved once dp is known
      if (const pugi::xml_node ml = n.child("masslimit")) {
        if (ml.attribute("value"))
          g.mass_limit = src.number(ml, "value", ctx.vars);
        else
          g.mass_limit = -src.number(ml, "coef", ctx.vars);  // coefficient, resolved later
      }
    } else if (kind == "maxz") {
      g.type = Gauge::Type::maxz;
      g.point0 = src.vec3(src.child(n, "point0"), ctx.vars);
      g.point2 = g.point0;
      g.point2[2] += src.number(src.child(n, "height"), "value", ctx.vars);
      const pugi::xml_node dl = src.child(n, "distlimit");
      if (dl.attribute("value"))
        g.dist_limit = src.number(dl, "value", ctx.vars);
      else if (dl.attribute("coefdp"))
        g.dist_limit = -src.number(dl, "coefdp", ctx.vars);  // coefficient, resolved later
      else
        src.fail(dl, "needs value or coefdp (coefh is not supported)");
    } else {
      src.fail(n, "gauge type not supported (velocity, swl, maxz, force, mesh)");
    }
    ctx.out.gauges.push_back(g);
  }
}

void read_damping(ReaderContext& ctx, pugi::xml_node damping) {
  const XmlSource& src = ctx.src;
  for (pugi::xml_node z : damping.children()) {
    if (is_comment(z)) continue;
    if (std::string(z.name()) != "dampingzone") src.fail(z, "not supported (only <dampingzone>)");
    only_children(src, z, {"limitmin", "limitmax", "overlimit", "redumax", "factorxyz"},
                  "<dampingzone>");
    DampingZone d;
    d.limit_min = src.vec3(src.child(z, "limitmin"), ctx.vars);
    d.limit_max = src.vec3(src.child(z, "limitmax"), ctx.vars);
    if (d.limit_min == d.limit_max) src.fail(z, "limitmin and limitmax are the same point");
    if (const pugi::xml_node o = z.child("overlimit"))
      d.overlimit = src.number(o, "value", ctx.vars);
    if (const pugi::xml_node r = z.child("redumax")) d.redumax = src.number(r, "value", ctx.vars);
    if (const pugi::xml_node f = z.child("factorxyz")) d.factorxyz = src.vec3(f, ctx.vars);
    ctx.out.damping.push_back(d);
  }
}

}  // namespace

std::vector<std::uint32_t> parse_mk_list(const XmlSource& src, pugi::xml_node n, const char* attr) {
  std::vector<std::uint32_t> out;
  std::stringstream ss(src.text(n, attr));
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    const auto dash = item.find('-', 1);
    try {
      std::size_t used = 0;
      const int a = std::stoi(item.substr(0, dash), &used);
      int b = a;
      if (dash != std::string::npos) b = std::stoi(item.substr(dash + 1));
      // A bound on the range's length: a mistyped 0-2000000000 is an error, not an hour's loop.
      if (a < 0 || b < a || b - a > 100000) throw std::invalid_argument("range");
      for (int k = a; k <= b; ++k) out.push_back(static_cast<std::uint32_t>(k));
    } catch (const std::exception&) {
      src.fail(n, attr, fmt::format("bad mk list item \"{}\" (expected e.g. 10 or 5-7,10)", item));
    }
  }
  if (out.empty()) src.fail(n, attr, "empty mk list");
  return out;
}

void read_motion_file(const XmlSource& src, pugi::xml_node n, const std::filesystem::path& file,
                      int field_time, std::array<int, 3> field_xyz, Motion& m,
                      std::vector<std::string>* warnings) {
  std::ifstream in(file);
  if (!in)
    throw std::runtime_error(
        fmt::format("{}: cannot open motion file '{}'", src.where(n), file.string()));
  m.file = file.string();
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    for (char& c : line)
      if (c == ';' || c == ',' || c == '\t') c = ' ';
    std::stringstream ss(line);
    std::vector<double> v;
    std::string tok;
    bool numeric = true;
    while (ss >> tok) {
      std::size_t used = 0;
      try {
        v.push_back(std::stod(tok, &used));
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tok.size()) {
        numeric = false;
        break;
      }
    }
    if (!numeric || v.empty()) {
      if (m.file_time.empty()) continue;  // header lines
      throw std::runtime_error(
          fmt::format("{}:{}: non-numeric line in motion file", file.string(), lineno));
    }
    auto col = [&](int k) {
      if (k < 0) return 0.0;
      if (static_cast<std::size_t>(k) >= v.size())
        throw std::runtime_error(fmt::format("{}:{}: expected at least {} columns, found {}",
                                             file.string(), lineno, k + 1, v.size()));
      return v[static_cast<std::size_t>(k)];
    };
    const double t = col(field_time);
    if (!m.file_time.empty() && t <= m.file_time.back()) {
      if (!warnings || m.file_time.size() < 2)
        throw std::runtime_error(fmt::format("{}:{}: times must increase ({} after {})",
                                             file.string(), lineno, t, m.file_time.back()));
      // DualSPHysics (JMotionMovActive::DfGetNewPos) walks the times forward and so never
      // reads past the first that does not increase before the run reaches it: the table ends
      // there, and the boundary holds its last position after it.
      warnings->push_back(fmt::format(
          "{}:{}: times stop increasing ({} after {}): the rows from this line on are not used; "
          "the motion holds its position of {} s after that time",
          file.string(), lineno, t, m.file_time.back(), m.file_time.back()));
      break;
    }
    m.file_time.push_back(t);
    m.file_displacement.push_back({col(field_xyz[0]), col(field_xyz[1]), col(field_xyz[2])});
  }
  if (m.file_time.size() < 2)
    throw std::runtime_error(
        fmt::format("{}: motion file '{}' has fewer than 2 samples", src.where(n), file.string()));
}

namespace {

/// The factor of a movement's anglesunits to radians (DualSPHysics's JMotion::ReadXml:
/// degrees where the attribute is absent).
double angle_unit(const XmlSource& src, pugi::xml_node mv) {
  if (!mv.attribute("anglesunits")) return std::numbers::pi / 180.0;
  const std::string units = src.text(mv, "anglesunits");
  if (units == "degrees") return std::numbers::pi / 180.0;
  if (units != "radians") src.fail(mv, "anglesunits", "expected degrees or radians");
  return 1.0;
}

/// The axis axisp1 -> axisp2 of a turning movement into m (right-handed about it).
void read_axis(const ReaderContext& ctx, pugi::xml_node mv, Motion& m) {
  const XmlSource& src = ctx.src;
  const Vec3 a1 = src.vec3(src.child(mv, "axisp1"), ctx.vars);
  const Vec3 a2 = src.vec3(src.child(mv, "axisp2"), ctx.vars);
  const Vec3 k{a2[0] - a1[0], a2[1] - a1[1], a2[2] - a1[2]};
  const double norm = std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
  if (!(norm > 0)) src.fail(mv.child("axisp2"), "axisp2 equals axisp1");
  m.turns = true;
  m.axis_point = a1;
  m.axis_dir = {k[0] / norm, k[1] / norm, k[2] / norm};
}

/// One movement of an <objreal> (its type, parameters and duration; start 0).
Motion read_movement(ReaderContext& ctx, pugi::xml_node mv) {
  const XmlSource& src = ctx.src;
  Motion m;
  const std::string kind = mv.name();
  const double dur = src.opt_number(mv, "duration", ctx.vars).value_or(-1.0);
  m.duration = dur > 0 ? dur : -1.0;
  if (kind == "mvnull" || kind == "wait") {
    m.type = Motion::Type::none;
    if (kind == "mvnull") m.duration = -1.0;  // to the run's end (DualSPHysics reads none)
  } else if (kind == "mvrect") {
    m.type = Motion::Type::rect;
    m.lin_velocity = src.vec3(src.child(mv, "vel"), ctx.vars);
  } else if (kind == "mvrectace") {
    m.type = Motion::Type::rect_ace;
    m.lin_accel = src.vec3(src.child(mv, "ace"), ctx.vars);
    m.initial_given = bool(mv.child("velini"));
    if (m.initial_given) m.lin_velocity = src.vec3(mv.child("velini"), ctx.vars);
  } else if (kind == "mvrectsinu") {
    m.type = Motion::Type::rect_sinusoidal;
    m.frequency = src.vec3(src.child(mv, "freq"), ctx.vars);
    m.amplitude = src.vec3(src.child(mv, "ampl"), ctx.vars);
    m.phase_given = bool(mv.child("phase"));
    if (const pugi::xml_node ph = mv.child("phase")) {
      const double f = angle_unit(src, mv);
      m.phase = src.vec3(ph, ctx.vars);
      for (double& x : m.phase) x *= f;
    }
  } else if (kind == "mvrot" || kind == "mvrotsinu" || kind == "mvrotace" || kind == "mvrotfile") {
    const double f = angle_unit(src, mv);
    read_axis(ctx, mv, m);
    if (kind == "mvrot") {
      m.type = Motion::Type::rotation;
      m.omega_rot = src.number(src.child(mv, "vel"), "ang", ctx.vars) * f;
    } else if (kind == "mvrotace") {
      m.type = Motion::Type::rot_ace;
      m.rot_accel = src.number(src.child(mv, "ace"), "ang", ctx.vars) * f;
      m.initial_given = bool(mv.child("velini"));
      if (m.initial_given) m.omega_rot = src.number(mv.child("velini"), "ang", ctx.vars) * f;
    } else if (kind == "mvrotsinu") {
      m.type = Motion::Type::rot_sinusoidal;
      m.rot_frequency = src.number(src.child(mv, "freq"), "v", ctx.vars);
      m.rot_amplitude = src.number(src.child(mv, "ampl"), "v", ctx.vars) * f;
      m.phase_given = bool(mv.child("phase"));
      if (const pugi::xml_node ph = mv.child("phase"))
        m.rot_phase = src.number(ph, "v", ctx.vars) * f;
    } else {
      // Two columns: time [s], angle [anglesunits] (DualSPHysics's JMotionMovRotFile).
      m.type = Motion::Type::rot_file;
      m.file_from_first_row = true;
      const pugi::xml_node fn = src.child(mv, "file");
      read_motion_file(src, fn, ctx.base_dir / src.text(fn, "name"), 0, {1, -1, -1}, m,
                       &ctx.out.warnings);
      for (const Vec3& v : m.file_displacement) m.file_angle.push_back(v[0] * f);
      m.file_displacement.clear();
    }
  } else if (kind == "mvcir" || kind == "mvcirace" || kind == "mvcirsinu") {
    // A translation carrying <ref> round the axis (DualSPHysics JMotionMovCir*): the axis is
    // read as a turn's, then kept as the circle's (the boundary does not turn).
    const double f = angle_unit(src, mv);
    read_axis(ctx, mv, m);
    m.turns = false;
    m.cir_point = m.axis_point;
    m.cir_dir = m.axis_dir;
    m.axis_point = {0.0, 0.0, 0.0};
    m.axis_dir = {0.0, 1.0, 0.0};
    m.cir_ref = src.vec3(src.child(mv, "ref"), ctx.vars);
    if (kind == "mvcir") {
      m.type = Motion::Type::circular;
      m.omega_rot = src.number(src.child(mv, "vel"), "ang", ctx.vars) * f;
    } else if (kind == "mvcirace") {
      m.type = Motion::Type::circular_ace;
      m.rot_accel = src.number(src.child(mv, "ace"), "ang", ctx.vars) * f;
      m.initial_given = bool(mv.child("velini"));
      if (m.initial_given) m.omega_rot = src.number(mv.child("velini"), "ang", ctx.vars) * f;
    } else {
      m.type = Motion::Type::circular_sinusoidal;
      m.rot_frequency = src.number(src.child(mv, "freq"), "v", ctx.vars);
      m.rot_amplitude = src.number(src.child(mv, "ampl"), "v", ctx.vars) * f;
      m.phase_given = bool(mv.child("phase"));
      if (const pugi::xml_node ph = mv.child("phase"))
        m.rot_phase = src.number(ph, "v", ctx.vars) * f;
    }
  } else if (kind == "mvrectfile" || kind == "mvfile" || kind == "mvpredef") {
    // mvfile and mvpredef: the older names (DualSPHysics's JMotion::ReadXml reads all three
    // into MovAddRectilinearFile).
    m.type = Motion::Type::file;
    m.file_from_first_row = true;
    const pugi::xml_node f = src.child(mv, "file");
    auto field = [&](const char* a) { return f.attribute(a) ? src.integer(f, a, ctx.vars) : -1; };
    const int ft = f.attribute("fieldtime") ? src.integer(f, "fieldtime", ctx.vars) : 0;
    read_motion_file(src, f, ctx.base_dir / src.text(f, "name"), ft,
                     {field("fieldx"), field("fieldy"), field("fieldz")}, m, &ctx.out.warnings);
  } else if (kind == "mvrotadvfile" || kind == "mvpathfile") {
    // Three angles (and, mvpathfile, a position) from a file (DualSPHysics's JMotion::ReadXml
    // and JMotionMovRotAdvFile / JMotionMovPathFile, with their defaults: columns time 0,
    // angles 1 2 3 (mvpathfile: x y z 1 2 3, angles 4 5 6), axes XYZ, intrinsic false,
    // movecenter true).
    const bool path = kind == "mvpathfile";
    const double f = angle_unit(src, mv);
    m.type = path ? Motion::Type::path_file : Motion::Type::rot_adv_file;
    m.turns = true;
    m.axis_point = src.vec3(src.child(mv, "center"), ctx.vars);
    const pugi::xml_node fn = src.child(mv, "file");
    auto field = [&](const char* a, int def) {
      return fn.attribute(a) ? src.integer(fn, a, ctx.vars) : def;
    };
    const int ft = field("fieldtime", 0);
    const auto file = ctx.base_dir / src.text(fn, "name");
    Motion angles;
    read_motion_file(src, fn, file, ft,
                     {field("fieldang1", path ? 4 : 1), field("fieldang2", path ? 5 : 2),
                      field("fieldang3", path ? 6 : 3)},
                     angles, &ctx.out.warnings);
    m.file = angles.file;
    m.file_time = angles.file_time;
    for (Vec3 a : angles.file_displacement) {
      for (double& x : a) x *= f;
      m.file_angles3.push_back(a);
    }
    if (path) {
      Motion pos;
      std::vector<std::string> again;  // the same rows: its warnings are the angles' own
      read_motion_file(src, fn, file, ft,
                       {field("fieldx", 1), field("fieldy", 2), field("fieldz", 3)}, pos, &again);
      m.file_displacement = pos.file_displacement;
      if (const pugi::xml_node mc = mv.child("movecenter"); mc && !src.boolean(mc, "value", true))
        src.fail(mc,
                 "movecenter false (the centre of the turns left where it was while the path "
                 "moves the boundary) is not supported");
    }
    if (const pugi::xml_node ax = mv.child("axes")) {
      m.euler_axes = src.text(ax, "value");
      bool ok = m.euler_axes.size() == 3;
      for (char ch : m.euler_axes) ok = ok && (ch == 'X' || ch == 'Y' || ch == 'Z');
      if (!ok) src.fail(ax, "value", "expected three of X, Y, Z (e.g. XYZ, ZYZ)");
    }
    if (const pugi::xml_node in = mv.child("intrinsic"))
      m.euler_intrinsic = src.boolean(in, "value", false);
  } else {
    src.fail(mv,
             "motion type not supported (mvnull, wait, mvrect, mvrectace, mvrectsinu, "
             "mvrectfile, mvfile, mvpredef, mvrot, mvrotace, mvrotsinu, mvrotfile, mvrotadvfile, "
             "mvpathfile, mvcir, mvcirace, mvcirsinu)");
  }
  return m;
}

}  // namespace

void read_motion(ReaderContext& ctx, pugi::xml_node motion) {
  const XmlSource& src = ctx.src;
  for (pugi::xml_node obj : motion.children()) {
    if (is_comment(obj)) continue;
    if (std::string(obj.name()) != "objreal")
      src.fail(obj, "not supported (only <objreal> motions; hierarchical <obj> is not)");
    const int ref = src.integer(obj, "ref", ctx.vars);
    if (ref < 0) src.fail(obj, "ref", "must be >= 0");
    if (motion_of(ctx.out, std::uint32_t(ref)))
      src.fail(obj, "ref", "this mkbound already has a motion");
    const pugi::xml_node begin = src.child(obj, "begin");
    // DualSPHysics starts one event per <begin> and runs them together (JMotionObj::AddEvent);
    // only one is modelled here.
    if (const pugi::xml_node again = begin.next_sibling("begin"))
      src.fail(again,
               "a second <begin> (movements of one object at the same time) is not supported: "
               "chain the movements with next= under one <begin>");
    const int mov = src.integer(begin, "mov", ctx.vars);
    // A movement's next= [-]: the id it hands over to, or -1 for none (no attribute, or 0 as
    // DualSPHysics's JMotionObj::LinkMovs reads it). DualSPHysics's JMotion::ReadXml reads no
    // next= and no duration for an <mvnull> (MovAddNull): the boundary stays where the chain
    // has brought it, for the rest of the run; both are said in a warning where written.
    auto next_id = [&](pugi::xml_node c) {
      if (std::string(c.name()) == "mvnull") return -1;
      if (!c.attribute("next")) return -1;
      const int nx = src.integer(c, "next", ctx.vars);
      if (nx < 0) src.fail(c, "next", "expected a movement id (0: none)");
      return nx == 0 ? -1 : nx;
    };
    // The movements by id, and the chain that <begin mov> starts (following next=).
    std::map<int, pugi::xml_node> by_id;
    for (pugi::xml_node c : obj.children()) {
      if (is_comment(c) || std::string(c.name()) == "begin") continue;
      const int id = src.integer(c, "id", ctx.vars);
      if (!by_id.emplace(id, c).second)
        src.fail(c, "id", fmt::format("a second movement with id {}", id));
    }
    if (!by_id.count(mov)) src.fail(begin, "mov", fmt::format("no movement with id {}", mov));
    std::vector<int> order;
    std::map<int, int> index;
    for (int id = mov; id >= 0 && !index.count(id);) {
      index[id] = int(order.size());
      order.push_back(id);
      const pugi::xml_node c = by_id.at(id);
      const int nx = next_id(c);
      if (nx < 0) break;
      if (!by_id.count(nx)) src.fail(c, "next", fmt::format("no movement with id {}", nx));
      id = nx;
    }
    for (const auto& [id, c] : by_id)
      for (const char* a : {"next", "duration"})
        if (std::string(c.name()) == "mvnull" && c.attribute(a))
          ctx.out.warnings.push_back(src.where(c) + ": <mvnull> " + a +
                                     "= is not read, as in DualSPHysics (JMotion::ReadXml): the "
                                     "boundary stays where the chain left it to the run's end");
    for (const auto& [id, c] : by_id)
      if (!index.count(id))
        ctx.out.warnings.push_back(src.where(c) + ": movement id " + std::to_string(id) +
                                   " is not reached from <begin mov=\"" + std::to_string(mov) +
                                   "\"> (ignored)");
    std::vector<Motion> segs;
    std::vector<int> next;
    for (int id : order) {
      const pugi::xml_node c = by_id.at(id);
      segs.push_back(read_movement(ctx, c));
      const int nx = next_id(c);
      next.push_back(nx < 0 ? -1 : index.at(nx));
    }
    Motion m;
    if (segs.size() == 1 && next[0] < 0) {
      m = segs[0];
    } else {
      // A chain (DualSPHysics's JMotionObj::ProcesTime): translations and turns about any
      // axes in any order, a rigid motion about the first turn's axis point.
      m.type = Motion::Type::chain;
      for (const Motion& sg : segs)
        if (sg.turns && !m.turns) {
          m.turns = true;
          m.axis_point = sg.axis_point;
          m.axis_dir = sg.axis_dir;
        }
      m.segments = std::move(segs);
      m.next = std::move(next);
    }
    m.mkbound = std::uint32_t(ref);
    m.start = src.opt_number(begin, "start", ctx.vars).value_or(0.0);
    if (begin.attribute("finish")) {
      m.finish = src.number(begin, "finish", ctx.vars);
      if (!(*m.finish > m.start)) src.fail(begin, "finish", "must be after start");
    }
    ctx.out.motions.push_back(m);
  }
}

namespace {

/// <special><timeout>: <tout time="T" timeout="DT" /> entries, T >= 0 strictly increasing, DT
/// > 0 (DualSPHysics's JDsOutputTime::ReadXml and AddTimeOut); active="false" leaves TimeOut.
void read_timeout(ReaderContext& ctx, pugi::xml_node e) {
  const XmlSource& src = ctx.src;
  if (!src.boolean(e, "active", true)) return;
  if (!ctx.out.parameters.time_out_table.empty()) src.fail(e, "a second <timeout>");
  std::vector<TimeOutSegment> tab;
  for (pugi::xml_node t : e.children()) {
    if (is_comment(t)) continue;
    if (std::string(t.name()) != "tout") src.fail(t, "expected <tout time=\"T\" timeout=\"DT\" />");
    TimeOutSegment s;
    s.time = src.number(t, "time", ctx.vars);
    s.interval = src.number(t, "timeout", ctx.vars);
    if (!(s.time >= 0.0)) src.fail(t, "time", "must be >= 0 [s]");
    if (!(s.interval > 0.0)) src.fail(t, "timeout", "must be > 0 [s]");
    if (!tab.empty() && !(s.time > tab.back().time))
      src.fail(t, "time",
               fmt::format("must be after the previous <tout>'s {} s (the entries go forward "
                           "in time)",
                           tab.back().time));
    tab.push_back(s);
  }
  if (tab.empty()) src.fail(e, "needs at least one <tout time=\"T\" timeout=\"DT\" />");
  ctx.out.parameters.time_out_table = std::move(tab);
}

}  // namespace

pugi::xml_node read_special(ReaderContext& ctx, pugi::xml_node special) {
  const XmlSource& src = ctx.src;
  pugi::xml_node initialize;
  for (pugi::xml_node s : special.children()) {
    if (is_comment(s)) continue;
    const std::string name = s.name();
    if (name == "wavepaddles") {
      for (pugi::xml_node p : s.children()) {
        if (is_comment(p)) continue;
        if (std::string(p.name()) == "piston")
          read_piston(ctx, p);
        else if (!read_wave_paddle(ctx, p))
          src.fail(p,
                   "wave paddle type not supported (piston, flap, piston_spectrum, "
                   "flap_spectrum, piston_solitary, piston_focused, flap_focused)");
      }
    } else if (name == "damping") {
      read_damping(ctx, s);
    } else if (name == "gauges") {
      if (ctx.gauges) src.fail(s, "a second <gauges>");
      ctx.gauges = s;  // read by resolve_gauges, once the geometry has defined Dp
    } else if (name == "initialize") {
      initialize = s;
    } else if (name == "moorings") {
      ctx.moorings = s;  // read once the floating bodies are resolved
    } else if (name == "savedt") {
      read_savedt(ctx, s);
    } else if (name == "timeout") {
      read_timeout(ctx, s);
    } else if (name == "inout") {
      src.fail(s, "inlet/outlet conditions are not supported");
    } else if (name == "chrono") {
      src.fail(s, "Chrono coupling is not supported");
    } else {
      src.fail(s,
               "special feature not supported (wavepaddles, damping, gauges, initialize, moorings, "
               "savedt, timeout)");
    }
  }
  return initialize;
}

void resolve_gauges(ReaderContext& ctx) {
  Case& c = ctx.out;
  // DualSPHysics's gauges take expressions of the case's variables and Dp ("#Dp*4").
  if (ctx.gauges) read_gauges(ctx, ctx.gauges);
  for (MeshGauge& m : c.mesh_gauges) {
    const double coef = m.mass_limit < 0 ? -m.mass_limit : (c.two_d ? 0.4 : 0.5);
    if (m.mass_limit <= 0) m.mass_limit = coef * c.constants.massfluid;
  }
  for (const ForceGauge& f : c.force_gauges) {
    // JGaugeSystem::AddGaugeForce: the particles of a fixed or moving boundary.
    const std::uint32_t mk = f.mkbound + c.mk_bound_first;
    bool any = false;
    for (std::size_t i = 0; i < c.particles.size(); ++i) {
      if (c.particles.mk[i] != mk || c.particles.kind[i] == ParticleKind::fluid) continue;
      if (c.particles.kind[i] == ParticleKind::floating)
        throw std::invalid_argument(
            fmt::format("{}: mkbound {} is a floating body: the force gauge takes fixed or moving "
                        "boundaries (as DualSPHysics's); a body's fluid force is in bodies.csv",
                        f.where, f.mkbound));
      any = true;
    }
    if (!any)
      throw std::invalid_argument(
          fmt::format("{}: no boundary particles were drawn with mkbound {}", f.where, f.mkbound));
  }
  for (Gauge& g : c.gauges) {
    if (g.dp_search < 0) g.dp_search = -g.dp_search * c.dp;
    if (g.dist_limit < 0) g.dist_limit = -g.dist_limit * c.dp;
    if (g.type == Gauge::Type::swl) {
      const double coef = g.mass_limit < 0 ? -g.mass_limit : (c.two_d ? 0.4 : 0.5);
      if (g.mass_limit <= 0) g.mass_limit = coef * c.constants.massfluid;
    }
  }
}

}  // namespace wavetank::solver::detail
