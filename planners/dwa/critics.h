#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/motion/arc.h"

namespace povbench::dwa {

// Trajectory critics in the style of Nav2's DWB: each scores one candidate
// trajectory and returns a raw value (larger is better); how a planner
// combines the values (DWA: each over its sum across the admissible
// candidates, weighted by the critic's scale) is the planner's own.

// A costmap as base_local_planner's critics read it, in the body frame
// (planners/navstack implements it on its local costmap).
class CostmapView {
 public:
  virtual ~CostmapView() = default;
  // base_local_planner's footprint cost: the largest cell cost (0..252)
  // under the footprint's outline and centre at `pose`, or negative when
  // the outline meets a lethal cell.
  virtual double FootprintCost(const motion::FootprintPose& pose) const = 0;
  // Cells from the global path / from the local goal on it, counted in
  // steps between 4-neighbours through cells that are not obstacles;
  // +inf when none leads there.
  virtual double PathDistance(double x, double y) const = 0;
  virtual double GoalDistance(double x, double y) const = 0;
};

// What a decision gives every critic alike, in the body frame. `path` is
// for critics to come (path alignment); `costmap` for the costmap critics
// below (null for planners without a costmap).
struct CriticContext {
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // m
  double v_max = 0.0;                              // m/s, the robot's
  const std::vector<Eigen::Vector2d>* path = nullptr;
  const CostmapView* costmap = nullptr;
};

// One candidate: the command held for the roll-out and what it sweeps.
struct Trajectory {
  double v = 0.0;      // m/s
  double omega = 0.0;  // rad/s
  // The arc's poses at t = k sim_dt, k = 1..steps (never empty).
  const std::vector<motion::FootprintPose>* poses = nullptr;
  double clearance = 0.0;  // m, least along the arc (capped)
};

using CriticFn = double (*)(const Trajectory&, const CriticContext&);

// A critic chosen by a planner: its name, its scale (weight) and scorer.
struct Critic {
  std::string name;
  double scale = 1.0;
  CriticFn score = nullptr;
};

// 1 - |e| / pi for the bearing error e of the goal from the arc's last
// pose: 1 facing the goal, 0 facing away.
double HeadingCritic(const Trajectory& t, const CriticContext& context);
// The clearance along the arc, m.
double ClearanceCritic(const Trajectory& t, const CriticContext& context);
// v / v_max (0 when v_max is 0).
double VelocityCritic(const Trajectory& t, const CriticContext& context);

// base_local_planner's critics (its TrajectoryPlanner's cost, term by
// term), on context.costmap, as negated costs so that larger stays better;
// -inf vetoes the trajectory, as base_local_planner rejects it. A planner
// sums them unscaled by any normalisation (navstack), unlike the DWA.
// -(path distance of the arc's last pose), in cells.
double PathDistanceCritic(const Trajectory& t, const CriticContext& context);
// -(distance of the arc's last pose from the local goal), in cells.
double GoalDistanceCritic(const Trajectory& t, const CriticContext& context);
// -(the largest footprint cost along the arc), -inf on a lethal cell.
double ObstacleCostCritic(const Trajectory& t, const CriticContext& context);

// The critics' names, in the order of their declaration: those any DWA may
// use (the DWA's `critics` parameter lists these).
const std::vector<std::string>& CriticNames();
// The costmap critics' names (path_distance, goal_distance, obstacle_cost):
// only for planners that fill CriticContext::costmap.
const std::vector<std::string>& CostmapCriticNames();
// The scorer of the critic `name` (of either list), or nullptr when none
// has that name.
CriticFn FindCritic(const std::string& name);

}  // namespace povbench::dwa
