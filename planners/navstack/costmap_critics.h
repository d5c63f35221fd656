#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "planners/motion/trajectory_critic.h"
#include "planners/navstack/costmap.h"

namespace povbench::navstack {

struct LocalPlannerSpec;  // local_planner.h

// nav-stack's trajectory critics (the interface: planners/motion/
// trajectory_critic.h), base_local_planner's three costs as DWB's critics
// have them: each scores the poses of a roll-out (in the odom frame), the
// local planner folds them and weighs them by their scales, pdist_scale,
// gdist_scale and occdist_scale; the least sum wins (local_planner.h).

// What a local decision gives nav-stack's critics. `map` stays valid for
// the decision; the rest only during Prepare.
struct CostmapContext {
  const Costmap* map = nullptr;  // The local costmap.
  // The global plan's cells from the one nearest the robot on, while in
  // the map (MapGrid's path cells); the last is the local goal's.
  const std::vector<Eigen::Vector2i>* plan_cells = nullptr;
  Eigen::Vector2d local_goal = Eigen::Vector2d::Zero();
  // The cells under the robot's footprint, which distances may cross
  // (RobotCells in map_grid.h).
  const cv::Mat* robot_cells = nullptr;
};

// base_local_planner's two refusals of a pose, as critics score them.
constexpr double kHits = -1.0;  // The footprint meets a lethal cell.
// A pose where a distance map does not reach.
constexpr double kImpossible = -2.0;

using CostmapCritic = motion::PoseCritic<CostmapContext>;
using CostmapCritics = std::vector<std::unique_ptr<CostmapCritic>>;
using CostmapCriticRow = motion::CriticRow<LocalPlannerSpec, CostmapCritic>;

// MapGrid's distance at each pose, in 4-neighbour cell steps from seeds
// that Prepare chooses, kImpossible where it does not reach (or off the
// map); the trajectory's is its last pose's (DWB's MapGridCritic with
// aggregation "last").
class MapGridCritic : public CostmapCritic {
 public:
  MapGridCritic(std::string name, double scale)
      : CostmapCritic(std::move(name), scale, motion::PoseFold::kLast) {}

  double ScorePose(const motion::FootprintPose& pose) const final {
    return DistanceAt({pose.x, pose.y});
  }
  // The distance at `p`, or kImpossible.
  double DistanceAt(const Eigen::Vector2d& p) const;

 protected:
  // The distances from `seeds` over context.map, crossing the robot's
  // cells.
  void Measure(const CostmapContext& context,
               const std::vector<Eigen::Vector2i>& seeds);

 private:
  const Costmap* map_ = nullptr;
  std::vector<int> distance_;  // Cell i is element i; -1 unreachable.
};

// goal_dist: the distance from the local goal; the local planner also
// turns in place towards where it is least (local_planner.h), so it keeps
// this critic at hand.
class GoalDistanceCritic final : public MapGridCritic {
 public:
  using MapGridCritic::MapGridCritic;
  void Prepare(const CostmapContext& context) override;
};

// nav-stack's critics, the one list of them (costmap_critics.cc), in the
// order base_local_planner sums them:
//   path_distance (pdist_scale): path_dist, MapGrid's distance from the
//     global plan's cells;
//   goal_distance (gdist_scale): goal_dist, from the local goal (a
//     GoalDistanceCritic);
//   obstacle_cost (occdist_scale): occ_cost, the largest cost of the
//     footprint's outline and centre over the poses (FootprintCostAt),
//     kHits where the outline meets a lethal cell or leaves the map.
std::span<const CostmapCriticRow> CostmapCriticTable();

}  // namespace povbench::navstack
