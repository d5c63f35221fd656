#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "world/geometry/shape.h"

namespace povbench::motion {

// The robot's footprint: a rectangle of half extents (hx, hy) about the
// body origin, at a pose (x, y, yaw) in the frame the obstacles are in.
// The yaw's cosine and sine are kept, as every distance needs them.
struct FootprintPose {
  FootprintPose() = default;
  FootprintPose(double x_in, double y_in, double yaw_in);
  // With the yaw's cosine and sine already known (they must be
  // std::cos(yaw_in) and std::sin(yaw_in)).
  FootprintPose(double x_in, double y_in, double yaw_in, double cos_in,
                double sin_in)
      : x(x_in), y(y_in), yaw(yaw_in), cos_yaw(cos_in), sin_yaw(sin_in) {}

  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;
};

// Distances from the footprint (grown by nothing) to obstacles; 0 when they
// touch or overlap.
double FootprintPointDistance(const FootprintPose& pose, double hx, double hy,
                              const Eigen::Vector2d& point);
// FootprintPointDistance where it is below `bound`, else some value not
// below it: std::min(bound, this) is exactly std::min(bound,
// FootprintPointDistance). Skips the slow hypot of a point off a corner
// when its distance along one axis alone reaches the bound.
double FootprintPointDistanceBelow(const FootprintPose& pose, double hx,
                                   double hy, const Eigen::Vector2d& point,
                                   double bound);
double FootprintCircleDistance(const FootprintPose& pose, double hx, double hy,
                               const Eigen::Vector2d& center, double radius);
// With a `bound`: the distance where it is below the bound, else some value
// not below it (std::min(bound, this) is std::min(bound, the distance)); it
// passes the edges that lie clearly beyond the bound.
double FootprintPolygonDistance(
    const FootprintPose& pose, double hx, double hy,
    const std::vector<Eigen::Vector2d>& polygon,
    double bound = std::numeric_limits<double>::infinity());
// The one of the two above that the shape's kind calls for.
double FootprintShapeDistance(
    const FootprintPose& pose, double hx, double hy, const Shape& shape,
    double bound = std::numeric_limits<double>::infinity());

}  // namespace povbench::motion
