#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/api/observation.h"
#include "planners/motion/footprint_distance.h"
#include "planners/navstack/costmap.h"
#include "planners/navstack/costmap_critics.h"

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
  // The critics' scales (costmap_critics.cc's table: path_distance,
  // goal_distance, obstacle_cost).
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

// One local decision as base_local_planner's TrajectoryPlanner makes it,
// built from nav-stack's critics (costmap_critics.h): the global plan's
// part within the local costmap (pruned behind the robot) prepares them
// (the path and goal distance maps); the (v, omega) samples of the dynamic
// window are rolled out for sim_time from the measured velocity
// (accelerating at the limits, Euler steps), every critic scoring each
// pose; the first pose a critic refuses ends the trajectory, which then
// costs the greatest refusal there (kHits: the footprint's outline meets a
// lethal cell, as base_local_planner checks the footprint first;
// kImpossible: a distance map does not reach). Otherwise it costs
// pdist path_dist + gdist goal_dist + occdist occ_cost (each critic's
// folded score times its scale, summed in the critics' order), the least
// winning. Then in-place rotations, then backing up at escape_vel, which
// base_local_planner commands even when it would hit something.
class LocalPlanner {
 public:
  // With nav-stack's critics, all of its table's.
  explicit LocalPlanner(const LocalPlannerSpec& spec);
  // With these critics, in this order (tests); one of them must be a
  // GoalDistanceCritic, which the in-place rotations look ahead with.
  LocalPlanner(const LocalPlannerSpec& spec, CostmapCritics critics);
  LocalPlanner(const LocalPlanner&) = delete;
  LocalPlanner& operator=(const LocalPlanner&) = delete;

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
  // The (v, omega) samples of the window at the controller period, as
  // createTrajectories with dwa: true bounds it.
  struct Samples {
    double v_lo, dv, w_lo, dw;
    int nv, nw;
  };
  // Where every roll-out of a decision starts.
  struct Start {
    const Costmap* map;
    Pose2 pose;
    double v, omega;
  };

  Samples WindowSamples(double v, double omega, double dt,
                        const RobotSpec& robot) const;
  // Prepares every critic for this decision; the local goal into *d.
  void PrepareCritics(const Costmap& local, const Pose2& pose,
                      const std::vector<Eigen::Vector2d>& plan,
                      LocalDecision* d);
  // For each speed the straight arc, then yaw rates from the window's
  // least; the strictly cheaper wins.
  void SampleForward(const Start& s, const Samples& w, LocalDecision* d);
  // In-place rotations towards where the goal distance is least.
  void SampleRotations(const Start& s, const Samples& w, LocalDecision* d);
  // Backing up at escape_vel when nothing is valid; false when even that
  // is impossible.
  bool Escape(const Start& s, const RobotSpec& robot, LocalDecision* d);
  // generateTrajectory of (cv, cw): its cost or its refusal; its last
  // pose checked into *end; counted (and its arc kept) into *d.
  double RollOut(const Start& s, double cv, double cw, Pose2* end,
                 LocalDecision* d);
  int Steps(double cv, double cw) const;
  // Every critic's score of `pose`, folded into scores_; the greatest
  // refusal, or 0 when none refuses.
  double ScorePose(const motion::FootprintPose& pose);
  // The critics' folded scores weighted by their scales, summed in order.
  double WeightedCost() const;
  // After a valid decision: base_local_planner's guard against
  // oscillating in place (a rotation one way after one the other way marks
  // the first direction stuck, until the robot has moved
  // oscillation_reset_dist) and the end of an escape.
  void UpdateFlags(const Pose2& pose, const LocalDecision& d);

  LocalPlannerSpec spec_;
  CostmapCritics critics_;
  const GoalDistanceCritic* goal_critic_;  // One of critics_.
  std::vector<double> scores_;             // Per critic, the roll-out's.
  bool record_arcs_ = true;
  bool rotating_negative_ = false, rotating_positive_ = false;
  bool stuck_negative_ = false, stuck_positive_ = false;
  bool escaping_ = false;
  Eigen::Vector2d rotated_at_ = Eigen::Vector2d::Zero();
  Pose2 escaped_at_;
  std::vector<Eigen::Vector2d> arc_;  // The roll-out's, when recorded.
  std::vector<std::vector<Eigen::Vector2d>> arcs_;
  std::vector<double> arc_scores_;
};

}  // namespace povbench::navstack
