// The Python bridge of the CLI (planners/registry/python_bridge_abi.h): an
// embedded interpreter with the povbench module built in, loaded only for
// `--python module:Class` or a suite entry {"python": "module:Class"}.
#include <filesystem>

#include "common/input_error.h"
#include "planners/registry/python_bridge_abi.h"
#include "python/bind_all.h"
#include "python/python_planner.h"
#include <dlfcn.h>
#include <pybind11/embed.h>

namespace py = pybind11;

// The compiled module, built in: the package's `from ._povbench import`
// finds it in sys.modules (see StartPython).
PYBIND11_EMBEDDED_MODULE(_povbench_embedded, m) {
  povbench::BindAll(m);
}

namespace povbench {

namespace {

// build/python, beside this library: the package's Python half.
std::string PackageDir() {
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&PackageDir), &info) == 0 ||
      info.dli_fname == nullptr) {
    return "python";
  }
  return (std::filesystem::path(info.dli_fname).parent_path() / "python")
      .string();
}

// Starts the interpreter once per process, without Python's signal
// handlers (the CLI's InterruptWatch takes Ctrl-C), and hands the GIL back
// so that the run's worker threads can take it.
void StartPython() {
  if (Py_IsInitialized()) {
    return;
  }
  py::initialize_interpreter(false);
  {
    const py::module_ sys = py::module_::import("sys");
    sys.attr("path").attr("insert")(0, PackageDir());
    sys.attr("path").attr("insert")(0, "");  // As `python3 -m`: the cwd.
    sys.attr("modules")["povbench._povbench"] =
        py::module_::import("_povbench_embedded");
    py::module_::import("povbench");
  }
  PyEval_SaveThread();  // The interpreter lives until the process ends.
}

py::object ImportClass(const std::string& spec) {
  const size_t colon = spec.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size()) {
    throw InputError("--python", spec, "expected module:Class");
  }
  py::object object = py::module_::import(spec.substr(0, colon).c_str());
  std::string rest = spec.substr(colon + 1);
  for (size_t dot; !rest.empty();
       rest = dot == std::string::npos ? "" : rest.substr(dot + 1)) {
    dot = rest.find('.');
    object = object.attr(rest.substr(0, dot).c_str());
  }
  return object;
}

}  // namespace

}  // namespace povbench

extern "C" __attribute__((visibility("default"))) void povbench_python_planners(
    const std::vector<std::string>& specs,
    povbench::PythonBridgeResult* result) {
  using povbench::InputError;
  std::string current;
  try {
    povbench::StartPython();
    py::gil_scoped_acquire gil;
    for (const std::string& spec : specs) {
      current = spec;
      try {
        result->planners.push_back(povbench::PythonPlannerInfo(
            povbench::ImportClass(spec), "python:" + spec));
      } catch (py::error_already_set& e) {
        throw InputError("--python", spec, povbench::PythonErrorLine(e));
      }
    }
    result->ok = true;
  } catch (const InputError& e) {
    result->file = e.file();
    result->place = e.place();
    result->problem = e.problem();
  } catch (const std::exception& e) {
    result->file = "--python";
    result->place = current;
    result->problem = e.what();
  }
}
