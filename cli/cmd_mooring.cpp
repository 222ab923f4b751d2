// `wavetank mooring`: the case's mooring lines alone, without fluid, their fairleads following
// a prescribed body motion (CSV), from the same static initial state as a coupled run. Writes
// OUT/mooring.csv (MoorDyn's end tensions, end-node net forces and their peaks per output
// interval; columns in tension_csv.hpp) and OUT/mooring_nodes.csv.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "output.hpp"
#include "wavetank/analysis/readers.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"
#include "wavetank/solver/mooring/moorings_xml.hpp"
#include "wavetank/solver/mooring/prescribed_motion.hpp"
#include "wavetank/solver/mooring/tension_csv.hpp"
#include "wavetank/solver/mooring/vtk_lines.hpp"

namespace wavetank::cli {

namespace mr = wavetank::solver::mooring;

namespace {
struct MooringOptions {
  std::string case_file;
  std::vector<std::string> motion;  ///< one per moored body, in the order of <bodies>
  std::string out;
  std::optional<double> tmax;
  std::optional<double> dt_out;
  std::string body_centre;
  bool vtk = false;
  bool json = false;
};

/// read_mooring_case's argument as this command's flag (the library's messages name it).
constexpr FieldFlag kMooringFlags[] = {{"read_mooring_case(centre)", "--body-centre"}};

mr::PrescribedMotion read_motion(const std::string& path) {
  const analysis::TimeSeries ts = analysis::read_csv(path);
  ts.validate();
  const std::size_t nc = ts.channels.size();
  if (nc != 3 && nc != 6)
    throw UsageError(fmt::format(
        "{}: a motion has columns t, x, y, z [, roll, pitch, yaw]: found {} columns after time",
        path, nc));
  mr::PrescribedMotion m;
  m.source = path;
  m.t = ts.time;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    m.displacement.push_back(
        {ts.channels[0].values[i], ts.channels[1].values[i], ts.channels[2].values[i]});
    if (nc == 6)
      m.angles.push_back(
          {ts.channels[3].values[i], ts.channels[4].values[i], ts.channels[5].values[i]});
  }
  return m;
}

void write_header(std::ofstream& tens, std::ofstream& nodes, const mr::MooringSystem& sys) {
  tens << mr::tensions_header(sys) << '\n';
  nodes << "t [s]";
  for (std::size_t i = 0; i < sys.line_count(); ++i)
    for (int k = 0; k <= sys.line(i).segments(); ++k)
      nodes << fmt::format(",line{0}_node{1}_x [m],line{0}_node{1}_y [m],line{0}_node{1}_z [m]", i,
                           k);
  nodes << '\n';
}

void run_mooring(const MooringOptions& o) {
  std::optional<solver::Vec3> centre;
  if (!o.body_centre.empty()) {
    const auto c = parse_numbers(o.body_centre, 3, "--body-centre");
    centre = solver::Vec3{c[0], c[1], c[2]};
  }
  if (o.tmax && !(*o.tmax > 0.0))
    throw UsageError(fmt::format("--tmax must be > 0 s, got {}", *o.tmax));
  if (o.dt_out && !(*o.dt_out > 0.0))
    throw UsageError(fmt::format("--dt-out must be > 0 s, got {}", *o.dt_out));
  mr::MooringCase mc;
  try {
    mc = mr::read_mooring_case(o.case_file, centre);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(with_flags(e.what(), kMooringFlags));
  }
  for (auto& note : mc.notes) note = with_flags(note, kMooringFlags);
  const std::size_t nb = mc.config.bodies.size();
  if (o.motion.size() != nb) {
    std::vector<std::string> refs;
    for (const auto& b : mc.config.bodies) refs.push_back(std::to_string(b.ref));
    throw UsageError(fmt::format(
        "{} --motion file(s) given for {} moored bod{} ({}): give one --motion per body, in "
        "the order of <bodies>",
        o.motion.size(), nb, nb == 1 ? "y" : "ies", fmt::join(refs, ", ")));
  }
  std::vector<mr::PrescribedMotion> motions;
  for (const std::string& m : o.motion) motions.push_back(read_motion(m));
  double motion_end = motions.front().t.back();
  for (const auto& m : motions) motion_end = std::min(motion_end, m.t.back());
  std::vector<std::string> warnings;

  mr::StandaloneOptions so;
  so.dt_out = o.dt_out                        ? *o.dt_out
              : mc.config.output.dt_out > 0.0 ? mc.config.output.dt_out
                                              : mc.time_out;
  if (!(so.dt_out > 0.0))
    throw UsageError("the case gives no TimeOut and no <savedata><time dtOut>: give --dt-out S");
  if (o.tmax) {
    so.t_max = *o.tmax;
  } else {
    so.t_max = mc.time_max;
    if (!(so.t_max > 0.0)) throw UsageError("the case gives no TimeMax: give --tmax S");
    if (motion_end < so.t_max) {
      warnings.push_back(
          fmt::format("the motion ends at {} s, before the case's TimeMax {} s: "
                      "the run stops there (use --tmax to choose)",
                      motion_end, so.t_max));
      so.t_max = motion_end;
    }
  }
  so.dt_outer = std::min(so.dt_out, 1e-3);
  if (mc.config.output.start >= 0.0 || mc.config.output.end >= 0.0)
    warnings.push_back("<savedata><time starTime/endTime> are ignored: the whole run is written");

  mr::MooringSystem sys(mc.config);
  const std::filesystem::path out(o.out);
  auto tens = open_csv(out / "mooring.csv");
  auto nodes = open_csv(out / "mooring_nodes.csv");
  write_header(tens, nodes, sys);
  const bool with_vtk = o.vtk || mc.config.output.vtk_lines;
  std::optional<mr::LineVtkSeries> vtk;
  if (with_vtk) vtk.emplace(out / "moorings");
  // on_sample runs with the system in the sample's state (before its peaks restart).
  const auto on_sample = [&](const mr::MooringSample& s) {
    mr::write_tensions_row(tens, s.t, sys);
    if (vtk) vtk->write(s.t, sys);
    nodes << s.t;
    for (std::size_t i = 0; i < s.tensions.size(); ++i)
      for (const auto& p : s.nodes[i]) nodes << ',' << p[0] << ',' << p[1] << ',' << p[2];
    nodes << '\n';
  };
  double last_shown = -1.0;
  const auto progress = [&](double t, double tmax) {
    if (t - last_shown < 0.01 * tmax && t < tmax) return;
    last_shown = t;
    fmt::print(stderr, "\rmooring: t = {:.3f} / {:.3f} s", t, tmax);
    if (t >= tmax) fmt::print(stderr, "\n");
  };
  const mr::StandaloneResult res = mr::run_standalone(sys, motions, so, on_sample, progress);
  if (!tens.flush() || !nodes.flush()) throw std::runtime_error("write failed in " + o.out);
  for (const auto& w : res.warnings) warnings.push_back(w);
  if (res.relaxation.ran && !res.relaxation.converged)
    warnings.push_back(
        fmt::format("the fallback dynamic relaxation did not converge within tmaxIC = {} s "
                    "(threshIC = {}): the "
                    "initial state may still be moving",
                    mc.config.env.tmax_ic, mc.config.env.thresh_ic));

  const mr::StabilityReport& st = sys.stability();
  nlohmann::json lines = nlohmann::json::array();
  for (std::size_t i = 0; i < sys.line_count(); ++i) {
    const auto& lc = sys.line(i).config();
    const auto& s = st.lines[i];
    const auto& mx = res.max[i];
    lines.push_back(
        {{"name", lc.name},
         {"body", lc.fairlead_point >= 0 ? nlohmann::json(nullptr) : nlohmann::json(lc.body_ref)},
         {"anchor_body",
          lc.anchor_on_body ? nlohmann::json(lc.anchor_body_ref) : nlohmann::json(nullptr)},
         {"ea", lc.props.ea},
         {"length", lc.props.length},
         {"segments", lc.props.segments},
         {"ba", sys.line(i).ba()},
         {"omega_axial", s.omega_axial},
         {"zeta_axial", s.zeta_axial},
         {"may_touch_seabed", s.may_touch_seabed},
         {"stability_limit", s.dt_limit},
         {"initial_fairlead_tension", res.relaxation.fairlead_tensions[i]},
         {"static_iterations", res.relaxation.static_lines[i].iterations},
         {"static_residual", res.relaxation.static_lines[i].residual},
         {"static_force_scale", res.relaxation.static_lines[i].scale},
         {"static_converged", res.relaxation.static_lines[i].converged},
         {"fairlead_tension_max", mx.fairlead_peak},
         {"fairlead_tension_max_time", mx.fairlead_peak_time},
         {"anchor_tension_max", mx.anchor_peak},
         {"anchor_tension_max_time", mx.anchor_peak_time},
         {"broken", sys.broken(i)}});
  }
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t p = 0; p < st.points.size(); ++p) {
    const auto& ps = st.points[p];
    const bool free = std::isfinite(ps.dt_limit);
    points.push_back({{"name", sys.config().points[p].name},
                      {"fixed", sys.config().points[p].fixed},
                      {"omega", ps.omega},
                      {"zeta", ps.zeta},
                      {"stability_limit", free ? nlohmann::json(ps.dt_limit) : nullptr}});
  }
  std::vector<std::string> outputs{(out / "mooring.csv").string(),
                                   (out / "mooring_nodes.csv").string()};
  if (vtk) outputs.push_back(vtk->collection().string());
  const nlohmann::json doc = {{"case", o.case_file},
                              {"motion", o.motion},
                              {"t_max", so.t_max},
                              {"dt_out", so.dt_out},
                              {"dt_m", st.dt_m},
                              {"dt_m_auto", st.dt_m_auto},
                              {"stability_limit", st.limit},
                              {"initial_state",
                               {{"static_converged", res.relaxation.static_converged},
                                {"static_residual", res.relaxation.static_residual}}},
                              {"relaxation",
                               {{"ran", res.relaxation.ran},
                                {"converged", res.relaxation.converged},
                                {"time", res.relaxation.time}}},
                              {"lines", lines},
                              {"points", points},
                              {"samples", res.samples},
                              {"outputs", outputs},
                              {"notes", mc.notes},
                              {"warnings", warnings}};
  if (o.json) {
    print_json(doc, {{"t_max", "s"},
                     {"body", "1"},
                     {"anchor_body", "1"},
                     {"dt_out", "s"},
                     {"dt_m", "s"},
                     {"stability_limit", "s"},
                     {"time", "s"},
                     {"ea", "N"},
                     {"length", "m"},
                     {"segments", "1"},
                     {"ba", "N s"},
                     {"omega_axial", "rad/s"},
                     {"omega", "rad/s"},
                     {"zeta", "1"},
                     {"zeta_axial", "1"},
                     {"relaxed_fairlead_tension", "N"},
                     {"initial_fairlead_tension", "N"},
                     {"static_iterations", "1"},
                     {"static_residual", "N"},
                     {"static_force_scale", "N"},
                     {"fairlead_tension_max", "N"},
                     {"fairlead_tension_max_time", "s"},
                     {"anchor_tension_max", "N"},
                     {"anchor_tension_max_time", "s"},
                     {"samples", "1"}});
    return;
  }
  for (const auto& w : warnings) warn(w);
  fmt::print("Mooring: {} line(s), dtM = {:g} s{} (stability limit {:g} s)\n", sys.line_count(),
             st.dt_m, st.dt_m_auto ? " (auto)" : "", st.limit);
  const mr::RelaxationReport& ic = res.relaxation;
  if (ic.static_converged) {
    fmt::print("  initial state: static equilibrium, largest node residual {:.3g} N\n",
               ic.static_residual);
  } else {
    fmt::print("  initial state: static solve NOT converged (largest node residual {:.3g} N); ",
               ic.static_residual);
    fmt::print("dynamic relaxation {} after {:g} s\n",
               !ic.ran        ? "not run (tmaxIC = 0)"
               : ic.converged ? "converged"
                              : "NOT converged",
               ic.time);
  }
  for (std::size_t i = 0; i < sys.line_count(); ++i) {
    const auto& mx = res.max[i];
    fmt::print(
        "  {}: EA = {:g} N; peak fairlead tension {:.4g} N at {:.4f} s, anchor {:.4g} N "
        "at {:.4f} s\n",
        sys.line(i).config().name, sys.line(i).config().props.ea, mx.fairlead_peak,
        mx.fairlead_peak_time, mx.anchor_peak, mx.anchor_peak_time);
  }
  fmt::print("  written: {}\n", fmt::join(outputs, ", "));
}
}  // namespace

void add_mooring(CLI::App& app) {
  auto opts = std::make_shared<MooringOptions>();
  CLI::App* sub = app.add_subcommand(
      "mooring", "Run a case's mooring lines alone under a prescribed body motion");
  sub->add_option("case", opts->case_file, "DualSPHysics case XML with a <moorings> block")
      ->required();
  sub->add_option("--motion", opts->motion,
                  "CSV: t [s], x, y, z [m] (displacement of the body from rest) "
                  "[, roll, pitch, yaw [rad] about its centre]; once per moored body, in the "
                  "order of <bodies>")
      ->required();
  sub->add_option("-o,--out", opts->out, "Output folder")->required();
  sub->add_option("--tmax", opts->tmax, "End time [s] (default: the case's TimeMax)");
  sub->add_option("--dt-out", opts->dt_out,
                  "Output interval [s] (default: <savedata><time dtOut>, else TimeOut)");
  sub->add_option("--body-centre", opts->body_centre,
                  "X,Y,Z: the moored body's centre at rest [m] (default: from the case)");
  sub->add_flag("--vtk", opts->vtk,
                "Write the lines for ParaView at every output time: OUT/moorings/moorings.pvd "
                "and moorings_NNNN.vtp (segment tension [N], strain); also on with "
                "<savevtk_moorings value=\"true\">");
  sub->add_flag("--json", opts->json, "Print one JSON summary (SI units)");
  sub->footer(
      "Example:\n"
      "  wavetank mooring data/seed/nanociem_moored_waveC.xml \\\n"
      "      --motion data/mooring/moored_waveC_motion.csv -o out/mooring --tmax 5 --vtk\n"
      "Writes OUT/mooring.csv: per line MoorDyn's fairlead and anchor tensions (end segments) "
      "and their interval peaks, the net forces on the end nodes, a broken flag.\n");
  sub->callback([opts] { run_mooring(*opts); });
}

}  // namespace wavetank::cli
