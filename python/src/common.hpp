// Helpers shared by the binding files: numpy arrays that own or view C++ vectors without a
// copy, and the registration functions of each submodule.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace wavetank::python {

namespace py = pybind11;

/// A 1-D numpy array that takes over `v` (no copy: the vector moves into the array's base).
template <typename T>
py::array_t<T> take(std::vector<T>&& v) {
  auto* owner = new std::vector<T>(std::move(v));
  py::capsule base(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({owner->size()}, {sizeof(T)}, owner->data(), base);
}
template <typename T>
py::array_t<T> take(const std::vector<T>& v) {
  return take(std::vector<T>(v));
}

/// A read-only 1-D view of `v`, kept alive by `owner` (the Python object holding `v`).
template <typename T>
py::array_t<T> view(const std::vector<T>& v, py::handle owner) {
  py::array_t<T> a({v.size()}, {sizeof(T)}, v.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A read-only (N, 3) view of a vector of 3-vectors, kept alive by `owner`.
inline py::array_t<double> view3(const std::vector<std::array<double, 3>>& v, py::handle owner) {
  py::array_t<double> a({v.size(), std::size_t(3)}, {sizeof(std::array<double, 3>), sizeof(double)},
                        v.empty() ? nullptr : v.front().data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A contiguous float64 copy of any array-like (a list, an int array), as a vector.
inline std::vector<double> to_vector(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const char* what) {
  if (a.ndim() != 1)
    throw std::invalid_argument(std::string(what) + ": expected a 1-D array, got " +
                                std::to_string(a.ndim()) + " dimensions");
  return std::vector<double>(a.data(), a.data() + a.size());
}

void bind_errors(py::module_& m);
void bind_theory(py::module_& m);
void bind_analysis(py::module_& m);
void bind_solver(py::module_& m);
void bind_pipeline(py::module_& m);
#ifdef WAVETANK_PYTHON_TRACKING
void bind_tracking(py::module_& m);
#endif

}  // namespace wavetank::python
