// read_case(): the document structure, <constantsdef>, <mkconfig>, <parameters>, the particles
// from the geometry and the resolved constants (constants.hpp; hswl auto = zmax - zmin of the
// fluid particles, as GenCase / DualSPHysics's JSpaceCtes).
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
      if (src.integer(e, "bound", ctx.vars) != 1 || src.integer(e, "fluid", ctx.vars) != 1)
        src.fail(e, "only the cubic lattice (bound=1 fluid=1) is supported");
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

void read_parameters(ReaderContext& ctx, pugi::xml_node n) {
  const XmlSource& src = ctx.src;
  Parameters& p = ctx.out.parameters;
  bool has_ddt = false;
  for (pugi::xml_node e : n.children()) {
    if (is_comment(e)) continue;
    const std::string tag = e.name();
    if (tag == "simulationdomain") continue;  // read after the particles exist
    if (tag != "parameter") src.fail(e, "expected <parameter> or <simulationdomain>");
    const std::string key = src.text(e, "key");
    if (!key.empty() && key[0] == '#') continue;  // commented-out key
    auto num = [&] { return src.number(e, "value", ctx.vars); };
    auto code = [&] { return src.integer(e, "value", ctx.vars); };
    auto bad = [&](const std::string& what) {
      src.fail(e, "value", fmt::format("{}: {}", key, what));
    };
    if (key == "Boundary") {
      ctx.boundary = e;
      const int v = code();
      if (v == 1)
        p.boundary = BoundaryMethod::dbc;
      else if (v == 2)
        p.boundary = BoundaryMethod::mdbc;
      else
        bad("expected 1 (DBC) or 2 (mDBC)");
    } else if (key == "MDBCCorrector") {
      const int v = code();
      if (v != 0 && v != 1) bad("expected 0 (mDBC before the predictor only) or 1 (both stages)");
      p.mdbc_corrector = v == 1;
    } else if (key == "SlipMode") {
      ctx.slip = e;
      const int v = code();
      if (v < 1 || v > 3) bad("expected 1 (wall velocity), 2 (no-slip) or 3 (free-slip)");
      p.slip = static_cast<SlipMode>(v);
    } else if (key == "NoPenetration") {
      ctx.no_penetration = e;
      if (!e.attribute("value")) bad("expected a value, true/false/1/0");
      p.no_penetration = src.boolean(e, "value", false);
    } else if (key == "StepAlgorithm") {
      const int v = code();
      if (v == 2)
        p.step = StepAlgorithm::symplectic;
      else if (v == 1)
        bad("Verlet is not implemented (use 2, symplectic)");
      else
        bad("expected 2 (symplectic)");
    } else if (key == "Kernel") {
      const int v = code();
      if (v == 1)
        p.kernel = KernelType::cubic_spline;
      else if (v == 2)
        p.kernel = KernelType::wendland;
      else
        bad("expected 1 (cubic spline) or 2 (Wendland)");
    } else if (key == "ViscoTreatment") {
      const int v = code();
      if (v == 2) bad("laminar + SPS viscosity (2) is not implemented");
      if (v != 1) bad("expected 1 (artificial viscosity)");
    } else if (key == "Visco") {
      p.visco = num();
    } else if (key == "ViscoBoundFactor") {
      p.visco_bound_factor = num();
    } else if (key == "DensityDT") {
      const int v = code();
      if (v < 0 || v > 3) bad("expected 0 (none), 1 (Molteni), 2 (Fourtakas), 3 (Fourtakas full)");
      p.density_dt = static_cast<DensityDiffusion>(v);
      has_ddt = true;
    } else if (key == "DensityDTvalue") {
      p.density_dt_value = num();
    } else if (key == "DeltaSPH") {  // older spelling of Molteni's term
      const double v = num();
      if (v > 0 && !has_ddt) {
        p.density_dt = DensityDiffusion::molteni;
        p.density_dt_value = v;
      }
    } else if (key == "Shifting") {
      if (code() != 0) bad("shifting is not implemented (use 0)");
    } else if (key == "RigidAlgorithm") {
      // 0: bodies interact with the fluid only; 1 (SPH) adds body-wall and body-body SPH
      // contact, which is not modelled here (only the fluid acts on bodies): said as a warning.
      const int v = code();
      if (v == 2) bad("DEM (2) is not supported (use 0 or 1)");
      if (v == 3) bad("Chrono (3) is not supported (use 0 or 1)");
      if (v != 0 && v != 1) bad("expected 0 (free) or 1 (SPH)");
      if (v == 1)
        ctx.out.warnings.push_back(
            src.where(e) +
            ": RigidAlgorithm 1: floating bodies feel the fluid only; contact of a body with walls "
            "or other bodies is not modelled");
    } else if (key == "FtPause") {
      p.ft_pause = num();
      if (p.ft_pause < 0) bad("must be >= 0 s");
    } else if (key == "CoefDtMin") {
      p.coef_dt_min = num();
    } else if (key == "DtIni") {
      p.dt_ini = num();
    } else if (key == "DtMin") {
      p.dt_min = num();
    } else if (key == "DtFixed") {
      p.dt_fixed = num();
    } else if (key == "DtFixedFile") {
      if (src.text(e, "value") != "NONE") bad("dt from a file is not supported (use NONE)");
    } else if (key == "DtAllParticles") {
      if (code() != 0) bad("dt from all particles (1) is not supported (use 0)");
    } else if (key == "TimeMax") {
      p.time_max = num();
    } else if (key == "TimeOut") {
      p.time_out = num();
    } else if (key == "PartsOutMax") {
      p.parts_out_max = num();
    } else if (key == "RhopOutMin" || key == "RhoOutMin") {
      p.rho_out_min = num();
    } else if (key == "RhopOutMax" || key == "RhoOutMax") {
      p.rho_out_max = num();
    } else if (key.size() == 13 && key.find("PeriodicInc") == 1) {
      // XPeriodicIncY ...: the key's presence makes the axis periodic (JSph::LoadCaseConfig).
      const int axis = key[0] - 'X', other = key[12] - 'X';
      if (axis < 0 || axis > 2 || other < 0 || other > 2 || axis == other)
        src.fail(e, "key", "unknown key");
      p.periodic[static_cast<std::size_t>(axis)] = true;
      p.periodic_increment[static_cast<std::size_t>(axis)][static_cast<std::size_t>(other)] = num();
    } else if (key == "XYPeriodic" || key == "XZPeriodic" || key == "YZPeriodic" ||
               key == "Symmetry" || key == "IncZ") {
      if (num() != 0) bad("not supported");
    } else if (key.rfind("DomainFixed", 0) == 0) {
      bad("deprecated; use <simulationdomain>");
    } else if (key == "SavePosDouble" || key == "PosDouble" || key == "VerletSteps" ||
               key == "ShiftCoef" || key == "ShiftTFS" || key == "FtIgnoreRadius" ||
               key == "WrnPartsOut") {
      // Output precision, or options of features that are off (Verlet, shifting, floatings).
    } else {
      src.fail(e, "key", fmt::format("parameter \"{}\" is not supported", key));
    }
  }
  if (p.time_max <= 0) src.fail(n, "TimeMax must be > 0");
  if (p.time_out <= 0) src.fail(n, "TimeOut must be > 0");
}

/// <simulationdomain>: "default", "default +- v", "default +- v%" or a number, per component.
void read_domain(ReaderContext& ctx, pugi::xml_node params, const Vec3& lo, const Vec3& hi) {
  const XmlSource& src = ctx.src;
  Parameters& p = ctx.out.parameters;
  p.domain_min = lo;
  p.domain_max = hi;
  const pugi::xml_node d = params.child("simulationdomain");
  if (!d || is_comment(d)) return;
  for (int which = 0; which < 2; ++which) {
    const pugi::xml_node e = d.child(which == 0 ? "posmin" : "posmax");
    if (!e) continue;
    Vec3& out = which == 0 ? p.domain_min : p.domain_max;
    const char* names[3] = {"x", "y", "z"};
    for (std::size_t i = 0; i < 3; ++i) {
      if (!e.attribute(names[i])) continue;
      std::string v = e.attribute(names[i]).value();
      v.erase(std::remove_if(v.begin(), v.end(),
                             [](char c) { return std::isspace(static_cast<unsigned char>(c)); }),
              v.end());
      const double size = hi[i] - lo[i];
      const double def = which == 0 ? lo[i] : hi[i];
      if (v.rfind("default", 0) == 0) {
        std::string rest = v.substr(7);
        if (rest.empty()) {
          out[i] = def;
          continue;
        }
        const char sign = rest[0];
        if (sign != '+' && sign != '-')
          src.fail(e, names[i], "expected default, default+V, default-V or default+V%");
        rest = rest.substr(1);
        const bool pct = !rest.empty() && rest.back() == '%';
        if (pct) rest.pop_back();
        double amount = src.eval(e, names[i], rest, ctx.vars);
        if (pct) amount = amount / 100.0 * size;
        out[i] = def + (sign == '+' ? amount : -amount);
      } else {
        out[i] = src.eval(e, names[i], v, ctx.vars);
      }
    }
  }
  for (std::size_t i = 0; i < 3; ++i)
    if (p.domain_max[i] < p.domain_min[i])
      src.fail(d, fmt::format("the domain's {} limits are inverted", "xyz"[i]));
}

}  // namespace
}  // namespace detail

Case read_case_text(const std::string& xml, const std::string& name,
                    const std::filesystem::path& base_dir) {
  using namespace detail;
  const XmlSource src(xml, name);
  Case out;
  out.source = name;
  out.name = std::filesystem::path(name).stem().string();
  ReaderContext ctx{src, {}, base_dir, out};
  const pugi::xml_node root = src.root();
  if (std::string(root.name()) != "case") src.fail(root, "the root element must be <case>");
  const pugi::xml_node casedef = src.child(root, "casedef");
  const pugi::xml_node execution = src.child(root, "execution");

  // 1. Structure and everything but the particles, in document order, so that an unsupported
  // element is reported before the (possibly long) particle generation.
  pugi::xml_node constants_node, geometry_node, normals_node, initialize_node, params_node;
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
      if (e.first_child()) src.fail(e, "initial conditions (<initials>) are not supported");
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
  std::vector<std::size_t> count(g.palette.size(), 0);
  g.lattice->for_each([&](const IVec&, std::uint8_t c) { ++count[c]; });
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
  g.lattice->for_each([&](const IVec& n, std::uint8_t c) {
    const std::size_t i = offset[c]++;
    P.position[i] = g.lattice->position(n);
    P.kind[i] = kind[c];
    P.mk[i] = mk[c];
  });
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
    src.fail(ctx.slip, "value", "SlipMode: 2 and 3 apply to mDBC only (Boundary 2)");
  if (pr.no_penetration && pr.slip == SlipMode::vel0)
    src.fail(ctx.no_penetration, "value",
             "NoPenetration: applies with SlipMode 2 (no-slip) or 3 (free-slip) only");
  // A known problem (docs/solver.md, "Known problems"; tests/solver/validation/
  // test_wall_impact.cpp): mDBC walls with SlipMode 1 give a fluid particle that reaches the
  // windows of their top layer the fluid's own pressure, so in 3D nothing pushes it back, and
  // under a dry wall it sinks through. Said before a run that may lose particles that way.
  if (!out.two_d && pr.boundary == BoundaryMethod::mdbc && !pr.no_penetration)
    out.warnings.push_back(
        (ctx.boundary ? src.where(ctx.boundary) + ": " : std::string()) +
        "Boundary 2 (mDBC) in 3D without NoPenetration lets fluid particles into the windows "
        "of a wall's top layer, and through a dry wall (docs/solver.md, \"Known problems\"); "
        "excluded.csv lists any it loses; SlipMode 3 with NoPenetration 1, or Boundary 1 "
        "(DBC), does not let them in");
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
