#pragma once
// Private to the Python module: the parts of `cecbs._cecbs`, each registered on
// the module by its own function, and the conversions they share.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <string>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/termination.hpp"

namespace cecbs::python {

namespace py = pybind11;

void bind_scenario(py::module_& m);  // Scenario, load_scenario, generate, bound
void bind_solution(py::module_& m);  // Solution, read_solution, write_solution, validate
void bind_solve(py::module_& m);     // solve
void bind_batch(py::module_& m);     // the parts of cecbs.batch: plan, one run, recorder, summary, merge

// Runs work(stop) with the GIL released on another thread, while this one lets
// Python handle signals: Ctrl-C fires `stop` and, once work has returned, raises
// KeyboardInterrupt. Exceptions of work are rethrown here.
void run_interruptible(const std::function<void(const TerminationCondition&)>& work);

// A Python value as the YAML text of a `planner:` entry: booleans as true /
// false, integers in decimal, floats in their shortest exact form (.inf, .nan),
// strings as double-quoted scalars (so "3000" stays a string, which a number
// setting refuses), sequences as a flow list. Throws std::invalid_argument,
// naming `field`, for anything else.
std::string yaml_text(const py::handle& value, const std::string& field);

// A setting's YAML text (Solution::settings) as a Python value: true / false as
// bool, whole numbers as int, other numbers (.inf, .nan) as float, a flow list
// as a list of those, anything else (auto, names) as str.
py::object yaml_value(const std::string& text);
// A recorded setting as a Python value of its registry type (settings_registry.hpp):
// a number setting as float, a count as int, a boolean as bool, a list as floats,
// a choice or `auto` as str; a key the registry does not know (another planner's)
// as yaml_value.
py::object setting_value(const std::string& key, const std::string& text);

// [x, y] from any sequence of two numbers; throws std::invalid_argument naming `field`.
Vec2 to_point(const py::handle& value, const std::string& field);
// An (n, 2) float array of points.
py::array_t<double> points_array(const std::vector<Vec2>& points);

// Raises FileNotFoundError (errno ENOENT, the path as its filename) when
// nothing is at `path`, as Python's own open() does; other unreadable files are
// left to the readers' ValueError with file and reason.
void require_existing_file(const std::string& path);

}  // namespace cecbs::python
