#pragma once

#include <vector>

#include "planners/registry/registry.h"

namespace povbench {

// The one table of built-in planners.
std::vector<PlannerInfo> BuiltinPlanners();

}  // namespace povbench
