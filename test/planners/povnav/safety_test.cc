// POVNav's safety governor and the point memory it uses, against
// hand-computed answers.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "planners/motion/obstacle_field.h"
#include "planners/motion/point_memory.h"
#include "planners/povnav/safety_governor.h"
#include "world/sensors/camera_model.h"

namespace povbench {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

TEST(PointMemory, CarriesPointsByTheArcDriven) {
  // 1 m straight on: a point 2 m ahead is 1 m ahead.
  const Vector2d ahead = motion::CarryPoint({2.0, 0.0}, 1.0, 0.0, 1.0);
  EXPECT_NEAR(ahead.x(), 1.0, 1e-12);
  EXPECT_NEAR(ahead.y(), 0.0, 1e-12);
  // A quarter turn left in place: what was ahead is on the right.
  const Vector2d right = motion::CarryPoint({1.0, 0.0}, 0.0, kPi / 2, 1.0);
  EXPECT_NEAR(right.x(), 0.0, 1e-12);
  EXPECT_NEAR(right.y(), -1.0, 1e-12);
  // A quarter circle of radius 2 to the left ends at (2, 2) facing +y: the
  // circle's centre (0, 2) is then 2 m to the left.
  const Vector2d centre = motion::CarryPoint({0.0, 2.0}, kPi, kPi / 2, 1.0);
  EXPECT_NEAR(centre.x(), 0.0, 1e-12);
  EXPECT_NEAR(centre.y(), 2.0, 1e-12);
}

TEST(PointMemory, KeepsWhatLeftTheViewAndForgetsTheRest) {
  const CameraModel camera{CameraSpec{}};
  motion::PointMemory memory(/*lifetime=*/1.0, /*range=*/2.0);
  // Seen now: 1.5 m ahead (in view), and 3 m ahead (beyond range).
  memory.Update(0.0, 0.0, 0.1, {{1.5, 0.0}, {3.0, 0.0}}, camera);
  EXPECT_TRUE(memory.OutOfView().empty());  // This frame's are not memory.
  // Still in view a tick later: the new frame describes it, so forgotten.
  memory.Update(0.0, 0.0, 0.1, {}, camera);
  EXPECT_TRUE(memory.OutOfView().empty());
  // Seen, then the robot turns 90 deg left in 0.1 s: the point is on the
  // right, out of the 69.4 deg view, 1.5 m away, and remembered there.
  memory.Update(0.0, 0.0, 0.1, {{1.5, 0.0}}, camera);
  memory.Update(0.0, kPi / 2 / 0.1, 0.1, {}, camera);
  ASSERT_EQ(memory.OutOfView().size(), 1u);
  EXPECT_NEAR(memory.OutOfView()[0].x(), 0.0, 1e-9);
  EXPECT_NEAR(memory.OutOfView()[0].y(), -1.5, 1e-9);
  // Backing 0.6 m leaves it sqrt(0.6^2 + 1.5^2) = 1.62 m away, kept; 0.9 m
  // more makes it 2.12 m, beyond the 2 m range, forgotten.
  memory.Update(-6.0, 0.0, 0.1, {}, camera);
  ASSERT_EQ(memory.OutOfView().size(), 1u);
  EXPECT_NEAR(memory.OutOfView()[0].x(), 0.6, 1e-9);
  memory.Update(-9.0, 0.0, 0.1, {}, camera);
  EXPECT_TRUE(memory.OutOfView().empty());
  // And a point beside the robot is forgotten after its lifetime.
  memory.Update(0.0, 0.0, 0.1, {{1.5, 0.0}}, camera);
  memory.Update(0.0, kPi / 2 / 0.1, 0.1, {}, camera);
  for (int k = 0; k < 8; ++k) {
    memory.Update(0.0, 0.0, 0.1, {}, camera);  // ages 0.2 .. 0.9 s
  }
  EXPECT_EQ(memory.OutOfView().size(), 1u);
  memory.Update(0.0, 0.0, 0.1, {}, camera);  // 1.0 s: still
  memory.Update(0.0, 0.0, 0.1, {}, camera);  // 1.1 s: gone
  EXPECT_TRUE(memory.OutOfView().empty());
}

TEST(SafetyGovernor, CutsSpeedThenCreepsThenTurnsAway) {
  const RobotSpec robot;  // 0.508 x 0.43 m, 1 m/s, 1 m/s^2, 3 rad/s^2.
  const povnav::GovernorConfig config;  // 1.5 s at 0.1 s, 0.05 m margin.
  // With the margin the footprint's half extents are 0.304 x 0.265 m.
  const motion::PointObstacleField none(std::vector<Vector2d>{{20.0, 20.0}});
  const auto free = povnav::GovernCommand({1.0, 0.3}, none, robot, 0.1, config);
  EXPECT_EQ(free.scale, 1.0);
  EXPECT_EQ(free.action.v, 1.0);
  EXPECT_EQ(free.action.omega, 0.3);
  // A point 0.9 m ahead. At 1 m/s the front touches it at t >= 0.596 s, so
  // the first pose in contact is t = 0.6 and 0.5 s are clear: braking
  // needs 0.1 + 1/2 = 0.6 m > 0.5 m. At 0.75 m/s contact is at t = 0.8,
  // 0.7 s clear (0.525 m) against 0.075 + 0.28 = 0.356 m needed.
  const motion::PointObstacleField ahead(std::vector<Vector2d>{{0.9, 0.0}});
  const auto cut = povnav::GovernCommand({1.0, 0.0}, ahead, robot, 0.1, config);
  EXPECT_EQ(cut.scale, 0.75);
  EXPECT_EQ(cut.action.v, 0.75);
  EXPECT_FALSE(cut.stopped);
  // A point 0.005 m off the left side, at x = 0. Turning left in place at
  // 1.5 rad/s brings it inside the box once 0.27 cos(a) <= 0.265, at
  // a >= 0.193 rad, t >= 0.129 s: 0.1 s clear, and stopping the turn needs
  // 0.15 + 1.5^2 / 6 = 0.525 rad > 0.15. Creeping straight at 0.25 m/s it
  // stays 0.005 m off the side throughout.
  const motion::PointObstacleField beside(std::vector<Vector2d>{{0.0, 0.27}});
  const auto creep =
      povnav::GovernCommand({0.0, 1.5}, beside, robot, 0.1, config);
  EXPECT_FALSE(creep.stopped);
  EXPECT_EQ(creep.action.v, 0.25);
  EXPECT_EQ(creep.action.omega, 0.0);
  // Wedged: a point by the left front corner, (0.2, 0.27), and one 0.056 m
  // ahead of the front, (0.36, 0). Turning left at 0.5 rad/s puts the first
  // inside the box at the first step (0.05 rad: y' = 0.27 cos - 0.2 sin =
  // 0.2597); creeping at 0.25 m/s touches the second at t >= 0.224 s, 0.2 s
  // clear, 0.05 m, short of the 0.025 + 0.031 m needed to stop. Turning
  // right swings the corner off the first (inside only after 1.30 rad) and
  // reaches the second after 0.565 rad, 1.2 s: 1.1 s clear, 0.55 rad
  // against 0.05 + 0.25/6 = 0.092 rad to stop. That is the way out.
  const motion::PointObstacleField wedged(
      std::vector<Vector2d>{{0.2, 0.27}, {0.36, 0.0}});
  const auto away =
      povnav::GovernCommand({0.0, 0.5}, wedged, robot, 0.1, config);
  EXPECT_FALSE(away.stopped);
  EXPECT_EQ(away.action.v, 0.0);
  EXPECT_EQ(away.action.omega, -0.5);
  // Its mirror image on the right as well: no way out, stop.
  const motion::PointObstacleField boxed(
      std::vector<Vector2d>{{0.2, 0.27}, {0.36, 0.0}, {0.2, -0.27}});
  const auto stop =
      povnav::GovernCommand({0.0, 0.5}, boxed, robot, 0.1, config);
  EXPECT_TRUE(stop.stopped);
  EXPECT_EQ(stop.action.v, 0.0);
  EXPECT_EQ(stop.action.omega, 0.0);
}

}  // namespace
}  // namespace povbench
