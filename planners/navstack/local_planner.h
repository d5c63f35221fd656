#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/api/observation.h"
#include "planners/motion/arc.h"
#include "planners/navstack/costmap.h"

namespace povbench::navstack {

// base_local_planner's TrajectoryPlanner with `dwa: true` (BARN's values
// by default; planners/navstack/README.md).
struct LocalPlannerSpec {
  double max_vel_x = 0.5;                 // m/s
  double min_vel_x = 0.1;                 // m/s
  double max_vel_theta = 1.57;            // rad/s
  double min_in_place_vel_theta = 0.314;  // rad/s
  double acc_lim_x = 10.0;                // m/s^2
  double acc_lim_theta = 20.0;            // rad/s^2
  double sim_time = 2.0;                  // s
  // Distance / angle between simulated poses (the step count is the larger
  // of the two quotients, base_local_planner's sim_granularity and
  // angular_sim_granularity); sim_dt > 0 instead fixes the step, s.
  double sim_granularity = 0.02;          // m
  double angular_sim_granularity = 0.02;  // rad
  double sim_dt = 0.0;                    // s, 0: the granularities
  int vx_samples = 6;
  int vtheta_samples = 20;
  double pdist_scale = 0.75;
  double gdist_scale = 1.0;
  double occdist_scale = 0.1;
  double escape_vel = -0.5;  // m/s, backwards when nothing else is valid
  // Travel that clears the in-place rotation flags, and travel or turn
  // that ends an escape (base_local_planner's oscillation_reset_dist,
  // escape_reset_dist, escape_reset_theta).
  double oscillation_reset_dist = 0.05;  // m
  double escape_reset_dist = 0.10;       // m
  double escape_reset_theta = 0.10;      // rad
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

// One local decision as base_local_planner's TrajectoryPlanner makes it:
// the global plan's part within the local costmap (pruned behind the
// robot) gives the path and goal distance maps; the (v, omega) samples of
// the dynamic window are rolled out for sim_time from the measured
// velocity (accelerating at the limits, Euler steps) and each costs
// pdist path_dist + gdist goal_dist + occdist occ_cost at its last pose,
// the least winning; a pose whose footprint outline meets a lethal cell
// rejects the trajectory, one where a distance map does not reach makes
// it impossible. Then in-place rotations, then backing up at escape_vel,
// which base_local_planner commands even when it would hit something.
class LocalPlanner {
 public:
  explicit LocalPlanner(const LocalPlannerSpec& spec);

  LocalDecision Decide(const Costmap& local, const Pose2& pose,
                       const std::vector<Eigen::Vector2d>& plan, double v,
                       double omega, double dt, const RobotSpec& robot);

  // Whether Decide keeps its arcs (only traces draw them: not keeping
  // them saves a tenth of its time).
  void RecordArcs(bool record) { record_arcs_ = record; }
  // The last decision's arcs in the body frame, for traces.
  const std::vector<std::vector<Eigen::Vector2d>>& arcs() const {
    return arcs_;
  }
  const std::vector<double>& arc_scores() const { return arc_scores_; }

 private:
  // After a valid decision: base_local_planner's guard against
  // oscillating in place (a rotation one way after one the other way marks
  // the first direction stuck, until the robot has moved
  // oscillation_reset_dist) and the end of an escape.
  void UpdateFlags(const Pose2& pose, const LocalDecision& d);

  LocalPlannerSpec spec_;
  bool record_arcs_ = true;
  bool rotating_negative_ = false, rotating_positive_ = false;
  bool stuck_negative_ = false, stuck_positive_ = false;
  bool escaping_ = false;
  Eigen::Vector2d rotated_at_ = Eigen::Vector2d::Zero();
  Pose2 escaped_at_;
  std::vector<int> path_distance_, goal_distance_;
  std::vector<std::vector<Eigen::Vector2d>> arcs_;
  std::vector<double> arc_scores_;
};

// The cells of `footprint` (length, width) centred at `pose`, filled:
// MapGrid's cells "within the robot", which its distances may cross
// whatever their cost. CV_8U, 255 inside.
cv::Mat RobotCells(const Costmap& map, const Pose2& pose,
                   const Eigen::Vector2d& footprint);

// Distances in 4-neighbour steps from the seed cells through cells below
// the inscribed cost or within `robot` (MapGrid's; a seed counts whatever
// its cost, as MapGrid's path cells do), -1 where unreachable.
void GridDistances(const Costmap& map,
                   const std::vector<Eigen::Vector2i>& seeds,
                   std::vector<int>* distance,
                   const cv::Mat& robot = cv::Mat());

// base_local_planner's footprint cost of the rectangle `footprint`
// (length, width) centred at `center` turned by `yaw`, in the map's frame:
// the largest cost on its outline (sampled every cell) and at its centre
// (the trajectory's occ_cost adds the centre cell), or -1 when the outline
// meets a lethal cell or leaves the map (CostmapModel::footprintCost
// checks the outline only: cells inside it, the centre's too, may be
// inscribed or lethal).
double FootprintCostAt(const Costmap& map, const Eigen::Vector2d& center,
                       double yaw, const Eigen::Vector2d& footprint);

}  // namespace povbench::navstack
