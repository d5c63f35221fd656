#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/suite.h"
#include "planners/registry/registry.h"
#include <pybind11/pybind11.h>

namespace povbench {

// A suite as Python holds it: its variants point into the registry it was
// read with, so the two live together.
struct LoadedSuite {
  std::shared_ptr<const PlannerRegistry> registry;
  Suite suite;
};

// The built-in planners, the plugins' and the Python planner classes'.
// Throws InputError (a plugin that does not load, a class that does not
// qualify).
std::shared_ptr<const PlannerRegistry> MakeRegistry(
    const pybind11::list& python_planners,
    const std::vector<std::string>& plugins);

// Suites or scenarios read with the CLI's validation, as one suite.
LoadedSuite LoadSuites(const std::vector<std::string>& files,
                       std::shared_ptr<const PlannerRegistry> registry);

void BindRun(pybind11::module_& m);

}  // namespace povbench
