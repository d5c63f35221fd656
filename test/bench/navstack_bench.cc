// BM_NavStackAct/barn_1: one nav-stack action (costmap update and
// inflation, replanning when due, the local planner) along its own
// episode in BARN world 1, with BARN's configuration (its defaults). The
// world steps outside the timing; the episode starts again when it ends.
#include <memory>

#include <benchmark/benchmark.h>

#include "engine/episode_stepper.h"
#include "engine/prepared_scenario.h"
#include "engine/suite.h"
#include "planners/registry/registry.h"

namespace povbench {
namespace {

void NavStackAct(benchmark::State& state) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  const Suite suite = LoadSuiteOrScenario(
      std::string(POVBENCH_SOURCE_DIR) + "/scenarios/barn/world_1.json",
      registry);
  const PreparedScenario ps = PrepareScenario(suite.scenarios[0], suite.seed);
  const PlannerInfo& info = registry.Get("navstack", "bench", "type");
  PlannerVariant variant;
  variant.name = "bench";
  auto start = [&](std::unique_ptr<Planner>* planner,
                   std::unique_ptr<EpisodeStepper>* episode,
                   EpisodeSetup* setup) {
    episode->reset();  // It holds on to *setup.
    *planner = info.create(ResolveParams(info.params, {}, "bench", "params"),
                           MakePlannerContext(ps.scenario));
    *setup = MakeEpisodeSetup(suite, ps, 0, 0, variant);
    *episode = std::make_unique<EpisodeStepper>(*setup, (*planner)->needs());
  };
  std::unique_ptr<Planner> planner;
  std::unique_ptr<EpisodeStepper> episode;
  EpisodeSetup setup;
  start(&planner, &episode, &setup);
  for (auto _ : state) {
    const Action a = planner->Act(episode->observation(), nullptr);
    benchmark::DoNotOptimize(a);
    state.PauseTiming();
    if (!episode->Command(a) || (episode->RunToNextTick(), episode->done())) {
      start(&planner, &episode, &setup);
    }
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations());
}

const bool kRegistered = [] {
  benchmark::RegisterBenchmark("BM_NavStackAct/barn_1", NavStackAct)
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace povbench
