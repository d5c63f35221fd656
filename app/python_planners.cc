#include "app/python_planners.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "common/input_error.h"
#include "common/json_node.h"
#include "planners/registry/python_bridge_abi.h"
#include <dlfcn.h>

namespace povbench {

namespace {

std::string BridgePath() {
  if (const char* path = std::getenv("POVBENCH_PYTHON_BRIDGE")) {
    return path;
  }
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return (exe.parent_path() / kPythonBridgeLibrary).string();
}

// The bridge's entry point. The library stays loaded for the life of the
// process: the registry's entries and the interpreter live in it.
PythonPlannersFunction LoadBridge(const PythonSpec& spec) {
  const std::string path = BridgePath();
  // RTLD_GLOBAL: Python's own extension modules (numpy's) find libpython's
  // symbols in the global scope, as they do in the python3 binary.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw InputError(spec.source, spec.spec,
                     "cannot load the Python bridge " + path + " (" +
                         (why ? why : "?") +
                         "; it is built when pybind11-dev and python3-dev "
                         "are installed: scripts/setup)");
  }
  auto function = reinterpret_cast<PythonPlannersFunction>(
      dlsym(handle, kPythonPlannersSymbol));
  if (function == nullptr) {
    throw InputError(path, "", "not a povbench Python bridge");
  }
  return function;
}

// The bridge's error with the place the failing spec came from: the bridge
// knows only the spec, and says "--python" for every one.
InputError FromItsSource(const PythonBridgeResult& result,
                         const std::vector<PythonSpec>& specs) {
  for (const PythonSpec& s : specs) {
    if (result.file == "--python" && result.place == s.spec) {
      if (s.from_report) {
        return InputError(s.source, "context.suite.planners: python:" + s.spec,
                          "the report's Python planner cannot be loaded to "
                          "run its episodes again (" +
                              result.problem +
                              "); put the folder of its module on "
                              "PYTHONPATH");
      }
      return InputError(s.source, s.spec, result.problem);
    }
  }
  return InputError(result.file, result.place, result.problem);
}

}  // namespace

void AddPythonPlanners(const std::vector<PythonSpec>& specs,
                       PlannerRegistry* registry) {
  if (specs.empty()) {
    return;
  }
  std::vector<std::string> names;
  for (const PythonSpec& s : specs) {
    names.push_back(s.spec);
  }
  PythonBridgeResult result;
  LoadBridge(specs.front())(names, &result);
  if (!result.ok) {
    throw FromItsSource(result, specs);
  }
  for (size_t i = 0; i < result.planners.size(); ++i) {
    if (registry->Find(result.planners[i].type) != nullptr) {
      throw InputError(specs[i].source, specs[i].spec,
                       "planner type \"" + result.planners[i].type +
                           "\" is already registered");
    }
    registry->Add(std::move(result.planners[i]));
  }
}

std::vector<PythonSpec> PythonSpecsOfSuites(
    const std::vector<std::string>& files) {
  std::vector<PythonSpec> specs;
  for (const std::string& file : files) {
    try {
      const nlohmann::json doc = ParseJsonFile(file);
      if (!doc.is_object() || !doc.contains("planners") ||
          !doc["planners"].is_array()) {
        continue;
      }
      for (const nlohmann::json& entry : doc["planners"]) {
        if (entry.is_object() && entry.contains("python") &&
            entry["python"].is_string()) {
          const std::string spec = entry["python"];
          if (std::none_of(
                  specs.begin(), specs.end(),
                  [&spec](const PythonSpec& s) { return s.spec == spec; })) {
            specs.push_back({spec, file});
          }
        }
      }
    } catch (const InputError&) {
      // The suite reader reports it, with its place.
    }
  }
  return specs;
}

std::vector<PythonSpec> PythonSpecsOfReport(const std::string& report_file) {
  std::vector<PythonSpec> specs;
  try {
    const nlohmann::json doc = ParseJsonFile(report_file);
    const nlohmann::json planners =
        doc.value("/context/suite/planners"_json_pointer, nlohmann::json());
    for (const nlohmann::json& p : planners) {
      const std::string origin = p.is_object() ? p.value("origin", "") : "";
      if (origin.rfind("python:", 0) == 0) {
        specs.push_back({origin.substr(7), report_file, true});
      }
    }
  } catch (const std::exception&) {
    // The report reader says what is wrong with the file.
  }
  return specs;
}

}  // namespace povbench
