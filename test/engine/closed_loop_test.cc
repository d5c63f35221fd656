// Closed loop on the world: planners drive the simulated robot to goals.
#include <cctype>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "planners/registry/registry.h"
#include "test/test_support.h"
#include "world/sim/pairs.h"
#include "world/sim/shortest_path.h"

namespace povbench {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

Scenario OpenArena() {
  return testing::ScenarioFromJson(testing::EmptyArena(30.0, 30.0).dump());
}

// A row of eight trees across x = 15 from y = 12 to 17.6, 0.3 m apart:
// too narrow to pass, so a planner must go round an end.
Scenario WallOfTrees() {
  nlohmann::json j = testing::EmptyArena(30.0, 30.0);
  j["obstacles"] = nlohmann::json::array();
  for (double y = 12.0; y <= 17.61; y += 0.8) {
    j["obstacles"].push_back({{"shape", "circle"},
                              {"center", {15.0, y}},
                              {"radius", 0.25},
                              {"height", 5.0},
                              {"class", "tree"}});
  }
  return testing::ScenarioFromJson(j.dump());
}

// A planner variant by name ("povnav", "povnav+", "i-dwa", ...): its type
// and the params its planner declares for it.
// `changes` are set on top of the variant's params.
EpisodeResult RunVariant(const Scenario& s, const Vector3d& start,
                         const Vector2d& goal, const std::string& variant,
                         const nlohmann::json& changes = {}) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  for (const PlannerInfo& info : registry.planners()) {
    for (const VariantSpec& v : info.DefaultVariants()) {
      if (v.name == variant) {
        nlohmann::json params = v.params;
        if (changes.is_object()) {
          params.update(changes);
        }
        return testing::RunTestEpisode(s, start, goal, info.type, params);
      }
    }
  }
  ADD_FAILURE() << "no variant " << variant;
  return {};
}

class EightDirections : public ::testing::TestWithParam<std::string> {};
// A variant, with the changes it is tested with.
struct WallCase {
  std::string variant;
  nlohmann::json changes;
};
void PrintTo(const WallCase& c, std::ostream* os) {
  *os << c.variant << c.changes.dump();
}
class AroundAWall : public ::testing::TestWithParam<WallCase> {};

TEST_P(EightDirections, ReachesGoalsAllAround) {
  const Scenario arena = OpenArena();
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4;  // 180 deg is straight behind.
    const Vector2d goal =
        Vector2d(15, 15) + 8.0 * Vector2d(std::cos(a), std::sin(a));
    const EpisodeResult r = RunVariant(arena, {15, 15, 0}, goal, GetParam());
    EXPECT_EQ(OutcomeName(r.outcome), std::string("success"))
        << GetParam() << " goal at " << k * 45 << " deg: " << r.reason;
    EXPECT_EQ(r.collisions, 0);
  }
}

TEST_P(AroundAWall, GoesAroundAWallOfTrees) {
  const Scenario s = WallOfTrees();
  // Facing the wall's middle, and off-centre towards one end.
  for (double y : {15.0, 16.2}) {
    const WallCase& c = GetParam();
    const EpisodeResult r =
        RunVariant(s, {8, y, 0}, {22, y}, c.variant, c.changes);
    EXPECT_EQ(OutcomeName(r.outcome), std::string("success"))
        << c.variant << c.changes.dump() << " from y = " << y << ": "
        << r.reason;
    EXPECT_EQ(r.collisions, 0);
    EXPECT_GT(r.min_clearance_m, 0.0);
    // It went round an end of the row, so further than the straight 14 m
    // (the goal tolerance takes 0.5 m off).
    EXPECT_GT(r.path_length_m, 14.4);
  }
}

INSTANTIATE_TEST_SUITE_P(Planners, EightDirections,
                         ::testing::Values("povnav", "povnav+", "i-dwa",
                                           "i-dwa+", "dwa-full"));
// The paper's POVNav and today's povnav+ are left out on purpose: facing
// the row's middle, the HOG lies in a gap between the trees too narrow for
// the footprint, the path ends before it, and the paper's rules have
// nothing to take the robot round an end (it ends stuck;
// planners/povnav/README.md). The additions povnav+ had before it was
// rebuilt on the paper's reading (every one on, k_p 0.8) do go round; on
// the tuning maps they did not help, so povnav+ dropped them.
// This tests that the mechanisms can go round, not that the tuned defaults
// do: with the values the tuning maps chose, i-dwa's 1.5 s arcs end stuck
// in front of the row (2 s arcs see round its end), and with w2 = 1 the
// additions graze a tree passing the end off-centre (w2 = 2 keeps further
// from it); planners/idwa/README.md and planners/povnav/README.md say so.
INSTANTIATE_TEST_SUITE_P(
    Planners, AroundAWall,
    ::testing::Values(WallCase{"povnav",  // With the additions of before.
                               {{"w2", 2.0},
                                {"k_p", 0.8},
                                {"w_persist", 0.5},
                                {"min_subgoal", 1.5},
                                {"feasible_pareto", true},
                                {"servo_jacobian", true},
                                {"phi_stop", 1.5},
                                {"behind_hysteresis", 0.6},
                                {"blocked_turn", true},
                                {"safety", true},
                                {"safety_memory", 10.0},
                                {"final_approach", 2.5},
                                {"max_speed", 10.0},
                                {"goal_speed_gain", 0.0},
                                {"lambda_stop", 1.0}}},
                      WallCase{"i-dwa", {{"sim_time", 2.0}}},
                      WallCase{"i-dwa+", {}}, WallCase{"dwa-full", {}}),
    [](const ::testing::TestParamInfo<WallCase>& info) {
      std::string name;
      for (char ch : info.param.variant) {
        name += ch == '+' ? std::string("plus")
                          : std::string(1, std::isalnum(ch) ? ch : '_');
      }
      return name;
    });

}  // namespace
}  // namespace povbench

namespace povbench {
namespace {

TEST(FullKnowledgeDwa, SucceedsOnEveryPairOfEnv1) {
  const Scenario s = LoadScenario(testing::SourcePath("scenarios/env1.json"));
  const ShortestPathPlanner planner(s, s.robot.InscribedRadius());
  for (const EpisodePair& pair : MakePairs(s, planner)) {
    const EpisodeResult r =
        testing::RunTestEpisode(s, pair.start, pair.goal, "dwa");
    EXPECT_EQ(OutcomeName(r.outcome), std::string("success"))
        << "pair " << pair.index << ": " << r.reason;
  }
}

}  // namespace
}  // namespace povbench
