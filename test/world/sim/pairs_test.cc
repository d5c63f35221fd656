#include "world/sim/pairs.h"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using Eigen::Vector2d;

TEST(Pairs, GeneratedPairsSatisfyEveryConstraint) {
  const Scenario s = LoadScenario(testing::SourcePath("scenarios/env5.json"));
  const ShortestPathPlanner planner(s, s.robot.InscribedRadius());
  const auto pairs = MakePairs(s, planner);
  ASSERT_EQ(pairs.size(), 20u);
  for (const EpisodePair& p : pairs) {
    const Vector2d start = p.start.head<2>();
    const double distance = (p.goal - start).norm();
    EXPECT_GE(distance, s.episodes.min_distance);
    EXPECT_LE(distance, s.episodes.max_distance);
    EXPECT_GE(s.StaticClearance(start), s.episodes.clearance);
    EXPECT_GE(s.StaticClearance(p.goal), s.episodes.clearance);
    EXPECT_GE(p.start.z(), -std::numbers::pi);
    EXPECT_LT(p.start.z(), std::numbers::pi);
    EXPECT_TRUE(std::isfinite(p.optimal_length));
    EXPECT_GE(p.optimal_length, distance - 1e-9);
  }
}

TEST(Pairs, SameSeedSamePairsAndPrefixesAgree) {
  Scenario s = LoadScenario(testing::SourcePath("scenarios/env2.json"));
  const ShortestPathPlanner planner(s, s.robot.InscribedRadius());
  const auto a = MakePairs(s, planner);
  const auto b = MakePairs(s, planner);
  s.episodes.pairs = 5;
  const auto c = MakePairs(s, planner);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start, b[i].start);
    EXPECT_EQ(a[i].goal, b[i].goal);
  }
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(a[i].start, c[i].start);
  }
  s.episodes.seed = 99;
  EXPECT_NE(MakePairs(s, planner)[0].start, a[0].start);
}

TEST(Pairs, UnreachablePairsAreNeverHandedOn) {
  // A wall across the arena, with no way round: every pair lies on one side.
  nlohmann::json j = testing::EmptyArena(20.0, 20.0);
  j["obstacles"] = {{{"shape", "box"},
                     {"center", {10, 10}},
                     {"size", {20, 1}},
                     {"height", 2},
                     {"class", "wall"}}};
  j["episodes"] = {{"pairs", 10}, {"min_distance", 3}, {"max_distance", 15}};
  const Scenario s = testing::ScenarioFromJson(j.dump());
  const ShortestPathPlanner planner(s, s.robot.InscribedRadius());
  for (const EpisodePair& p : MakePairs(s, planner)) {
    EXPECT_EQ(p.start.y() > 10.0, p.goal.y() > 10.0);
    EXPECT_TRUE(std::isfinite(p.optimal_length));
  }
  // An explicit pair across the wall is an error, not an infinite length.
  j["pairs"] = {{{"start", {5, 5, 0}}, {"goal", {5, 15}}}};
  const Scenario explicit_pair = testing::ScenarioFromJson(j.dump());
  try {
    MakePairs(explicit_pair, ShortestPathPlanner(explicit_pair, 0.215));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "pairs[0]");
  }
}

TEST(Pairs, ImpossibleBoundsAreAnInputError) {
  nlohmann::json j = testing::EmptyArena(10.0, 10.0);
  j["episodes"] = {{"pairs", 2}, {"min_distance", 13}, {"max_distance", 14}};
  const Scenario s = testing::ScenarioFromJson(j.dump());
  EXPECT_THROW(MakePairs(s, ShortestPathPlanner(s, 0.215)), InputError);
}

}  // namespace
}  // namespace povbench
