#include "test/bench/bench_scenes.h"

#include <cmath>

#include "world/sim/pairs.h"
#include "world/sim/shortest_path.h"

namespace povbench {

BenchScene LoadBenchScene(const std::string& env, int poses) {
  BenchScene scene;
  scene.scenario = LoadScenario(std::string(POVBENCH_SOURCE_DIR) +
                                "/scenarios/" + env + ".json");
  scene.scenario.episodes.pairs = poses;
  scene.terrain = std::make_unique<TerrainMap>(scene.scenario);
  const ShortestPathPlanner planner(scene.scenario,
                                    scene.scenario.robot.InscribedRadius());
  for (const EpisodePair& pair : MakePairs(scene.scenario, planner)) {
    const Eigen::Vector2d to_goal = pair.goal - pair.start.head<2>();
    scene.worlds.push_back(std::make_unique<World>(
        scene.scenario, Pose2{pair.start.x(), pair.start.y(),
                              std::atan2(to_goal.y(), to_goal.x())}));
    scene.goals.push_back(pair.goal);
  }
  return scene;
}

}  // namespace povbench
