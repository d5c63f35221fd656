#pragma once

#include <string>
#include <vector>

#include "planners/registry/registry.h"

namespace povbench {

// The one entry point of the Python bridge (libpovbench_python_bridge.so,
// python/bridge.cc), which the CLI loads with dlopen only when a Python
// planner is asked for, so that the povbench binary itself never needs
// libpython. Both sides are built together from this tree, so C++ types
// cross it.
struct PythonBridgeResult {
  std::vector<PlannerInfo> planners;  // One per spec, in order.
  bool ok = false;
  // When not ok: the InputError to throw.
  std::string file, place, problem;
};

// Starts the interpreter (once), imports each "module:Class" and makes its
// registry entry (origin "python:module:Class").
using PythonPlannersFunction = void (*)(const std::vector<std::string>& specs,
                                        PythonBridgeResult* result);
inline constexpr const char* kPythonPlannersSymbol = "povbench_python_planners";
inline constexpr const char* kPythonBridgeLibrary =
    "libpovbench_python_bridge.so";

}  // namespace povbench
