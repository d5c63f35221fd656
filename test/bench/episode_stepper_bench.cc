// BM_EpisodeStepperTick/env1/mask: one control tick of an episode driven
// from outside, as the Python Env steps it (command, ten physics steps,
// camera, mask, odometry), without Python: what Env.step costs in C++ alone
// (docs/python.md, Measurements).
#include <memory>

#include <benchmark/benchmark.h>

#include "engine/episode_stepper.h"
#include "engine/prepared_scenario.h"
#include "engine/suite.h"

namespace povbench {
namespace {

void StepTicks(benchmark::State& state) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  const Suite suite = LoadSuiteOrScenario(
      std::string(POVBENCH_SOURCE_DIR) + "/scenarios/env1.json", registry);
  const PreparedScenario ps = PrepareScenario(suite.scenarios[0], suite.seed);
  PlannerVariant variant;
  variant.name = "bench";
  PlannerNeeds needs;
  needs.mask = true;
  size_t pair = 0;
  EpisodeSetup setup = MakeEpisodeSetup(suite, ps, pair, 0, variant);
  auto episode = std::make_unique<EpisodeStepper>(setup, needs);
  for (auto _ : state) {
    if (episode->done()) {  // Turning in place ends as stuck: the next pair.
      state.PauseTiming();
      pair = (pair + 1) % ps.pairs.size();
      episode.reset();
      setup = MakeEpisodeSetup(suite, ps, pair, 0, variant);
      episode = std::make_unique<EpisodeStepper>(setup, needs);
      state.ResumeTiming();
    }
    episode->Command({0.0, 0.3});
    episode->RunToNextTick();
    benchmark::DoNotOptimize(episode->observation().mask.data);
  }
  state.SetItemsProcessed(state.iterations());
}

const bool kRegistered = [] {
  benchmark::RegisterBenchmark("BM_EpisodeStepperTick/env1/mask", StepTicks)
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace povbench
