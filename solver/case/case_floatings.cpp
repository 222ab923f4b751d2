// <floatings> in <casedef> (DualSPHysics doc/xml_format/GenCase_CaseTemplate.xml): one rigid
// body per mkbound, and the <moorings> block of <execution><special> attached to them.
//   <floating mkbound="15" [rhopbody="R" | relativeweight="W"] [property="..."]>
//     <massbody value="M"/> | <rhopbody value="R"/>    mass, or density times particle volume
//                                                       (relativeweight: density W rho0)
//     <masspart value="m | distributed_bodymass"/>     mass of each particle in the SPH sums
//     <center x y z/>                                   else the particles' mean (GenCase)
//     <inertia x y z/> | <inertiafull><values v11../>   else from the particles
//     <translationDOF x y z/> <rotationDOF x y z/>      0 locks a degree of freedom
//     <linearvelini x y z/> <angularvelini x y z/>      initial velocities
// Imposed velocities or forces (<linearvel>, <linearforce>...) and DEM/Chrono materials are
// errors naming the element.
#include <cmath>

#include <fmt/format.h>

#include "case_parts.hpp"
#include "wavetank/solver/mooring/moorings_xml.hpp"

namespace wavetank::solver::detail {

namespace {

std::array<bool, 3> dof(const XmlSource& src, pugi::xml_node n, const ExpressionVars& vars) {
  const Vec3 v = src.vec3(n, vars, Vec3{1.0, 1.0, 1.0});
  const char* names[3] = {"x", "y", "z"};
  std::array<bool, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (v[i] != 0.0 && v[i] != 1.0) src.fail(n, names[i], "expected 0 (locked) or 1 (free)");
    out[i] = v[i] != 0.0;
  }
  return out;
}

}  // namespace

void read_floatings(ReaderContext& ctx, pugi::xml_node floatings) {
  const XmlSource& src = ctx.src;
  for (pugi::xml_node f : floatings.children()) {
    if (is_comment(f)) continue;
    if (std::string(f.name()) != "floating") src.fail(f, "expected <floating>");
    FloatingSpec spec;
    spec.node = f;
    spec.def.where = src.where(f);
    // A material for DEM (RigidAlgorithm 2) or Chrono contact, which the reader refuses: with
    // RigidAlgorithm 0 or 1 DualSPHysics does not use it either (JSphCpu::LoadConfigParameters
    // reads the materials for DEM only).
    if (f.attribute("property"))
      ctx.out.warnings.push_back(
          src.where(f) + ": <floating> property=\"" + f.attribute("property").value() +
          "\": read, not used (materials act in DEM and Chrono contact only, which are not "
          "supported)");
    spec.rhopbody = src.opt_number(f, "rhopbody", ctx.vars);
    // GenCase (JSpaceFloating): exactly one of massbody, relativeweight, rhopbody.
    spec.relativeweight = src.opt_number(f, "relativeweight", ctx.vars);
    for (pugi::xml_node e : f.children()) {
      if (is_comment(e)) continue;
      const std::string k = e.name();
      if (k == "massbody") {
        spec.massbody = src.number(e, "value", ctx.vars);
      } else if (k == "rhopbody") {
        spec.rhopbody = src.number(e, "value", ctx.vars);
      } else if (k == "masspart") {
        if (std::string(e.attribute("value").value()) == "distributed_bodymass")
          spec.masspart_distributed = true;
        else
          spec.masspart = src.number(e, "value", ctx.vars);
      } else if (k == "center") {
        spec.def.centre = src.vec3(e, ctx.vars);
        spec.centre_given = true;
      } else if (k == "inertia") {
        const Vec3 d = src.vec3(e, ctx.vars);
        spec.def.inertia = {Vec3{d[0], 0, 0}, Vec3{0, d[1], 0}, Vec3{0, 0, d[2]}};
        spec.inertia_given = true;
      } else if (k == "inertiafull") {
        int row = 0;
        for (pugi::xml_node v : e.children("values")) {
          if (row > 2) src.fail(v, "<inertiafull> has three <values> rows");
          for (int c = 0; c < 3; ++c) {
            const std::string a = fmt::format("v{}{}", row + 1, c + 1);
            spec.def.inertia[std::size_t(row)][std::size_t(c)] = src.number(v, a.c_str(), ctx.vars);
          }
          ++row;
        }
        if (row != 3) src.fail(e, "expected three <values v11 v12 v13/> rows");
        spec.inertia_given = true;
      } else if (k == "translationDOF") {
        spec.def.translation_free = dof(src, e, ctx.vars);
      } else if (k == "rotationDOF") {
        spec.def.rotation_free = dof(src, e, ctx.vars);
      } else if (k == "linearvelini" || k == "velini") {
        spec.def.velocity = src.vec3(e, ctx.vars, Vec3{0, 0, 0});
      } else if (k == "angularvelini" || k == "omegaini") {
        spec.def.omega = src.vec3(e, ctx.vars, Vec3{0, 0, 0});
      } else if (k == "linearvel" || k == "angularvel" || k == "linearforce" ||
                 k == "angularforce") {
        src.fail(e, "imposed velocities and external forces on floatings are not supported");
      } else {
        src.fail(e,
                 "not supported in <floating> (massbody, rhopbody, masspart, center, inertia, "
                 "inertiafull, translationDOF, rotationDOF, linearvelini, angularvelini)");
      }
    }
    if (int(spec.massbody.has_value()) + int(spec.rhopbody.has_value()) +
            int(spec.relativeweight.has_value()) >
        1)
      src.fail(f, "give one of massbody, rhopbody or relativeweight, not several");
    if (!spec.massbody && !spec.rhopbody && !spec.relativeweight)
      src.fail(f, "needs <massbody>, rhopbody or relativeweight");
    if (spec.relativeweight && !(*spec.relativeweight > 0))
      src.fail(f, "relativeweight", "relativeweight must be > 0 (the body's density over rho0)");
    if (spec.massbody && !(*spec.massbody > 0)) src.fail(f, "massbody must be > 0 kg");
    if (spec.rhopbody && !(*spec.rhopbody > 0)) src.fail(f, "rhopbody must be > 0 kg/m^3");
    if (spec.masspart && !(*spec.masspart > 0)) src.fail(f, "masspart must be > 0 kg");
    for (std::uint32_t mk : parse_mk_list(src, f, "mkbound")) {
      FloatingSpec one = spec;
      one.def.mkbound = mk;
      for (const FloatingSpec& o : ctx.floatings)
        if (o.def.mkbound == mk)
          src.fail(f, "mkbound", fmt::format("mkbound {} is already a floating", mk));
      ctx.floatings.push_back(one);
    }
  }
}

bool is_floating_mk(const ReaderContext& ctx, std::uint32_t mkbound) {
  for (const FloatingSpec& f : ctx.floatings)
    if (f.def.mkbound == mkbound) return true;
  return false;
}

void resolve_floatings(ReaderContext& ctx) {
  Case& c = ctx.out;
  const InitialParticles& P = c.particles;
  const double vol = c.two_d ? c.dp * c.dp : c.dp * c.dp * c.dp;
  for (FloatingSpec& spec : ctx.floatings) {
    FloatingDef& d = spec.def;
    const std::uint32_t mk = d.mkbound + c.mk_bound_first;
    std::size_t first = P.size(), count = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == ParticleKind::floating && P.mk[i] == mk) {
        if (count == 0) first = i;
        if (i != first + count)
          ctx.src.fail(spec.node, "the body's particles are not contiguous (internal error)");
        ++count;
      }
    if (count == 0)
      ctx.src.fail(spec.node, "mkbound",
                   fmt::format("no particles were drawn with mkbound {}", d.mkbound));
    d.first = first;
    d.count = count;
    const double rhop =
        spec.relativeweight ? *spec.relativeweight * c.constants.rho0 : spec.rhopbody.value_or(0.0);
    d.mass = spec.massbody ? *spec.massbody : rhop * vol * double(count);
    d.particle_mass = spec.masspart_distributed ? d.mass / double(count)
                      : spec.masspart           ? *spec.masspart
                                                : c.constants.massbound;
    if (!spec.centre_given) {
      Vec3 s{0, 0, 0};
      for (std::size_t i = first; i < first + count; ++i)
        for (std::size_t a = 0; a < 3; ++a) s[a] += P.position[i][a];
      for (double& v : s) v /= double(count);
      d.centre = s;
    }
    if (!spec.inertia_given) {
      // I = sum m_p (|r|^2 1 - r r^T), m_p = M / N: the body's mass spread over its particles
      // (DualSPHysics computes the inertia of a floating the same way).
      const double mp = d.mass / double(count);
      std::array<Vec3, 3> I{};
      for (std::size_t i = first; i < first + count; ++i) {
        Vec3 r;
        for (std::size_t a = 0; a < 3; ++a) r[a] = P.position[i][a] - d.centre[a];
        const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        for (std::size_t a = 0; a < 3; ++a)
          for (std::size_t b = 0; b < 3; ++b) I[a][b] += mp * ((a == b ? r2 : 0.0) - r[a] * r[b]);
      }
      d.inertia = I;
    }
    if (c.two_d) {
      // 2D: the body moves in the x-z plane and turns about y only.
      d.translation_free[1] = false;
      d.rotation_free[0] = d.rotation_free[2] = false;
    }
    c.floatings.push_back(d);
  }
}

void resolve_moorings(ReaderContext& ctx, pugi::xml_node moorings) {
  if (!moorings) return;
  Case& c = ctx.out;
  mooring::MooringReadContext m;
  m.source = ctx.src.name();
  m.text = ctx.src.text();
  m.base_dir = ctx.base_dir.string();
  const Vec3& g = c.constants.gravity;
  if (g[0] != 0.0 || g[1] != 0.0 || !(g[2] < 0.0))
    ctx.src.fail(moorings, "the mooring model needs gravity along -z (x = y = 0, z < 0)");
  m.gravity = -g[2];
  m.rho_w = c.constants.rho0;
  for (const FloatingDef& f : c.floatings) m.bodies.push_back({f.mkbound, f.centre, -1.0});
  auto cfg = std::make_shared<mooring::MooringConfig>(mooring::read_moorings(moorings, m));
  if (!cfg->lines.empty()) c.moorings = std::move(cfg);
}

}  // namespace wavetank::solver::detail
