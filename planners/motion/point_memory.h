#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "world/sensors/camera_model.h"

namespace povbench::motion {

// A short memory of obstacle points in the body frame, carried along by the
// measured motion. A camera forgets an obstacle the moment it leaves the
// field of view, yet the robot still has to turn past it: a tree the robot
// is skirting is beside it, out of view, exactly when the robot turns round
// it. The memory keeps such points for `lifetime` seconds while they stay
// within `range` of the robot and out of the image (in view, the current
// frame says where the obstacles are, so the memory defers to it: a moving
// obstacle that left is not remembered where it was). Points are thinned
// to one per 2 cm square.
class PointMemory {
 public:
  PointMemory(double lifetime, double range)
      : lifetime_(lifetime), range_(range) {}

  // Moves the remembered points by one control period `dt` at the measured
  // (v, omega), forgets the expired, far and now visible ones, and adds
  // `seen` (this frame's points).
  void Update(double v, double omega, double dt,
              const std::vector<Eigen::Vector2d>& seen,
              const CameraModel& camera);

  // The remembered points out of view (not including this frame's).
  std::vector<Eigen::Vector2d> OutOfView() const;
  // The same, appended to `points` (this frame's, for an obstacle field).
  void AppendOutOfView(std::vector<Eigen::Vector2d>* points) const;

  void Clear() { points_.clear(); }

 private:
  struct Remembered {
    Eigen::Vector2d p;
    double age = 0.0;
  };
  static constexpr double kCell = 0.02;  // m
  double lifetime_;
  double range_;
  std::vector<Remembered> points_;     // Oldest first.
  std::unordered_set<int64_t> cells_;  // Scratch for the thinning.
};

// A body-frame point after the body moved for `dt` at (v, omega): the
// point's coordinates in the new body frame.
Eigen::Vector2d CarryPoint(const Eigen::Vector2d& p, double v, double omega,
                           double dt);

}  // namespace povbench::motion
