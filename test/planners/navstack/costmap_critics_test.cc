// nav-stack's critics against hand-counted cells, their table (names,
// factories, base_local_planner's scale parameters) and their lifecycle in
// the local planner (prepared once per decision; a refused pose rejecting
// the trajectory).
#include "planners/navstack/costmap_critics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planners/navstack/local_planner.h"
#include "planners/navstack/map_grid.h"
#include "planners/navstack/navstack_planner.h"

namespace povbench::navstack {
namespace {

using Eigen::Vector2d;
using Eigen::Vector2i;
using motion::FootprintPose;
using ::testing::ElementsAre;

// A 10 m costmap centred at the origin: cell (c, r) spans
// [-5 + 0.05 c, -5 + 0.05 (c + 1)) in x, likewise in y.
Costmap TenMetres() {
  return Costmap(CostmapSpec(), 10.0, Vector2d::Zero());
}

// Every critic of the table, in its order, prepared for a plan along y = 0
// from x = 0 to x = 2 (cells 100..140 of row 100; the local goal is the
// last) with the robot at the origin.
CostmapCritics PreparedCritics(const Costmap& map,
                               const LocalPlannerSpec& spec) {
  CostmapCritics critics = motion::MakeAllCritics(CostmapCriticTable(), spec);
  std::vector<Vector2i> plan;
  for (int c = 100; c <= 140; ++c) {
    plan.emplace_back(c, 100);
  }
  const cv::Mat robot = RobotCells(map, {0.0, 0.0, 0.0}, spec.footprint);
  const CostmapContext context{&map, &plan, Vector2d(2.025, 0.025), &robot};
  for (const auto& c : critics) {
    c->Prepare(context);
  }
  return critics;
}

TEST(CostmapCritics, DistancesAreTheLastPosesCellSteps) {
  const Costmap map = TenMetres();
  const CostmapCritics critics = PreparedCritics(map, LocalPlannerSpec());
  // (1.025, 0.525) is cell (120, 110): 10 rows from the plan, 20 columns
  // and 10 rows from the goal's cell (140, 100). The trajectory's score is
  // its last pose's.
  const std::vector<FootprintPose> poses = {{0.0, 0.0, 0.0},
                                            {1.025, 0.525, 0.0}};
  const motion::Trajectory t{0.5, 0.0, &poses};
  EXPECT_EQ(critics[0]->name(), "path_distance");
  EXPECT_EQ(critics[0]->Score(t), 10.0);
  EXPECT_EQ(critics[1]->name(), "goal_distance");
  EXPECT_EQ(critics[1]->Score(t), 30.0);
  // Nothing in the map: no cost anywhere.
  EXPECT_EQ(critics[2]->name(), "obstacle_cost");
  EXPECT_EQ(critics[2]->Score(t), 0.0);
  // Off the map the distances do not reach.
  const std::vector<FootprintPose> out = {{0.0, 0.0, 0.0}, {6.0, 0.0, 0.0}};
  EXPECT_EQ(critics[0]->Score({0.5, 0.0, &out}), kImpossible);
  EXPECT_EQ(critics[2]->Score({0.5, 0.0, &out}), kHits);
}

TEST(CostmapCritics, ObstacleCostIsTheLargestAlongAndHitsOnLethal) {
  Costmap map = TenMetres();
  map.SetObstacle(140, 100);  // x = 2.025.
  map.Inflate();
  // A footprint (0.62 m along x, 0.53 m along y) centred 0.55 m short of
  // the lethal cell has its front edge (x = 1.785, cell 135) 5 cells from
  // it, within the inscribed radius (0.265 m): its outline's worst is 253;
  // its centre cell is free.
  const CostmapCritics critics = PreparedCritics(map, LocalPlannerSpec());
  const FootprintPose near{1.475, 0.025, 0.0};
  EXPECT_EQ(critics[2]->ScorePose(near), kInscribedCost);
  const FootprintPose far{-2.0, 0.025, 0.0};
  EXPECT_EQ(critics[2]->ScorePose(far), 0.0);
  // The trajectory's: the greatest of its poses'.
  const std::vector<FootprintPose> poses = {far, near, far};
  EXPECT_EQ(critics[2]->Score({0.5, 0.0, &poses}), kInscribedCost);
  // Its front edge on the lethal cell (x = 2.025): a hit, and the
  // trajectory with it.
  const FootprintPose touching{1.715, 0.025, 0.0};
  EXPECT_EQ(critics[2]->ScorePose(touching), kHits);
  const std::vector<FootprintPose> hits = {far, touching, far};
  EXPECT_EQ(critics[2]->Score({0.5, 0.0, &hits}), kHits);
  // Centred on the lethal cell, the outline passes round it: only the
  // outline is checked (CostmapModel::footprintCost), so the pose costs the
  // centre's 254 and is not refused.
  const FootprintPose astride{2.025, 0.025, 0.0};
  EXPECT_EQ(critics[2]->ScorePose(astride), kLethalCost);
}

// The one list: base_local_planner's three costs, in its sum's order, each
// scaled by the parameter that sets its member.
TEST(CostmapCriticTable, EveryCriticIsScaledByItsParameter) {
  std::vector<std::string> names, parameters;
  for (const CostmapCriticRow& row : CostmapCriticTable()) {
    names.emplace_back(row.name);
    parameters.emplace_back(row.weight_parameter);
  }
  EXPECT_THAT(names,
              ElementsAre("path_distance", "goal_distance", "obstacle_cost"));
  EXPECT_THAT(parameters,
              ElementsAre("pdist_scale", "gdist_scale", "occdist_scale"));
  const NavStackConfig config = NavStackConfig::Table().FromJson(
      {{"pdist_scale", 0.5}, {"gdist_scale", 2.0}, {"occdist_scale", 0.25}});
  EXPECT_EQ(config.local.pdist_scale, 0.5);
  EXPECT_EQ(config.local.gdist_scale, 2.0);
  EXPECT_EQ(config.local.occdist_scale, 0.25);
  const CostmapCritics critics =
      motion::MakeAllCritics(CostmapCriticTable(), config.local);
  ASSERT_EQ(critics.size(), 3u);
  EXPECT_EQ(critics[0]->scale(), 0.5);
  EXPECT_EQ(critics[1]->scale(), 2.0);
  EXPECT_EQ(critics[2]->scale(), 0.25);
  // BARN's defaults.
  const CostmapCritics barn =
      motion::MakeAllCritics(CostmapCriticTable(), LocalPlannerSpec());
  EXPECT_EQ(barn[0]->scale(), 0.75);
  EXPECT_EQ(barn[1]->scale(), 1.0);
  EXPECT_EQ(barn[2]->scale(), 0.1);
}

// A pose critic that counts its preparations and refuses every pose turned
// left of +x (yaw > 0) with kHits; scale 0, so it adds nothing to a cost.
class LeftVeto final : public CostmapCritic {
 public:
  explicit LeftVeto(int* prepared)
      : CostmapCritic("left_veto", 0.0, motion::PoseFold::kLast),
        prepared_(prepared) {}
  void Prepare(const CostmapContext& /*context*/) override { ++*prepared_; }
  double ScorePose(const FootprintPose& pose) const override {
    return pose.yaw > 0.0 ? kHits : 0.0;
  }

 private:
  int* prepared_;
};

TEST(CostmapCriticLifecycle, PreparedOncePerDecisionARefusalRejects) {
  const Costmap map = TenMetres();
  const LocalPlannerSpec spec;
  CostmapCritics critics = motion::MakeAllCritics(CostmapCriticTable(), spec);
  int prepared = 0;
  critics.push_back(std::make_unique<LeftVeto>(&prepared));
  LocalPlanner planner(spec, std::move(critics));
  LocalPlanner plain(spec);
  RobotSpec robot;
  robot.v_max = 2.0;
  robot.omega_max = 4.0;
  const std::vector<Vector2d> plan = {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}};
  const Pose2 pose{0.0, 0.0, 0.0};
  const LocalDecision d =
      planner.Decide(map, pose, plan, 0.0, 0.0, 0.05, robot);
  EXPECT_EQ(prepared, 1);
  // From rest at 20 Hz the yaw rates span [-1, 1] in steps of 2 / 19:
  // forward, per speed, the straight arc and -1 + 2j / 19 for j = 0..18,
  // of which j = 10..18 turn left (9); in place -1 + 2i / 19 for i =
  // 0..19, of which i = 10..19 turn left (10). On an empty map all 140
  // are valid without the veto; with it, 6 x 9 + 10 = 64 fewer.
  const LocalDecision p = plain.Decide(map, pose, plan, 0.0, 0.0, 0.05, robot);
  EXPECT_EQ(p.candidates, 140);
  EXPECT_EQ(p.valid_candidates, 140);
  EXPECT_EQ(d.candidates, 140);
  EXPECT_EQ(d.valid_candidates, 140 - 64);
  EXPECT_LE(d.action.omega, 0.0);
  // A vetoed trajectory ends at its first left-turned pose, the second: its
  // arc holds the robot's pose and that one, and it has no score.
  int vetoed = 0;
  for (size_t i = 0; i < planner.arcs().size(); ++i) {
    if (std::isinf(planner.arc_scores()[i])) {
      ++vetoed;
      EXPECT_EQ(planner.arcs()[i].size(), 2u);
    }
  }
  EXPECT_EQ(vetoed, 64);
  // The veto's scale is 0: the valid trajectories cost what they cost
  // without it.
  EXPECT_EQ(d.cost, p.cost);
  planner.Decide(map, pose, plan, 0.0, 0.0, 0.05, robot);
  EXPECT_EQ(prepared, 2);
}

// At a pose where the obstacle critic refuses (kHits) and the distance
// critics too (kImpossible), the trajectory hits: base_local_planner tests
// the map's bounds and the footprint before the distances. A robot off its
// local map has every pose so: every sample hits, and it backs up (a
// trajectory that hits may still escape; an impossible one may not).
TEST(CostmapCriticLifecycle, APoseThatHitsAndIsImpossibleHits) {
  const Costmap map = TenMetres();
  LocalPlanner planner{LocalPlannerSpec()};
  RobotSpec robot;
  robot.v_max = 2.0;
  robot.omega_max = 4.0;
  const std::vector<Vector2d> plan = {{0.0, 0.0}, {1.0, 0.0}};
  const LocalDecision d =
      planner.Decide(map, {6.0, 0.0, 0.0}, plan, 0.0, 0.0, 0.05, robot);
  EXPECT_EQ(d.valid_candidates, 0);
  EXPECT_EQ(d.mode, "escape");
  EXPECT_DOUBLE_EQ(d.action.v, -0.5);
  EXPECT_EQ(d.cost, 1.0);  // An escape costs at least 1.
}

TEST(CostmapCriticLifecycle, TheLocalPlannerNeedsAGoalCritic) {
  CostmapCritics critics;
  int prepared = 0;
  critics.push_back(std::make_unique<LeftVeto>(&prepared));
  EXPECT_THROW(LocalPlanner(LocalPlannerSpec(), std::move(critics)),
               std::invalid_argument);
}

}  // namespace
}  // namespace povbench::navstack
