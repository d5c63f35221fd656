// nav-stack's parts against hand-worked values: the costmap's marking,
// clearing and inflation (costmap_2d's cost function), the global A*, the
// distance maps and base_local_planner's escape, and the whole stack
// driving round a wall that it only learns of through its laser.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "planners/navstack/costmap.h"
#include "planners/navstack/global_planner.h"
#include "planners/navstack/local_planner.h"
#include "planners/navstack/map_grid.h"
#include "test/test_support.h"

namespace povbench::navstack {
namespace {

using Eigen::Vector2d;
using Eigen::Vector2i;

constexpr float kInf = std::numeric_limits<float>::infinity();

// A 10 m costmap centred at the origin: cell (c, r) spans
// [-5 + 0.05 c, -5 + 0.05 (c + 1)) in x, likewise in y.
Costmap TenMetres() {
  return Costmap(CostmapSpec(), 10.0, Vector2d::Zero());
}

// One beam straight ahead reading `range` (and nothing else).
LaserScan AheadScan(float range) {
  LaserScan scan;
  scan.spec.fov_deg = 0.0;  // A single beam at bearing 0.
  scan.spec.beams = 1;
  scan.ranges = {range};
  return scan;
}

TEST(Costmap, MarksReturnsAndClearsWhatBeamsCrossLater) {
  Costmap map = TenMetres();
  const Pose2 pose{0.0, 0.0, 0.0};
  // The sensor is 0.12 m ahead: a 1 m return marks x = 1.12, cell 122.
  EXPECT_TRUE(map.Update(pose, AheadScan(1.0f)));
  EXPECT_EQ(map.obstacles().at<uint8_t>(100, 122), 255);
  // A return at 2.8 m, beyond obstacle_range (2.5 m), marks nothing, but
  // its beam crosses the earlier return's cell and clears it.
  EXPECT_TRUE(map.Update(pose, AheadScan(2.8f)));
  EXPECT_EQ(cv::countNonZero(map.obstacles()), 0);
  // So does a beam without a return (cleared out to 3 m).
  map.Update(pose, AheadScan(1.0f));
  EXPECT_TRUE(map.Update(pose, AheadScan(kInf)));
  EXPECT_EQ(map.obstacles().at<uint8_t>(100, 122), 0);
  EXPECT_EQ(cv::countNonZero(map.obstacles()), 0);
}

TEST(Costmap, InflationFollowsCostmap2dsCostFunction) {
  Costmap map = TenMetres();
  map.Update({0.0, 0.0, 0.0}, AheadScan(0.905f));  // x = 1.025: cell 120.
  ASSERT_EQ(map.obstacles().at<uint8_t>(100, 120), 255);
  map.Inflate();
  EXPECT_EQ(map.cost(120, 100), kLethalCost);
  // 0.10 m and 0.25 m away: within the inscribed radius 0.265 m.
  EXPECT_EQ(map.cost(122, 100), kInscribedCost);
  EXPECT_EQ(map.cost(120, 105), kInscribedCost);
  // 0.30 m: 252 exp(-10 (0.30 - 0.265)) = 177.6.
  EXPECT_EQ(map.cost(126, 100), 177);
  EXPECT_EQ(map.cost(120, 94), 177);
  // 0.35 m: beyond the inflation radius.
  EXPECT_EQ(map.cost(127, 100), kFreeCost);
}

TEST(Costmap, RollsWithTheRobotKeepingWhatBothWindowsShare) {
  Costmap map = TenMetres();
  map.Update({0.0, 0.0, 0.0}, AheadScan(0.905f));  // Cell 120 at x = 1.025.
  map.Recentre({2.0, 0.0});                        // 40 cells to the right.
  EXPECT_EQ(map.obstacles().at<uint8_t>(100, 80), 255);
  EXPECT_DOUBLE_EQ(map.origin().x(), -3.0);
  map.ResetBeyond({2.0, 0.0}, 0.5);  // 0.975 m away: forgotten.
  EXPECT_EQ(cv::countNonZero(map.obstacles()), 0);
}

TEST(GlobalPlanner, GoesRoundAWallThroughItsGap) {
  Costmap map = TenMetres();
  // A wall at x = 0 from y = -5 to 5 with a gap for y in [1.5, 2.5].
  for (int r = 0; r < map.rows(); ++r) {
    const double y = map.CenterOf(100, r).y();
    if (y < 1.5 || y > 2.5) {
      map.SetObstacle(100, r);
    }
  }
  map.Inflate();
  GlobalPlanner planner;
  const std::vector<Vector2d> path = planner.Plan(map, {-2.0, 0.0}, {2.0, 0.0});
  ASSERT_FALSE(path.empty());
  double length = 0.0;
  bool through_gap = false;
  for (size_t i = 0; i < path.size(); ++i) {
    EXPECT_LT(map.CostAt(path[i]), kInscribedCost);
    if (std::abs(path[i].x()) < 0.05) {
      through_gap = path[i].y() > 1.5 && path[i].y() < 2.5;
    }
    if (i > 0) {
      length += (path[i] - path[i - 1]).norm();
    }
  }
  EXPECT_TRUE(through_gap);
  // At least the two straight legs to the gap's near corner, (0, ~1.82):
  // 2 hypot(2, 1.82) = 5.41 m; a grid path within a few percent of it.
  EXPECT_GT(length, 5.3);
  EXPECT_LT(length, 6.2);
  // No way through a closed wall.
  for (int r = 0; r < map.rows(); ++r) {
    map.SetObstacle(100, r);
  }
  map.Inflate();
  EXPECT_TRUE(planner.Plan(map, {-2.0, 0.0}, {2.0, 0.0}).empty());
}

TEST(LocalPlanner, DistanceMapsCountFourNeighbourSteps) {
  Costmap map = TenMetres();
  std::vector<int> d;
  GridDistances(map, {Vector2i(10, 10)}, &d);
  EXPECT_EQ(d[10 * 200 + 10], 0);
  EXPECT_EQ(d[14 * 200 + 13], 7);  // 3 across and 4 up.
}

// MapGrid's exceptions: a path cell seeds the distances whatever its
// cost, and the cells under the robot are crossed even when inscribed or
// lethal.
TEST(LocalPlanner, DistanceMapsCrossTheCellsUnderTheRobot) {
  Costmap map = TenMetres();
  for (int r = 0; r < map.rows(); ++r) {
    map.SetObstacle(100, r);  // A wall across the whole map at x = 0.
  }
  map.Inflate();
  std::vector<int> d;
  GridDistances(map, {Vector2i(90, 50)}, &d);
  EXPECT_EQ(d[50 * 200 + 110], -1);  // Walled off.
  // A seed on the wall itself still counts (distance 0), but goes nowhere.
  GridDistances(map, {Vector2i(100, 50)}, &d);
  EXPECT_EQ(d[50 * 200 + 100], 0);
  EXPECT_EQ(d[50 * 200 + 101], -1);
  // The robot astride the wall: 0.62 x 0.53 m centred on (0, -2.475)
  // (cell (100, 50)) spans x in [-0.285, 0.335], cells 94..106, and y in
  // [-2.74, -2.21], cells 45..55; the wall's inscribed cells are 95..105
  // (within 5.3 cells). 20 steps from (90, 50) straight to (110, 50).
  const cv::Mat robot =
      RobotCells(map, {0.025, -2.475, 0.0}, Vector2d(0.62, 0.53));
  EXPECT_EQ(robot.at<uint8_t>(50, 100), 255);
  EXPECT_EQ(robot.at<uint8_t>(50, 94), 255);
  EXPECT_EQ(robot.at<uint8_t>(50, 93), 0);
  EXPECT_EQ(robot.at<uint8_t>(55, 100), 255);
  EXPECT_EQ(robot.at<uint8_t>(56, 100), 0);
  GridDistances(map, {Vector2i(90, 50)}, &d, robot);
  EXPECT_EQ(d[50 * 200 + 110], 20);
}

// With its outline on a lethal cell every sample is invalid, in place
// too: base_local_planner then backs up at escape_vel all the same (BARN:
// -0.5 m/s), and samples no forward motion until it has moved
// escape_reset_dist.
TEST(LocalPlanner, BacksUpWhenNothingIsValid) {
  Costmap map = TenMetres();
  // The footprint's front edge is at x = 0.31: cell 106 spans
  // [0.30, 0.35).
  map.SetObstacle(106, 100);
  map.Inflate();
  LocalPlanner planner{LocalPlannerSpec()};
  RobotSpec robot;
  robot.v_max = 2.0;
  robot.omega_max = 4.0;
  const std::vector<Vector2d> plan = {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}};
  const Pose2 pose{0.0, 0.0, 0.0};
  LocalDecision d = planner.Decide(map, pose, plan, 0.0, 0.0, 0.05, robot);
  ASSERT_TRUE(d.valid);
  EXPECT_EQ(d.mode, "escape");
  EXPECT_DOUBLE_EQ(d.action.v, -0.5);
  EXPECT_DOUBLE_EQ(d.action.omega, 0.0);
  EXPECT_EQ(d.valid_candidates, 0);
  // 6 x 20 forward samples, 20 in place, the escape.
  EXPECT_EQ(d.candidates, 6 * 20 + 20 + 1);
  // Still escaping (it has not moved): no forward samples, in place and
  // the escape only.
  d = planner.Decide(map, pose, plan, -0.5, 0.0, 0.05, robot);
  EXPECT_EQ(d.mode, "escape");
  EXPECT_EQ(d.candidates, 20 + 1);
}

// A 10 x 12 m room with a wall across its middle, open only at its left
// end: the goal straight ahead is reached only by a detour the robot
// learns of through its laser (nav-stack never gets reference obstacles).
TEST(NavStack, DrivesRoundAWallItOnlySeesWithItsLaser) {
  nlohmann::json j = testing::EmptyArena(10.0, 12.0);
  j["obstacles"] = {{{"shape", "box"},
                     {"center", {6.0, 6.0}},
                     {"size", {8.0, 0.3}},
                     {"height", 1.0},
                     {"class", "wall"}}};
  // BARN's rules: no stuck rule (the detour first leads away from the
  // goal), the Jackal's limits at 20 Hz.
  j["episodes"] = {{"time_limit", 60.0}, {"stuck_progress", 0.0}};
  j["robot"] = {{"v_max", 2.0},
                {"omega_max", 4.0},
                {"a_max", 20.0},
                {"alpha_max", 25.0},
                {"control_rate", 20.0}};
  const Scenario scenario = testing::ScenarioFromJson(j.dump());
  const EpisodeResult r = testing::RunTestEpisode(
      scenario, {6.0, 3.0, 1.5708}, {6.0, 9.0}, "navstack", {}, true);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  // It went round the wall's open (left) end, x < 2 at the wall's height.
  bool left_of_wall = false;
  for (const auto& s : r.trajectory) {
    left_of_wall = left_of_wall || (std::abs(s.y - 6.0) < 0.3 && s.x < 2.0);
  }
  EXPECT_TRUE(left_of_wall);
}

}  // namespace
}  // namespace povbench::navstack
