// The terrain metric `nonnavigable_m` (docs/formats.md: metres driven on
// non-navigable terrain) on hand-made episodes.
//
// RunEpisode adds a physics step's length to nonnavigable_m when the body
// origin ends that step on a class the scenario does not list as navigable.
// So for a crossing of a strip [a, b], the counted steps are those ending
// in [a, b]: their lengths sum to x_last - x_before, where x_before < a is
// the last position before the strip and x_last <= b the last one in it;
// the result is within one physics step of b - a. At the robot's v_max of
// 1 m/s and 100 Hz physics a step is 1 cm.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/episode.h"
#include "test/test_support.h"

namespace povbench {
namespace {

// Drives at a fixed command whatever it sees.
class Scripted : public Planner {
 public:
  explicit Scripted(double v) : v_(v) {}
  PlannerNeeds needs() const override { return {}; }
  Action Act(const Observation&, PlannerTrace*) override { return {v_, 0.0}; }

 private:
  double v_;
};

// A 20 x 10 m arena of grass with a snow strip x in [10, 12] across it;
// `navigable` lists the navigable classes.
Scenario SnowStrip(const nlohmann::json& navigable) {
  nlohmann::json j = testing::EmptyArena(20.0, 10.0);
  j["ground"] = {{"class", "grass"},
                 {"regions",
                  {{{"class", "snow"},
                    {"polygon", {{10, 0}, {12, 0}, {12, 10}, {10, 10}}}}}}};
  j["navigable"] = navigable;
  return testing::ScenarioFromJson(j.dump());
}

EpisodeResult Drive(const Scenario& s, const Eigen::Vector3d& start,
                    const Eigen::Vector2d& goal) {
  const TerrainMap terrain(s);
  EpisodeSetup setup;
  setup.scenario = &s;
  setup.terrain = &terrain;
  setup.pair.start = start;
  setup.pair.goal = goal;
  setup.pair.optimal_length = (goal - start.head<2>()).norm();
  setup.planner_name = "scripted";
  Scripted planner(1.0);
  return RunEpisode(setup, planner);
}

// One physics step at full speed (v_max / physics_rate).
double Step(const Scenario& s) {
  return s.robot.v_max / s.robot.physics_rate;
}

TEST(TerrainMetric, TheScenarioIsWhatTheTestMeans) {
  const Scenario s = SnowStrip({"grass"});
  const TerrainMap terrain(s);
  EXPECT_FALSE(s.navigable[terrain.ClassAt({11.0, 5.0})]);  // Snow.
  EXPECT_TRUE(s.navigable[terrain.ClassAt({9.0, 5.0})]);    // Grass.
  EXPECT_TRUE(s.navigable[terrain.ClassAt({13.0, 5.0})]);
  EXPECT_NEAR(Step(s), 0.01, 1e-12);
}

TEST(TerrainMetric, CrossingTheStripCountsItsWidth) {
  const Scenario s = SnowStrip({"grass"});
  // From x = 8 towards a goal at 14.5: the episode ends within the 0.5 m
  // goal tolerance, at x = 14 (to one step). It accelerates at 1 m/s^2 and
  // is at 1 m/s after 0.5 m, long before the strip at x = 10, so it
  // crosses 10 -> 12 at 1 cm a step: 2.0 m within one step.
  const EpisodeResult r = Drive(s, {8.0, 5.0, 0.0}, {14.5, 5.0});
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_NEAR(r.path_length_m, 6.0, Step(s) + 1e-6);
  EXPECT_NEAR(r.nonnavigable_m, 2.0, Step(s) + 1e-6);
}

TEST(TerrainMetric, StayingOnGrassCountsNothing) {
  const Scenario s = SnowStrip({"grass"});
  // x = 2 -> 8.5, all of it on grass (the strip begins at 10).
  const EpisodeResult r = Drive(s, {2.0, 5.0, 0.0}, {9.0, 5.0});
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_GT(r.path_length_m, 6.0);
  EXPECT_EQ(r.nonnavigable_m, 0.0);
}

TEST(TerrainMetric, DrivingAlongInsideTheStripCountsEveryMetre) {
  const Scenario s = SnowStrip({"grass"});
  // Up the middle of the strip (x = 11) from y = 2 towards 5.5: it stops at
  // y = 5 within the tolerance, 3 m, every step of it on snow.
  const EpisodeResult r =
      Drive(s, {11.0, 2.0, std::numbers::pi / 2}, {11.0, 5.5});
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_NEAR(r.path_length_m, 3.0, Step(s) + 1e-6);
  EXPECT_NEAR(r.nonnavigable_m, 3.0, Step(s) + 1e-6);
  // Every step counted: the two are the same sum.
  EXPECT_NEAR(r.nonnavigable_m, r.path_length_m, 1e-9);
}

TEST(TerrainMetric, SnowListedAsNavigableCountsNothing) {
  // The same crossing, with snow navigable: the metric follows the
  // scenario's navigable table, not the class.
  const Scenario s = SnowStrip({"grass", "snow"});
  const EpisodeResult r = Drive(s, {8.0, 5.0, 0.0}, {14.5, 5.0});
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_EQ(r.nonnavigable_m, 0.0);
}

TEST(TerrainMetric, ANonNavigableGroundCountsAllButTheStrip) {
  // The converse: snow navigable, grass not. The crossing 8 -> 14 drives
  // 6 m of which the 2 m strip is navigable: 4 m, within a step per edge.
  const Scenario s = SnowStrip({"snow"});
  const EpisodeResult r = Drive(s, {8.0, 5.0, 0.0}, {14.5, 5.0});
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_NEAR(r.nonnavigable_m, 4.0, 2 * Step(s) + 1e-6);
  EXPECT_NEAR(r.nonnavigable_m, r.path_length_m - 2.0, Step(s) + 1e-6);
}

}  // namespace
}  // namespace povbench
