#pragma once

#include <Eigen/Core>

#include "common/random.h"
#include "world/sim/world.h"

namespace povbench {

// How the planner learns where the goal is: from odometry, as the paper's
// robot did (an approximate goal pose). Exact by default; with noise, the
// believed pose integrates the measured motion with per-metre and per-
// radian error (a random walk that drifts), and the goal handed over may
// carry a constant offset.
struct OdometrySpec {
  double goal_offset_sigma = 0.0;  // m, one draw per episode.
  // Random-walk intensities: after L metres (or radians) the error per
  // axis has standard deviation d sqrt(L), whatever the step size.
  double drift_per_metre = 0.0;       // m per sqrt(m) driven, per axis.
  double yaw_drift_per_radian = 0.0;  // rad per sqrt(rad) turned.
  double yaw_drift_per_metre = 0.0;   // rad per sqrt(m) driven.

  bool exact() const {
    return goal_offset_sigma == 0.0 && drift_per_metre == 0.0 &&
           yaw_drift_per_radian == 0.0 && yaw_drift_per_metre == 0.0;
  }
};

class Odometry {
 public:
  Odometry(const OdometrySpec& spec, const Pose2& start,
           const Eigen::Vector2d& goal, Rng* rng);

  // Feeds the true pose after each physics step.
  void Update(const Pose2& truth);
  // The goal in the body frame as the robot believes it.
  Eigen::Vector2d GoalInBody() const;
  const Pose2& believed() const { return believed_; }

 private:
  OdometrySpec spec_;
  Rng* rng_;
  Pose2 last_truth_;
  Pose2 believed_;
  Eigen::Vector2d goal_;
};

}  // namespace povbench
