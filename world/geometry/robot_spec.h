#pragma once

#include <Eigen/Core>

namespace povbench {

// The robot's shape, limits and rates: what a scenario declares and what
// every planner may know (PlannerContext::robot, Observation::robot).
// Box2D-free, so that planners can include it.
struct RobotSpec {
  Eigen::Vector2d footprint{0.508, 0.430};  // Length (x) by width (y), m.
  double v_max = 1.0;                       // m/s, |v| <= v_max.
  double omega_max = 1.5;                   // rad/s.
  double a_max = 1.0;                       // m/s^2.
  double alpha_max = 3.0;                   // rad/s^2.
  double physics_rate = 100.0;              // Hz.
  double control_rate = 10.0;               // Hz.

  double InscribedRadius() const;
  double CircumscribedRadius() const;
};

}  // namespace povbench
