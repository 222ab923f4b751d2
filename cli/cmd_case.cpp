// `wavetank case`: reads a DualSPHysics/GenCase XML case, prints its particle counts (per kind
// and per mk), domain, h, c0 and dt estimate, and writes the initial particles as .vtu.
#include <chrono>
#include <cstdio>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/io/vtu_writer.hpp"
#include "wavetank/solver/mooring/mooring_config.hpp"

namespace wavetank::cli {

namespace sv = wavetank::solver;

namespace {

struct CaseOptions {
  std::string file;
  std::string vtu;
  bool json = false;
  bool ascii = false;
};

const char* kind_name(sv::ParticleKind k) {
  switch (k) {
    case sv::ParticleKind::fixed:
      return "fixed";
    case sv::ParticleKind::moving:
      return "moving";
    case sv::ParticleKind::floating:
      return "floating";
    case sv::ParticleKind::fluid:
      return "fluid";
  }
  return "?";
}

void run_case_summary(const CaseOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  fmt::print(stderr, "case: reading {} ...\n", o.file);
  const sv::Case c = sv::read_case(o.file);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print(stderr, "case: {} particles generated in {:.2f} s\n", c.particles.size(), secs);
  for (const std::string& w : c.warnings) warn(w);

  std::size_t n[4] = {0, 0, 0, 0};
  for (sv::ParticleKind k : c.particles.kind) ++n[static_cast<int>(k)];
  const std::vector<sv::MkCount> mks = sv::count_by_mk(c);
  const sv::DtEstimate dt = sv::estimate_dt(c);
  const auto& p = c.parameters;

  if (!o.vtu.empty()) {
    sv::io::write_case_vtu(o.vtu, c,
                           o.ascii ? sv::io::VtuEncoding::ascii : sv::io::VtuEncoding::base64);
    fmt::print(stderr, "case: wrote {}\n", o.vtu);
  }
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& f : c.floatings)
    bodies.push_back({{"mkbound", f.mkbound},
                      {"particles", f.count},
                      {"mass", f.mass},
                      {"centre", f.centre},
                      {"inertia", f.inertia},
                      {"translation_free", f.translation_free},
                      {"rotation_free", f.rotation_free}});
  // The force and mesh gauges (<gauges><force>, <mesh>): what each measures.
  nlohmann::json force = nlohmann::json::array(), mesh = nlohmann::json::array();
  for (const sv::ForceGauge& g : c.force_gauges)
    force.push_back({{"name", g.name}, {"mkbound", g.mkbound}});
  for (const sv::MeshGauge& g : c.mesh_gauges)
    mesh.push_back({{"name", g.name}, {"points", g.points()}});
  if (o.json) {
    nlohmann::json per_mk = nlohmann::json::array();
    for (const auto& m : mks)
      per_mk.push_back({{"kind", kind_name(m.kind)},
                        {"mk", m.mk},
                        {m.kind == sv::ParticleKind::fluid ? "mkfluid" : "mkbound", m.user_mk},
                        {"count", m.count}});
    nlohmann::json doc = {{"case", c.name},
                          {"dimensions", c.two_d ? 2 : 3},
                          {"total", c.particles.size()},
                          {"fixed", n[0]},
                          {"moving", n[1]},
                          {"floating", n[2]},
                          {"fluid", n[3]},
                          {"per_mk", per_mk},
                          {"dp", c.dp},
                          {"h", c.constants.h},
                          {"c0", c.constants.c0},
                          {"b", c.constants.b},
                          {"hswl", c.constants.hswl},
                          {"massfluid", c.constants.massfluid},
                          {"massbound", c.constants.massbound},
                          {"dt", dt.dt},
                          {"dt_ini", dt.dt_ini},
                          {"dt_min", dt.dt_min},
                          {"domain_min", p.domain_min},
                          {"domain_max", p.domain_max},
                          {"time_max", p.time_max},
                          {"time_out", p.time_out},
                          {"motions", c.motions.size()},
                          {"damping_zones", c.damping.size()},
                          {"gauges", c.gauges.size()},
                          {"force_gauges", force},
                          {"mesh_gauges", mesh},
                          {"bodies", bodies},
                          {"mooring_lines", c.moorings ? c.moorings->lines.size() : 0},
                          {"warnings", c.warnings}};
    print_json(doc, {{"dimensions", "1"},
                     {"total", "1"},
                     {"fixed", "1"},
                     {"moving", "1"},
                     {"floating", "1"},
                     {"fluid", "1"},
                     {"mk", "1"},
                     {"mkfluid", "1"},
                     {"mkbound", "1"},
                     {"count", "1"},
                     {"particles", "1"},
                     {"dp", "m"},
                     {"h", "m"},
                     {"c0", "m/s"},
                     {"b", "Pa"},
                     {"hswl", "m"},
                     {"massfluid", "kg"},
                     {"massbound", "kg"},
                     {"mass", "kg"},
                     {"centre", "m"},
                     {"inertia", "kg m^2"},
                     {"translation_free", "1"},
                     {"rotation_free", "1"},
                     {"dt", "s"},
                     {"dt_ini", "s"},
                     {"dt_min", "s"},
                     {"domain_min", "m"},
                     {"domain_max", "m"},
                     {"time_max", "s"},
                     {"time_out", "s"},
                     {"motions", "1"},
                     {"damping_zones", "1"},
                     {"gauges", "1"},
                     {"points", "1"},
                     {"mooring_lines", "1"}});
    return;
  }
  fmt::print("case {} ({}D), dp = {} m\n", c.name, c.two_d ? 2 : 3, c.dp);
  fmt::print("  particles  {:>10} total\n", c.particles.size());
  fmt::print("             {:>10} fixed, {} moving, {} floating, {} fluid\n", n[0], n[1], n[2],
             n[3]);
  fmt::print("  per mk     {:<9} {:>5} {:>8} {:>10}\n", "kind", "mk", "mkbound/", "count");
  for (const auto& m : mks)
    fmt::print("             {:<9} {:>5} {:>8} {:>10}\n", kind_name(m.kind), m.mk, m.user_mk,
               m.count);
  fmt::print("  domain     [{:.4f}, {:.4f}, {:.4f}] .. [{:.4f}, {:.4f}, {:.4f}] m\n",
             p.domain_min[0], p.domain_min[1], p.domain_min[2], p.domain_max[0], p.domain_max[1],
             p.domain_max[2]);
  fmt::print("  h          {:.6g} m\n  c0         {:.6g} m/s (hswl {:.6g} m)\n", c.constants.h,
             c.constants.c0, c.constants.hswl);
  fmt::print(
      "  dt         {:.6g} s  (CFL {} * min(sqrt(h/g), h/c0); DtIni {:.6g} s, DtMin {:.6g} "
      "s)\n",
      dt.dt, c.constants.cflnumber, dt.dt_ini, dt.dt_min);
  std::string outputs = fmt::format("TimeOut {} s", p.time_out);
  if (!p.time_out_table.empty()) {
    outputs = "outputs from <timeout>:";
    for (const auto& e : p.time_out_table)
      outputs += fmt::format(" every {} s from {} s;", e.interval, e.time);
    outputs.pop_back();
  }
  fmt::print("  motions {}, damping zones {}, gauges {}; TimeMax {} s, {}\n", c.motions.size(),
             c.damping.size(), c.gauges.size(), p.time_max, outputs);
  for (const auto& f : c.floatings)
    fmt::print(
        "  floating   mkbound {}: {} particles, mass {:.6g} kg{}, centre ({:.5g}, {:.5g}, {:.5g}) "
        "m, "
        "inertia diag ({:.4g}, {:.4g}, {:.4g}) kg m^2\n",
        f.mkbound, f.count, f.mass, c.two_d ? "/m" : "", f.centre[0], f.centre[1], f.centre[2],
        f.inertia[0][0], f.inertia[1][1], f.inertia[2][2]);
  for (const sv::ForceGauge& g : c.force_gauges)
    fmt::print("  force gauge {}: the fluid's force on mkbound {}\n", g.name, g.mkbound);
  for (const sv::MeshGauge& g : c.mesh_gauges)
    fmt::print("  mesh gauge  {}: {} x {} x {} points from ({:.5g}, {:.5g}, {:.5g}) m\n", g.name,
               g.n[0], g.n[1], g.n[2], g.point[0], g.point[1], g.point[2]);
  if (c.moorings) fmt::print("  moorings   {} line(s)\n", c.moorings->lines.size());
}

}  // namespace

void add_case(CLI::App& app) {
  auto o = std::make_shared<CaseOptions>();
  CLI::App* sub = app.add_subcommand(
      "case", "Read a DualSPHysics/GenCase XML case: particle counts, h, c0, dt, initial .vtu");
  sub->add_option("file", o->file, "Case file (DualSPHysics/GenCase XML)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--vtu", o->vtu, "Write the initial particles to this .vtu file (ParaView)");
  sub->add_flag("--ascii", o->ascii, "Write the .vtu as ASCII instead of base64 binary");
  sub->add_flag("--json", o->json, "Print one JSON object (SI units)");
  sub->footer(
      "Example:\n  wavetank case data/flume2d/flume2d_waveC_dp0.01.xml --vtu /tmp/flume.vtu\n"
      "  wavetank case data/flume2d/flume2d_waveC_dp0.01.xml --json");
  sub->callback([o] { run_case_summary(*o); });
}

}  // namespace wavetank::cli
