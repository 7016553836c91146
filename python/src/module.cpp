// The compiled part of the Python package safepath (python/safepath/ holds
// the pure-Python part and re-exports everything here). Errors: the
// library's core::InputError (a bad value a user gave: a file, a flag, an
// argument) becomes ValueError and std::invalid_argument too (pybind11's own
// rule; the GP raises it for malformed data); gp::CholeskyError becomes
// safepath.CholeskyError, a RuntimeError; any other std::exception a
// RuntimeError. Each keeps the library's one-line message.
#include <cmath>
#include <filesystem>

#include "common.hpp"
#include "safepath/core/error.hpp"
#include "safepath/gp/linalg/cholesky.hpp"
#include "safepath/scenario/scenario.hpp"

namespace safepath::python {

py::array_t<double> field_view(field::Field& f, py::handle owner) {
  const auto rows = static_cast<py::ssize_t>(f.rows()), cols = static_cast<py::ssize_t>(f.cols());
  return py::array_t<double>({rows, cols}, {cols * static_cast<py::ssize_t>(sizeof(double)), py::ssize_t(sizeof(double))},
                             f.values().data(), owner);
}

field::Field field_from_array(const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
                              double cell_size, double x0, double y0, const std::string& name) {
  if (values.ndim() != 2 || values.shape(0) < 1 || values.shape(1) < 1)
    throw core::InputError(name, "shape", "a 2-D array (rows, cols) with at least one cell, found " +
                                              std::to_string(values.ndim()) + " dimensions");
  if (!(cell_size > 0) || !std::isfinite(cell_size))
    throw core::InputError(name, "cell_size " + std::to_string(cell_size), "a finite cell size > 0 (metres)");
  if (!std::isfinite(x0) || !std::isfinite(y0)) throw core::InputError(name, "x0, y0", "finite coordinates (metres)");
  field::Field f(static_cast<int>(values.shape(1)), static_cast<int>(values.shape(0)), cell_size, x0, y0);
  std::copy(values.data(), values.data() + values.size(), f.values().begin());
  return f;
}

py::array_t<double> path_to_array(const plan::Path& path) {
  py::array_t<double> out({static_cast<py::ssize_t>(path.size()), py::ssize_t(2)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) a(i, 0) = path[i].x, a(i, 1) = path[i].y;
  return out;
}

plan::Path path_from_object(const py::handle& object, const std::string& name) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 2 || a.shape(1) != 2)
    throw core::InputError(name, "shape", "an (n, 2) array of waypoints x, y in metres");
  plan::Path path(static_cast<std::size_t>(a.shape(0)));
  auto v = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    if (!std::isfinite(v(i, 0)) || !std::isfinite(v(i, 1)))
      throw core::InputError(name, "row " + std::to_string(i), "finite coordinates (metres)");
    path[static_cast<std::size_t>(i)] = {v(i, 0), v(i, 1)};
  }
  return path;
}

field::Pose pose_from_object(const py::handle& object, const std::string& name, double fallback_heading) {
  if (py::isinstance<field::Pose>(object)) return object.cast<field::Pose>();
  std::vector<double> v;
  try {
    v = object.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
  }
  if (v.size() != 2 && v.size() != 3)
    throw core::InputError(name, "value", "a Pose, or (x, y) or (x, y, heading) in metres and radians");
  return {v[0], v[1], v.size() == 3 ? v[2] : fallback_heading};
}

double bearing(const py::handle& from, const py::handle& to) {
  const field::Pose a = pose_from_object(from, "start", 0), b = pose_from_object(to, "goal", 0);
  return std::atan2(b.y - a.y, b.x - a.x);
}

std::string default_scenario_dir() {
  const std::string library = scenario::default_scenario_dir();
  if (std::filesystem::is_directory(library)) return library;
  return SAFEPATH_TREE_SCENARIO_DIR;
}

}  // namespace safepath::python

PYBIND11_MODULE(_safepath, m) {
  namespace py = pybind11;
  using namespace safepath;
  m.doc() = "The compiled core of safepath (import safepath, not this).";
  static py::exception<gp::CholeskyError> cholesky(m, "CholeskyError", PyExc_RuntimeError);
  cholesky.doc() = "A covariance the GP could not factorise, even with the largest jitter.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const gp::CholeskyError& e) {
      cholesky(e.what());
    }
  });
  python::init_field(m);
  python::init_gp(m);
  python::init_plan(m);
  python::init_survey(m);
}
