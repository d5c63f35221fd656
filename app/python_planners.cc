#include "app/python_planners.h"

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
PythonPlannersFunction LoadBridge(const std::string& spec) {
  const std::string path = BridgePath();
  // RTLD_GLOBAL: Python's own extension modules (numpy's) find libpython's
  // symbols in the global scope, as they do in the python3 binary.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw InputError("--python", spec,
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

}  // namespace

void AddPythonPlanners(const std::vector<std::string>& specs,
                       PlannerRegistry* registry) {
  if (specs.empty()) {
    return;
  }
  PythonBridgeResult result;
  LoadBridge(specs.front())(specs, &result);
  if (!result.ok) {
    throw InputError(result.file, result.place, result.problem);
  }
  for (size_t i = 0; i < result.planners.size(); ++i) {
    if (registry->Find(result.planners[i].type) != nullptr) {
      throw InputError("--python", specs[i],
                       "planner type \"" + result.planners[i].type +
                           "\" is already registered");
    }
    registry->Add(std::move(result.planners[i]));
  }
}

std::vector<std::string> PythonSpecsOfSuites(
    const std::vector<std::string>& files) {
  std::vector<std::string> specs;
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
          if (std::find(specs.begin(), specs.end(), spec) == specs.end()) {
            specs.push_back(spec);
          }
        }
      }
    } catch (const InputError&) {
      // The suite reader reports it, with its place.
    }
  }
  return specs;
}

std::vector<std::string> PythonSpecsOfReport(const std::string& report_file) {
  std::vector<std::string> specs;
  try {
    const nlohmann::json doc = ParseJsonFile(report_file);
    const nlohmann::json planners =
        doc.value("/context/suite/planners"_json_pointer, nlohmann::json());
    for (const nlohmann::json& p : planners) {
      const std::string origin = p.is_object() ? p.value("origin", "") : "";
      if (origin.rfind("python:", 0) == 0) {
        specs.push_back(origin.substr(7));
      }
    }
  } catch (const std::exception&) {
    // The report reader says what is wrong with the file.
  }
  return specs;
}

}  // namespace povbench
