// BM_DwaFullAct: the full-knowledge DWA's action from the starts of env3
// and env5 pairs, with the true obstacles within its radius.
#include <benchmark/benchmark.h>

#include "planners/registry/registry.h"
#include "test/bench/bench_scenes.h"

namespace povbench {
namespace {

void DwaFullAct(benchmark::State& state) {
  std::vector<BenchScene> scenes;
  scenes.push_back(LoadBenchScene("env3"));
  scenes.push_back(LoadBenchScene("env5"));
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  const PlannerInfo& info = registry.Get("dwa", "bench", "type");
  const ParamValues values = ResolveParams(info.params, {}, "bench", "params");
  struct Case {
    std::vector<Shape> obstacles;
    Observation observation;
  };
  std::vector<Case> cases;
  for (BenchScene& scene : scenes) {
    for (size_t i = 0; i < scene.worlds.size(); ++i) {
      const World& world = *scene.worlds[i];
      const Pose2 pose = world.robot_pose();
      Case c;
      for (const ObstaclePiece& piece : world.ObstaclesNear(pose.xy(), 6.0)) {
        c.obstacles.push_back(piece.shape.InFrameOf(pose));
      }
      c.observation.goal_body = pose.Inverse(scene.goals[i]);
      c.observation.v = 0.5;
      cases.push_back(std::move(c));
    }
  }
  for (Case& c : cases)
    c.observation.reference_obstacles = &c.obstacles;
  const PlannerContext context{CameraModel{CameraSpec{}}, RobotSpec{}, 0.1};
  auto planner = info.create(values, context);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        planner->Act(cases[i++ % cases.size()].observation, nullptr));
  }
}

BENCHMARK(DwaFullAct)->Name("BM_DwaFullAct")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace povbench
