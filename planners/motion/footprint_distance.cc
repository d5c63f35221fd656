#include "planners/motion/footprint_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

namespace povbench::motion {

using Eigen::Vector2d;

FootprintPose::FootprintPose(double x_in, double y_in, double yaw_in)
    : x(x_in),
      y(y_in),
      yaw(yaw_in),
      cos_yaw(std::cos(yaw_in)),
      sin_yaw(std::sin(yaw_in)) {}

namespace {

// A point in the footprint's own frame.
Vector2d ToFootprint(const FootprintPose& pose, const Vector2d& p) {
  const double c = pose.cos_yaw;
  const double s = pose.sin_yaw;
  const double dx = p.x() - pose.x;
  const double dy = p.y() - pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

// How far a point in the footprint's frame lies beyond the rectangle of
// half extents (hx, hy) along each axis (0 within its extent).
struct RectGaps {
  RectGaps(double hx, double hy, const Vector2d& local)
      : dx(std::max(std::abs(local.x()) - hx, 0.0)),
        dy(std::max(std::abs(local.y()) - hy, 0.0)) {}
  double dx;
  double dy;
};

double RectPointDistance(double hx, double hy, const Vector2d& local) {
  const auto [dx, dy] = RectGaps(hx, hy, local);
  // hypot(d, 0) is exactly d: most points lie beside or ahead of the
  // rectangle, and hypot is slow.
  if (dx == 0.0) {
    return dy;
  }
  if (dy == 0.0) {
    return dx;
  }
  return std::hypot(dx, dy);
}

double SegmentPointDistance(const Vector2d& a, const Vector2d& b,
                            const Vector2d& p) {
  const Vector2d ab = b - a;
  const double t = std::clamp(
      (p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

bool PointInConvex(std::span<const Vector2d> polygon, const Vector2d& p) {
  // Counter-clockwise polygon: p is inside when left of every edge.
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Vector2d e = polygon[(i + 1) % n] - polygon[i];
    const Vector2d d = p - polygon[i];
    if (e.x() * d.y() - e.y() * d.x() < 0.0) {
      return false;
    }
  }
  return true;
}

bool SegmentsCross(const Vector2d& a, const Vector2d& b, const Vector2d& c,
                   const Vector2d& d) {
  auto cross = [](const Vector2d& u, const Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  };
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

}  // namespace

double FootprintPointDistance(const FootprintPose& pose, double hx, double hy,
                              const Vector2d& point) {
  return RectPointDistance(hx, hy, ToFootprint(pose, point));
}

double FootprintPointDistanceBelow(const FootprintPose& pose, double hx,
                                   double hy, const Vector2d& point,
                                   double bound) {
  // hypot(dx, dy) >= max(dx, dy), rounding included (it is monotone and
  // exact on an axis).
  const auto [dx, dy] = RectGaps(hx, hy, ToFootprint(pose, point));
  if (std::max(dx, dy) >= bound) {
    return bound;
  }
  if (dx == 0.0 || dy == 0.0) {
    return std::max(dx, dy);  // What RectPointDistance returns there.
  }
  // sqrt(dx^2 + dy^2) is within 3 ulp of the true distance and hypot
  // within 1, so an estimate that far above the bound proves hypot is too.
  const double estimate = std::sqrt(dx * dx + dy * dy);
  if (estimate >= bound * (1.0 + 1e-15)) {
    return bound;
  }
  return std::hypot(dx, dy);
}

double FootprintCircleDistance(const FootprintPose& pose, double hx, double hy,
                               const Vector2d& center, double radius) {
  return std::max(0.0, FootprintPointDistance(pose, hx, hy, center) - radius);
}

double FootprintPolygonDistance(const FootprintPose& pose, double hx, double hy,
                                const std::vector<Vector2d>& polygon,
                                double bound) {
  // In the footprint's frame (on the stack for the usual few vertices:
  // this runs once per pose and polygon of every DWA arc).
  constexpr size_t kOnStack = 16;
  std::array<Vector2d, kOnStack> small;
  std::vector<Vector2d> large;
  if (polygon.size() > kOnStack) {
    large.resize(polygon.size());
  }
  const std::span<Vector2d> local =
      polygon.size() > kOnStack
          ? std::span<Vector2d>(large)
          : std::span<Vector2d>(small.data(), polygon.size());
  for (size_t i = 0; i < polygon.size(); ++i) {
    local[i] = ToFootprint(pose, polygon[i]);
  }
  // The rectangle's corners, CCW.
  const Vector2d rect[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  double best = std::numeric_limits<double>::infinity();
  // An edge whose box lies this far from the rectangle can neither cross
  // it nor come nearer than the bound: the margin covers the rounding of
  // the distances it would have given.
  const double far = bound * (1.0 + 1e-12) + 1e-300;
  const size_t n = local.size();
  for (size_t i = 0; i < n; ++i) {
    const Vector2d& a = local[i];
    const Vector2d& b = local[(i + 1) % n];
    if (std::abs(a.x()) <= hx && std::abs(a.y()) <= hy) {
      return 0.0;  // A vertex inside the rectangle.
    }
    const double gap_x =
        std::max(std::min(a.x(), b.x()) - hx, -hx - std::max(a.x(), b.x()));
    const double gap_y =
        std::max(std::min(a.y(), b.y()) - hy, -hy - std::max(a.y(), b.y()));
    if (std::max(gap_x, gap_y) >= far) {
      continue;
    }
    best = std::min(best, RectPointDistance(hx, hy, a));
    for (int k = 0; k < 4; ++k) {
      if (SegmentsCross(a, b, rect[k], rect[(k + 1) % 4])) {
        return 0.0;
      }
      best = std::min(best, SegmentPointDistance(a, b, rect[k]));
    }
  }
  if (PointInConvex(local, Vector2d::Zero())) {
    return 0.0;  // The rectangle inside the polygon.
  }
  return best;
}

double FootprintShapeDistance(const FootprintPose& pose, double hx, double hy,
                              const Shape& shape, double bound) {
  switch (shape.kind()) {
    case ShapeKind::kCircle:
      return FootprintCircleDistance(pose, hx, hy, shape.center(),
                                     shape.radius());
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      return FootprintPolygonDistance(pose, hx, hy, shape.outline(), bound);
  }
  return 0.0;  // Not reached: the switch is exhaustive.
}

}  // namespace povbench::motion
