#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/data_paths.h"
#include "app/plugins.h"
#include "engine/suite.h"

namespace povbench {

namespace {

// The variants of the suites of --suite (by default the paper suite, when
// it is found): each name with its type and the parameters it changes.
void PrintVariants(const CliArgs& args, const PlannerRegistry& registry) {
  std::vector<std::string> files = args.Values("suite");
  if (files.empty()) {
    files.push_back(DefaultDataPath("scenarios/suites/paper.json"));
  }
  for (const std::string& file : files) {
    const Suite suite = LoadSuiteOrScenario(file, registry);
    std::cout << "variants of " << file
              << " (the names --planners, --param and reports use):\n";
    for (const PlannerVariant& v : suite.planners) {
      std::cout << "  " << v.name << "  type " << v.type;
      if (!v.params.empty()) {
        std::cout << ", " << v.params.dump();
      }
      std::cout << "\n";
    }
    std::cout << "\n";
  }
}

}  // namespace

const CommandSpec& PlannersCommandSpec() {
  static const CommandSpec spec{
      .name = "planners",
      .usage = {"planners [--plugin LIB.so] [--suite S.json] [--json]"},
      .summary =
          "the planner types with their parameters, and the suites' "
          "planner variants",
      .details =
          "A type (povnav, idwa, dwa) is an implementation; a variant "
          "(povnav+, i-dwa, dwa-full) is a name a suite gives to a "
          "type with parameters, and is what --planners and reports "
          "use. A scenario run alone runs every type under its own "
          "name.",
      .options = {
          PluginOption(),
          PythonOption(),
          {.name = "suite",
           .repeatable = true,
           .value_name = "S.json",
           .default_text = "scenarios/suites/paper.json",
           .help = "list the variants of this suite"},
          {.name = "json", .takes_value = false, .help = "the types as JSON"},
      }};
  return spec;
}

int RunPlannersCommand(const std::vector<std::string>& argv) {
  const CliArgs args(PlannersCommandSpec(), argv);
  const PlannerRegistry registry = RegistryWithPlugins(args);
  if (args.Has("json")) {
    nlohmann::json out = nlohmann::json::array();
    for (const PlannerInfo& info : registry.planners()) {
      nlohmann::json params = nlohmann::json::array();
      for (const ParamSpec& p : info.params) {
        params.push_back({{"name", p.name},
                          {"default", p.DefaultText()},
                          {"range", p.RangeText()},
                          {"doc", p.doc}});
      }
      out.push_back({{"type", info.type},
                     {"origin", info.origin},
                     {"description", info.description},
                     {"params", params}});
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "planner types (a suite's \"type\"; their parameters with "
               "default and range):\n\n";
  for (const PlannerInfo& info : registry.planners()) {
    std::cout << info.type << "  (" << info.origin << ")\n  "
              << info.description << "\n";
    for (const ParamSpec& p : info.params) {
      std::cout << "    " << p.name << " = " << p.DefaultText() << "  "
                << p.RangeText() << "\n        " << p.doc << "\n";
    }
    std::cout << "\n";
  }
  PrintVariants(args, registry);
  return 0;
}

}  // namespace povbench
