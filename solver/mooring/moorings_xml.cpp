// read_moorings(): the <moorings> block of a DualSPHysics case and its MoorDyn+/MoorDynPlus
// configuration (DualSPHysics doc/xml_format/_FmtXML_MoorDynPlus.xml; MoorDynPlus
// IEnvironment/ILine/IBody readers for the defaults).
#include "wavetank/solver/mooring/moorings_xml.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>
#include <pugixml.hpp>

#include "xml_util.hpp"

namespace wavetank::solver::mooring {

using detail::is_active;
using detail::XmlWhere;

namespace {

// A line's properties as read, before the E/EA resolution.
struct RawProps {
  LineProperties p;
  std::optional<double> e, ea;
};

const char* const kPropNames =
    "ea e diameter massDenInAir ba can cat cdn cdt breaktension length segments outputFlags";

void read_props(const XmlWhere& x, const pugi::xml_node& n, RawProps& r,
                std::vector<std::string>& warnings) {
  for (const pugi::xml_node c : n.children()) {
    if (c.type() != pugi::node_element) continue;
    int count = 0;
    for (const pugi::xml_node d : n.children(c.name())) count += is_active(d) ? 1 : 0;
    const std::string name = c.name();
    if (count > 1 && name.find("connection") == std::string::npos && name != "fix" &&
        name != "vessel")
      x.fail(c, fmt::format("<{}> is given more than once in <{}>", name, n.name()));
  }
  const bool has_e = static_cast<bool>(n.child("e")), has_ea = static_cast<bool>(n.child("ea"));
  if (has_e && has_ea)
    x.fail(n,
           "<e> and <ea> cannot both be given: <e> is Young's modulus [N/m^2] (EA = E pi d^2/4), "
           "<ea> is EA [N]; give one of them");
  if (has_e) r.e = x.child_value(n, "e"), r.ea.reset();
  if (has_ea) r.ea = x.child_value(n, "ea"), r.e.reset();
  if (auto v = x.child_value(n, "diameter")) r.p.diameter = *v;
  if (auto v = x.child_value(n, "massDenInAir")) r.p.mass_per_length = *v;
  if (auto v = x.child_value(n, "ba")) r.p.ba = *v;
  if (auto v = x.child_value(n, "can")) r.p.can = *v;
  if (auto v = x.child_value(n, "cat")) r.p.cat = *v;
  if (auto v = x.child_value(n, "cdn")) r.p.cdn = *v;
  if (auto v = x.child_value(n, "cdt")) r.p.cdt = *v;
  if (auto v = x.child_value(n, "breaktension")) r.p.break_tension = *v;
  if (auto v = x.child_value(n, "length")) r.p.length = *v;
  if (auto v = x.child_value(n, "segments")) {
    if (*v != static_cast<double>(static_cast<int>(*v)) || *v < 1.0)
      x.fail(n.child("segments"), fmt::format("segments must be a whole number >= 1, got {}", *v));
    r.p.segments = static_cast<int>(*v);
  }
  if (const pugi::xml_node f = n.child("outputFlags")) {
    const std::string flags = f.attribute("value").value();
    for (char c : flags)
      if (std::string_view("-pvUtDcsdKb").find(c) == std::string_view::npos)
        x.fail(f, fmt::format("outputFlags '{}' is not one of - p v U t D c s d", c));
    for (char c : flags)
      if (c != '-' && c != 'p') {
        warnings.push_back(fmt::format(
            "{}: outputFlags \"{}\": only node positions (p) are written (mooring_nodes.csv) and "
            "end tensions (mooring.csv)",
            x.where(f), flags));
        break;
      }
  }
}

// The <moordyn>/<moordynplus> configuration: inline, or loaded from file="...".
struct MoordynRoot {
  pugi::xml_node node;
  std::unique_ptr<pugi::xml_document> doc;  // when loaded from a file
  std::string text;
  std::string source;
};

MoordynRoot find_moordyn(const XmlWhere& x, const pugi::xml_node& moorings,
                         const std::string& base_dir) {
  MoordynRoot root;
  pugi::xml_node found;
  for (const pugi::xml_node c : moorings.children()) {
    const std::string name = c.name();
    if ((name == "moordyn" || name == "moordynplus") && is_active(c)) {
      if (found) x.fail(c, "only one active <moordyn>/<moordynplus> configuration is allowed");
      found = c;
    }
  }
  if (!found) x.fail(moorings, "no active <moordyn> or <moordynplus> configuration inside");
  const pugi::xml_attribute file = found.attribute("file");
  if (!file) {
    root.node = found;
    root.source = x.source();
    return root;
  }
  const std::filesystem::path path = std::filesystem::path(base_dir) / file.value();
  std::ifstream in(path, std::ios::binary);
  if (!in) x.fail(found, fmt::format("cannot open the MoorDyn file \"{}\"", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  root.text = ss.str();
  root.source = path.string();
  root.doc = std::make_unique<pugi::xml_document>();
  const pugi::xml_parse_result res = root.doc->load_buffer(root.text.data(), root.text.size());
  if (!res)
    x.fail(found, fmt::format("\"{}\" is not well-formed XML at offset {}: {}", path.string(),
                              res.offset, res.description()));
  root.node = root.doc->document_element();
  return root;
}

void read_solver_options(const XmlWhere& x, const pugi::xml_node& so, MooringEnvironment& env,
                         std::vector<std::string>& warnings) {
  x.check_children(so,
                   "waterDepth freesurface kBot cBot dtM waveKin writeUnits frictionCoefficient "
                   "fricDamp statDynFricScale dtIC cdScaleIC threshIC tmaxIC timeMax");
  if (auto v = x.child_value(so, "waterDepth")) env.water_depth = *v;
  if (auto v = x.child_value(so, "freesurface")) env.free_surface = *v;
  if (auto v = x.child_value(so, "kBot")) env.k_bot = *v;
  if (auto v = x.child_value(so, "cBot")) env.c_bot = *v;
  if (const pugi::xml_node d = so.child("dtM")) {
    env.dt_m = x.number(d, "value");
    env.dt_m_auto = x.boolean(d, "auto", true);  // MoorDynPlus: auto unless auto="false"
  }
  if (const pugi::xml_node w = so.child("waveKin"))
    if (x.number(w, "value") != 0.0)
      x.fail(w, "only waveKin = 0 (still water, as MoorDynPlus) is implemented");
  if (const pugi::xml_node w = so.child("writeUnits")) {
    const std::string v = w.attribute("value").value();
    if (v != "yes" && v != "no") x.fail(w, "writeUnits must be yes or no");
    if (v == "no")
      warnings.push_back(x.where(w) + ": writeUnits=\"no\": the CSV headers always carry units");
  }
  if (auto v = x.child_value(so, "frictionCoefficient")) env.friction_coefficient = *v;
  if (auto v = x.child_value(so, "fricDamp")) env.fric_damp = *v;
  if (auto v = x.child_value(so, "statDynFricScale")) env.stat_dyn_fric_scale = *v;
  if (auto v = x.child_value(so, "dtIC")) env.dt_ic = *v;
  if (auto v = x.child_value(so, "cdScaleIC")) env.cd_scale_ic = *v;
  if (auto v = x.child_value(so, "threshIC")) env.thresh_ic = *v;
  if (auto v = x.child_value(so, "tmaxIC")) env.tmax_ic = *v;
  if (const pugi::xml_node t = so.child("timeMax"))
    warnings.push_back(x.where(t) + ": timeMax is ignored: the run time is the case's TimeMax");
  auto positive = [&](const char* name, double v, bool zero_ok) {
    if (!(zero_ok ? v >= 0.0 : v > 0.0))
      x.fail(so.child(name), fmt::format("{} must be {} 0, got {}", name, zero_ok ? ">=" : ">", v));
  };
  if (so.child("waterDepth")) positive("waterDepth", env.water_depth, false);
  if (so.child("kBot")) positive("kBot", env.k_bot, true);
  if (so.child("cBot")) positive("cBot", env.c_bot, true);
  if (so.child("dtM")) positive("dtM", env.dt_m, false);
  if (so.child("frictionCoefficient"))
    positive("frictionCoefficient", env.friction_coefficient, true);
  if (so.child("fricDamp")) positive("fricDamp", env.fric_damp, true);
  if (so.child("statDynFricScale")) positive("statDynFricScale", env.stat_dyn_fric_scale, false);
  if (so.child("dtIC")) positive("dtIC", env.dt_ic, false);
  if (so.child("cdScaleIC")) positive("cdScaleIC", env.cd_scale_ic, false);
  if (so.child("threshIC")) positive("threshIC", env.thresh_ic, false);
  if (so.child("tmaxIC")) positive("tmaxIC", env.tmax_ic, true);
}

LineConfig read_line(const XmlWhere& x, const pugi::xml_node& ln, const RawProps& defaults,
                     std::size_t index, std::vector<std::string>& warnings) {
  x.check_children(
      ln, std::string(kPropNames) + " depth fix fixconnection vessel vesselconnection connect");
  LineConfig lc;
  lc.name = fmt::format("line {}", index);
  RawProps r = defaults;
  read_props(x, ln, r, warnings);
  if (auto v = x.child_value(ln, "depth")) lc.water_depth = *v;
  if (!r.e && !r.ea)
    x.fail(ln,
           "the line has no stiffness: give <e> (Young's modulus, N/m^2) or <ea> (EA, N) "
           "here or in <linedefault>");
  if (r.p.diameter <= 0.0) x.fail(ln, "the line has no <diameter> (here or in <linedefault>)");
  if (r.p.mass_per_length <= 0.0)
    x.fail(ln, "the line has no <massDenInAir> (here or in <linedefault>)");
  if (r.p.length <= 0.0) x.fail(ln, "the line has no <length> (here or in <linedefault>)");
  if (r.p.segments <= 0) x.fail(ln, "the line has no <segments> (here or in <linedefault>)");
  // MoorDynPlus ILine::Setup: E given -> EA = E A with A = pi d^2 / 4.
  r.p.ea = r.ea ? *r.ea : *r.e * std::numbers::pi / 4.0 * r.p.diameter * r.p.diameter;
  lc.props = r.p;

  int fixes = 0, vessels = 0;
  for (const pugi::xml_node c : ln.children()) {
    const std::string name = c.name();
    if (!is_active(c)) continue;
    if (name == "connect")
      x.fail(c,
             "connection nodes (<connect>, <connects>) are not implemented: attach each "
             "line to an anchor (<fixconnection>) and a body (<vesselconnection>)");
    if (name == "fix" || name == "fixconnection") {
      lc.anchor = x.point(c);
      if (c.attribute("bodyref"))
        warnings.push_back(x.where(c) + ": bodyref of a fixed connection is ignored (it is fixed)");
      ++fixes;
    } else if (name == "vessel" || name == "vesselconnection") {
      lc.fairlead = x.point(c);
      const double ref = x.number(c, "bodyref");
      if (ref < 0.0 || ref != static_cast<double>(static_cast<std::uint32_t>(ref)))
        x.fail(c, fmt::format("bodyref must be a whole mkbound >= 0, got {}", ref));
      lc.body_ref = static_cast<std::uint32_t>(ref);
      ++vessels;
    }
  }
  if (fixes != 1 || vessels != 1)
    x.fail(ln, fmt::format("a line needs exactly one <fixconnection> (anchor) and one "
                           "<vesselconnection> (fairlead); found {} and {}",
                           fixes, vessels));
  // A line shorter than its span starts stretched: the first step sees EA * strain at once, an
  // impulse no tank experiment has: refused, not warned (docs/bad-inputs.md).
  const double dx = lc.fairlead[0] - lc.anchor[0], dy = lc.fairlead[1] - lc.anchor[1],
               dz = lc.fairlead[2] - lc.anchor[2];
  const double span = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (lc.props.length < span)
    x.fail(ln, fmt::format("{}: unstretched <length> {:g} m is shorter than the anchor-fairlead "
                           "distance {:.6g} m (the line would start stretched); expected a "
                           "length >= {:.6g} m",
                           lc.name, lc.props.length, span, span));
  return lc;
}

}  // namespace

MooringConfig read_moorings(const pugi::xml_node& moorings, const MooringReadContext& ctx) {
  const XmlWhere x(ctx.source, ctx.text);
  MooringConfig cfg;
  cfg.source = ctx.source;
  cfg.env.gravity = ctx.gravity;
  cfg.env.rho_w = ctx.rho_w;
  cfg.env.tmax_ic = 0.0;  // MoorDynPlus default: no relaxation unless tmaxIC is given
  if (!is_active(moorings)) return cfg;
  x.check_children(moorings,
                   "start savevtk_lines savevtk_moorings savecsv_points savevtk_points "
                   "mooredfloatings moordyn moordynplus");
  if (const pugi::xml_node s = moorings.child("start")) {
    cfg.start_time = x.number(s, "value");
    if (auto r = x.opt_number(s, "ramptime")) cfg.ramp_time = *r;
    if (cfg.start_time < 0.0 || cfg.ramp_time < 0.0) x.fail(s, "start and ramptime must be >= 0 s");
  }
  for (const char* name : {"savevtk_lines", "savevtk_moorings"})
    if (const pugi::xml_node n = moorings.child(name))
      cfg.output.vtk_lines = x.boolean(n, "value", false) || cfg.output.vtk_lines;
  if (const pugi::xml_node n = moorings.child("savevtk_points"))
    if (x.boolean(n, "value", false))
      cfg.warnings.push_back(
          fmt::format("{}: VTK files of the connection points are not written (this model has "
                      "no connection points; the lines' VTK files are <savevtk_moorings>)",
                      x.where(n)));
  if (const pugi::xml_node n = moorings.child("savecsv_points")) (void)x.boolean(n, "value", true);

  std::vector<std::uint32_t> moored;
  if (const pugi::xml_node mf = moorings.child("mooredfloatings")) {
    x.check_children(mf, "floating");
    for (const pugi::xml_node f : mf.children("floating"))
      if (is_active(f)) moored.push_back(static_cast<std::uint32_t>(x.number(f, "mkbound")));
  }

  const MoordynRoot root = find_moordyn(x, moorings, ctx.base_dir);
  const XmlWhere xm(root.source, root.doc ? std::string_view(root.text) : ctx.text);
  const pugi::xml_node md = root.node;
  xm.check_children(md, "solverOptions bodies connects lines savedata");
  if (const pugi::xml_node c = md.child("connects"))
    if (c.first_child()) xm.fail(c, "connection nodes (<connects>) are not implemented");
  for (const pugi::xml_node so : md.children("solverOptions"))
    read_solver_options(xm, so, cfg.env, cfg.warnings);

  if (const pugi::xml_node bodies = md.child("bodies")) {
    xm.check_children(bodies, "body");
    for (const pugi::xml_node b : bodies.children("body")) {
      if (!is_active(b)) continue;
      xm.check_children(b, "depth");
      const auto ref = static_cast<std::uint32_t>(xm.number(b, "ref"));
      const MooringBody* known = nullptr;
      for (const MooringBody& kb : ctx.bodies)
        if (kb.ref == ref) known = &kb;
      if (!known)
        xm.fail(b, fmt::format("the centre of body {0} is not known: it must be a <floating> of "
                               "the case (MooringReadContext::bodies holds no body {0})",
                               ref));
      MooringBody mb = *known;
      if (auto d = xm.child_value(b, "depth")) mb.water_depth = *d;
      if (!moored.empty() && std::find(moored.begin(), moored.end(), ref) == moored.end())
        cfg.warnings.push_back(
            fmt::format("{}: body {} is not listed in <mooredfloatings>", xm.where(b), ref));
      cfg.bodies.push_back(mb);
    }
  }

  const pugi::xml_node lines = md.child("lines");
  if (!lines) xm.fail(md, "no <lines>");
  xm.check_children(lines, "linedefault line");
  RawProps defaults;
  if (const pugi::xml_node ld = lines.child("linedefault")) {
    xm.check_children(ld, kPropNames);
    read_props(xm, ld, defaults, cfg.warnings);
  }
  for (const pugi::xml_node ln : lines.children("line")) {
    if (!is_active(ln)) continue;
    LineConfig lc = read_line(xm, ln, defaults, cfg.lines.size(), cfg.warnings);
    bool body_known = false;
    for (const MooringBody& b : cfg.bodies) body_known = body_known || b.ref == lc.body_ref;
    if (!body_known)
      xm.fail(ln, fmt::format("the fairlead's bodyref {} is not in <bodies>", lc.body_ref));
    cfg.lines.push_back(lc);
  }
  if (cfg.lines.empty()) xm.fail(lines, "no active <line>");

  if (const pugi::xml_node sd = md.child("savedata")) {
    xm.check_children(sd, "time tension force velocity position");
    if (const pugi::xml_node t = sd.child("time")) {
      if (auto v = xm.opt_number(t, "starTime")) cfg.output.start = *v;
      if (auto v = xm.opt_number(t, "endTime")) cfg.output.end = *v;
      if (auto v = xm.opt_number(t, "dtOut")) cfg.output.dt_out = *v;
    }
    for (const char* name : {"tension", "force", "velocity", "position"})
      if (const pugi::xml_node n = sd.child(name)) (void)xm.boolean(n, "value", false);
  }
  return cfg;
}

}  // namespace wavetank::solver::mooring
