// The time-alignment and provenance sections: each clock offset with its uncertainty, and what
// produced the report (tool version, campaign, profile, parameters, input hashes, stage run
// times, SPH particle counts).
#include <cmath>

#include "context.hpp"
#include "wavetank/pipeline/stamp.hpp"

namespace wavetank::pipeline {

std::string Context::hash_input(const std::string& role, const std::filesystem::path& file) {
  for (const auto& h : inputs)
    if (h.path == file.string()) return h.hash;
  const std::string h = hex(hash_file(file));
  inputs.push_back({role, file.string(), h});
  return h;
}

void section_alignment(Context& ctx) {
  ctx.report.add_section(
      "Time alignment",
      "Every record is put on the SPH clock (t = 0: the paddle starts). The wavemaker .dat by "
      "cross-correlating its paddle record with the Madsen motion that drives the SPH piston; "
      "the video by cross-correlating the buoy's heave with the gauge record moved by the phase "
      "travel time from the gauge to the buoy (linear dispersion). Offsets: t_SPH = t_source - "
      "offset; uncertainty: the grid's quantisation and the scatter over four sub-windows. "
      "Comparisons resample every record onto one uniform time base.");
  analysis::Table t;
  t.caption = "Clock offsets";
  t.header = {"source",          "method",     "against",        "offset [s]",
              "uncertainty [s]", "peak r [-]", "next peak r [-]"};
  std::vector<std::string> warn;
  auto& js = ctx.summary["offsets"];
  for (const auto& o : ctx.offsets) {
    t.rows.push_back({o.source, o.method, o.against, num(o.offset, 5), num(o.uncertainty, 2),
                      num(o.correlation, 4), num(o.runner_up, 4)});
    nlohmann::json e = {{"source", o.source},     {"method", o.method},
                        {"against", o.against},   {"offset", o.offset},
                        {"uncertainty", nullptr}, {"correlation", o.correlation}};
    if (std::isfinite(o.uncertainty)) e["uncertainty"] = o.uncertainty;
    js[identifier(o.source)] = e;
    for (const auto& s : o.warnings) warn.push_back(o.source + ": " + s);
  }
  if (t.rows.empty())
    ctx.report.add_paragraph("No record needed aligning.");
  else
    ctx.report.add_table(t);
  if (!warn.empty()) ctx.report.add_list(warn);
}

}  // namespace wavetank::pipeline
