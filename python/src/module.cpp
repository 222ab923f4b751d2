// The extension module wavetank._core: one submodule per library (theory, analysis, solver,
// pipeline, tracking when built), re-exported by the package's wavetank/*.py files.
#include "common.hpp"

PYBIND11_MODULE(_core, m) {
  namespace wp = wavetank::python;
  m.doc() = "wavetank's C++ libraries (use the package wavetank, not this module)";
  m.attr("__version__") = WAVETANK_VERSION;
#ifdef WAVETANK_HAVE_CUDA
  m.attr("have_cuda") = true;
#else
  m.attr("have_cuda") = false;
#endif
#ifdef WAVETANK_PYTHON_TRACKING
  m.attr("have_tracking") = true;
#else
  m.attr("have_tracking") = false;
#endif
  wp::bind_errors(m);
  auto theory = m.def_submodule("theory", "Wave theory (wavetank::wavetheory)");
  wp::bind_theory(theory);
  auto analysis = m.def_submodule("analysis", "Series analysis (wavetank::analysis)");
  wp::bind_analysis(analysis);
  auto solver = m.def_submodule("solver", "SPH cases and runs (wavetank::solver)");
  wp::bind_solver(solver);
  auto pipeline = m.def_submodule("pipeline", "Campaigns (wavetank::pipeline)");
  wp::bind_pipeline(pipeline);
#ifdef WAVETANK_PYTHON_TRACKING
  auto tracking = m.def_submodule("tracking", "Video tracking (wavetank::tracking)");
  wp::bind_tracking(tracking);
#endif
}
