#pragma once

#include "app/cli_args.h"
#include "planners/registry/registry.h"

namespace povbench {

// The built-in planners and those of every `--plugin lib.so` given.
PlannerRegistry RegistryWithPlugins(const CliArgs& args);

}  // namespace povbench
