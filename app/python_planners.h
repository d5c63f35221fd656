#pragma once

#include <string>
#include <vector>

#include "planners/registry/registry.h"

namespace povbench {

// Registers Python planner classes ("module:Class") through the Python
// bridge (planners/registry/python_bridge_abi.h), loaded from beside the
// povbench binary (or $POVBENCH_PYTHON_BRIDGE) on first use only. Throws
// InputError naming the spec and where it came from: no bridge built, a
// module that does not import, a class that is no povbench.Planner, a type
// already registered.
// Each spec comes from somewhere the user should be told of when it fails:
// "--python" on the command line, a suite file, or a report whose run used
// it (a report's planner names no option the user gave).
struct PythonSpec {
  std::string spec;    // module:Class
  std::string source;  // "--python", or the file that named it.
  bool from_report = false;
};
void AddPythonPlanners(const std::vector<PythonSpec>& specs,
                       PlannerRegistry* registry);

// The "python" specs of the planner entries of suite files, so that the
// registry can hold them before the suites are read (files that do not
// parse are left to the suite reader to report).
std::vector<PythonSpec> PythonSpecsOfSuites(
    const std::vector<std::string>& files);

// The Python planners a report's run used (context.suite.planners[] of
// origin python:module:Class), so that rendering it loads them again.
std::vector<PythonSpec> PythonSpecsOfReport(const std::string& report_file);

}  // namespace povbench
