// <execution><parameters>: each <parameter> read through its entry of the table
// (parameter_table.hpp), and <simulationdomain>.
#include <algorithm>
#include <cctype>

#include <fmt/core.h>

#include "case_parts.hpp"

namespace wavetank::solver::detail {
namespace {

/// Parses in.node's value by the entry's type, checks it against the entry's range or
/// choices, and stores it; an error names the file, line, key and what was expected.
void read_value(ParameterInput& in) {
  const XmlSource& src = in.ctx.src;
  const ParameterSpec& s = in.spec;
  Parameters& p = in.ctx.out.parameters;
  switch (s.type) {
    case ParameterType::real: {
      in.value = src.number(in.node, "value", in.ctx.vars);
      if (!s.checked_after_block && !s.in_range(in.value))
        in.bad(s.refusal.empty() ? fmt::format("must be {}, got {}", describe_allowed(s), in.value)
                                 : std::string(s.refusal));
      if (s.real_member) p.*s.real_member = in.value;
      break;
    }
    case ParameterType::code: {
      const int v = src.integer(in.node, "value", in.ctx.vars);
      in.value = v;
      const ParameterChoice* c = s.choice(v);
      if (!c) in.bad("expected " + describe_allowed(s));
      if (!c->refusal.empty()) in.bad(std::string(c->refusal));
      if (s.store_code) s.store_code(p, c->stored);
      break;
    }
    case ParameterType::flag: {
      if (!in.node.attribute("value")) in.bad("expected a value, true/false/1/0");
      const bool b = src.boolean(in.node, "value", false);
      in.value = b ? 1 : 0;
      if (s.flag_member) p.*s.flag_member = b;
      break;
    }
    case ParameterType::text:
      if (src.text(in.node, "value") != s.default_text) in.bad(std::string(s.refusal));
      break;
    case ParameterType::refused:
      in.bad(std::string(s.refusal));
    case ParameterType::ignored:
      break;
  }
}

}  // namespace

void read_parameters(ReaderContext& ctx, pugi::xml_node n) {
  const XmlSource& src = ctx.src;
  for (pugi::xml_node e : n.children()) {
    if (is_comment(e)) continue;
    const std::string tag = e.name();
    if (tag == "simulationdomain") continue;  // read after the particles exist
    if (tag != "parameter") src.fail(e, "expected <parameter> or <simulationdomain>");
    const std::string key = src.text(e, "key");
    if (!key.empty() && key[0] == '#') continue;  // commented-out key
    const ParameterSpec* spec = find_parameter(key);
    if (!spec) src.fail(e, "key", fmt::format("parameter \"{}\" is not supported", key));
    ParameterInput in{ctx, e, *spec, key};
    read_value(in);
    ctx.parameter_nodes[std::string(spec->key)] = e;
    if (spec->custom) spec->custom(in);
  }
  // DualSPHysics runs Verlet where the key is absent; wavetank keeps its validated symplectic
  // scheme (Verlet refuses floating bodies and NoPenetration here) and says so.
  if (!ctx.parameter_node("StepAlgorithm"))
    ctx.out.warnings.push_back(
        src.where(n) +
        ": StepAlgorithm is not given: DualSPHysics would run Verlet (1), wavetank runs its "
        "default, symplectic (2); write <parameter key=\"StepAlgorithm\" value=\"1\" /> for "
        "DualSPHysics's scheme");
  const Parameters& p = ctx.out.parameters;
  for (const ParameterSpec& s : parameter_table()) {
    if (!s.checked_after_block || !s.real_member || s.in_range(p.*s.real_member)) continue;
    const pugi::xml_node given = ctx.parameter_node(s.key);
    src.fail(n, fmt::format("{} must be {}, got {}{}", s.key, describe_allowed(s), p.*s.real_member,
                            given ? " (" + src.where(given) + ")" : ""));
  }
}

/// <simulationdomain>: "default", "default +- v", "default +- v%" or a number, per component.
void read_domain(ReaderContext& ctx, pugi::xml_node params, const Vec3& lo, const Vec3& hi) {
  const XmlSource& src = ctx.src;
  Parameters& p = ctx.out.parameters;
  p.domain_min = lo;
  p.domain_max = hi;
  const pugi::xml_node d = params.child("simulationdomain");
  // IncZ (deprecated in DualSPHysics v5.0, which refuses it beside a <simulationdomain> that
  // is not all default: JSph::LoadConfigParameters).
  if (p.inc_z > 0.0) {
    if (d && !is_comment(d))
      for (const char* corner : {"posmin", "posmax"})
        for (const char* axis : {"x", "y", "z"}) {
          const pugi::xml_attribute a = d.child(corner).attribute(axis);
          std::string v = a ? a.value() : "default";
          v.erase(
              std::remove_if(v.begin(), v.end(),
                             [](char c) { return std::isspace(static_cast<unsigned char>(c)); }),
              v.end());
          if (v != "default")
            src.fail(d.child(corner), axis,
                     "IncZ in <parameters> cannot be combined with a <simulationdomain> that is "
                     "not default (as DualSPHysics): give the domain's top in one of them");
        }
    p.domain_max[2] = hi[2] + p.inc_z * (hi[2] - lo[2]);
    std::string where;
    for (pugi::xml_node e : params.children("parameter"))
      if (std::string(e.attribute("key").value()) == "IncZ") where = src.where(e) + ": ";
    ctx.out.warnings.push_back(
        where + "IncZ " + fmt::format("{}", p.inc_z) +
        ": the domain's top raised by that fraction of the particles' height, to z = " +
        fmt::format("{}", p.domain_max[2]) +
        " m (deprecated in DualSPHysics; <simulationdomain><posmax z=\"default + " +
        fmt::format("{}", 100.0 * p.inc_z) + "%\"/> says the same)");
  }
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

}  // namespace wavetank::solver::detail
