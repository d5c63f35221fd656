// BM_CameraRender/640x480: one frame of the ray-cast camera (labels and
// depth) from poses spread over the paper's env3 and env5; .../labels_only:
// the frame a mask-only planner (POVNav) asks for.
#include <vector>

#include <benchmark/benchmark.h>

#include "test/bench/bench_scenes.h"
#include "world/sensors/camera_renderer.h"
#include "world/sensors/navigability_mask.h"

namespace povbench {
namespace {

void RenderFrames(benchmark::State& state, const std::vector<std::string>& envs,
                  FrameParts parts, int width, int height) {
  std::vector<BenchScene> scenes;
  for (const std::string& env : envs) {
    scenes.push_back(LoadBenchScene(env));
  }
  CameraSpec spec = scenes[0].scenario.camera;
  spec.width = width;
  spec.height = height;
  CameraRenderer renderer{spec};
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

// BM_NavigabilityMask/640x480: the mask of an env5 frame's labels, which
// every mask planner's observation costs on top of the frame.
void MaskFrames(benchmark::State& state) {
  BenchScene scene = LoadBenchScene("env5");
  CameraRenderer renderer{scene.scenario.camera};
  CameraFrame frame;
  renderer.Render(*scene.worlds[0], *scene.terrain, &frame, {.depth = false});
  const NavigabilityMasker masker(scene.scenario.navigable);
  cv::Mat mask;
  for (auto _ : state) {
    masker.Apply(frame.labels, &mask);
    benchmark::DoNotOptimize(mask.data);
  }
  state.SetItemsProcessed(state.iterations());
}

const bool kRegistered = [] {
  benchmark::RegisterBenchmark("BM_NavigabilityMask/640x480", MaskFrames)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_CameraRender/640x480", RenderFrames,
                               std::vector<std::string>{"env3", "env5"},
                               FrameParts{}, 640, 480)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_CameraRender/640x480/labels_only",
                               RenderFrames,
                               std::vector<std::string>{"env3", "env5"},
                               FrameParts{.depth = false}, 640, 480)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_CameraRender/640x480/env3", RenderFrames,
                               std::vector<std::string>{"env3"}, FrameParts{},
                               640, 480)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_CameraRender/640x480/env5", RenderFrames,
                               std::vector<std::string>{"env5"}, FrameParts{},
                               640, 480)
      ->Unit(benchmark::kMillisecond);
  // The cost curve against image size (scripts/cost_curves).
  for (const auto& [w, h] : kImageSweepSizes) {
    benchmark::RegisterBenchmark(
        ("BM_CameraRender/size/" + ImageSizeName(w, h)).c_str(), RenderFrames,
        std::vector<std::string>{"env3", "env5"}, FrameParts{}, w, h)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace povbench

BENCHMARK_MAIN();
