// <special><wavepaddles> other than the regular piston (case_special.cpp): the flap, irregular
// waves from a spectrum, solitary waves and focused groups. Each becomes a Motion of type
// paddle_law, driven by a law of wavetheory's paddle_law.hpp; the XML follows DualSPHysics's
// (doc/xml_format/_FmtXML_WavePaddles.xml, _FmtXML_WavePaddlesSolitary.xml), and
// <piston_focused> / <flap_focused> are ours (docs/wavetheory.md).
#include <cmath>
#include <numbers>
#include <set>

#include <fmt/core.h>

#include "case_parts.hpp"
#include "wavetank/wavetheory/paddle_law.hpp"

namespace wavetank::solver::detail {

namespace wt = wavetank::wavetheory;

namespace {

/// What every paddle element shares: its element, its motion, the number reader.
struct PaddleReader {
  ReaderContext& ctx;
  pugi::xml_node p;
  Motion* m = nullptr;
  std::string name;

  const XmlSource& src() const { return ctx.src; }
  double num(const char* child, std::optional<double> def) const {
    const pugi::xml_node n = p.child(child);
    if (!n) {
      if (!def) src().fail(p, fmt::format("missing <{}>", child));
      return *def;
    }
    return src().number(n, "value", ctx.vars);
  }
  double positive(const char* child, std::optional<double> def = std::nullopt) const {
    const double v = num(child, def);
    if (!(v > 0)) src().fail(p.child(child) ? p.child(child) : p, "value", "must be > 0");
    return v;
  }
  int integer(const char* child, int def) const {
    const pugi::xml_node n = p.child(child);
    return n ? src().integer(n, "value", ctx.vars) : def;
  }
  [[noreturn]] void fail(const char* child, const std::string& what) const {
    const pugi::xml_node n = p.child(child);
    if (n) src().fail(n, "value", what);
    src().fail(p, what);
  }
};

void only_children(const XmlSource& src, pugi::xml_node n, const std::set<std::string>& allowed,
                   const std::string& what) {
  for (pugi::xml_node c : n.children()) {
    if (is_comment(c)) continue;
    const std::string name = c.name();
    if (name == "awas_zsurf" && !allowed.count(name))
      src.fail(c, fmt::format("AWAS is for pistons only (<piston>, <piston_spectrum>), as "
                              "DualSPHysics's; not in {}",
                              what));
    if (!allowed.count(name)) src.fail(c, fmt::format("not supported in {}", what));
  }
}

/// The children that place the wavemaker: a piston's direction or a flap's hinge.
void add_geometry_children(std::set<std::string>& allowed, bool flap) {
  if (flap)
    allowed.insert({"variabledraft", "flapaxis0", "flapaxis1"});
  else
    allowed.insert("pistondir");
}

/// The mkbound's Motion (it must be a moving boundary of <motion>), its start and duration.
void bind_motion(PaddleReader& r) {
  const XmlSource& src = r.src();
  const pugi::xml_node mkn = src.child(r.p, "mkbound");
  const int mk = src.integer(mkn, "value", r.ctx.vars);
  for (Motion& m : r.ctx.out.motions)
    if (mk >= 0 && m.mkbound == std::uint32_t(mk)) r.m = &m;
  if (r.m == nullptr)
    src.fail(mkn, "value",
             fmt::format("mkbound {} has no <objreal> in <motion> (DualSPHysics needs the paddle "
                         "to be a moving boundary, e.g. with <mvnull>)",
                         mk));
  r.m->start = r.num("start", 0.0);
  const double dur = r.num("duration", 0.0);
  r.m->duration = dur > 0 ? dur : -1.0;
  r.m->paddle = r.name;
  for (const char* out : {"savemotion", "saveserie", "saveseriewaves", "calcserielength"})
    for (pugi::xml_node s : r.p.children(out))
      r.ctx.out.warnings.push_back(src.where(s) + ": <" + out +
                                   "> output is not written (ignored)");
}

/// The wavemaker: a piston along <pistondir>, or a flap about <flapaxis0>-<flapaxis1> with its
/// hinge <variabledraft> below (> 0) or above (< 0) the bed.
wt::Wavemaker read_wavemaker(PaddleReader& r, bool flap) {
  wt::Wavemaker w;
  w.kind = flap ? wt::Paddle::flap : wt::Paddle::piston;
  w.depth = r.positive("depth");
  w.gravity = std::abs(r.ctx.out.constants.gravity[2]) > 0
                  ? std::abs(r.ctx.out.constants.gravity[2])
                  : wt::kGravity;
  Motion& m = *r.m;
  m.depth = w.depth;
  if (!flap) {
    if (const pugi::xml_node d = r.p.child("pistondir")) m.piston_dir = r.src().vec3(d, r.ctx.vars);
    const Vec3& d = m.piston_dir;
    if (!(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 0))
      r.src().fail(r.p.child("pistondir"), "pistondir is the zero vector");
    return w;
  }
  const double draft = r.num("variabledraft", 0.0);
  const double l = w.depth + draft;
  if (!(l > 0))
    r.fail("variabledraft", fmt::format("the hinge would be {} m above the still water "
                                        "(depth + variabledraft must be > 0)",
                                        -l));
  w.hinge_depth = l;
  m.turns = true;
  m.hinge_depth = l;
  const Vec3 a0 = r.src().vec3(r.src().child(r.p, "flapaxis0"), r.ctx.vars);
  const Vec3 a1 = r.src().vec3(r.src().child(r.p, "flapaxis1"), r.ctx.vars);
  const Vec3 k{a1[0] - a0[0], a1[1] - a0[1], a1[2] - a0[2]};
  const double norm = std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
  if (!(norm > 0)) r.src().fail(r.p.child("flapaxis1"), "flapaxis1 equals flapaxis0");
  m.axis_point = a0;
  m.axis_dir = {k[0] / norm, k[1] / norm, k[2] / norm};
  return w;
}

wt::Spectrum read_spectrum(PaddleReader& r) {
  const pugi::xml_node sn = r.src().child(r.p, "spectrum");
  const std::string kind = r.src().text(sn, "value");
  const double hs = r.positive("waveheight"), tp = r.positive("waveperiod");
  try {
    if (kind == "jonswap") return wt::make_jonswap(hs, tp, r.num("peakcoef", 3.3));
    if (kind == "pierson-moskowitz") return wt::make_pierson_moskowitz(hs, tp);
  } catch (const std::exception& e) {
    r.src().fail(r.p.child("peakcoef") ? r.p.child("peakcoef") : sn, e.what());
  }
  r.src().fail(sn, "value", "expected jonswap or pierson-moskowitz, got '" + kind + "'");
}

/// Builds the law, reporting wavetheory's refusals at the element.
template <class F>
void make_law(PaddleReader& r, F&& build) {
  try {
    r.m->law = build();
  } catch (const std::exception& e) {
    r.src().fail(r.p, e.what());
  }
  r.m->type = Motion::Type::paddle_law;
}

void read_flap(PaddleReader& r) {
  only_children(
      r.src(), r.p,
      {"mkbound", "start", "duration", "depth", "variabledraft", "flapaxis0", "flapaxis1",
       "waveorder", "waveheight", "waveperiod", "gainstroke", "phase", "ramp", "savemotion"},
      "<flap>");
  bind_motion(r);
  wt::RegularPaddleOptions o;
  o.paddle = read_wavemaker(r, true);
  o.order = r.integer("waveorder", 1);
  if (o.order != 1 && o.order != 2) r.fail("waveorder", "waveorder must be 1 or 2");
  o.second_order = wt::SecondOrderMethod::modal;  // Madsen's result is the piston's only
  o.period = r.positive("waveperiod");
  const double h = r.positive("waveheight");
  const double gain = r.num("gainstroke", 1.0);
  if (!(gain > 0)) r.fail("gainstroke", "must be > 0");
  o.height = gain * h;  // the stroke times the gain makes gain x H (linear theory)
  o.phase = r.num("phase", 0.0) * std::numbers::pi;  // in units of pi, as DualSPHysics
  o.ramp_time = r.num("ramp", 0.0) * o.period;       // periods
  make_law(r, [&] { return wt::make_regular_paddle(o); });
}

void read_spectrum_paddle(PaddleReader& r, bool flap) {
  std::set<std::string> allowed{"mkbound",    "depth",          "start",          "duration",
                                "spectrum",   "discretization", "waveorder",      "waveheight",
                                "waveperiod", "gainstroke",     "peakcoef",       "waves",
                                "randomseed", "serieini",       "ramptime",       "savemotion",
                                "saveserie",  "saveseriewaves", "calcserielength"};
  add_geometry_children(allowed, flap);
  if (!flap) allowed.insert("awas_zsurf");
  only_children(r.src(), r.p, allowed, "<" + r.name + ">");
  bind_motion(r);
  wt::SpectrumPaddleOptions o;
  o.paddle = read_wavemaker(r, flap);
  o.spectrum = read_spectrum(r);
  o.order = r.integer("waveorder", 1);
  if (o.order != 1 && o.order != 2) r.fail("waveorder", "waveorder must be 1 or 2");
  o.waves = r.integer("waves", 50);
  if (o.waves < 2) r.fail("waves", "at least 2 components");
  if (const pugi::xml_node d = r.p.child("discretization")) {
    try {
      o.discretization = wt::parse_discretization(r.src().text(d, "value"));
    } catch (const std::exception& e) {
      r.src().fail(d, "value", e.what());
    }
  }
  o.seed = std::uint64_t(r.integer("randomseed", 1));
  o.gain_stroke = r.num("gainstroke", 1.0);
  if (!(o.gain_stroke > 0)) r.fail("gainstroke", "must be > 0");
  o.ramp_time = r.num("ramptime", 0.0);
  if (o.ramp_time < 0) r.fail("ramptime", "must be >= 0");
  if (const pugi::xml_node s = r.p.child("serieini")) {
    o.serie_ini = r.src().number(s, "value", r.ctx.vars);
    if (r.src().boolean(s, "autofit", false))
      r.src().fail(s, "autofit",
                   "autofit (a start where the series is near rest) is not implemented: give "
                   "<ramptime> for a smooth start instead");
  }
  if (r.m->duration > 0) o.duration = r.m->duration;
  make_law(r, [&] { return wt::make_spectrum_paddle(o); });
  if (const pugi::xml_node a = r.p.child("awas_zsurf"))
    read_awas(r.ctx, a, *r.m, o.spectrum.tp, o.ramp_time);
}

void read_solitary(PaddleReader& r) {
  const XmlSource& src = r.src();
  std::set<std::string> allowed{"mkbound",      "theory",     "start", "depth",     "pistondir",
                                "durationcoef", "waveheight", "waves", "savemotion"};
  const int waves = r.integer("waves", 1);
  if (waves < 1) r.fail("waves", "at least one wave");
  for (int k = 2; k <= waves; ++k) {
    allowed.insert(fmt::format("startcoef{}", k));
    allowed.insert(fmt::format("waveheight{}", k));
  }
  for (pugi::xml_node c : r.p.children())
    if (std::string(c.name()).rfind("durationcoef", 0) == 0 &&
        std::string(c.name()) != "durationcoef")
      src.fail(c, "a duration coefficient per wave is not supported (one <durationcoef> for all)");
  only_children(src, r.p, allowed, "<piston_solitary>");
  bind_motion(r);
  wt::SolitaryPaddleOptions o;
  o.paddle = read_wavemaker(r, false);
  try {
    o.theory = wt::solitary_theory_from_code(r.integer("theory", 2));
  } catch (const std::exception& e) {
    r.fail("theory", e.what());
  }
  o.duration_coef = r.positive("durationcoef", 1.0);
  double h = r.positive("waveheight"), start = 1.0;
  o.pulses.push_back({h, 0.0});
  for (int k = 2; k <= waves; ++k) {
    // Undefined coefficients take the previous wave's values (DualSPHysics's defaults).
    const std::string hk = fmt::format("waveheight{}", k), sk = fmt::format("startcoef{}", k);
    if (const pugi::xml_node n = r.p.child(hk.c_str())) h = src.number(n, "value", r.ctx.vars);
    if (const pugi::xml_node n = r.p.child(sk.c_str())) start = src.number(n, "value", r.ctx.vars);
    if (!(h > 0)) src.fail(r.p.child(hk.c_str()), "value", "must be > 0");
    o.pulses.push_back({h, start});
  }
  make_law(r, [&] { return wt::make_solitary_paddle(o); });
}

void read_focused(PaddleReader& r, bool flap) {
  std::set<std::string> allowed{"mkbound",    "start",    "depth",      "spectrum",  "waveheight",
                                "waveperiod", "peakcoef", "waves",      "focusx",    "focustime",
                                "amplitude",  "ramptime", "gainstroke", "savemotion"};
  add_geometry_children(allowed, flap);
  only_children(r.src(), r.p, allowed, "<" + r.name + ">");
  bind_motion(r);
  wt::FocusedPaddleOptions o;
  o.paddle = read_wavemaker(r, flap);
  o.spectrum = read_spectrum(r);
  o.waves = r.integer("waves", 100);
  if (o.waves < 2) r.fail("waves", "at least 2 components");
  o.focus_x = r.num("focusx", std::nullopt);
  if (o.focus_x < 0) r.fail("focusx", "must be >= 0 (from the paddle into the flume)");
  o.focus_time = r.positive("focustime");
  if (r.p.child("amplitude")) o.amplitude = r.positive("amplitude");
  if (r.p.child("ramptime")) o.ramp_time = r.num("ramptime", 0.0);
  o.gain_stroke = r.num("gainstroke", 1.0);
  if (!(o.gain_stroke > 0)) r.fail("gainstroke", "must be > 0");
  make_law(r, [&] { return wt::make_focused_paddle(o); });
}

}  // namespace

bool read_wave_paddle(ReaderContext& ctx, pugi::xml_node p) {
  PaddleReader r{ctx, p, nullptr, p.name()};
  if (r.name == "flap")
    read_flap(r);
  else if (r.name == "piston_spectrum" || r.name == "flap_spectrum")
    read_spectrum_paddle(r, r.name == "flap_spectrum");
  else if (r.name == "piston_solitary")
    read_solitary(r);
  else if (r.name == "piston_focused" || r.name == "flap_focused")
    read_focused(r, r.name == "flap_focused");
  else
    return false;
  return true;
}

}  // namespace wavetank::solver::detail
