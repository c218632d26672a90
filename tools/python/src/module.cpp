// `cecbs._cecbs`: the library's scenario reader, solver path (the one the CLI
// runs, every solved plan re-checked by the independent validator), validator,
// lower bound, generator and solution files, for Python. The package
// `cecbs` (tools/python/cecbs) re-exports these names and adds plot().

#include "bindings.hpp"
#include "cecbs/core/errors.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_cecbs, m) {
  m.doc() = "cecbs: multi-agent path finding in continuous 2D space (CE-CBS)";
  // Bad input is a ValueError with the CLI's message (file:line:column: field: message);
  // std::invalid_argument already maps to ValueError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cecbs::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  cecbs::python::bind_scenario(m);
  cecbs::python::bind_solution(m);
  cecbs::python::bind_solve(m);
  cecbs::python::bind_batch(m);
}
