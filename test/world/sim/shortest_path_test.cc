#include "world/sim/shortest_path.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "test/test_support.h"
#include "world/geometry/geometry.h"

namespace povbench {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 0.215;  // The Jackal's inscribed radius.

Scenario WithObstacles(const nlohmann::json& obstacles) {
  nlohmann::json j = testing::EmptyArena(30.0, 30.0);
  j["obstacles"] = obstacles;
  return testing::ScenarioFromJson(j.dump());
}

TEST(ShortestPath, AroundOneCircle) {
  const Scenario s = WithObstacles({{{"shape", "circle"},
                                     {"center", {15, 15}},
                                     {"radius", 1.0},
                                     {"height", 3},
                                     {"class", "tree"}}});
  const ShortestPathPlanner planner(s, kRho);
  // Tangent from 5 m away to the grown circle R, arc over the top, tangent
  // down: 2 sqrt(D^2 - R^2) + R (pi - 2 acos(R / D)).
  const double r = 1.0 + kRho;
  const double d = 5.0;
  const double expected =
      2.0 * std::sqrt(d * d - r * r) + r * (kPi - 2.0 * std::acos(r / d));
  const auto length = planner.Length({10, 15}, {20, 15});
  ASSERT_TRUE(length.has_value());
  EXPECT_NEAR(*length, expected, 1e-3 * expected);
  // The polyline keeps the disc off the tree.
  const auto path = planner.Path({10, 15}, {20, 15});
  ASSERT_TRUE(path.has_value());
  for (const Vector2d& p : *path) {
    EXPECT_GE((p - Vector2d(15, 15)).norm(), r - 1e-6);
  }
}

TEST(ShortestPath, AroundASquareByItsCorners) {
  const Scenario s = WithObstacles({{{"shape", "box"},
                                     {"center", {15, 15}},
                                     {"size", {2, 2}},
                                     {"height", 3},
                                     {"class", "rock"}}});
  const ShortestPathPlanner planner(s, kRho);
  // Over the top: tangent from (10, 15) to the disc about corner (14, 16),
  // its arc to the top (angle pi/2), the 2 m offset edge, and the mirror.
  const Vector2d start(10, 15);
  const Vector2d corner(14, 16);
  const double d = (corner - start).norm();
  const double tangent = std::sqrt(d * d - kRho * kRho);
  const double phi = std::atan2(start.y() - corner.y(), start.x() - corner.x());
  const double touch = WrapAngle(phi - std::acos(kRho / d));  // Upper side.
  ASSERT_GT(touch, kPi / 2);
  const double arc = kRho * (touch - kPi / 2);
  const double expected = 2.0 * (tangent + arc) + 2.0;
  const auto length = planner.Length(start, {20, 15});
  ASSERT_TRUE(length.has_value());
  EXPECT_NEAR(*length, expected, 1e-3 * expected);
}

TEST(ShortestPath, StraightWhenNothingIsInTheWay) {
  const Scenario s = WithObstacles(nlohmann::json::array());
  const ShortestPathPlanner planner(s, kRho);
  EXPECT_NEAR(*planner.Length({3, 4}, {23, 19}), 25.0, 1e-12);
}

TEST(ShortestPath, NarrowGapIsNotPassable) {
  // Two trees 0.4 m apart edge to edge: the 0.43 m disc cannot pass.
  auto trees = [](double r) {
    return nlohmann::json{{{"shape", "circle"},
                           {"center", {15, 14}},
                           {"radius", r},
                           {"height", 3},
                           {"class", "tree"}},
                          {{"shape", "circle"},
                           {"center", {15, 16}},
                           {"radius", r},
                           {"height", 3},
                           {"class", "tree"}}};
  };
  const Scenario narrow = WithObstacles(trees(0.8));
  const Scenario wide = WithObstacles(trees(0.7));
  const double through = 10.0;
  EXPECT_GT(*ShortestPathPlanner(narrow, kRho).Length({10, 15}, {20, 15}),
            through + 0.1);
  EXPECT_NEAR(*ShortestPathPlanner(wide, kRho).Length({10, 15}, {20, 15}),
              through, 1e-9);
}

TEST(ShortestPath, EnclosedGoalAndBlockedStartAreUnreachable) {
  // A closed room of four walls round (20, 20).
  const Scenario s = WithObstacles({{{"shape", "box"},
                                     {"center", {20, 17}},
                                     {"size", {6.5, 0.5}},
                                     {"height", 2},
                                     {"class", "wall"}},
                                    {{"shape", "box"},
                                     {"center", {20, 23}},
                                     {"size", {6.5, 0.5}},
                                     {"height", 2},
                                     {"class", "wall"}},
                                    {{"shape", "box"},
                                     {"center", {17, 20}},
                                     {"size", {0.5, 6.5}},
                                     {"height", 2},
                                     {"class", "wall"}},
                                    {{"shape", "box"},
                                     {"center", {23, 20}},
                                     {"size", {0.5, 6.5}},
                                     {"height", 2},
                                     {"class", "wall"}},
                                    {{"shape", "circle"},
                                     {"center", {5, 5}},
                                     {"radius", 1.0},
                                     {"height", 3},
                                     {"class", "tree"}}});
  const ShortestPathPlanner planner(s, kRho);
  EXPECT_FALSE(planner.Length({3, 25}, {20, 20}).has_value());
  EXPECT_FALSE(planner.Length({5, 5.5}, {25, 25}).has_value());
  EXPECT_TRUE(planner.Length({3, 25}, {25, 3}).has_value());
}

TEST(ShortestPath, NeverShorterThanTheLineAndSymmetric) {
  const Scenario s = LoadScenario(testing::SourcePath("scenarios/env4.json"));
  const ShortestPathPlanner planner(s, kRho);
  const Vector2d a(2.0, 2.0), b(27.5, 26.0);
  ASSERT_TRUE(planner.IsFree(a) && planner.IsFree(b));
  const auto ab = planner.Length(a, b);
  const auto ba = planner.Length(b, a);
  ASSERT_TRUE(ab && ba);
  EXPECT_GE(*ab, (b - a).norm());
  EXPECT_NEAR(*ab, *ba, 1e-9);
}

}  // namespace
}  // namespace povbench
