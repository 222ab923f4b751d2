// read_case(): the document structure, <constantsdef>, <mkconfig>, the particles from the
// geometry and the resolved constants (constants.hpp; hswl auto = zmax - zmin of the fluid
// particles, as GenCase / DualSPHysics's JSpaceCtes); <parameters> in case_parameters.cpp.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include <fmt/core.h>

#include "case_parts.hpp"
#include "constants.hpp"
#include "motion_travel.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/physics/eos.hpp"

namespace wavetank::solver {

namespace detail {
namespace {

struct RawConstants {
  Vec3 gravity{};
  double rho0 = 0, gamma = 0, coefsound = 0, coefh = 0, hdp = 0, cfl = 0;
  std::optional<double> hswl, speedsystem, speedsound, h, b, massbound, massfluid;
  int rhopgradient = 2;
  int lattice_bound = 1, lattice_fluid = 1;  ///< 1 cubic, 2 body-centred (<lattice>)
};

RawConstants read_constants(ReaderContext& ctx, pugi::xml_node n) {
  const XmlSource& src = ctx.src;
  RawConstants r;
  bool has_rho = false;
  auto value_auto = [&](pugi::xml_node e) -> std::optional<double> {
    if (src.boolean(e, "auto", false)) return std::nullopt;
    return src.number(e, "value", ctx.vars);
  };
  for (pugi::xml_node e : n.children()) {
    if (is_comment(e)) continue;
    const std::string k = e.name();
    if (k == "gravity") {
      r.gravity = src.vec3(e, ctx.vars);
    } else if (k == "rhop0" || k == "rho0") {
      r.rho0 = src.number(e, "value", ctx.vars);
      has_rho = true;
    } else if (k == "hswl") {
      r.hswl = value_auto(e);
    } else if (k == "gamma") {
      r.gamma = src.number(e, "value", ctx.vars);
    } else if (k == "speedsystem") {
      r.speedsystem = value_auto(e);
    } else if (k == "coefsound") {
      r.coefsound = src.number(e, "value", ctx.vars);
    } else if (k == "speedsound") {
      r.speedsound = value_auto(e);
    } else if (k == "coefh" || k == "coefficient") {
      r.coefh = src.number(e, "value", ctx.vars);
    } else if (k == "hdp") {
      r.hdp = src.number(e, "value", ctx.vars);
    } else if (k == "cflnumber") {
      r.cfl = src.number(e, "value", ctx.vars);
    } else if (k == "h") {
      r.h = value_auto(e);
    } else if (k == "b") {
      r.b = value_auto(e);
    } else if (k == "massbound") {
      r.massbound = value_auto(e);
    } else if (k == "massfluid") {
      r.massfluid = value_auto(e);
    } else if (k == "rhopgradient" || k == "rhogradient") {
      r.rhopgradient = src.integer(e, "value", ctx.vars);
      if (r.rhopgradient < 1 || r.rhopgradient > 3)
        src.fail(e, "value", "expected 1 (rho0), 2 (water column) or 3 (max. water height)");
    } else if (k == "lattice") {
      // 1: one particle a node; 2: two, at the node -+ dp/4 on every axis (a body-centred
      // lattice of half the particle mass), as GenCase v5.0.229 writes them.
      for (const char* a : {"bound", "fluid"}) {
        const int v = e.attribute(a) ? src.integer(e, a, ctx.vars) : 1;
        if (v != 1 && v != 2) src.fail(e, a, "expected 1 (cubic) or 2 (body-centred)");
        (std::string(a) == "bound" ? r.lattice_bound : r.lattice_fluid) = v;
      }
    } else if (k == "eps") {
      if (src.number(e, "value", ctx.vars) != 0) src.fail(e, "value", "XSPH eps is not supported");
    } else {
      src.fail(e, "unknown constant");
    }
  }
  if (!has_rho) src.fail(n, "missing <rhop0> (or <rho0>)");
  if (!n.child("gravity")) src.fail(n, "missing <gravity>");
  if (!n.child("hswl")) src.fail(n, "missing <hswl>");
  if (!(r.gamma > 0)) src.fail(n, "missing or non-positive <gamma>");
  if (!(r.cfl > 0)) src.fail(n, "missing or non-positive <cflnumber>");
  if (r.coefh != 0 && r.hdp != 0) src.fail(n, "give only one of <coefh> and <hdp>");
  if (r.coefh == 0 && r.hdp == 0 && !r.h) src.fail(n, "missing <coefh> (or <hdp>)");
  if (!r.speedsound && !(r.coefsound > 0)) src.fail(n, "missing or non-positive <coefsound>");
  return r;
}

}  // namespace
}  // namespace detail

Case read_case_text(const std::string& xml, const std::string& name,
                    const std::filesystem::path& base_dir) {
  using namespace detail;
  const XmlSource src(xml, name);
  Case out;
  apply_parameter_defaults(out.parameters);  // the table's defaults (parameter_table.cpp)
  out.source = name;
  out.name = std::filesystem::path(name).stem().string();
  ReaderContext ctx{src, {}, base_dir, out};
  const pugi::xml_node root = src.root();
  if (std::string(root.name()) != "case") src.fail(root, "the root element must be <case>");
  const pugi::xml_node casedef = src.child(root, "casedef");
  const pugi::xml_node execution = src.child(root, "execution");

  // 1. Structure and everything but the particles, in document order, so that an unsupported
  // element is reported before the (possibly long) particle generation.
  pugi::xml_node constants_node, geometry_node, normals_node, initialize_node, params_node,
      initials_node;
  std::uint32_t boundcount = 240, fluidcount = 10;
  bool has_mkconfig = false;
  for (pugi::xml_node e : casedef.children()) {
    if (is_comment(e)) continue;
    const std::string k = e.name();
    if (k == "constantsdef") {
      constants_node = e;
    } else if (k == "mkconfig") {
      has_mkconfig = true;
      boundcount = static_cast<std::uint32_t>(std::max(0, src.integer(e, "boundcount", ctx.vars)));
      fluidcount = static_cast<std::uint32_t>(std::max(0, src.integer(e, "fluidcount", ctx.vars)));
    } else if (k == "geometry") {
      geometry_node = e;
    } else if (k == "floatings") {
      read_floatings(ctx, e);
    } else if (k == "motion") {
      read_motion(ctx, e);
    } else if (k == "normals") {
      normals_node = e;
    } else if (k == "initials") {
      initials_node = e;
    } else if (k == "properties") {
      // Materials (a <propertyfile>, <property> definitions, <links> of mk to material) for
      // DEM and Chrono contact, which are refused (RigidAlgorithm 2, 3, <chrono>): with the
      // other rigid algorithms DualSPHysics does not use them either.
      out.warnings.push_back(src.where(e) +
                             ": <properties>: the materials are read, not used (they act in "
                             "DEM and Chrono contact only, which are not supported)");
    } else {
      src.fail(e, "not supported in <casedef>");
    }
  }
  if (!constants_node) src.fail(casedef, "missing <constantsdef>");
  if (!geometry_node) src.fail(casedef, "missing <geometry>");
  if (!has_mkconfig)
    out.warnings.push_back(src.where(casedef) +
                           ": no <mkconfig>; GenCase's default boundcount=240 fluidcount=10 used");
  out.mk_fluid_first = 1;
  out.mk_bound_first = fluidcount + 1;
  const RawConstants rc = read_constants(ctx, constants_node);
  for (pugi::xml_node e : execution.children()) {
    if (is_comment(e)) continue;
    const std::string k = e.name();
    if (k == "special") {
      initialize_node = read_special(ctx, e);
    } else if (k == "parameters") {
      params_node = e;
      read_parameters(ctx, e);
    } else if (k == "particles" || k == "constants" || k == "motion") {
      // GenCase's output sections: the particles are regenerated from <casedef>.
    } else {
      src.fail(e, "not supported in <execution>");
    }
  }
  if (!params_node) src.fail(execution, "missing <parameters>");

  // 2. Geometry -> particles.
  Geometry g = read_geometry(src, geometry_node, ctx.vars);
  out.warnings.insert(out.warnings.end(), g.warnings.begin(), g.warnings.end());
  out.two_d = g.two_d;
  out.dp = g.dp;
  out.point_min = g.point_min;
  out.point_max = g.point_max;
  for (std::size_t c = 1; c < g.palette.size(); ++c) {
    const Material& m = g.palette[c];
    if (m.fluid ? m.mk >= fluidcount : m.mk >= boundcount)
      src.fail(
          geometry_node,
          fmt::format("mk{} {} is not below mkconfig's {} ({})", m.fluid ? "fluid" : "bound", m.mk,
                      m.fluid ? "fluidcount" : "boundcount", m.fluid ? fluidcount : boundcount));
  }
  // Kind and DualSPHysics mk per lattice code.
  std::vector<ParticleKind> kind(g.palette.size(), ParticleKind::fixed);
  std::vector<std::uint32_t> mk(g.palette.size(), 0);
  for (std::size_t c = 1; c < g.palette.size(); ++c) {
    const Material& m = g.palette[c];
    if (m.fluid) {
      kind[c] = ParticleKind::fluid;
      mk[c] = m.mk + out.mk_fluid_first;
    } else {
      mk[c] = m.mk + out.mk_bound_first;
      for (const Motion& mo : out.motions)
        if (mo.mkbound == m.mk) kind[c] = ParticleKind::moving;
      if (is_floating_mk(ctx, m.mk)) {
        if (kind[c] == ParticleKind::moving)
          src.fail(casedef, fmt::format("mkbound {} is both a floating and a moving boundary "
                                        "(<motion>)",
                                        m.mk));
        kind[c] = ParticleKind::floating;
      }
    }
  }
  // Particles a node per code (<lattice>): 2 on the body-centred lattice.
  std::vector<std::size_t> per_node(g.palette.size(), 1);
  for (std::size_t c = 1; c < g.palette.size(); ++c)
    per_node[c] =
        static_cast<std::size_t>(g.palette[c].fluid ? rc.lattice_fluid : rc.lattice_bound);
  if ((rc.lattice_bound == 2 || rc.lattice_fluid == 2) && normals_node)
    src.fail(normals_node, "<normals> (mDBC) with the body-centred <lattice> 2 is not supported");
  std::vector<std::size_t> count(g.palette.size(), 0);
  g.lattice->for_each([&](const IVec&, std::uint8_t c) { count[c] += per_node[c]; });
  std::vector<std::size_t> order(g.palette.size() - 1);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i + 1;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (kind[a] != kind[b]) return kind[a] < kind[b];
    return mk[a] < mk[b];
  });
  std::vector<std::size_t> offset(g.palette.size(), 0);
  std::size_t total = 0;
  for (std::size_t c : order) {
    offset[c] = total;
    total += count[c];
  }
  InitialParticles& P = out.particles;
  P.position.resize(total);
  P.kind.resize(total);
  P.mk.resize(total);
  P.velocity.assign(total, Vec3{0, 0, 0});
  P.normal.assign(total, Vec3{0, 0, 0});
  P.density.assign(total, rc.rho0);
  const double q = 0.25 * g.dp;
  g.lattice->for_each([&](const IVec& n, std::uint8_t c) {
    const Vec3 x = g.lattice->position(n);
    for (std::size_t k = 0; k < per_node[c]; ++k) {
      const std::size_t i = offset[c]++;
      P.position[i] = x;
      if (per_node[c] == 2) {
        const double s = k == 0 ? -q : q;
        P.position[i] = {x[0] + s, g.two_d ? x[1] : x[1] + s, x[2] + s};
      }
      P.kind[i] = kind[c];
      P.mk[i] = mk[c];
    }
  });
  if (initials_node) apply_initials(ctx, initials_node);
  for (const Motion& mo : out.motions) {
    bool found = false;
    for (std::size_t c = 1; c < g.palette.size(); ++c)
      found = found || (!g.palette[c].fluid && g.palette[c].mk == mo.mkbound && count[c] > 0);
    if (!found)
      out.warnings.push_back(fmt::format("motion of mkbound {} moves no particles", mo.mkbound));
  }

  // 3. Constants (constants.hpp).
  Constants& K = out.constants;
  K.gravity = rc.gravity;
  K.rho0 = rc.rho0;
  K.gamma = rc.gamma;
  K.coefsound = rc.coefsound;
  K.cflnumber = rc.cfl;
  K.coefh = rc.coefh;
  const double g_abs = std::sqrt(K.gravity[0] * K.gravity[0] + K.gravity[1] * K.gravity[1] +
                                 K.gravity[2] * K.gravity[2]);
  double zmin = std::numeric_limits<double>::max(), zmax = -zmin;
  std::size_t nfluid = 0;
  for (std::size_t i = 0; i < total; ++i)
    if (P.kind[i] == ParticleKind::fluid) {
      zmin = std::min(zmin, P.position[i][2]);
      zmax = std::max(zmax, P.position[i][2]);
      ++nfluid;
    }
  if (rc.hswl) {
    K.hswl = *rc.hswl;
  } else {
    if (nfluid == 0)
      src.fail(constants_node.child("hswl"), "auto needs fluid particles, and there are none");
    K.hswl = zmax - zmin;
  }
  const GivenConstants given{
      .hdp = rc.coefh == 0 ? std::optional<double>(rc.hdp) : std::nullopt,  // no coefh given
      .h = rc.h,
      .speedsystem = rc.speedsystem,
      .speedsound = rc.speedsound,
      .b = rc.b,
      .massbound = rc.massbound,
      .massfluid = rc.massfluid};
  resolve_constants(out, given);
  // Two particles a node share its mass (GenCase v5.0.229: massbound 7.8125 kg with lattice
  // bound 2 at dp = 0.125 m in 2D, 15.625 kg with 1).
  if (rc.lattice_bound == 2 && !rc.massbound) K.massbound *= 0.5;
  if (rc.lattice_fluid == 2 && !rc.massfluid) K.massfluid *= 0.5;
  if (!(K.c0 > 0))
    src.fail(constants_node, "the speed of sound resolves to 0 (hswl or gravity is 0)");

  // 4. Initial density: hydrostatic through the Tait equation (p = B((rho/rho0)^gamma - 1),
  // Monaghan 1994), p = rho0 |g| (zsurf - z); zsurf = top of each water column (rhopgradient 2,
  // GenCase's default) or of all the fluid (3); rho0 everywhere with 1.
  if (rc.rhopgradient != 1 && nfluid > 0) {
    const physics::TaitEos<double> eos(K.rho0, K.c0, K.gamma, K.b);
    std::unordered_map<std::int64_t, double> top;
    auto column = [&](const Vec3& x) {
      const auto ix = static_cast<std::int64_t>(std::llround((x[0] - out.point_min[0]) / out.dp));
      const auto iy = static_cast<std::int64_t>(std::llround((x[1] - out.point_min[1]) / out.dp));
      return ix * 1000003 + iy;
    };
    if (rc.rhopgradient == 2)
      for (std::size_t i = 0; i < total; ++i)
        if (P.kind[i] == ParticleKind::fluid) {
          auto [it, ins] = top.try_emplace(column(P.position[i]), P.position[i][2]);
          if (!ins) it->second = std::max(it->second, P.position[i][2]);
        }
    for (std::size_t i = 0; i < total; ++i) {
      if (P.kind[i] != ParticleKind::fluid) continue;
      const double zs = rc.rhopgradient == 2 ? top[column(P.position[i])] : zmax;
      const double pr = K.rho0 * g_abs * (zs - P.position[i][2]);
      P.density[i] = eos.density(pr);
    }
  }

  // 5. Normals, gauges, domain.
  compute_normals(ctx, g, normals_node, initialize_node);
  resolve_gauges(ctx);
  resolve_floatings(ctx);
  resolve_moorings(ctx, ctx.moorings);
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  if (total > 0) {
    lo = hi = P.position[0];
    for (const Vec3& x : P.position)
      for (std::size_t i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], x[i]);
        hi[i] = std::max(hi[i], x[i]);
      }
  }
  read_domain(ctx, params_node, lo, hi);
  check_motion_travel(src, out);  // a paddle driven out of the domain: refused here
  if (total == 0) out.warnings.push_back("the case generates no particles");
  if (std::any_of(out.parameters.periodic.begin(), out.parameters.periodic.end(),
                  [](bool b) { return b; }))
    out.warnings.push_back(
        fmt::format("periodic boundaries along {}{}{} (DualSPHysics's *PeriodicInc* keys)",
                    out.parameters.periodic[0] ? "x" : "", out.parameters.periodic[1] ? "y" : "",
                    out.parameters.periodic[2] ? "z" : ""));
  // SlipMode and NoPenetration belong to mDBC (DualSPHysics reads NoPenetration only with
  // SlipMode 2 or 3): asked for where they would do nothing, they are refused.
  const Parameters& pr = out.parameters;
  if (pr.slip != SlipMode::vel0 && pr.boundary != BoundaryMethod::mdbc)
    src.fail(ctx.parameter_node("SlipMode"), "value",
             "SlipMode: 2 and 3 apply to mDBC only (Boundary 2)");
  if (pr.no_penetration && pr.slip == SlipMode::vel0)
    src.fail(ctx.parameter_node("NoPenetration"), "value",
             "NoPenetration: applies with SlipMode 2 (no-slip) or 3 (free-slip) only");
  // Verlet (StepAlgorithm 1) with NoPenetration: NoPenetration corrects the symplectic
  // corrector (step_constants.hpp's check_step_algorithm, which the backends apply to cases not
  // read from XML).
  if (pr.step == StepAlgorithm::verlet && pr.no_penetration)
    src.fail(ctx.parameter_node("NoPenetration"), "value",
             "NoPenetration: with StepAlgorithm 1 (Verlet) it is not implemented (it corrects "
             "the symplectic corrector): use StepAlgorithm 2 or NoPenetration 0");
  // ShiftTFS against div r of a full support, 2 in 2D (the table allows [0, 3)): at or above
  // it the shift would be off in the bulk or change sign (physics/shifting.hpp).
  if (out.two_d && pr.shifting != 0 && pr.shift_tfs >= 2.0)
    src.fail(ctx.parameter_node("ShiftTFS"), "value",
             fmt::format("ShiftTFS: {} must be below 2 in 2D (the divergence of position in a "
                         "full support; DualSPHysics's examples use 1.5 in 2D, 2.75 in 3D)",
                         pr.shift_tfs));
  // A known problem (docs/solver.md, "Known problems"; tests/solver/validation/
  // test_wall_impact.cpp): mDBC walls with SlipMode 1 give a fluid particle that reaches the
  // windows of their top layer the fluid's own pressure, so in 3D nothing pushes it back, and
  // under a dry wall it sinks through. Said before a run that may lose particles that way.
  const pugi::xml_node boundary = ctx.parameter_node("Boundary");
  if (!out.two_d && pr.boundary == BoundaryMethod::mdbc && !pr.no_penetration)
    out.warnings.push_back(
        (boundary ? src.where(boundary) + ": " : std::string()) +
        fmt::format("Boundary 2 (mDBC) in 3D with SlipMode {} and without NoPenetration lets "
                    "fluid particles into the windows of a wall's top layer, and through a dry "
                    "wall (docs/solver.md, \"Known problems\"); excluded.csv lists any it "
                    "loses; SlipMode 3 with NoPenetration 1 (DualSPHysics v5.4's remedy), or "
                    "Boundary 1 (DBC), does not let them in",
                    int(pr.slip)));
  return out;
}

Case read_case(const std::filesystem::path& xml) {
  std::ifstream in(xml, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot open case file '{}'", xml.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return read_case_text(ss.str(), xml.string(), xml.parent_path());
}

DtEstimate estimate_dt(const Case& c) {
  const Constants& k = c.constants;
  const double g = std::sqrt(k.gravity[0] * k.gravity[0] + k.gravity[1] * k.gravity[1] +
                             k.gravity[2] * k.gravity[2]);
  DtEstimate d;
  d.dt_sound = k.h / k.c0;
  d.dt_force = g > 0 ? std::sqrt(k.h / g) : std::numeric_limits<double>::infinity();
  d.dt = k.cflnumber * std::min(d.dt_force, d.dt_sound);
  d.dt_ini = c.parameters.dt_ini > 0 ? c.parameters.dt_ini : d.dt_sound;
  d.dt_min = c.parameters.dt_min > 0 ? c.parameters.dt_min : c.parameters.coef_dt_min * d.dt_sound;
  if (c.parameters.dt_fixed > 0) d.dt = c.parameters.dt_fixed;
  return d;
}

std::vector<MkCount> count_by_mk(const Case& c) {
  std::vector<MkCount> out;
  const InitialParticles& P = c.particles;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (out.empty() || out.back().mk != P.mk[i] || out.back().kind != P.kind[i]) {
      MkCount m;
      m.kind = P.kind[i];
      m.mk = P.mk[i];
      m.user_mk = P.kind[i] == ParticleKind::fluid ? P.mk[i] - c.mk_fluid_first
                                                   : P.mk[i] - c.mk_bound_first;
      out.push_back(m);
    }
    ++out.back().count;
  }
  return out;
}

}  // namespace wavetank::solver
