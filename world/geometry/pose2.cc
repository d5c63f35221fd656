#include "world/geometry/pose2.h"

#include <cmath>

namespace povbench {

using Eigen::Vector2d;

Vector2d Pose2::Apply(const Vector2d& local) const {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
}

Vector2d Pose2::Inverse(const Vector2d& world) const {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const Vector2d d = world - xy();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

}  // namespace povbench
