// C++ exceptions -> the package's exception classes (wavetank/_errors.py), with the message
// the command line prints (cli/main.cpp prints "wavetank: error: " + what()).
#include <stdexcept>

#include "common.hpp"
#include "wavetank/pipeline/campaign.hpp"
#include "wavetank/solver/simulation_types.hpp"
#include "wavetank/solver/stop.hpp"

namespace wavetank::python {

namespace {
// Leaked on purpose: the classes live as long as the interpreter, and a static py::object
// would be destroyed after it.
py::dict* cls = nullptr;
}  // namespace

void bind_errors(py::module_& m) {
  py::module_ errors = py::module_::import("wavetank._errors");
  cls = new py::dict();
  for (const char* name :
       {"Error", "InputError", "RunError", "SimulationError", "RunInterrupted"}) {
    (*cls)[name] = errors.attr(name);
    m.attr(name) = errors.attr(name);
  }
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    const py::dict& c = *cls;
    auto set = [&](const char* name, const char* what) { PyErr_SetString(c[name].ptr(), what); };
    try {
      std::rethrow_exception(p);
    } catch (const py::builtin_exception&) {
      throw;  // pybind11's own (StopIteration, casts): its default translator
    } catch (const solver::RunInterrupted& e) {
      py::object err = c["RunInterrupted"](e.what());
      err.attr("signal") = e.signal;
      PyErr_SetObject(c["RunInterrupted"].ptr(), err.ptr());
    } catch (const pipeline::CampaignError& e) {
      set("InputError", e.what());  // a campaign file against its schema: bad input
    } catch (const solver::SimulationError& e) {
      set("SimulationError", e.what());
    } catch (const std::invalid_argument& e) {
      set("InputError", e.what());
    } catch (const std::domain_error& e) {
      set("InputError", e.what());
    } catch (const std::out_of_range& e) {
      set("InputError", e.what());
    } catch (const std::runtime_error& e) {
      set("RunError", e.what());
    } catch (const std::bad_alloc&) {
      throw;  // MemoryError
    } catch (const std::exception& e) {
      set("Error", e.what());
    }
  });
}

}  // namespace wavetank::python
