#pragma once

#include <memory>
#include <vector>

#include "engine/episode.h"
#include "engine/suite.h"
#include "world/scenario/scenario.h"
#include "world/sim/pairs.h"
#include "world/sim/terrain_map.h"

namespace povbench {

// A suite's scenario ready to run: parsed, its terrain map built and its
// pairs drawn (with their shortest-path lengths).
struct PreparedScenario {
  Scenario scenario;
  std::unique_ptr<TerrainMap> terrain;
  std::vector<EpisodePair> pairs;
  // Built once here rather than per episode (a tenth of a short episode).
  std::shared_ptr<const CameraTables> camera_tables;
};

// A run seed other than 0 draws other pairs: it is mixed into the
// scenario's own episodes.seed. Throws InputError.
PreparedScenario PrepareScenario(const SuiteScenario& scenario,
                                 uint64_t suite_seed);

// The setup of one episode of a suite (trial `repeat` of a pair):
// everything its result depends on.
EpisodeSetup MakeEpisodeSetup(const Suite& suite, const PreparedScenario& ps,
                              size_t pair, int repeat,
                              const PlannerVariant& variant);

// The context a variant's planner is made with.
PlannerContext MakePlannerContext(const Scenario& scenario);

// The suite a report was made by, rebuilt from its context.suite echo, to
// run its episodes again (renders, videos). Throws InputError naming
// `file` when the echo is missing or names an unknown planner.
Suite SuiteFromReport(const nlohmann::json& context, const std::string& file,
                      const PlannerRegistry& registry);

}  // namespace povbench
