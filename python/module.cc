// The povbench Python module's compiled half, _povbench (the package
// povbench wraps it: python/povbench/). One Bind* per part.
#include "common/input_error.h"
#include "python/loaded_suite.h"
#include "python/py_observation.h"
#include <pybind11/pybind11.h>

namespace povbench {
void BindEnv(pybind11::module_& m);
}  // namespace povbench

namespace py = pybind11;

PYBIND11_MODULE(_povbench, m) {
  m.doc() = "povbench's C++ core (use the povbench package)";
  // povbench.InputError: a ValueError carrying file, place and problem, as
  // the CLI's one-line message does.
  static py::exception<povbench::InputError> input_error(m, "InputError",
                                                         PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) {
        std::rethrow_exception(p);
      }
    } catch (const povbench::InputError& e) {
      py::object error =
          py::reinterpret_borrow<py::object>(input_error)(e.what());
      error.attr("file") = e.file();
      error.attr("place") = e.place();
      error.attr("problem") = e.problem();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    }
  });
  povbench::BindObservation(m);
  povbench::BindRun(m);
  povbench::BindEnv(m);
}
