// The compiled half of the povbench package (python/povbench/ wraps it),
// one Bind* per part: made the extension module _povbench by
// extension_module.cc, and embedded in the CLI's bridge by bridge.cc.
#include "python/bind_all.h"

#include "common/input_error.h"
#include "python/loaded_suite.h"
#include "python/py_observation.h"

namespace py = pybind11;

namespace povbench {

void BindAll(py::module_& m) {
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
  BindObservation(m);
  BindRun(m);
  BindEnv(m);
  BindOutcomes(m);
  BindStats(m);
  BindReport(m);
}

}  // namespace povbench
