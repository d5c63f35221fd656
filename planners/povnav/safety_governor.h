#pragma once

#include <vector>

#include <Eigen/Core>

#include "planners/api/observation.h"
#include "planners/motion/obstacle_field.h"
#include "world/sensors/camera_model.h"

namespace povbench::povnav {

// Where the visible navigable ground ends, as points in B: the ground point
// (through the calibration, no depth) of the lower edge of each column's
// first non-navigable pixel above the horizon; for a column closed at the
// bottom, the image's bottom edge (the obstacle is at least that near).
// Columns whose horizon lies beyond `max_range` are left out.
std::vector<Eigen::Vector2d> HorizonGroundPoints(const std::vector<int>& psi,
                                                 const CameraModel& camera,
                                                 double max_range);

// POVNav's safety governor (povbench's addition; the paper's visual servo
// says nothing of it): the servo's (v, omega) is rolled out as an arc for
// `horizon` seconds with the footprint (grown by `margin`) against the
// horizon's ground points; if the robot could not stop before touching
// one (Fox's braking test, as i-DWA applies it to its own arcs), v is cut
// in steps down to a turn in place, and to a stop when even that touches.
// The image path keeps the footprint clear row by row, but a unicycle
// turning onto it sweeps wider than the path; this keeps what the camera
// sees from being hit.
struct GovernorConfig {
  double horizon = 1.5;  // s
  double sim_dt = 0.1;   // s
  double margin = 0.05;  // m
};

struct GovernedAction {
  Action action;
  double scale = 1.0;  // The fraction of the servo's v kept.
  bool stopped = false;
};

GovernedAction GovernCommand(const Action& desired,
                             const motion::ObstacleField& obstacles,
                             const RobotSpec& robot, double control_dt,
                             const GovernorConfig& config);

}  // namespace povbench::povnav
