#include "world/geometry/shape.h"

#include <algorithm>
#include <utility>

namespace povbench {

using Eigen::Vector2d;

Shape Shape::MakeCircle(const Vector2d& center, double radius) {
  Shape s;
  s.is_circle_ = true;
  s.center_ = center;
  s.radius_ = radius;
  return s;
}

Shape Shape::MakeBox(const Vector2d& center, const Vector2d& size, double yaw) {
  Shape s = MakePolygon(BoxCorners(center, size, yaw), center);
  s.is_box_ = true;
  return s;
}

Shape Shape::MakePolygon(Polygon outline) {
  Vector2d sum = Vector2d::Zero();
  for (const Vector2d& q : outline) {
    sum += q;
  }
  const Vector2d mean = sum / static_cast<double>(outline.size());
  return MakePolygon(std::move(outline), mean);
}

Shape Shape::MakePolygon(Polygon outline, const Vector2d& reference) {
  Shape s;
  s.is_circle_ = false;
  s.center_ = reference;
  s.outline_ = std::move(outline);
  return s;
}

double Shape::DistanceTo(const Vector2d& p) const {
  if (is_circle_) {
    return std::max(0.0, (p - center_).norm() - radius_);
  }
  return PointPolygonDistance(p, outline_);
}

double Shape::SegmentDistance(const Vector2d& a, const Vector2d& b) const {
  if (is_circle_) {
    return PointSegmentDistance(center_, a, b) - radius_;
  }
  return SegmentPolygonDistance(a, b, outline_);
}

bool Shape::Overlaps(const Polygon& convex) const {
  if (is_circle_) {
    return PointPolygonDistance(center_, convex) < radius_;
  }
  // Edges that meet, or the polygon wholly inside the convex one.
  bool overlap = false;
  for (size_t i = 0; i < convex.size() && !overlap; ++i) {
    overlap = SegmentPolygonDistance(convex[i], convex[(i + 1) % convex.size()],
                                     outline_) <= 0.0;
  }
  return overlap || PointInPolygon(outline_[0], convex);
}

double Shape::BoundingRadius() const {
  if (is_circle_) {
    return radius_;
  }
  double r = 0.0;
  for (const Vector2d& q : outline_) {
    r = std::max(r, (q - center_).norm());
  }
  return r;
}

Shape::Circle Shape::BoundingCircle() const {
  if (is_circle_) {
    return {center_, radius_};
  }
  Vector2d c = Vector2d::Zero();
  for (const Vector2d& p : outline_) {
    c += p;
  }
  c /= static_cast<double>(std::max<size_t>(1, outline_.size()));
  double r = 0.0;
  for (const Vector2d& p : outline_) {
    r = std::max(r, (p - c).norm());
  }
  return {c, r};
}

Polygon Shape::ExtentPoints() const {
  if (!is_circle_) {
    return outline_;
  }
  return {center_ + Vector2d(radius_, 0), center_ - Vector2d(radius_, 0),
          center_ + Vector2d(0, radius_), center_ - Vector2d(0, radius_)};
}

std::vector<Shape::Circle> Shape::CornerCircles(double margin) const {
  if (is_circle_) {
    return {{center_, radius_ + margin}};
  }
  std::vector<Circle> out;
  const Polygon& p = outline_;  // Counter-clockwise.
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const Vector2d& prev = p[(i + n - 1) % n];
    const Vector2d& next = p[(i + 1) % n];
    if (Cross(p[i] - prev, next - p[i]) > 0.0) {
      out.push_back({p[i], margin});
    }
  }
  return out;
}

std::vector<Polygon> Shape::ConvexPieces() const {
  if (is_circle_) {
    return {};
  }
  // Scenario polygons have always been triangulated, convex or not; keep
  // it so, since the number of fixtures shows in contact counts.
  return is_box_ ? std::vector<Polygon>{outline_} : Triangulate(outline_);
}

Shape Shape::InFrameOf(const Pose2& frame) const {
  Shape s = *this;
  s.center_ = frame.Inverse(center_);
  for (Vector2d& p : s.outline_) {
    p = frame.Inverse(p);
  }
  return s;
}

}  // namespace povbench
