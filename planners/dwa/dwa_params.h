#pragma once

#include <vector>

#include "planners/api/params.h"
#include "planners/dwa/dwa_core.h"

namespace povbench::dwa {

// The parameters both DWA planners declare, with `defaults` as their
// default values, and the config they make.
std::vector<ParamSpec> DwaParams(const DwaConfig& defaults = DwaConfig());
DwaConfig DwaConfigFrom(const ParamValues& values);

}  // namespace povbench::dwa
