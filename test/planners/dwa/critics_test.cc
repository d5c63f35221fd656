// The DWA's critics: their values against hand-worked ones, their table
// (names, factories, weights' parameters), and their lifecycle in a DWA
// decision (prepared once, scored per candidate, a negative score
// rejecting the candidate).
#include "planners/dwa/critics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planners/api/params.h"
#include "planners/dwa/dwa_core.h"
#include "planners/dwa/dwa_planner.h"
#include "planners/idwa/idwa_planner.h"
#include "planners/motion/obstacle_field.h"

namespace povbench::dwa {
namespace {

using motion::FootprintPose;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

// A straight arc at 1 m/s sampled at t = 1, 2 s: it ends at (2, 0) facing
// +x.
const std::vector<FootprintPose> kStraight = {{1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
// A quarter turn in place: it ends at the origin facing +y.
const std::vector<FootprintPose> kQuarterTurn = {{0.0, 0.0, kPi / 4},
                                                 {0.0, 0.0, kPi / 2}};

// The critic `name` from the table, prepared for `context`.
std::unique_ptr<DwaCritic> Prepared(const std::string& name,
                                    const CriticContext& context) {
  DwaConfig config;
  config.critics = name;
  DwaCritics critics = MakeCritics(config);
  critics.at(0)->Prepare(context);
  return std::move(critics[0]);
}

TEST(Critics, HeadingScoresTheBearingErrorAtTheArcsEnd) {
  const Trajectory straight{1.0, 0.0, &kStraight, 1.5};
  auto heading = [&](Eigen::Vector2d goal, const Trajectory& t) {
    return Prepared("heading", {goal, 1.0})->Score(t);
  };
  // Dead ahead of the end: error 0.
  EXPECT_DOUBLE_EQ(heading({5.0, 0.0}, straight), 1.0);
  // Square left of the end: error pi / 2.
  EXPECT_DOUBLE_EQ(heading({2.0, 3.0}, straight), 0.5);
  // Behind the end: error pi.
  EXPECT_NEAR(heading({-1.0, 0.0}, straight), 0.0, 1e-15);
  // Right of the end at 45 degrees.
  EXPECT_DOUBLE_EQ(heading({4.0, -2.0}, straight), 0.75);
  // Facing +y, the goal on +x is a quarter turn away on either arc.
  const Trajectory turn{0.0, kPi / 4, &kQuarterTurn, 1.5};
  EXPECT_DOUBLE_EQ(heading({1.0, 0.0}, turn), 0.5);
}

TEST(Critics, ClearanceAndVelocityAreTheTrajectorysOwn) {
  const Trajectory t{0.5, 0.2, &kStraight, 0.7};
  EXPECT_EQ(Prepared("clearance", {{}, 2.0})->Score(t), 0.7);
  EXPECT_EQ(Prepared("velocity", {{}, 2.0})->Score(t), 0.25);
  // No speed to scale by.
  EXPECT_EQ(Prepared("velocity", {{}, 0.0})->Score(t), 0.0);
}

// The one list: every row names its critic and the weight parameter that
// the `critics` parameter's doc promises (<name>_weight), and that
// parameter, declared from the row, sets the member the critic's scale is
// read from.
TEST(CriticTable, EveryCriticIsWeightedByItsNameWeight) {
  EXPECT_THAT(CriticNames(), ElementsAre("heading", "clearance", "velocity"));
  ASSERT_EQ(CriticTable().size(), 3u);
  const std::vector<ParamSpec> specs = DwaConfig::Table().Specs();
  double weight = 1.0;
  for (const DwaCriticRow& row : CriticTable()) {
    const std::string parameter = std::string(row.name) + "_weight";
    EXPECT_EQ(row.weight_parameter, parameter);
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](auto& s) {
      return s.name == parameter;
    });
    ASSERT_NE(spec, specs.end()) << parameter;
    EXPECT_EQ(spec->min_value, 0.0);
    EXPECT_EQ(spec->max_value, 100.0);
    weight += 1.0;
    const DwaConfig config = DwaConfig::Table().FromJson(
        {{parameter, weight}, {"critics", row.name}});
    EXPECT_EQ(config.*row.weight, weight);
    const DwaCritics critics = MakeCritics(config);
    ASSERT_EQ(critics.size(), 1u);
    EXPECT_EQ(critics[0]->name(), row.name);
    EXPECT_EQ(critics[0]->scale(), weight);
  }
}

TEST(CriticTable, IDwaAndDwaFullWeighTheSameCriticsTheirOwnWay) {
  // Their own defaults, through the same members.
  EXPECT_EQ(IdwaConfig{}.dwa.heading_weight, 0.2);
  EXPECT_EQ(DwaFullConfig{}.dwa.heading_weight, 0.35);
  const DwaCritics idwa = MakeCritics(IdwaConfig{}.dwa);
  const DwaCritics full = MakeCritics(DwaFullConfig{}.dwa);
  ASSERT_EQ(idwa.size(), 3u);
  ASSERT_EQ(full.size(), 3u);
  EXPECT_EQ(idwa[0]->scale(), 0.2);
  EXPECT_EQ(idwa[1]->scale(), 0.1);
  EXPECT_EQ(idwa[2]->scale(), 1.0);
  EXPECT_EQ(full[0]->scale(), 0.35);
  EXPECT_EQ(full[1]->scale(), 0.3);
  EXPECT_EQ(full[2]->scale(), 1.0);
}

TEST(CriticTable, PlannersChooseAndOrderThemByName) {
  DwaConfig config;
  config.critics = "velocity, heading";
  config.heading_weight = 0.4;
  config.velocity_weight = 2.0;
  const DwaCritics critics = MakeCritics(config);
  ASSERT_EQ(critics.size(), 2u);
  EXPECT_EQ(critics[0]->name(), "velocity");
  EXPECT_EQ(critics[0]->scale(), 2.0);
  EXPECT_EQ(critics[1]->name(), "heading");
  EXPECT_EQ(critics[1]->scale(), 0.4);
}

TEST(CriticTable, UnknownNamesAreRefusedWithTheKnownOnes) {
  DwaConfig config;
  config.critics = "heading,speed";
  try {
    MakeCritics(config);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.name(), "critics");
    EXPECT_THAT(e.problem(), HasSubstr("unknown critic \"speed\" (known: "
                                       "heading, clearance, velocity)"));
  }
  // The parameter's check says the same before any planner is made.
  try {
    DwaConfig::Table().FromJson({{"critics", "velocity,path_distance"}});
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.name(), "critics");
    EXPECT_THAT(e.problem(),
                HasSubstr("\"path_distance\" (known: heading, clearance, "
                          "velocity)"));
  }
}

// A critic that counts its calls, remembers the goal it was prepared
// with, and (when `veto_left`) scores arcs turning left -1.
class Spy final : public DwaCritic {
 public:
  struct Calls {
    int prepare = 0;
    int score = 0;
    Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  };
  Spy(Calls* calls, bool veto_left)
      : DwaCritic("spy", 1.0), calls_(calls), veto_left_(veto_left) {}
  void Prepare(const CriticContext& context) override {
    ++calls_->prepare;
    calls_->goal = context.goal;
  }
  double Score(const Trajectory& t) const override {
    ++calls_->score;
    return veto_left_ && t.omega > 0.0 ? -1.0 : 0.0;
  }

 private:
  Calls* calls_;
  bool veto_left_;
};

TEST(CriticLifecycle, PreparedOncePerDecisionAndScoredPerCandidate) {
  DwaConfig config;
  config.v_samples = 3;
  config.omega_samples = 5;
  DwaCritics critics = MakeCritics(config);
  Spy::Calls calls;
  critics.push_back(std::make_unique<Spy>(&calls, false));
  const motion::PointObstacleField none({Eigen::Vector2d(50, 50)});
  DwaDecision d =
      Decide(config, &critics, RobotSpec{}, 0.5, 0.0, 0.1, {4, 1}, 0.5, none);
  EXPECT_EQ(calls.prepare, 1);
  EXPECT_EQ(calls.score, 3 * 5);
  EXPECT_EQ(calls.goal, Eigen::Vector2d(4, 1));
  EXPECT_THAT(d.critic_names,
              ElementsAre("heading", "clearance", "velocity", "spy"));
  d = Decide(config, &critics, RobotSpec{}, 0.5, 0.0, 0.1, {3, 0}, 0.5, none);
  EXPECT_EQ(calls.prepare, 2);
  EXPECT_EQ(calls.score, 2 * 3 * 5);
  EXPECT_EQ(calls.goal, Eigen::Vector2d(3, 0));
  // At the goal nothing is scored: no critic is prepared.
  d = Decide(config, &critics, RobotSpec{}, 0.5, 0.0, 0.1, {0.2, 0}, 0.5, none);
  EXPECT_EQ(d.mode, "at_goal");
  EXPECT_EQ(calls.prepare, 2);
}

TEST(CriticLifecycle, ANegativeScoreRejectsTheCandidate) {
  // At 0.5 m/s the window holds v = 0.5 (one sample) and omega in
  // {-0.3, 0, 0.3}; goal (5, 2). Without the veto the left arc wins
  // (dwa_test.cc, ChoosesAmongThreeCandidates); vetoed, it is rejected and
  // left out of the sums, and the straight arc, which faces the goal
  // better than the right one, wins.
  DwaConfig config;
  config.v_samples = 1;
  config.omega_samples = 3;
  config.critics = "heading,velocity";
  config.heading_weight = 1.0;
  config.velocity_weight = 1.0;
  DwaCritics critics = MakeCritics(config);
  Spy::Calls calls;
  critics.push_back(std::make_unique<Spy>(&calls, true));
  const motion::PointObstacleField none({Eigen::Vector2d(50, 50)});
  RobotSpec robot;
  robot.v_max = 1.0;
  const DwaDecision d =
      Decide(config, &critics, robot, 0.5, 0.0, 0.1, {5, 2}, 0.5, none);
  ASSERT_EQ(d.candidates.size(), 3u);
  EXPECT_EQ(d.candidates[2].rejection, Rejection::kCritic);
  EXPECT_EQ(d.rejected_critic, 1);
  EXPECT_EQ(d.rejected_collision, 0);
  EXPECT_EQ(d.CriticValue(2, "spy"), -1.0);
  // By hand: the straight arc ends at (1, 0) facing +x, h0 = 1 -
  // atan2(2, 4) / pi; the right one (r = 5/3 m, 0.6 rad) ends at (r sin
  // 0.6, -r (1 - cos 0.6)) facing -0.6 rad. Velocity is alike on both
  // (each half of the sum), the spy's values are 0 (sum 0: no term).
  const double r = 0.5 / 0.3;
  const double right_x = r * std::sin(0.6);
  const double right_y = -r * (1 - std::cos(0.6));
  const double h0 = 1 - std::atan2(2.0, 4.0) / kPi;
  const double h1 =
      1 - std::abs(std::atan2(2 - right_y, 5 - right_x) + 0.6) / kPi;
  EXPECT_NEAR(d.candidates[0].score, h1 / (h0 + h1) + 0.5, 1e-9);
  EXPECT_NEAR(d.candidates[1].score, h0 / (h0 + h1) + 0.5, 1e-9);
  EXPECT_EQ(d.candidates[2].score, 0.0);
  EXPECT_EQ(d.best, 1);
  EXPECT_EQ(d.mode, "arc");
  PlannerTrace trace;
  TraceCandidates(config, d, &trace);
  EXPECT_EQ(trace.lines[2].name, "arc_rejected_critic");
  EXPECT_EQ(trace.scalars["rejected_critic"], 1.0);
}

TEST(CriticLifecycle, VelocityAloneDrivesTheFastestAdmissibleArc) {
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
