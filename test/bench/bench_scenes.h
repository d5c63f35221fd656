#pragma once

#include <memory>
#include <string>
#include <utility>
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

// The image sizes of the cost curves against image size (the camera frame
// and the planner actions; scripts/cost_curves reads them by name), and the
// "WxH" that names one.
inline constexpr std::pair<int, int> kImageSweepSizes[] = {
    {160, 120}, {320, 240}, {640, 480}, {960, 720}, {1280, 960}};
inline std::string ImageSizeName(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace povbench
