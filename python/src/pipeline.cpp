// wavetank.pipeline: run a campaign (read_campaign + run_pipeline) with the GIL released; the
// progress events re-acquire it for the caller's function. wavetank/pipeline.py reads
// summary.json into the dict it returns.
#include <optional>

#include "common.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/pipeline.hpp"

namespace wavetank::python {

namespace pl = wavetank::pipeline;
using namespace pybind11::literals;

void bind_pipeline(py::module_& m) {
  m.def(
      "run_campaign",
      [](const std::string& campaign, const std::string& out, const std::string& profile,
         bool force, int threads, const std::string& device, py::object progress) {
        pl::PipelineOptions o;
        o.out = out;
        o.profile = profile;
        o.force = force;
        o.threads = threads;
        o.device = device;
        o.tool_version = std::string("wavetank ") + WAVETANK_VERSION + " (Python)";
        std::optional<py::error_already_set> error;
        if (!progress.is_none()) {
          o.on_progress = [&progress, &error](const pl::Progress& p) {
            py::gil_scoped_acquire gil;
            if (error) return;
            try {
              progress(py::dict("stage"_a = p.stage, "index"_a = p.index, "count"_a = p.count,
                                "text"_a = p.text, "finished"_a = p.finished,
                                "state"_a = pl::to_string(p.state)));
            } catch (py::error_already_set& e) {
              error.emplace(std::move(e));
            }
          };
        }
        pl::PipelineResult r;
        {
          py::gil_scoped_release nogil;
          r = pl::run_pipeline(pl::read_campaign(campaign), o);
        }
        if (error) throw std::move(*error);
        py::list stages;
        for (const pl::StageResult& s : r.stages)
          stages.append(py::dict("name"_a = s.name, "state"_a = pl::to_string(s.state),
                                 "message"_a = s.message, "seconds"_a = s.seconds));
        py::list offsets;
        for (const pl::OffsetEstimate& e : r.offsets)
          offsets.append(py::dict("source"_a = e.source, "method"_a = e.method,
                                  "against"_a = e.against, "offset"_a = e.offset,
                                  "uncertainty"_a = e.uncertainty, "correlation"_a = e.correlation,
                                  "runner_up"_a = e.runner_up, "warnings"_a = e.warnings));
        return py::dict("ok"_a = r.ok(), "stages"_a = stages, "offsets"_a = offsets,
                        "report"_a = r.report.string(), "summary_path"_a = r.summary.string());
      },
      "campaign"_a, "out"_a, py::kw_only(), "profile"_a = "quick", "force"_a = false,
      "threads"_a = 2, "device"_a = "cpu", "progress"_a = py::none(),
      "Runs a campaign TOML file into `out` (as `wavetank pipeline`); see wavetank.pipeline.run.");
}

}  // namespace wavetank::python
