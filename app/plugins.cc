#include "app/plugins.h"

#include <algorithm>

#include "app/python_planners.h"

namespace povbench {

OptionSpec PluginOption() {
  return {.name = "plugin",
          .repeatable = true,
          .value_name = "LIB.so",
          .help = "load the planner types of a plugin (docs/planners.md)"};
}

OptionSpec PythonOption() {
  return {.name = "python",
          .repeatable = true,
          .value_name = "module:Class",
          .help =
              "load a Python planner class, a subclass of "
              "povbench.Planner (docs/python.md)"};
}

PlannerRegistry RegistryWithPlugins(const CliArgs& args,
                                    const std::vector<std::string>& files,
                                    const std::vector<std::string>& more) {
  PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  for (const std::string& plugin : args.Values("plugin")) {
    registry.LoadPlugin(plugin);
  }
  std::vector<std::string> python = args.Values("python");
  std::vector<std::string> found = PythonSpecsOfSuites(files);
  found.insert(found.end(), more.begin(), more.end());
  for (const std::string& spec : found) {
    if (std::find(python.begin(), python.end(), spec) == python.end()) {
      python.push_back(spec);
    }
  }
  AddPythonPlanners(python, &registry);
  return registry;
}

}  // namespace povbench
