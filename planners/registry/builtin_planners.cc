#include "planners/registry/builtin_planners.h"

#include <memory>

#include "planners/dwa/dwa_planner.h"
#include "planners/idwa/idwa_planner.h"
#include "planners/navstack/navstack_planner.h"
#include "planners/povnav/povnav_planner.h"

namespace povbench {

namespace {

// A planner T with a config struct T::Config (a ConfigTable) and its own
// default variants: its specs come from the table and a default config,
// its instances from the resolved values converted through the table.
template <typename T>
PlannerInfo Builtin(std::string type, std::string description) {
  using Config = typename T::Config;
  return {std::move(type),
          std::move(description),
          Config::Table().Specs(),
          [](const ParamValues& values,
             const PlannerContext& context) -> std::unique_ptr<Planner> {
            const Config config = Config::Table().FromJson(values.json());
            // A type whose variants are different classes makes them.
            if constexpr (requires { T::Create(config, context); }) {
              return T::Create(config, context);
            } else {
              return std::make_unique<T>(config, context);
            }
          },
          "built-in",
          T::DefaultVariants()};
}

}  // namespace

std::vector<PlannerInfo> BuiltinPlanners() {
  return {
      Builtin<PovNavPlanner>(
          "povnav",
          "POVNav (Pushp et al., ISER 2023): Pareto-optimal sub-goal on the "
          "visual horizon, visual path, visual servoing"),
      Builtin<IdwaPlanner>(
          "idwa",
          "image DWA (Chen et al., RA-L 2023): the Dynamic Window Approach on "
          "obstacle points from the navigability image and depth"),
      Builtin<DwaPlanner>(
          "dwa",
          "full-knowledge DWA: the same DWA core on the true obstacle "
          "geometry within a radius (a reference, not a vision planner)"),
      Builtin<NavStackPlanner>(
          "navstack",
          "a move_base-like stack on the 2-D laser: costmaps from the scans, "
          "global A*, base_local_planner's DWA, recoveries (BARN's "
          "configuration)"),
  };
}

}  // namespace povbench
