#pragma once

#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/python_planners.h"
#include "planners/registry/registry.h"

namespace povbench {

// `--plugin lib.so`, as every command that loads planners declares it.
OptionSpec PluginOption();
// `--python module:Class`, likewise (docs/python.md).
OptionSpec PythonOption();

// The built-in planners, those of every `--plugin lib.so` given, and the
// Python planner classes of every `--python module:Class` given, of the
// suite `files`' {"python": "module:Class"} entries and of `python`.
PlannerRegistry RegistryWithPlugins(const CliArgs& args,
                                    const std::vector<std::string>& files = {},
                                    const std::vector<PythonSpec>& python = {});

}  // namespace povbench
