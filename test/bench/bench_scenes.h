#pragma once

#include <memory>
#include <string>
#include <vector>

#include "world/scenario/scenario.h"
#include "world/sim/terrain_map.h"
#include "world/sim/world.h"

namespace povbench {

// A paper environment with robots placed at the starts of its first
// episode pairs, heading for their goals: the poses benchmarks render and
// plan from.
struct BenchScene {
  Scenario scenario;
  std::unique_ptr<TerrainMap> terrain;
  std::vector<std::unique_ptr<World>> worlds;
  std::vector<Eigen::Vector2d> goals;  // One per world.
};

BenchScene LoadBenchScene(const std::string& env, int poses = 16);

}  // namespace povbench
