#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/api/observation.h"
#include "planners/dwa/critics.h"
#include "planners/navstack/costmap.h"

namespace povbench::navstack {

// base_local_planner's TrajectoryPlanner with `dwa: true` (BARN's values
// by default; planners/navstack/README.md).
struct LocalPlannerSpec {
  double max_vel_x = 0.5;               // m/s
  double min_vel_x = 0.1;               // m/s
  double max_vel_theta = 1.57;          // rad/s
  double min_in_place_vel_theta = 0.4;  // rad/s
  double acc_lim_x = 10.0;              // m/s^2
  double acc_lim_theta = 20.0;          // rad/s^2
  double sim_time = 2.0;                // s
  double sim_dt = 0.05;                 // s between simulated poses
  int vx_samples = 6;
  int vtheta_samples = 20;
  double pdist_scale = 0.75;
  double gdist_scale = 1.0;
  double occdist_scale = 0.1;
  double escape_vel = -0.1;  // m/s, backwards when nothing else is valid
  // The padded footprint (BARN: 0.42 x 0.33 m and 0.1 m padding), m.
  Eigen::Vector2d footprint{0.62, 0.53};
};

struct LocalDecision {
  Action action;
  bool valid = false;  // False: no trajectory is valid, the robot stops.
  std::string mode;    // "forward", "rotate", "escape", "none"
  double cost = 0.0;   // base_local_planner's cost of the chosen one.
  int candidates = 0;
  int valid_candidates = 0;
  Eigen::Vector2d local_goal = Eigen::Vector2d::Zero();  // odom frame
};

// One local decision: the global plan's part within the local costmap
// (pruned behind the robot) gives the path and goal distance maps, the
// (v, omega) samples of the dynamic window are rolled out for sim_time,
// and each is costed pdist path_distance + gdist goal_distance + occdist
// obstacle_cost: the dwa critics path_distance, goal_distance and
// obstacle_cost summed without normalisation; the least cost wins. Then
// in-place rotations, then a slow escape backwards, as base_local_planner
// tries them.
class LocalPlanner {
 public:
  explicit LocalPlanner(const LocalPlannerSpec& spec);

  LocalDecision Decide(const Costmap& local, const Pose2& pose,
                       const std::vector<Eigen::Vector2d>& plan, double v,
                       double omega, double dt, const RobotSpec& robot);

  // The last decision's arcs in the body frame, for traces.
  const std::vector<std::vector<Eigen::Vector2d>>& arcs() const {
    return arcs_;
  }
  const std::vector<double>& arc_scores() const { return arc_scores_; }

 private:
  // base_local_planner's guard against oscillating in place: a rotation
  // one way after one the other way marks the first direction stuck, until
  // the robot has moved escape_reset_dist forward.
  void UpdateOscillationFlags(const Pose2& pose, const LocalDecision& d);

  LocalPlannerSpec spec_;
  std::vector<dwa::Critic> critics_;
  bool turning_negative_ = false, turning_positive_ = false;
  bool stuck_negative_ = false, stuck_positive_ = false;
  Eigen::Vector2d turned_at_ = Eigen::Vector2d::Zero();
  std::vector<int> path_distance_, goal_distance_;
  std::vector<std::vector<Eigen::Vector2d>> arcs_;
  std::vector<double> arc_scores_;
};

// Distances in 4-neighbour steps from the seed cells through cells below
// the inscribed cost (MapGrid's), -1 where unreachable.
void GridDistances(const Costmap& map,
                   const std::vector<Eigen::Vector2i>& seeds,
                   std::vector<int>* distance);

// base_local_planner's footprint cost of the rectangle `footprint`
// (length, width) centred at `center` turned by `yaw`, in the map's frame:
// the largest cost on its outline (sampled every cell) and at its
// centre, or -1 when the outline meets a lethal cell or leaves the map
// (CostmapModel::footprintCost: a polygon footprint's centre may be in
// inscribed cost).
double FootprintCostAt(const Costmap& map, const Eigen::Vector2d& center,
                       double yaw, const Eigen::Vector2d& footprint);

}  // namespace povbench::navstack
