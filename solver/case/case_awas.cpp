// <awas_zsurf> inside a <piston> or <piston_spectrum>: DualSPHysics's active wave absorption
// (doc/xml_format/_FmtXML_WavePaddlesAwas.xml), read into Motion::awas. Defaults that depend
// on the case (5 dp, the domain, the mass threshold) are resolved by the run driver (awas.hpp).
#include <set>

#include <fmt/core.h>

#include "case_parts.hpp"

namespace wavetank::solver::detail {

void read_awas(ReaderContext& ctx, pugi::xml_node a, Motion& m, double period, double ramp) {
  const XmlSource& src = ctx.src;
  if (!src.boolean(a, "active", true)) return;
  static const std::set<std::string> allowed{
      "startawas", "swl",        "elevation",    "gaugex",        "gaugey",
      "gaugezmin", "gaugezmax",  "gaugedp",      "coefmasslimit", "savedata",
      "limitace",  "correction", "controlperiod"};
  for (pugi::xml_node c : a.children()) {
    if (is_comment(c)) continue;
    if (!allowed.count(c.name())) src.fail(c, "not supported in <awas_zsurf>");
  }
  const double pd = m.piston_dir[0], py = m.piston_dir[1], pz = m.piston_dir[2];
  if (!(pd > 0.0) || py != 0.0 || pz != 0.0)
    src.fail(a, fmt::format("AWAS needs a piston moving along +x (pistondir {} {} {}), as "
                            "DualSPHysics's",
                            pd, py, pz));
  AwasConfig w;
  w.where = src.where(a);
  auto value = [&](const char* child) -> std::optional<double> {
    const pugi::xml_node n = a.child(child);
    if (!n) return std::nullopt;
    return src.number(n, "value", ctx.vars);
  };
  w.law_period = period;
  w.law_ramp = ramp;
  w.start = value("startawas");
  if (w.start && *w.start < m.start + ramp)
    src.fail(a.child("startawas"), "value",
             fmt::format("AWAS must start after the paddle's ramp, at t >= {} s", m.start + ramp));
  const pugi::xml_node swl = src.child(a, "swl");
  w.swl = src.number(swl, "value", ctx.vars);
  if (const pugi::xml_node e = a.child("elevation")) {
    w.elevation_order = src.integer(e, "value", ctx.vars);
    if (w.elevation_order != 1 && w.elevation_order != 2)
      src.fail(e, "value", "order of the target elevation must be 1 or 2");
  }
  if (const pugi::xml_node g = a.child("gaugex")) {
    int given = 0;
    for (auto [attr, unit] :
         {std::pair{"value", AwasConfig::Unit::metres}, std::pair{"valueh", AwasConfig::Unit::h},
          std::pair{"valuedp", AwasConfig::Unit::dp}})
      if (g.attribute(attr)) {
        ++given;
        w.gauge_x = src.number(g, attr, ctx.vars);
        w.gauge_x_unit = unit;
        if (!(*w.gauge_x > 0.0))
          src.fail(g, attr, "the gauge must be in front of the paddle (> 0)");
      }
    if (given != 1) src.fail(g, "give exactly one of value, valueh, valuedp");
  }
  w.gauge_y = value("gaugey").value_or(0.0);
  w.gauge_zmin = value("gaugezmin");
  w.gauge_zmax = value("gaugezmax");
  if (w.gauge_zmin && w.gauge_zmax && !(*w.gauge_zmax > *w.gauge_zmin))
    src.fail(a.child("gaugezmax"), "value", "gaugezmax must be above gaugezmin");
  if (const auto v = value("gaugedp")) {
    if (!(*v > 0.0)) src.fail(a.child("gaugedp"), "value", "must be > 0");
    w.gauge_dp = *v;
  }
  if (const auto v = value("coefmasslimit")) {
    if (!(*v > 0.0)) src.fail(a.child("coefmasslimit"), "value", "must be > 0");
    w.mass_coef = v;
  }
  if (const pugi::xml_node s = a.child("savedata")) {
    const int v = src.integer(s, "value", ctx.vars);
    if (v < 0 || v > 3) src.fail(s, "value", "savedata must be 0 to 3");
  }
  if (const auto v = value("limitace")) {
    if (!(*v >= 0.0)) src.fail(a.child("limitace"), "value", "must be >= 0 (0: no limit)");
    w.limit_ace = *v;
  }
  if (const pugi::xml_node c = a.child("correction")) {
    w.drift_stroke = c.attribute("coefstroke") ? src.number(c, "coefstroke", ctx.vars) : 0.0;
    w.drift_period = c.attribute("coefperiod") ? src.number(c, "coefperiod", ctx.vars) : 0.0;
    w.drift_power = c.attribute("powerfunc") ? src.number(c, "powerfunc", ctx.vars) : 1.0;
    if (!(w.drift_power >= 1.0)) src.fail(c, "powerfunc", "must be >= 1");
    if (w.drift_stroke != 0.0 || w.drift_period != 0.0) {
      if (!(w.drift_stroke > 1.0))
        src.fail(c, "coefstroke", "must be > 1 (times the paddle's amplitude)");
      if (!(w.drift_period > 0.0)) src.fail(c, "coefperiod", "must be > 0 (times the period)");
    }
  }
  if (const auto v = value("controlperiod")) {
    if (!(*v > 0.0)) src.fail(a.child("controlperiod"), "value", "must be > 0 [s]");
    w.control_period = v;
  }
  m.awas = w;
}

}  // namespace wavetank::solver::detail
