#pragma once
// What the binding files share: NumPy views of library values, the
// conversions of poses, points and paths, and each file's init function.
//
// Copies. A Field's values are a std::vector the library owns; Python sees
// them as a (rows, cols) view of that storage, kept alive by the Field, so
// nothing is copied either way once a Field exists (making one from an array
// copies once: the library's Field owns its vector). Eigen results returned
// by value are moved into the NumPy array (pybind11 wraps the moved object in
// a capsule), so they are not copied either. Eigen arguments the library
// takes as const Eigen::MatrixXd& are converted by pybind11, which copies
// unless nothing else is possible; that cost is O(n) beside O(n^3) fits.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/field/pose.hpp"

namespace safepath::python {

namespace py = pybind11;

// The values of `f` as a (rows, cols) float64 array over its own storage,
// row 0 south; `owner` (the Python object holding f) is kept alive by it.
py::array_t<double> field_view(field::Field& f, py::handle owner);

// A Field from a 2-D array (rows, cols), row 0 south: one copy into the
// library's storage. `name` is the argument's name for the error message.
field::Field field_from_array(const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
                              double cell_size, double x0, double y0, const std::string& name);

// A path (list of points) as an (n, 2) array, and back from any (n, 2)
// array-like; `name` names the argument in errors.
py::array_t<double> path_to_array(const plan::Path& path);
plan::Path path_from_object(const py::handle& object, const std::string& name);

// A pose from a Pose, or from (x, y) / (x, y, heading) with the heading in
// radians; `fallback_heading` when none is given.
field::Pose pose_from_object(const py::handle& object, const std::string& name, double fallback_heading);
// The bearing from a to b (radians): the heading a pose takes by default, as
// the plan driver's --start and --goal without a heading.
double bearing(const py::handle& from, const py::handle& to);

// The default folder of the scenario ids: the library's (SAFEPATH_SCENARIO_DIR,
// else the installed copy) if it exists, else this source tree's scenarios/.
std::string default_scenario_dir();

void init_field(py::module_& m);
void init_gp(py::module_& m);
void init_plan(py::module_& m);
void init_survey(py::module_& m);

}  // namespace safepath::python
