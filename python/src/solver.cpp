// wavetank.solver: read a case (its counts, parameters and particles as numpy views) and run it
// with the run driver (run.hpp), the GIL released while it steps. The driver's progress
// callback is where Python gets control back: it re-acquires the GIL, runs the signal handlers
// (PyErr_CheckSignals: Ctrl-C raises KeyboardInterrupt there), checks the caller's stop flag
// and calls the caller's progress function; any of them ends the run through the solver's own
// stop request (stop.hpp), so the driver writes its checkpoint and outputs exactly as it does
// for SIGINT under the command line, and the run resumes from them to the same result.
#include <chrono>
#include <csignal>
#include <optional>
#include <stdexcept>

#include "common.hpp"
#include "wavetank/solver/backend.hpp"
#include "wavetank/solver/case/read_case.hpp"
#include "wavetank/solver/run.hpp"
#include "wavetank/solver/stop.hpp"

namespace wavetank::python {

namespace so = wavetank::solver;
using namespace pybind11::literals;

namespace {

const char* kind_name(so::ParticleKind k) {
  switch (k) {
    case so::ParticleKind::fixed:
      return "fixed";
    case so::ParticleKind::moving:
      return "moving";
    case so::ParticleKind::floating:
      return "floating";
    case so::ParticleKind::fluid:
      return "fluid";
  }
  return "?";
}

py::dict constants_dict(const so::Constants& c) {
  return py::dict("gravity"_a = c.gravity, "rho0"_a = c.rho0, "hswl"_a = c.hswl,
                  "gamma"_a = c.gamma, "coefsound"_a = c.coefsound, "c0"_a = c.c0,
                  "coefh"_a = c.coefh, "h"_a = c.h, "cflnumber"_a = c.cflnumber, "b"_a = c.b,
                  "massfluid"_a = c.massfluid, "massbound"_a = c.massbound);
}

py::dict parameters_dict(const so::Parameters& p) {
  const char* kernel = p.kernel == so::KernelType::wendland ? "wendland" : "cubic_spline";
  const char* boundary = p.boundary == so::BoundaryMethod::dbc ? "dbc" : "mdbc";
  const char* step = p.step == so::StepAlgorithm::symplectic ? "symplectic" : "verlet";
  const char* dd = p.density_dt == so::DensityDiffusion::none        ? "none"
                   : p.density_dt == so::DensityDiffusion::molteni   ? "molteni"
                   : p.density_dt == so::DensityDiffusion::fourtakas ? "fourtakas"
                                                                     : "fourtakas_full";
  const char* slip = p.slip == so::SlipMode::vel0      ? "vel0"
                     : p.slip == so::SlipMode::no_slip ? "no_slip"
                                                       : "free_slip";
  return py::dict(
      "step"_a = step, "kernel"_a = kernel, "boundary"_a = boundary,
      "mdbc_corrector"_a = p.mdbc_corrector, "slip"_a = slip, "no_penetration"_a = p.no_penetration,
      "visco"_a = p.visco, "visco_bound_factor"_a = p.visco_bound_factor, "density_dt"_a = dd,
      "density_dt_value"_a = p.density_dt_value, "coef_dt_min"_a = p.coef_dt_min,
      "dt_ini"_a = p.dt_ini, "dt_min"_a = p.dt_min, "dt_fixed"_a = p.dt_fixed,
      "time_max"_a = p.time_max, "time_out"_a = p.time_out, "parts_out_max"_a = p.parts_out_max,
      "rho_out_min"_a = p.rho_out_min, "rho_out_max"_a = p.rho_out_max,
      "domain_min"_a = p.domain_min, "domain_max"_a = p.domain_max, "periodic"_a = p.periodic,
      "ft_pause"_a = p.ft_pause);
}

/// What the progress callback needs; lives on the stack of run() while the GIL is released.
struct PyControl {
  py::object progress;  // callable(dict) or None
  py::object stop;      // object with is_set() (threading.Event) or None
  double progress_seconds = 2.0;
  std::chrono::steady_clock::time_point last;
  std::optional<py::error_already_set> error;  // raised by the progress callable
  bool keyboard_interrupt = false;
};

void on_progress(PyControl& ctl, const so::RunProgress& p) {
  py::gil_scoped_acquire gil;
  if (so::stop_requested()) return;
  if (PyErr_CheckSignals() != 0) {
    // A KeyboardInterrupt (or another handler's exception): stop cleanly, raise it after.
    ctl.error.emplace();
    ctl.keyboard_interrupt = ctl.error->matches(PyExc_KeyboardInterrupt);
    so::request_stop(SIGINT);
    return;
  }
  try {
    if (!ctl.stop.is_none() && py::bool_(ctl.stop.attr("is_set")())) {
      so::request_stop(SIGINT);
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (!ctl.progress.is_none() &&
        std::chrono::duration<double>(now - ctl.last).count() >= ctl.progress_seconds) {
      ctl.last = now;
      py::object r = ctl.progress(py::dict("t"_a = p.t, "t_end"_a = p.t_end, "steps"_a = p.steps,
                                           "steps_per_second"_a = p.steps_per_second,
                                           "eta_seconds"_a = p.eta_seconds,
                                           "particles"_a = p.particles, "excluded"_a = p.excluded));
      if (!r.is_none() && r.is(py::bool_(false))) so::request_stop(SIGINT);
    }
  } catch (py::error_already_set& e) {
    ctl.error.emplace(std::move(e));
    ctl.keyboard_interrupt = ctl.error->matches(PyExc_KeyboardInterrupt);
    so::request_stop(SIGINT);
  }
}

py::dict result_dict(const so::RunResult& r) {
  const so::Diagnostics& d = r.diagnostics;
  return py::dict(
      "t_end"_a = r.t_end, "steps"_a = r.steps, "wall_seconds"_a = r.wall_seconds,
      "particles"_a = r.particles, "outputs"_a = r.outputs, "warnings"_a = r.warnings,
      "diagnostics"_a = py::dict(
          "steps"_a = d.steps, "dt_min_hits"_a = d.dt_min_hits,
          "excluded_position"_a = d.excluded_position, "excluded_density"_a = d.excluded_density,
          "excluded_nan"_a = d.excluded_nan, "initial_fluid"_a = d.initial_fluid,
          "last_dt"_a = d.last_dt, "max_fluid_speed"_a = d.max_fluid_speed));
}

py::dict run(const so::Case& c, const std::string& out, double t_max, const std::string& device,
             int threads, bool resume, bool snapshots, double checkpoint_minutes,
             py::object progress, double progress_seconds, py::object stop, double poll_seconds) {
  if (!(poll_seconds > 0.0)) throw std::invalid_argument("poll_seconds: must be > 0 s");
  if (!(progress_seconds >= 0.0)) throw std::invalid_argument("progress_seconds: must be >= 0 s");
  if (threads < 1) throw std::invalid_argument("threads: must be >= 1");
  PyControl ctl;
  ctl.progress = std::move(progress);
  ctl.stop = std::move(stop);
  ctl.progress_seconds = progress_seconds;
  ctl.last = std::chrono::steady_clock::now();
  so::RunOptions o;
  o.out = out;
  o.t_max = t_max;
  o.device = so::parse_device(device);
  o.threads = threads;
  o.resume = resume;
  o.snapshots = snapshots;
  o.checkpoint_minutes = checkpoint_minutes;
  // The driver calls back every poll_seconds; the caller's function runs every
  // progress_seconds of those.
  o.progress_seconds =
      std::min(poll_seconds, progress_seconds > 0.0 ? progress_seconds : poll_seconds);
  o.on_progress = [&ctl](const so::RunProgress& p) { on_progress(ctl, p); };
  so::clear_stop();
  try {
    so::RunResult r;
    {
      py::gil_scoped_release nogil;
      r = so::run_case(c, o);
    }
    so::clear_stop();
    return result_dict(r);
  } catch (const so::RunInterrupted& e) {
    so::clear_stop();
    if (ctl.error) {
      if (ctl.keyboard_interrupt) {
        // The checkpoint is written: say so in the KeyboardInterrupt the user sees.
        PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
        throw py::error_already_set();
      }
      throw std::move(*ctl.error);  // the progress callable's own exception
    }
    throw;  // a stop flag: RunInterrupted (errors.cpp)
  } catch (...) {
    so::clear_stop();
    throw;
  }
}

}  // namespace

void bind_solver(py::module_& m) {
  py::class_<so::Case, std::shared_ptr<so::Case>>(
      m, "Case",
      "An SPH case read from DualSPHysics/GenCase XML: parameters, constants, and the initial\n"
      "particles as read-only numpy views (no copy).")
      .def_readonly("name", &so::Case::name, "file stem")
      .def_readonly("source", &so::Case::source, "the path it was read from")
      .def_readonly("two_d", &so::Case::two_d)
      .def_readonly("dp", &so::Case::dp, "particle spacing [m]")
      .def_readonly("point_min", &so::Case::point_min, "[m]")
      .def_readonly("point_max", &so::Case::point_max, "[m]")
      .def_readonly("warnings", &so::Case::warnings)
      .def_property_readonly(
          "constants", [](const so::Case& c) { return constants_dict(c.constants); },
          "resolved constants (SI): gravity [m/s^2], rho0 [kg/m^3], c0 [m/s], h [m], ...")
      .def_property_readonly(
          "parameters", [](const so::Case& c) { return parameters_dict(c.parameters); },
          "run parameters (SI; DualSPHysics codes as names)")
      .def_property_readonly(
          "size", [](const so::Case& c) { return c.particles.size(); }, "number of particles")
      .def("__len__", [](const so::Case& c) { return c.particles.size(); })
      .def_property_readonly(
          "counts",
          [](const so::Case& c) {
            py::dict out("fixed"_a = 0, "moving"_a = 0, "floating"_a = 0, "fluid"_a = 0);
            for (so::ParticleKind k : c.particles.kind) {
              const char* n = kind_name(k);
              out[n] = out[n].cast<std::size_t>() + 1;
            }
            return out;
          },
          "particles per kind: fixed, moving, floating, fluid")
      .def_property_readonly(
          "counts_by_mk",
          [](const so::Case& c) {
            py::list out;
            for (const so::MkCount& k : so::count_by_mk(c))
              out.append(py::dict("kind"_a = kind_name(k.kind), "mk"_a = k.mk,
                                  "user_mk"_a = k.user_mk, "count"_a = k.count));
            return out;
          },
          "per mk: kind, mk, user_mk (mkbound/mkfluid), count")
      .def_property_readonly(
          "position",
          [](py::object self) {
            return view3(self.cast<const so::Case&>().particles.position, self);
          },
          "(N, 3) positions [m]")
      .def_property_readonly(
          "velocity",
          [](py::object self) {
            return view3(self.cast<const so::Case&>().particles.velocity, self);
          },
          "(N, 3) velocities [m/s]")
      .def_property_readonly(
          "normal",
          [](py::object self) {
            return view3(self.cast<const so::Case&>().particles.normal, self);
          },
          "(N, 3) mDBC normals to the ghost node [m] (0: none)")
      .def_property_readonly(
          "density",
          [](py::object self) {
            return view(self.cast<const so::Case&>().particles.density, self);
          },
          "(N,) densities [kg/m^3]")
      .def_property_readonly(
          "mk",
          [](py::object self) { return view(self.cast<const so::Case&>().particles.mk, self); },
          "(N,) DualSPHysics mk")
      .def_property_readonly(
          "kind",
          [](py::object self) {
            const auto& k = self.cast<const so::Case&>().particles.kind;
            static_assert(sizeof(so::ParticleKind) == 1);
            py::array_t<std::uint8_t> a({k.size()}, {std::size_t(1)},
                                        reinterpret_cast<const std::uint8_t*>(k.data()), self);
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a;
          },
          "(N,) uint8 kind: 0 fixed, 1 moving, 2 floating, 3 fluid")
      .def(
          "estimate_dt",
          [](const so::Case& c) {
            const so::DtEstimate d = so::estimate_dt(c);
            return py::dict("dt"_a = d.dt, "dt_force"_a = d.dt_force, "dt_sound"_a = d.dt_sound,
                            "dt_ini"_a = d.dt_ini, "dt_min"_a = d.dt_min);
          },
          "DualSPHysics's time-step figures at rest [s]: dt, dt_force, dt_sound, dt_ini, dt_min.")
      .def("__repr__", [](const so::Case& c) {
        return "Case(" + c.name + ", " + std::to_string(c.particles.size()) +
               " particles, dp=" + std::to_string(c.dp) + " m" + (c.two_d ? ", 2D)" : ", 3D)");
      });

  m.def(
      "read_case",
      [](const std::string& path) {
        py::gil_scoped_release nogil;
        return std::make_shared<so::Case>(so::read_case(path));
      },
      "path"_a,
      "Reads a DualSPHysics/GenCase XML case (docs/case-format.md) with GenCase's particle\n"
      "placement; errors name the file, line, column, element and attribute.");
  m.def(
      "read_case_text",
      [](const std::string& xml, const std::string& name, const std::string& base_dir) {
        py::gil_scoped_release nogil;
        return std::make_shared<so::Case>(so::read_case_text(xml, name, base_dir));
      },
      "xml"_a, "name"_a = "case.xml", "base_dir"_a = "",
      "Reads a case from XML text; `name` is used in messages, base_dir resolves motion files.");
  m.def("run", &run, "case"_a, "out"_a, py::kw_only(), "t_max"_a = -1.0, "device"_a = "cpu",
        "threads"_a = 2, "resume"_a = false, "snapshots"_a = true, "checkpoint_minutes"_a = 10.0,
        "progress"_a = py::none(), "progress_seconds"_a = 2.0, "stop"_a = py::none(),
        "poll_seconds"_a = 0.1,
        "Runs the case into the folder `out` (gauges.csv, probes.csv, bodies.csv,\n"
        "mooring.csv, snapshots/, checkpoint.bin, run_status.json as `wavetank run`) to\n"
        "t_max [s] (< 0: the case's TimeMax) on device \"cpu\" (threads OpenMP threads) or\n"
        "\"cuda\". The GIL is released while it steps. Every poll_seconds of wall time it\n"
        "checks Ctrl-C and `stop` (an object with is_set(), e.g. threading.Event); every\n"
        "progress_seconds it calls progress(dict of t, t_end [s], steps, steps_per_second,\n"
        "eta_seconds, particles, excluded) (returning False stops the run). A stop writes\n"
        "the checkpoint and outputs and raises RunInterrupted (stop, False) or\n"
        "KeyboardInterrupt (Ctrl-C); resume=True continues to the same result. Returns a\n"
        "dict: t_end [s], steps, wall_seconds, particles, outputs, warnings, diagnostics.");
  m.def(
      "request_stop", [] { so::request_stop(SIGINT); },
      "Asks a running run() (in another thread) to stop after its current step.");
}

}  // namespace wavetank::python
