// The near-miss time (near_miss_s, report/metrics.h): the time the
// footprint spends within 0.2 m of an obstacle or wall, counted at control
// ticks, on hand-made cases.
#include <gtest/gtest.h>

#include "engine/episode.h"
#include "engine/episode_meter.h"
#include "test/test_support.h"

namespace povbench {
namespace {

TEST(NearMiss, CountsTheControlPeriodsBelowTheDistance) {
  const EpisodeSpec spec;
  EpisodeMeter meter(spec, {0, 0}, {10, 0}, 0.1);
  // Three of five ticks nearer than 0.2 m; 0.2 itself is not a near miss.
  for (double clearance : {0.5, 0.15, 0.19, 0.2, 0.05}) {
    meter.OnTick(clearance, 0.0, 0.0);
  }
  EpisodeResult r;
  meter.Finish(1.0, &r);
  ASSERT_TRUE(r.near_miss_s.has_value());
  EXPECT_NEAR(*r.near_miss_s, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(r.min_clearance_m, 0.05);
}

// Stands still, so every tick sees the same clearance.
class Still : public Planner {
 public:
  PlannerNeeds needs() const override { return {}; }
  Action Act(const Observation&, PlannerTrace*) override { return {}; }
};

// A robot parked beside a wall until the time limit: near-miss time is
// the whole episode when its side is 0.1 m from the wall, none at 0.3 m.
double ParkedBesideTheWall(double gap) {
  nlohmann::json j = testing::EmptyArena(20.0, 10.0);
  j["episodes"] = {{"time_limit", 2.0}, {"stuck_window", 100.0}};
  const Scenario s = testing::ScenarioFromJson(j.dump());
  const TerrainMap terrain(s);
  EpisodeSetup setup;
  setup.scenario = &s;
  setup.terrain = &terrain;
  // Facing +x, the robot's left side (half width 0.215 m) is `gap` below
  // the wall at y = 10.
  setup.pair.start = {5.0, 10.0 - 0.215 - gap, 0.0};
  setup.pair.goal = {15.0, 5.0};
  setup.pair.optimal_length = 10.0;
  setup.planner_name = "still";
  Still planner;
  const EpisodeResult r = RunEpisode(setup, planner);
  EXPECT_EQ(r.outcome, Outcome::kTimeout) << r.reason;
  EXPECT_NEAR(r.min_clearance_m, gap, 1e-6);
  return r.near_miss_s.value_or(-1.0);
}

TEST(NearMiss, IsTheWholeEpisodeBesideAWallAndNoneFarther) {
  // Ticks at t = 0, 0.1, ..., 1.9 s: 20 control periods of 0.1 s.
  EXPECT_NEAR(ParkedBesideTheWall(0.1), 2.0, 1e-9);
  EXPECT_NEAR(ParkedBesideTheWall(0.3), 0.0, 1e-12);
}

}  // namespace
}  // namespace povbench
