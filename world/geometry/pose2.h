#pragma once

#include <Eigen/Core>

namespace povbench {

// A planar pose (x, y, yaw): the robot's, or a frame's. Box2D-free, so that
// shapes can be moved into a frame without the simulation.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Eigen::Vector2d xy() const { return {x, y}; }
  // A point given in this pose's frame, in the parent frame.
  Eigen::Vector2d Apply(const Eigen::Vector2d& local) const;
  // A point given in the parent frame, in this pose's frame.
  Eigen::Vector2d Inverse(const Eigen::Vector2d& world) const;
};

}  // namespace povbench
