#pragma once

#include "app/cli_args.h"
#include "planners/registry/registry.h"

namespace povbench {

// `--plugin lib.so`, as every command that loads planners declares it.
OptionSpec PluginOption();

// The built-in planners and those of every `--plugin lib.so` given.
PlannerRegistry RegistryWithPlugins(const CliArgs& args);

}  // namespace povbench
