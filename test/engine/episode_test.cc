// Episodes and their metrics on hand-made cases.
#include "engine/episode.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test/test_support.h"

namespace povbench {
namespace {

// Drives straight at a fixed command; counts its calls.
class Straight : public Planner {
 public:
  explicit Straight(double v) : v_(v) {}
  PlannerNeeds needs() const override { return {}; }
  Action Act(const Observation&, PlannerTrace*) override { return {v_, 0.0}; }

 private:
  double v_;
};

Scenario TreeBesideTheLine() {
  nlohmann::json j = testing::EmptyArena(20.0, 10.0);
  j["obstacles"] = {{{"shape", "circle"},
                     {"center", {7.0, 6.0}},
                     {"radius", 0.3},
                     {"height", 3},
                     {"class", "tree"}}};
  return testing::ScenarioFromJson(j.dump());
}

EpisodeResult Drive(const Scenario& s, double optimal, Planner& planner) {
  const TerrainMap terrain(s);
  EpisodeSetup setup;
  setup.scenario = &s;
  setup.terrain = &terrain;
  setup.pair.start = {5.0, 5.0, 0.0};
  setup.pair.goal = {9.0, 5.0};
  setup.pair.optimal_length = optimal;
  setup.planner_name = "straight";
  return RunEpisode(setup, planner);
}

TEST(Episode, StraightRunHasTheKnownMetrics) {
  const Scenario s = TreeBesideTheLine();
  Straight planner(1.0);
  const EpisodeResult r = Drive(s, 4.0, planner);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  // It stops counting once within 0.5 m of the goal: 3.5 m driven (to one
  // 1 cm physics step).
  EXPECT_NEAR(r.path_length_m, 3.5, 0.011);
  // From rest at 1 m/s^2: 0.505 m in the first second, then 1 m/s.
  EXPECT_NEAR(r.time_s, 1.0 + (3.5 - 0.505), 0.011);
  // SPL = S l / max(p, l) with l = 4 > p: 1.
  EXPECT_DOUBLE_EQ(r.spl, 1.0);
  // Passing the tree: its surface at y = 5.7, the robot's side at 5.215.
  EXPECT_NEAR(r.min_clearance_m, 6.0 - 0.3 - 5.0 - 0.215, 1e-4);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_DOUBLE_EQ(r.nonnavigable_m, 0.0);
  EXPECT_EQ(r.compute_ms.n, r.actions);
  EXPECT_NEAR(r.final_distance_m, 0.5, 0.011);
}

TEST(Episode, SplShrinksWithALongerPath) {
  const Scenario s = TreeBesideTheLine();
  Straight planner(1.0);
  // Pretend the shortest path were 2 m: SPL = 2 / 3.5.
  const EpisodeResult r = Drive(s, 2.0, planner);
  EXPECT_NEAR(r.spl, 2.0 / r.path_length_m, 1e-12);
  EXPECT_NEAR(r.spl, 2.0 / 3.5, 0.002);
}

TEST(Episode, CollisionAndTimeout) {
  nlohmann::json j = testing::EmptyArena(20.0, 10.0);
  j["obstacles"] = {{{"shape", "circle"},
                     {"center", {7.0, 5.0}},
                     {"radius", 0.3},
                     {"height", 3},
                     {"class", "tree"}}};
  const Scenario s = testing::ScenarioFromJson(j.dump());
  Straight fast(1.0);
  const EpisodeResult hit = Drive(s, 4.0, fast);
  EXPECT_EQ(hit.outcome, Outcome::kCollision);
  EXPECT_EQ(hit.collisions, 1);
  EXPECT_EQ(hit.spl, 0.0);
  // Front face 5.254 -> tree surface 6.7, less the 1 cm skin.
  EXPECT_NEAR(hit.path_length_m, 6.7 - 5.254 - 0.01, 0.02);

  nlohmann::json k = testing::EmptyArena(20.0, 10.0);
  k["episodes"] = {{"time_limit", 3.0}, {"stuck_window", 100}};
  const Scenario slow_scenario = testing::ScenarioFromJson(k.dump());
  Straight slow(0.1);
  const EpisodeResult out = Drive(slow_scenario, 4.0, slow);
  EXPECT_EQ(out.outcome, Outcome::kTimeout);
  EXPECT_NEAR(out.time_s, 3.0, 1e-9);
}

TEST(Episode, StuckWhenNoProgress) {
  nlohmann::json k = testing::EmptyArena(20.0, 10.0);
  k["episodes"] = {{"stuck_window", 5.0}, {"stuck_progress", 0.5}};
  const Scenario s = testing::ScenarioFromJson(k.dump());
  Straight still(0.0);
  const EpisodeResult r = Drive(s, 4.0, still);
  EXPECT_EQ(r.outcome, Outcome::kStuck);
  EXPECT_NEAR(r.time_s, 5.0, 0.11);
}

// Returns a command beyond the robot's limits, then NaN.
class Broken : public Planner {
 public:
  explicit Broken(Action a) : a_(a) {}
  PlannerNeeds needs() const override { return {}; }
  Action Act(const Observation&, PlannerTrace*) override { return a_; }

 private:
  Action a_;
};

TEST(Episode, BadActionsEndAsPlannerError) {
  const Scenario s = TreeBesideTheLine();
  Broken nan({std::numeric_limits<double>::quiet_NaN(), 0.0});
  EXPECT_EQ(Drive(s, 4.0, nan).outcome, Outcome::kPlannerError);
  Broken too_fast({5.0, 0.0});
  const EpisodeResult r = Drive(s, 4.0, too_fast);
  EXPECT_EQ(r.outcome, Outcome::kPlannerError);
  EXPECT_NE(r.reason.find("beyond v_max"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace povbench
