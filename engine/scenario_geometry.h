#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "world/scenario/scenario.h"
#include "world/sim/pairs.h"

namespace povbench {

// A scenario as run, for a report's context.scenarios
// (common/scenario_geometry.h): arena, terrain, every obstacle (generated
// ones included, boxes as polygons, each with the discs and polygons that
// draw it), moving obstacles' waypoints and the pairs with their reference
// lengths, so that plots and outside tools need not run the generators
// again.
nlohmann::json ScenarioGeometryJsonOf(const Scenario& scenario,
                                      const std::vector<EpisodePair>& pairs);

}  // namespace povbench
