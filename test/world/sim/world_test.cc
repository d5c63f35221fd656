#include "world/sim/world.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test/test_support.h"

namespace povbench {
namespace {

using Eigen::Vector2d;

constexpr double kHalfLength = 0.254;  // Jackal 0.508 x 0.430.
constexpr double kHalfWidth = 0.215;

Scenario Arena(const nlohmann::json& obstacles = nlohmann::json::array()) {
  nlohmann::json j = testing::EmptyArena(10.0, 10.0);
  j["obstacles"] = obstacles;
  return testing::ScenarioFromJson(j.dump());
}

TEST(World, DrivingIntoTheWallCollidesAtThePredictedTime) {
  const Scenario s = Arena();
  World world(s, {5.0, 5.0, 0.0});
  // From rest at 1 m/s^2 the speed after step k is 0.01 k m/s (100 Hz), so
  // the first 100 steps cover 0.01 * 0.01 * 5050 = 0.505 m; then 1 m/s.
  // The front face starts 10 - 5.254 m from the wall (x = 10), and Box2D's
  // contact begins within its 2 cm polygon-to-polygon skin.
  const double gap = 10.0 - 5.0 - kHalfLength - 0.02;
  const double predicted = 1.0 + (gap - 0.505) / 1.0;
  double collided_at = -1.0;
  while (world.time() < 10.0) {
    world.Step(1.0, 0.0);
    if (world.touching()) {
      collided_at = world.time();
      break;
    }
  }
  EXPECT_NEAR(collided_at, predicted, 0.03);
  EXPECT_EQ(world.contacts_begun(), 1);
}

TEST(World, AccelerationLimitsShapeTheVelocity) {
  const Scenario s = Arena();
  World world(s, {2.0, 5.0, 0.0});
  for (int k = 0; k < 50; ++k) {
    world.Step(1.0, 1.0);
  }
  // 0.5 s at 1 m/s^2; omega saturates at 3 rad/s^2 after 1/3 s.
  EXPECT_NEAR(world.applied_v(), 0.5, 1e-9);
  // Box2D holds the world-frame velocity through the step while the body
  // turns by omega dt, so odometry reads v cos(omega dt).
  EXPECT_NEAR(world.measured_v(), 0.5 * std::cos(0.01), 1e-6);
  EXPECT_NEAR(world.applied_omega(), 1.0, 1e-9);
  World turn(s, {5.0, 5.0, 0.0});
  for (int k = 0; k < 200; ++k) {
    turn.Step(0.0, 1.0);
  }
  // Yaw after 2 s: ramp 0..1 rad/s over 1/3 s (1/6 rad), then 5/3 s at 1.
  EXPECT_NEAR(turn.robot_pose().yaw, 1.0 / 6.0 + 5.0 / 3.0, 0.02);
  EXPECT_NEAR(turn.robot_pose().x, 5.0, 1e-4);
}

TEST(World, ClearanceMatchesHandComputedDistances) {
  const Scenario s = Arena({{{"shape", "circle"},
                             {"center", {8, 5}},
                             {"radius", 0.5},
                             {"height", 3},
                             {"class", "tree"}},
                            {{"shape", "box"},
                             {"center", {5, 8.5}},
                             {"size", {2, 1}},
                             {"height", 1},
                             {"class", "rock"}}});
  // Facing the tree: from the front face to the trunk.
  EXPECT_NEAR(World(s, {5, 5, 0}).Clearance(), 8 - 0.5 - 5 - kHalfLength, 1e-5);
  // Turned 90 degrees the side faces the tree; the box (y 8..9) is now
  // ahead: its face at y = 8 is 8 - 5 - 0.254 away, nearer than the tree.
  EXPECT_NEAR(World(s, {5, 5, M_PI / 2}).Clearance(),
              std::min(8 - 0.5 - 5 - kHalfWidth, 8 - 5 - kHalfLength), 1e-5);
  // From a corner diagonally: corner (5.254, 5.215) of a robot at (5, 5).
  const Scenario corner = Arena({{{"shape", "circle"},
                                  {"center", {7, 7}},
                                  {"radius", 0.5},
                                  {"height", 3},
                                  {"class", "tree"}}});
  EXPECT_NEAR(
      World(corner, {5, 5, 0}).Clearance(),
      (Vector2d(7, 7) - Vector2d(5 + kHalfLength, 5 + kHalfWidth)).norm() - 0.5,
      1e-5);
  // Walls only: the nearest wall from the arena's centre.
  EXPECT_NEAR(World(Arena(), {5, 5, 0}).Clearance(), 5 - kHalfLength, 1e-5);
}

TEST(World, MovingObstaclesFollowTheirWaypoints) {
  Motion loop{{{2, 0}, {2, 2}, {0, 2}}, 1.0, true};
  // Lead-in from (0, 0) to (2, 0) takes 2 s, then round the triangle of
  // waypoints (2,0) -> (2,2) -> (0,2) -> (2,0).
  EXPECT_NEAR((MotionPosition({0, 0}, loop, 1.0) - Vector2d(1, 0)).norm(), 0,
              1e-12);
  EXPECT_NEAR((MotionPosition({0, 0}, loop, 3.0) - Vector2d(2, 1)).norm(), 0,
              1e-12);
  EXPECT_NEAR((MotionPosition({0, 0}, loop, 5.0) - Vector2d(1, 2)).norm(), 0,
              1e-12);
  const double period = 4.0 + std::sqrt(8.0);
  EXPECT_NEAR(
      (MotionPosition({0, 0}, loop, 3.0 + period) - Vector2d(2, 1)).norm(), 0,
      1e-9);
  Motion back_and_forth{{{0, 0}, {4, 0}}, 2.0, false};
  EXPECT_NEAR(
      (MotionPosition({0, 0}, back_and_forth, 1.5) - Vector2d(3, 0)).norm(), 0,
      1e-12);
  EXPECT_NEAR(
      (MotionPosition({0, 0}, back_and_forth, 2.5) - Vector2d(3, 0)).norm(), 0,
      1e-12);

  const Scenario s = Arena(
      {{{"shape", "circle"},
        {"center", {2, 2}},
        {"radius", 0.3},
        {"height", 1.7},
        {"class", "person"},
        {"motion",
         {{"waypoints", {{2, 2}, {6, 2}}}, {"speed", 0.5}, {"loop", false}}}}});
  World world(s, {5, 8, 0});
  for (int k = 0; k < 300; ++k) {
    world.Step(0.0, 0.0);
  }
  const auto near = world.ObstaclesNear({3.5, 2}, 1.0);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_NEAR(near[0].shape.center().x(), 3.5, 1e-3);  // 3 s at 0.5 m/s.
  EXPECT_NEAR(near[0].shape.center().y(), 2.0, 1e-3);
}

TEST(World, ObstaclesNearReturnsCurrentGeometry) {
  const Scenario s =
      Arena({{{"shape", "circle"},
              {"center", {3, 3}},
              {"radius", 0.4},
              {"height", 3},
              {"class", "tree"}},
             {{"shape", "polygon"},
              {"points", {{6, 6}, {8, 6}, {8, 8}, {7, 7.2}, {6, 8}}},
              {"height", 2},
              {"class", "building"}}});
  const World world(s, {5, 2, 0});
  const auto tree = world.ObstaclesNear({3, 3}, 0.5);
  ASSERT_EQ(tree.size(), 1u);
  EXPECT_EQ(tree[0].shape.kind(), ShapeKind::kCircle);
  EXPECT_NEAR(tree[0].shape.radius(), 0.4, 1e-6);
  // The concave building comes as convex pieces (triangles).
  const auto building = world.ObstaclesNear({7, 7}, 0.1);
  EXPECT_GE(building.size(), 1u);
  for (const ObstaclePiece& piece : building) {
    EXPECT_NE(piece.shape.kind(), ShapeKind::kCircle);
    EXPECT_EQ(piece.obstacle, 1);
  }
}

}  // namespace
}  // namespace povbench
