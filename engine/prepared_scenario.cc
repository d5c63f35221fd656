#include "engine/prepared_scenario.h"

#include "common/input_error.h"
#include "common/json_node.h"
#include "common/random.h"
#include "world/sensors/sensor_specs.h"
#include "world/sim/shortest_path.h"

namespace povbench {

PreparedScenario PrepareScenario(const SuiteScenario& s, uint64_t suite_seed) {
  PreparedScenario p;
  p.scenario = ParseScenario(s.document, s.path);
  if (suite_seed != 0) {
    p.scenario.episodes.seed =
        DeriveSeed(p.scenario.episodes.seed, {suite_seed});
  }
  p.terrain = std::make_unique<TerrainMap>(p.scenario);
  const ShortestPathPlanner planner(p.scenario,
                                    p.scenario.robot.InscribedRadius());
  p.pairs = MakePairs(p.scenario, planner);
  p.camera_tables = MakeCameraTables(p.scenario.camera);
  return p;
}

PlannerContext MakePlannerContext(const Scenario& scenario) {
  return {CameraModel(scenario.camera), scenario.robot,
          1.0 / scenario.robot.control_rate};
}

EpisodeSetup MakeEpisodeSetup(const Suite& suite, const PreparedScenario& ps,
                              size_t pair, int repeat,
                              const PlannerVariant& variant) {
  EpisodeSetup setup;
  setup.scenario = &ps.scenario;
  setup.terrain = ps.terrain.get();
  setup.camera_tables = ps.camera_tables;
  setup.pair = ps.pairs[pair];
  setup.planner_name = variant.name;
  setup.segmentation = suite.segmentation;
  setup.odometry = suite.odometry;
  // The same stream for every planner on a pair, whatever the threads,
  // order or shard.
  setup.seed = DeriveSeed(
      suite.seed,
      {HashString(ps.scenario.name), static_cast<uint64_t>(setup.pair.index)});
  // With repeats, each trial (the same for every planner) gets a stream of
  // its own, keyed by the perturbation seed; with one, the stream is the
  // pair's as it always was.
  setup.repeat = repeat;
  setup.perturbed = ps.scenario.episodes.repeats > 1;
  setup.perturbation = suite.perturbation;
  if (setup.perturbed) {
    setup.seed =
        DeriveSeed(setup.seed, {HashString("repeat"), suite.perturbation.seed,
                                static_cast<uint64_t>(repeat)});
  }
  setup.record_trajectory = suite.record_trajectories;
  setup.limits = suite.limits;
  return setup;
}

Suite SuiteFromReport(const nlohmann::json& context, const std::string& file,
                      const PlannerRegistry& registry) {
  const JsonNode root(context, file, "context");
  if (!root.Has("suite")) {
    root.Fail("the report does not echo its suite (context.suite)");
  }
  const JsonNode echo = root.At("suite");
  Suite suite;
  suite.file = file;
  suite.name = echo.StringOr("name", "");
  const nlohmann::json& e = context["suite"];
  suite.seed = e.value("seed", uint64_t{0});
  if (echo.Has("segmentation")) {
    suite.segmentation = ParseSegmentation(echo.At("segmentation"));
  }
  if (echo.Has("odometry")) {
    suite.odometry = ParseOdometry(echo.At("odometry"));
  }
  if (echo.Has("perturbation")) {  // Absent before repeats existed.
    suite.perturbation = ParsePerturbation(echo.At("perturbation"));
  }
  for (const JsonNode& s : echo.At("scenarios").Elements()) {
    suite.scenarios.push_back({s.StringOr("path", ""), s.raw()["document"]});
  }
  for (const JsonNode& p : echo.At("planners").Elements()) {
    PlannerVariant v;
    v.name = p.At("name").String();
    v.type = p.At("type").String();
    v.info = &registry.Get(v.type, file, p.path() + ".type");
    v.params = p.raw().value("params", nlohmann::json::object());
    v.values =
        ResolveParams(v.info->params, v.params, file, p.path() + ".params");
    suite.planners.push_back(std::move(v));
  }
  return suite;
}

}  // namespace povbench
