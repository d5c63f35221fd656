// The typed scenario geometry of reports (common/scenario_geometry.h):
// the defaults of a scenario without keys, a round trip, and the drawing
// that reports written before `draw` get from their kind's keys.
#include "common/scenario_geometry.h"

#include <gtest/gtest.h>

namespace povbench {
namespace {

using nlohmann::json;

TEST(ScenarioGeometry, MissingKeysTakeTheScenarioFormatsDefaults) {
  const ScenarioGeometry g = ScenarioGeometryFromJson(json::object());
  EXPECT_EQ(g.arena, Eigen::Vector2d(30.0, 30.0));
  EXPECT_TRUE(g.walls);
  EXPECT_EQ(g.ground, "grass");
  EXPECT_DOUBLE_EQ(g.goal_tolerance, 0.5);
  EXPECT_TRUE(g.obstacles.empty());
  EXPECT_TRUE(g.regions.empty());
  EXPECT_TRUE(g.pairs.empty());
}

ScenarioGeometry EveryPart() {
  ScenarioGeometry g;
  g.arena = {12.0, 8.5};
  g.walls = false;
  g.ground = "snow";
  g.navigable = {"snow", "road"};
  g.goal_tolerance = 1.0;
  g.regions.push_back({"road", {{0, 0}, {2, 0}, {2, 8.5}}});
  ObstacleGeometry circle{"tree", 4.0, {}, {3, 4}, std::nullopt};
  circle.shape.shape = "circle";
  circle.shape.center = Eigen::Vector2d(3, 4);
  circle.shape.radius = 0.25;
  circle.shape.draw.discs.push_back({{3, 4}, 0.25});
  ObstacleGeometry moving{"car", 1.5, {}, {6, 1}, PointList{{6, 7}, {9, 7}}};
  moving.shape.shape = "polygon";
  moving.shape.points = PointList{{5, 0}, {7, 0}, {7, 2}, {5, 2}};
  moving.shape.draw.polygons.push_back(*moving.shape.points);
  // A shape drawn from both: say, a capsule.
  ObstacleGeometry both{"rock", 0.5, {}, {10, 5}, std::nullopt};
  both.shape.shape = "capsule";
  both.shape.draw.discs = {{{9.5, 5}, 0.2}, {{10.5, 5}, 0.2}};
  both.shape.draw.polygons.push_back({{9.5, 4.8}, {10.5, 4.8}, {10.5, 5.2}});
  g.obstacles = {circle, moving, both};
  g.pairs.push_back({3, {1, 2, 0.5}, {11, 7}, 12.25});
  return g;
}

TEST(ScenarioGeometry, ReadsBackWhatItWrites) {
  const json written = ScenarioGeometryJson(EveryPart());
  const json again = ScenarioGeometryJson(ScenarioGeometryFromJson(written));
  EXPECT_EQ(again, written);
  // The keys outside tools read, as before `draw`.
  const json& circle = written["obstacles"][0];
  EXPECT_EQ(circle["shape"], "circle");
  EXPECT_EQ(circle["center"], json::array({3.0, 4.0}));
  EXPECT_EQ(circle["radius"], 0.25);
  EXPECT_FALSE(circle.contains("points"));
  EXPECT_FALSE(circle.contains("waypoints"));
  EXPECT_EQ(circle["draw"]["discs"], json::parse("[[3.0, 4.0, 0.25]]"));
  EXPECT_EQ(written["obstacles"][1]["waypoints"],
            json::parse("[[6.0, 7.0], [9.0, 7.0]]"));
  EXPECT_EQ(written["pairs"][0]["start"], json::parse("[1.0, 2.0, 0.5]"));
}

TEST(ScenarioGeometry, OldReportsGetTheirDrawingFromTheirKindsKeys) {
  const json old = json::parse(R"({
    "obstacles": [
      {"class": "tree", "height": 4, "shape": "circle",
       "center": [3, 4], "radius": 0.5},
      {"class": "rock", "height": 1, "shape": "polygon",
       "points": [[5, 0], [7, 0], [7, 2]], "waypoints": [[1, 1]]}]})");
  const ScenarioGeometry g = ScenarioGeometryFromJson(old);
  ASSERT_EQ(g.obstacles.size(), 2u);
  ASSERT_EQ(g.obstacles[0].shape.draw.discs.size(), 1u);
  EXPECT_EQ(g.obstacles[0].shape.draw.discs[0].center, Eigen::Vector2d(3, 4));
  EXPECT_DOUBLE_EQ(g.obstacles[0].shape.draw.discs[0].radius, 0.5);
  EXPECT_TRUE(g.obstacles[0].shape.draw.polygons.empty());
  EXPECT_EQ(g.obstacles[0].reference, Eigen::Vector2d(3, 4));
  ASSERT_EQ(g.obstacles[1].shape.draw.polygons.size(), 1u);
  EXPECT_EQ(g.obstacles[1].shape.draw.polygons[0].size(), 3u);
  EXPECT_TRUE(g.obstacles[1].shape.draw.discs.empty());
  ASSERT_TRUE(g.obstacles[1].waypoints.has_value());
  EXPECT_EQ(g.obstacles[1].waypoints->size(), 1u);
}

TEST(ScenarioGeometry, AValueOfTheWrongTypeThrows) {
  EXPECT_THROW(ScenarioGeometryFromJson(json::parse(R"({"arena": "big"})")),
               json::exception);
  EXPECT_THROW(
      ScenarioGeometryFromJson(json::parse(R"({"goal_tolerance": "near"})")),
      json::exception);
}

}  // namespace
}  // namespace povbench
