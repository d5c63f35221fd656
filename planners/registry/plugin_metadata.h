#pragma once

#include <cstddef>
#include <string>

#include "planners/api/plugin_abi.h"

namespace povbench {

// Bounds on what a plugin's planner list may say (docs/planners.md).
inline constexpr size_t kMaxPluginPlanners = 1000;
inline constexpr size_t kMaxPluginParams = 256;
inline constexpr size_t kMaxPluginNameBytes = 64;
inline constexpr size_t kMaxPluginTextBytes = 4096;

// Checks a plugin's planner list before anything is made from it: every
// string non-NULL where it is required, well-formed UTF-8 without control
// characters and within its bound; the type and each parameter name
// non-empty and unique; the functions present; every number finite, with
// min <= default <= max. Throws InputError naming the plugin (`path`), the
// planner and the field: a plugin's metadata can never crash or abort
// povbench, nor reach a report unchecked.
void CheckPluginMetadata(const PovbenchPlannerInfo* infos, size_t count,
                         const std::string& path);

}  // namespace povbench
