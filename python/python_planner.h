#pragma once

#include "planners/registry/registry.h"
#include <pybind11/pybind11.h>

namespace povbench {

// A planner written in Python: a subclass of povbench.Planner, one
// instance per episode. Every call into it takes the GIL; everything else
// runs without it, so several jobs overlap their C++ work.
//
// The registry entry of a Python planner class: its type name (the class's
// `name`, else its __name__), description, parameters (the class's
// `params`: name -> (default, min, max, doc)) and a factory that makes an
// instance with the resolved parameters and calls its reset(context).
// Throws InputError naming `origin` when the class does not qualify.
PlannerInfo PythonPlannerInfo(const pybind11::object& cls,
                              const std::string& origin);

// "ValueError: boom": the last line of the Python error's traceback.
std::string PythonErrorLine(const pybind11::error_already_set& e);

}  // namespace povbench
