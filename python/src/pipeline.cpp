// wavetank.pipeline: run a campaign (read_campaign + run_pipeline) with the GIL released; the
// progress events re-acquire it for the caller's function. wavetank/pipeline.py reads
// summary.json into the dict it returns.
#include <csignal>
#include <optional>

#include "common.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/pipeline/pipeline.hpp"
#include "wavetank/solver/stop.hpp"

namespace wavetank::python {

namespace pl = wavetank::pipeline;
namespace solver = wavetank::solver;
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
        // Every event takes the GIL back for a moment: Python's signal handlers run there, and
        // a Ctrl-C (KeyboardInterrupt) asks the SPH stage in progress to stop (stop.hpp); it
        // writes its checkpoint and fails with its reason, the remaining stages and the report
        // follow, then the KeyboardInterrupt is raised.
        std::optional<py::error_already_set> error;
        o.on_progress = [&progress, &error](const pl::Progress& p) {
          py::gil_scoped_acquire gil;
          if (error) return;
          try {
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            if (!progress.is_none())
              progress(py::dict("stage"_a = p.stage, "index"_a = p.index, "count"_a = p.count,
                                "text"_a = p.text, "finished"_a = p.finished,
                                "state"_a = pl::to_string(p.state)));
          } catch (py::error_already_set& e) {
            error.emplace(std::move(e));
            solver::request_stop(SIGINT);
          }
        };
        pl::PipelineResult r;
        solver::clear_stop();
        {
          py::gil_scoped_release nogil;
          r = pl::run_pipeline(pl::read_campaign(campaign), o);
        }
        solver::clear_stop();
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
