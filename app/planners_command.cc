#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/plugins.h"

namespace povbench {

int RunPlannersCommand(const std::vector<std::string>& argv) {
  const CliArgs args(
      "planners", argv,
      {{"plugin", true, true}, {"python", true, true}, {"json", false}});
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
  for (const PlannerInfo& info : registry.planners()) {
    std::cout << info.type << "  (" << info.origin << ")\n  "
              << info.description << "\n";
    for (const ParamSpec& p : info.params) {
      std::cout << "    " << p.name << " = " << p.DefaultText() << "  "
                << p.RangeText() << "\n        " << p.doc << "\n";
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace povbench
