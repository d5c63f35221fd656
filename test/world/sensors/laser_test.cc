// The laser against hand geometry: a robot at (5, 15) facing +x in a
// 30 x 30 m walled arena, the sensor 0.12 m ahead of it at (5.12, 15); every
// expected range below is worked out from that by hand.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test/test_support.h"
#include "world/sensors/laser_scanner.h"
#include "world/sim/world.h"

namespace povbench {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSensorX = 5.12;

// 541 beams over 270 degrees: 0.5 degree steps, beam 270 straight ahead.
LaserSpec HalfDegreeSpec() {
  LaserSpec spec;
  spec.beams = 541;
  return spec;
}

LaserScan ScanOf(const nlohmann::json& scenario_json, const LaserSpec& spec,
                 uint64_t seed = 1) {
  const Scenario scenario = testing::ScenarioFromJson(scenario_json.dump());
  const World world(scenario, {5.0, 15.0, 0.0});
  LaserScanner scanner(spec);
  Rng rng(seed);
  LaserScan scan;
  scanner.Scan(world, &rng, &scan);
  return scan;
}

nlohmann::json WithObstacle(nlohmann::json obstacle) {
  nlohmann::json j = testing::EmptyArena();
  j["obstacles"] = nlohmann::json::array({obstacle});
  return j;
}

TEST(LaserTest, JackalDefaults) {
  const LaserSpec spec;
  EXPECT_EQ(spec.beams, 720);
  EXPECT_NEAR(spec.angle(0), -0.75 * kPi, 1e-12);
  EXPECT_NEAR(spec.angle(719), 0.75 * kPi, 1e-12);
}

TEST(LaserTest, WallsOfAnEmptyArena) {
  const LaserScan scan = ScanOf(testing::EmptyArena(), HalfDegreeSpec());
  ASSERT_EQ(scan.ranges.size(), 541u);
  // Straight ahead: the wall's face at x = 30.
  EXPECT_NEAR(scan.ranges[270], 30.0 - kSensorX, 1e-4);
  // 20 degrees left: still that wall, along a slanted beam.
  EXPECT_NEAR(scan.ranges[310], (30.0 - kSensorX) / std::cos(20 * kPi / 180),
              1e-3);
  // 90 degrees left: the wall at y = 30.
  EXPECT_NEAR(scan.ranges[450], 15.0, 1e-4);
  // 135 degrees right (the last beam on that side): the wall at x = 0,
  // 5.12 m behind, met after 5.12 / cos(45 degrees) (before y = 0).
  EXPECT_NEAR(scan.ranges[0], kSensorX / std::cos(kPi / 4), 1e-3);
}

TEST(LaserTest, NearestSurfaceOfACircle) {
  const LaserScan scan = ScanOf(WithObstacle({{"shape", "circle"},
                                              {"center", {8.0, 15.0}},
                                              {"radius", 0.5},
                                              {"height", 1.0},
                                              {"class", "tree"}}),
                                HalfDegreeSpec());
  const double d = 8.0 - kSensorX;
  EXPECT_NEAR(scan.ranges[270], d - 0.5, 1e-4);
  // 5 degrees off: the chord's near end, d cos a - sqrt(r^2 - d^2 sin^2 a).
  const double a = 5 * kPi / 180;
  const double expected =
      d * std::cos(a) - std::sqrt(0.25 - d * d * std::sin(a) * std::sin(a));
  EXPECT_NEAR(scan.ranges[280], expected, 1e-4);
  EXPECT_NEAR(scan.ranges[260], expected, 1e-4);
  // Past the tangent, asin(0.5 / 2.88) = 10 degrees: the far wall again.
  EXPECT_GT(scan.ranges[292], 20.0);
}

TEST(LaserTest, FaceOfABox) {
  const LaserScan scan = ScanOf(WithObstacle({{"shape", "box"},
                                              {"center", {7.5, 15.0}},
                                              {"size", {1.0, 4.0}},
                                              {"height", 1.0},
                                              {"class", "rock"}}),
                                HalfDegreeSpec());
  EXPECT_NEAR(scan.ranges[270], 7.0 - kSensorX, 1e-3);
  // 30 degrees right: the face x = 7 at 1.88 / cos 30 (within its 2 m).
  EXPECT_NEAR(scan.ranges[210], (7.0 - kSensorX) / std::cos(kPi / 6), 1e-3);
}

TEST(LaserTest, ObstaclesBelowTheMountAndBeyondRangeAreNotSeen) {
  nlohmann::json low = {{"shape", "circle"},
                        {"center", {8.0, 15.0}},
                        {"radius", 0.5},
                        {"height", 0.1},
                        {"class", "rock"}};
  EXPECT_GT(ScanOf(WithObstacle(low), HalfDegreeSpec()).ranges[270], 20.0);
  LaserSpec short_range = HalfDegreeSpec();
  short_range.range_max = 10.0;
  const LaserScan scan = ScanOf(testing::EmptyArena(), short_range);
  EXPECT_TRUE(std::isinf(scan.ranges[270]));
  // The wall at y = 30, 15 m to the left, is beyond 10 m too.
  EXPECT_TRUE(std::isinf(scan.ranges[450]));
}

TEST(LaserTest, NoiseAndDropoutsComeFromTheStream) {
  LaserSpec noisy = HalfDegreeSpec();
  noisy.range_noise = 0.05;
  const LaserScan a = ScanOf(testing::EmptyArena(), noisy, 7);
  const LaserScan b = ScanOf(testing::EmptyArena(), noisy, 7);
  const LaserScan c = ScanOf(testing::EmptyArena(), noisy, 8);
  EXPECT_EQ(a.ranges, b.ranges);
  EXPECT_NE(a.ranges, c.ranges);
  // The ahead beam's error is one N(0, 0.05) draw: within 5 sigma.
  EXPECT_NEAR(a.ranges[270], 30.0 - kSensorX, 0.25);
  EXPECT_NE(a.ranges[270], static_cast<float>(30.0 - kSensorX));
  LaserSpec dead = HalfDegreeSpec();
  dead.dropout = 1.0;
  for (float r : ScanOf(testing::EmptyArena(), dead).ranges) {
    EXPECT_TRUE(std::isnan(r));
  }
}

TEST(LaserTest, ScenarioKeyIsRead) {
  nlohmann::json j = testing::EmptyArena();
  j["laser"] = {{"beams", 181}, {"fov_deg", 180}, {"range_noise", 0.01}};
  const Scenario s = testing::ScenarioFromJson(j.dump());
  EXPECT_EQ(s.laser.beams, 181);
  EXPECT_DOUBLE_EQ(s.laser.fov_deg, 180.0);
  EXPECT_DOUBLE_EQ(s.laser.range_noise, 0.01);
  EXPECT_DOUBLE_EQ(s.laser.range_max, 30.0);
  j["laser"] = {{"dropout", 1.5}};
  EXPECT_THROW(testing::ScenarioFromJson(j.dump()), InputError);
  j["laser"] = {{"range", 3}};
  EXPECT_THROW(testing::ScenarioFromJson(j.dump()), InputError);
}

}  // namespace
}  // namespace povbench
