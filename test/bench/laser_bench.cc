// BM_LaserScan: one scan of the Jackal's default laser (270 degrees, 720
// beams, 30 m) from the starts of env3 and env5, and (/barn) in BARN's
// worlds 0 and 250, the densest obstacle field of povbench.
#include <vector>

#include <benchmark/benchmark.h>

#include "test/bench/bench_scenes.h"
#include "world/sensors/laser_scanner.h"

namespace povbench {
namespace {

void Scans(benchmark::State& state, const std::vector<std::string>& envs) {
  std::vector<BenchScene> scenes;
  for (const std::string& env : envs) {
    scenes.push_back(LoadBenchScene(env));
  }
  LaserScanner scanner{LaserSpec()};
  LaserScan scan;
  Rng rng(1);
  size_t i = 0;
  for (auto _ : state) {
    BenchScene& scene = scenes[i % scenes.size()];
    World& world = *scene.worlds[(i / scenes.size()) % scene.worlds.size()];
    scanner.Scan(world, &rng, &scan);
    benchmark::DoNotOptimize(scan.ranges.data());
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}

const bool kRegistered = [] {
  benchmark::RegisterBenchmark("BM_LaserScan", Scans,
                               std::vector<std::string>{"env3", "env5"})
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(
      "BM_LaserScan/barn", Scans,
      std::vector<std::string>{"barn/world_0", "barn/world_250"})
      ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace
}  // namespace povbench
