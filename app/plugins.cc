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
                                    const std::vector<PythonSpec>& more) {
  PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  for (const std::string& plugin : args.Values("plugin")) {
    registry.LoadPlugin(plugin);
  }
  std::vector<PythonSpec> python;
  const auto add = [&python](const PythonSpec& s) {
    if (std::none_of(python.begin(), python.end(),
                     [&s](const PythonSpec& p) { return p.spec == s.spec; })) {
      python.push_back(s);
    }
  };
  for (const std::string& spec : args.Values("python")) {
    add({spec, "--python"});
  }
  for (const PythonSpec& s : PythonSpecsOfSuites(files)) {
    add(s);
  }
  for (const PythonSpec& s : more) {
    add(s);
  }
  AddPythonPlanners(python, &registry);
  return registry;
}

}  // namespace povbench
