#include "app/plugins.h"

namespace povbench {

OptionSpec PluginOption() {
  return {.name = "plugin",
          .repeatable = true,
          .value_name = "LIB.so",
          .help = "load the planner types of a plugin (docs/planners.md)"};
}

PlannerRegistry RegistryWithPlugins(const CliArgs& args) {
  PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  for (const std::string& plugin : args.Values("plugin")) {
    registry.LoadPlugin(plugin);
  }
  return registry;
}

}  // namespace povbench
