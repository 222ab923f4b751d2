// read_mooring_case(): what `wavetank mooring` needs from a whole DualSPHysics case file:
// rho0 and gravity, TimeMax/TimeOut, the moored bodies' centres, and the <moorings> block.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>
#include <pugixml.hpp>

#include "wavetank/solver/mooring/moorings_xml.hpp"
#include "xml_util.hpp"

namespace wavetank::solver::mooring {

using detail::is_active;
using detail::XmlWhere;

namespace {

// Every body ref a line of the block names (bodies/body@ref and vesselconnection@bodyref).
void collect_refs(const XmlWhere& x, const pugi::xml_node& n, std::vector<std::uint32_t>& refs) {
  for (const pugi::xml_node c : n.children()) {
    if (c.type() != pugi::node_element || !is_active(c)) continue;
    const std::string name = c.name();
    std::optional<double> ref;
    if (name == "body") ref = x.opt_number(c, "ref");
    if (name == "vessel" || name == "vesselconnection") ref = x.opt_number(c, "bodyref");
    if (ref && *ref >= 0.0) {
      const auto r = static_cast<std::uint32_t>(*ref);
      if (std::find(refs.begin(), refs.end(), r) == refs.end()) refs.push_back(r);
    }
    collect_refs(x, c, refs);
  }
}

// The centre of floating `ref`: its <center>, else the single <drawsphere> of that mk in
// <mainlist>. Returns nullopt with the reason in `why`.
std::optional<Vec3> centre_from_case(const XmlWhere& x, const pugi::xml_node& casedef,
                                     std::uint32_t ref, std::string& note, std::string& why) {
  for (const pugi::xml_node f : casedef.child("floatings").children("floating"))
    if (is_active(f) && f.attribute("mkbound").as_uint(~0u) == ref)
      if (const pugi::xml_node c = f.child("center")) {
        note = fmt::format("body {}: centre from {}", ref, x.where(c));
        return x.point(c);
      }
  const pugi::xml_node mainlist = casedef.child("geometry").child("commands").child("mainlist");
  long current = -1;  // the mkbound being drawn, -1 for none
  std::vector<pugi::xml_node> draws;
  for (const pugi::xml_node c : mainlist.children()) {
    const std::string name = c.name();
    if (name == "setmkbound") current = c.attribute("mk").as_int(-1);
    if (name == "setmkfluid" || name == "setmkvoid") current = -1;
    if (name.rfind("draw", 0) == 0 || name == "fillbox" || name == "fillpoint")
      if (current == static_cast<long>(ref)) draws.push_back(c);
  }
  if (draws.size() == 1 && std::string(draws[0].name()) == "drawsphere") {
    const pugi::xml_node p = draws[0].child("point");
    if (p) {
      for (const char* a : {"x", "y", "z"})
        if (std::string(p.attribute(a).value()).rfind('#', 0) == 0) {
          why = x.where(p) + " is an expression";
          return std::nullopt;
        }
      note = fmt::format("body {}: centre of the sphere at {}", ref, x.where(draws[0]));
      return x.point(p);
    }
  }
  why = fmt::format("{} draw command(s) with mk {} in <mainlist>, not one <drawsphere>",
                    draws.size(), ref);
  return std::nullopt;
}

}  // namespace

MooringCase read_mooring_case(const std::string& path, const std::optional<Vec3>& centre) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot open the case file \"{}\"", path));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_buffer(text.data(), text.size());
  if (!res)
    throw std::runtime_error(fmt::format("{}: not well-formed XML at offset {}: {}", path,
                                         res.offset, res.description()));
  const XmlWhere x(path, text);
  const pugi::xml_node root = doc.document_element();
  const pugi::xml_node casedef = root.child("casedef");
  const pugi::xml_node moorings = root.child("execution").child("special").child("moorings");
  if (!moorings) x.fail(root, "the case has no <execution><special><moorings> block");

  MooringReadContext ctx;
  ctx.source = path;
  ctx.text = text;
  ctx.base_dir = std::filesystem::path(path).parent_path().string();
  const pugi::xml_node consts = casedef.child("constantsdef");
  if (const pugi::xml_node g = consts.child("gravity")) {
    const Vec3 gv = x.point(g);
    if (gv[0] != 0.0 || gv[1] != 0.0 || !(gv[2] < 0.0))
      x.fail(g, "the mooring model needs gravity along -z (x = y = 0, z < 0)");
    ctx.gravity = -gv[2];
  }
  if (const pugi::xml_node r = consts.child("rho0")) ctx.rho_w = x.number(r, "value");

  MooringCase mc;
  std::vector<std::uint32_t> refs;
  collect_refs(x, moorings, refs);
  // Messages name the argument (read_mooring_case(centre)); `wavetank mooring` turns it into
  // its flag.
  if (centre && refs.size() != 1)
    throw std::invalid_argument(fmt::format(
        "{}: a body centre ({}, {}, {}) was given (read_mooring_case(centre)) but {} bodies are "
        "moored (it needs exactly one)",
        path, (*centre)[0], (*centre)[1], (*centre)[2], refs.size()));
  for (const std::uint32_t ref : refs) {
    if (centre) {
      ctx.bodies.push_back(MooringBody{ref, *centre, -1.0});
      mc.notes.push_back(
          fmt::format("body {}: centre ({}, {}, {}) from the caller "
                      "(read_mooring_case(centre))",
                      ref, (*centre)[0], (*centre)[1], (*centre)[2]));
      continue;
    }
    std::string note, why;
    const auto c = centre_from_case(x, casedef, ref, note, why);
    if (!c)
      throw std::invalid_argument(fmt::format(
          "{}: the centre of moored body {} cannot be read from the case ({}): give it (X, Y, "
          "Z [m]) with read_mooring_case(centre)",
          path, ref, why));
    ctx.bodies.push_back(MooringBody{ref, *c, -1.0});
    mc.notes.push_back(note);
  }

  mc.config = read_moorings(moorings, ctx);
  for (const pugi::xml_node p : root.child("execution").child("parameters").children("parameter")) {
    const std::string key = p.attribute("key").value();
    if (key == "TimeMax") mc.time_max = x.number(p, "value");
    if (key == "TimeOut") mc.time_out = x.number(p, "value");
  }
  return mc;
}

}  // namespace wavetank::solver::mooring
