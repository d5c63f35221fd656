#pragma once

#include <string>
#include <vector>

#include "planners/registry/registry.h"

namespace povbench {

// The planners of a plugin library (see plugin_abi.h). The library stays
// loaded while any returned PlannerInfo or planner made from it lives.
// Throws InputError naming the library.
std::vector<PlannerInfo> LoadPluginPlanners(const std::string& path);

}  // namespace povbench
