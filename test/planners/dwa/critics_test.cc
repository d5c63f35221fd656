#include "planners/dwa/critics.h"

#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planners/api/params.h"
#include "planners/dwa/dwa_core.h"
#include "planners/motion/obstacle_field.h"

namespace povbench::dwa {
namespace {

using motion::FootprintPose;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

// A straight arc at 1 m/s sampled at t = 1, 2 s: it ends at (2, 0) facing
// +x.
const std::vector<FootprintPose> kStraight = {{1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
// A quarter turn in place: it ends at the origin facing +y.
const std::vector<FootprintPose> kQuarterTurn = {{0.0, 0.0, kPi / 4},
                                                 {0.0, 0.0, kPi / 2}};

TEST(Critics, HeadingScoresTheBearingErrorAtTheArcsEnd) {
  const Trajectory straight{1.0, 0.0, &kStraight, 1.5};
  CriticContext context;
  context.goal = {5.0, 0.0};  // Dead ahead of the end: error 0.
  EXPECT_DOUBLE_EQ(HeadingCritic(straight, context), 1.0);
  context.goal = {2.0, 3.0};  // Square left of the end: error pi / 2.
  EXPECT_DOUBLE_EQ(HeadingCritic(straight, context), 0.5);
  context.goal = {-1.0, 0.0};  // Behind the end: error pi.
  EXPECT_NEAR(HeadingCritic(straight, context), 0.0, 1e-15);
  context.goal = {4.0, -2.0};  // Right of the end at 45 degrees.
  EXPECT_DOUBLE_EQ(HeadingCritic(straight, context), 0.75);
  // Facing +y, the goal on +x is a quarter turn away on either arc.
  const Trajectory turn{0.0, kPi / 4, &kQuarterTurn, 1.5};
  context.goal = {1.0, 0.0};
  EXPECT_DOUBLE_EQ(HeadingCritic(turn, context), 0.5);
}

TEST(Critics, ClearanceAndVelocityAreTheTrajectorysOwn) {
  const Trajectory t{0.5, 0.2, &kStraight, 0.7};
  CriticContext context;
  context.v_max = 2.0;
  EXPECT_EQ(ClearanceCritic(t, context), 0.7);
  EXPECT_EQ(VelocityCritic(t, context), 0.25);
  context.v_max = 0.0;  // No speed to scale by.
  EXPECT_EQ(VelocityCritic(t, context), 0.0);
}

TEST(Critics, AreFoundByName) {
  EXPECT_THAT(CriticNames(),
              ::testing::ElementsAre("heading", "clearance", "velocity"));
  EXPECT_EQ(FindCritic("heading"), &HeadingCritic);
  EXPECT_EQ(FindCritic("clearance"), &ClearanceCritic);
  EXPECT_EQ(FindCritic("velocity"), &VelocityCritic);
  EXPECT_EQ(FindCritic("path_distance"), nullptr);
}

TEST(Critics, PlannersChooseAndWeightThemByName) {
  DwaConfig config;
  config.critics = "velocity, heading";
  config.heading_weight = 0.4;
  config.velocity_weight = 2.0;
  const std::vector<Critic> critics = MakeCritics(config);
  ASSERT_EQ(critics.size(), 2u);
  EXPECT_EQ(critics[0].name, "velocity");
  EXPECT_EQ(critics[0].scale, 2.0);
  EXPECT_EQ(critics[1].name, "heading");
  EXPECT_EQ(critics[1].scale, 0.4);
  config.critics = "heading,speed";
  try {
    MakeCritics(config);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.name(), "critics");
    EXPECT_THAT(e.problem(), HasSubstr("unknown critic \"speed\" (known: "
                                       "heading, clearance, velocity)"));
  }
}

TEST(Critics, VelocityAloneDrivesTheFastestAdmissibleArc) {
  // From rest at 1 m/s^2 the window's v runs over [0, 0.1]: with only the
  // velocity critic the fastest sample wins whatever its heading.
  DwaConfig config;
  config.critics = "velocity";
  config.v_samples = 3;
  config.omega_samples = 3;
  const motion::PointObstacleField none({Eigen::Vector2d(50, 50)});
  const DwaDecision d =
      Decide(config, RobotSpec{}, 0.0, 0.0, 0.1, {0.0, 5.0}, 0.5, none);
  ASSERT_EQ(d.critic_names, std::vector<std::string>{"velocity"});
  ASSERT_GE(d.best, 0);
  EXPECT_DOUBLE_EQ(d.candidates[d.best].v, 0.1);
  EXPECT_DOUBLE_EQ(d.CriticValue(d.best, "velocity"), 0.1);
  EXPECT_THROW(d.CriticValue(0, "heading"), std::out_of_range);
}

}  // namespace
}  // namespace povbench::dwa
