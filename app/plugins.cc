#include "app/plugins.h"

namespace povbench {

PlannerRegistry RegistryWithPlugins(const CliArgs& args) {
  PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  for (const std::string& plugin : args.Values("plugin")) {
    registry.LoadPlugin(plugin);
  }
  return registry;
}

}  // namespace povbench
