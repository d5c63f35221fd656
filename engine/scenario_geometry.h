#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "world/scenario/scenario.h"
#include "world/sim/pairs.h"

namespace povbench {

// A scenario as run, for a report's context.scenarios: arena, terrain,
// every obstacle (generated ones included, boxes as polygons), moving
// obstacles' waypoints and the pairs with their reference lengths, so
// that plots and outside tools need not run the generators again.
nlohmann::json ScenarioGeometry(const Scenario& scenario,
                                const std::vector<EpisodePair>& pairs);

}  // namespace povbench
