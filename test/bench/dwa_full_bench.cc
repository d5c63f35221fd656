// BM_DwaFullAct: the full-knowledge DWA's action from the starts of env3
// and env5 pairs, with the true obstacles within its radius.
#include <benchmark/benchmark.h>

#include "common/random.h"
#include "planners/dwa/dwa_core.h"
#include "planners/motion/obstacle_field.h"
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

namespace povbench {
namespace {

// BM_DwaDecide/obstacles/N: one full-knowledge DWA decision among N circles
// of radius 0.1 m placed at random within 6 m ahead (the cost curve against
// obstacles in range; BARN has about 300 poles).
void DwaDecideAmong(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Rng rng(17);
  std::vector<Shape> circles;
  while (static_cast<int>(circles.size()) < n) {
    const Eigen::Vector2d c(rng.Uniform(-1.0, 6.0), rng.Uniform(-6.0, 6.0));
    if (c.norm() > 1.0 && c.norm() < 6.0) {
      circles.push_back(Shape::MakeCircle(c, 0.1));
    }
  }
  const motion::ShapeObstacleField field(std::move(circles));
  const dwa::DwaConfig config;
  const RobotSpec robot;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dwa::Decide(
        config, robot, 0.5, 0.0, 0.1, Eigen::Vector2d(8.0, 0.0), 0.3, field));
  }
}

BENCHMARK(DwaDecideAmong)
    ->Name("BM_DwaDecide/obstacles")
    ->Arg(10)
    ->Arg(30)
    ->Arg(100)
    ->Arg(300)
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace povbench
