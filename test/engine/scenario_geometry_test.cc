// A scenario's geometry in reports (engine/scenario_geometry.h): every
// shape kind keeps the keys reports have always had and gains the drawing
// its shape gives (Shape::Geometry), and the defaults that readers assume
// (common/scenario_geometry.h) are the scenario format's.
#include "engine/scenario_geometry.h"

#include <gtest/gtest.h>

#include "common/scenario_geometry.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using nlohmann::json;

TEST(ScenarioGeometryJson, EveryShapeKindIsDrawnFromDiscsOrPolygons) {
  const Scenario s =
      LoadScenario(testing::SourcePath("test/python/data/every_shape.json"));
  const json g = ScenarioGeometryJsonOf(s, {});
  const json& obstacles = g["obstacles"];
  ASSERT_EQ(obstacles.size(), 4u);
  // The circle: its centre and radius, one disc.
  EXPECT_EQ(obstacles[0]["shape"], "circle");
  EXPECT_EQ(obstacles[0]["draw"]["discs"], json::parse("[[4.0, 8.0, 0.6]]"));
  EXPECT_TRUE(obstacles[0]["draw"]["polygons"].empty());
  // The box: a polygon, as reports have always written it, drawn so.
  EXPECT_EQ(obstacles[1]["shape"], "polygon");
  EXPECT_EQ(obstacles[1]["points"].size(), 4u);
  EXPECT_EQ(obstacles[1]["draw"]["polygons"],
            json::array({obstacles[1]["points"]}));
  EXPECT_EQ(obstacles[1]["reference"], json::parse("[8.0, 4.0]"));
  // The polygon, counter-clockwise as read.
  EXPECT_EQ(obstacles[2]["shape"], "polygon");
  EXPECT_EQ(obstacles[2]["draw"]["polygons"],
            json::array({obstacles[2]["points"]}));
  EXPECT_TRUE(obstacles[2]["draw"]["discs"].empty());
  // The moving one: where its path starts, and its waypoints.
  EXPECT_EQ(obstacles[3]["reference"], json::parse("[3.0, 3.0]"));
  EXPECT_EQ(obstacles[3]["waypoints"], json::parse("[[3.0, 6.0], [5.0, 6.0]]"));
}

TEST(ScenarioGeometryJson, ReadersDefaultsAreTheScenarioFormats) {
  const Scenario s;
  const ScenarioGeometry g = ScenarioGeometryFromJson(json::object());
  EXPECT_EQ(g.arena, s.arena_size);
  EXPECT_EQ(g.ground, s.classes.Name(s.ground_class));
  EXPECT_EQ(g.goal_tolerance, s.episodes.goal_tolerance);
  EXPECT_EQ(g.walls, s.walls);
}

TEST(ScenarioGeometryJson, ReadsBackAsWritten) {
  const Scenario s =
      LoadScenario(testing::SourcePath("test/python/data/every_shape.json"));
  const json g = ScenarioGeometryJsonOf(s, {});
  EXPECT_EQ(ScenarioGeometryJson(ScenarioGeometryFromJson(g)), g);
}

}  // namespace
}  // namespace povbench
