#pragma once

#include <memory>

#include "planners/api/observation.h"
#include "planners/api/params.h"
#include "planners/api/trace.h"
#include "world/sensors/camera_model.h"

namespace povbench {

// What a planner needs the harness to produce each tick, so that a planner
// that uses no image does not pay for the camera.
struct PlannerNeeds {
  bool labels = false;
  bool mask = false;
  bool depth = false;
  bool reference_obstacles = false;
  double reference_radius = 0.0;  // m, around the robot.
  bool laser = false;             // The 2-D laser scan (Observation::scan).

  bool camera() const { return labels || mask || depth; }
};

// What a planner knows when it is made: its camera and robot, and the
// control period.
struct PlannerContext {
  CameraModel camera;
  RobotSpec robot;
  double control_dt = 0.1;
};

// A local planner: one instance per episode, called once per control tick.
// Act() may throw; the harness ends the episode as planner_error and the
// run goes on.
class Planner {
 public:
  virtual ~Planner() = default;

  virtual PlannerNeeds needs() const = 0;
  // `trace` is null unless the harness records this tick.
  virtual Action Act(const Observation& observation, PlannerTrace* trace) = 0;
};

}  // namespace povbench
