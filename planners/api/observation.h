#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "world/geometry/pose2.h"
#include "world/geometry/robot_spec.h"
#include "world/geometry/shape.h"
#include "world/sensors/camera_model.h"
#include "world/sensors/laser_scan.h"

namespace povbench {

// What a planner sees at one control tick (docs/architecture.md). Images
// are filled only when the planner declares it needs them; they are views
// the harness owns for the duration of the call.
struct Observation {
  double time = 0.0;  // s since the episode began.
  double dt = 0.1;    // Control period, s.
  cv::Mat labels;     // CV_8U class ids.
  cv::Mat mask;       // CV_8U, 255 navigable, 0 not.
  cv::Mat depth;      // CV_32F metres along the optical axis, 0 = no return.
  const CameraModel* camera = nullptr;
  // The goal in the body frame, from (possibly noisy) odometry.
  Eigen::Vector2d goal_body = Eigen::Vector2d::Zero();
  double goal_tolerance = 0.5;
  // The robot's pose as odometry believes it: it begins at the start pose
  // in the arena's frame and integrates the measured motion (exact unless
  // the odometry is noisy). A map-building planner's odom frame, as
  // move_base's; the goal in the body frame comes from the same belief.
  Pose2 odometry;
  double v = 0.0;      // Measured forward velocity, m/s.
  double omega = 0.0;  // Measured yaw rate, rad/s.
  RobotSpec robot;
  // True obstacle geometry near the robot, in the body frame, for
  // reference planners only (the full-knowledge DWA); vision planners never
  // get it. Filled only for planners that declare `reference_obstacles`.
  const std::vector<Shape>* reference_obstacles = nullptr;
  // The laser scan of this tick; filled only for planners that declare
  // `laser`.
  const LaserScan* scan = nullptr;
};

// The command: forward velocity (m/s) and yaw rate (rad/s). The harness
// checks it is finite and within the robot's limits.
struct Action {
  double v = 0.0;
  double omega = 0.0;
};

}  // namespace povbench
