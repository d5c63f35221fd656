// BM_CameraRender/640x480: one frame of the ray-cast camera (labels and
// depth) from poses spread over the paper's env3 and env5; .../labels_only:
// the frame a mask-only planner (POVNav) asks for.
#include <vector>

#include <benchmark/benchmark.h>

#include "test/bench/bench_scenes.h"
#include "world/sensors/camera_renderer.h"

namespace povbench {
namespace {

void RenderFrames(benchmark::State& state, const std::vector<std::string>& envs,
                  FrameParts parts) {
  std::vector<BenchScene> scenes;
  for (const std::string& env : envs) {
    scenes.push_back(LoadBenchScene(env));
  }
  CameraRenderer renderer{CameraModel(scenes[0].scenario.camera)};
  CameraFrame frame;
  size_t i = 0;
  for (auto _ : state) {
    BenchScene& scene = scenes[i % scenes.size()];
    World& world = *scene.worlds[(i / scenes.size()) % scene.worlds.size()];
    renderer.Render(world, *scene.terrain, &frame, parts);
    benchmark::DoNotOptimize(frame.labels.data);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}

const bool kRegistered = [] {
  benchmark::RegisterBenchmark("BM_CameraRender/640x480", RenderFrames,
                               std::vector<std::string>{"env3", "env5"},
                               FrameParts{})
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(
      "BM_CameraRender/640x480/labels_only", RenderFrames,
      std::vector<std::string>{"env3", "env5"}, FrameParts{.depth = false})
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_CameraRender/640x480/env3", RenderFrames,
                               std::vector<std::string>{"env3"}, FrameParts{})
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_CameraRender/640x480/env5", RenderFrames,
                               std::vector<std::string>{"env5"}, FrameParts{})
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace povbench

BENCHMARK_MAIN();
