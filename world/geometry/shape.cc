#include "world/geometry/shape.h"

#include <algorithm>
#include <utility>

namespace povbench {

using Eigen::Vector2d;

Shape Shape::MakeCircle(const Vector2d& center, double radius) {
  Shape s;
  s.kind_ = ShapeKind::kCircle;
  s.center_ = center;
  s.radius_ = radius;
  return s;
}

Shape Shape::MakeBox(const Vector2d& center, const Vector2d& size, double yaw) {
  Shape s = MakePolygon(BoxCorners(center, size, yaw), center);
  s.kind_ = ShapeKind::kBox;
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
  s.kind_ = ShapeKind::kPolygon;
  s.center_ = reference;
  s.outline_ = std::move(outline);
  return s;
}

double Shape::DistanceTo(const Vector2d& p) const {
  switch (kind_) {
    case ShapeKind::kCircle:
      return std::max(0.0, (p - center_).norm() - radius_);
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      return PointPolygonDistance(p, outline_);
  }
  return 0.0;  // Not reached: the switch is exhaustive.
}

double Shape::SegmentDistance(const Vector2d& a, const Vector2d& b) const {
  switch (kind_) {
    case ShapeKind::kCircle:
      return PointSegmentDistance(center_, a, b) - radius_;
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      return SegmentPolygonDistance(a, b, outline_);
  }
  return 0.0;
}

namespace {

// Edges that meet, or `outline` wholly inside the convex polygon.
bool PolygonOverlaps(const Polygon& outline, const Polygon& convex) {
  bool overlap = false;
  for (size_t i = 0; i < convex.size() && !overlap; ++i) {
    overlap = SegmentPolygonDistance(convex[i], convex[(i + 1) % convex.size()],
                                     outline) <= 0.0;
  }
  return overlap || PointInPolygon(outline[0], convex);
}

// The vertex mean and the farthest vertex from it.
Shape::Circle PolygonBoundingCircle(const Polygon& outline) {
  Vector2d c = Vector2d::Zero();
  for (const Vector2d& p : outline) {
    c += p;
  }
  c /= static_cast<double>(std::max<size_t>(1, outline.size()));
  double r = 0.0;
  for (const Vector2d& p : outline) {
    r = std::max(r, (p - c).norm());
  }
  return {c, r};
}

// A circle of `margin` about every convex corner.
std::vector<Shape::Circle> ConvexCornerCircles(const Polygon& p,
                                               double margin) {
  std::vector<Shape::Circle> out;  // p is counter-clockwise.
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

}  // namespace

bool Shape::Overlaps(const Polygon& convex) const {
  switch (kind_) {
    case ShapeKind::kCircle:
      return PointPolygonDistance(center_, convex) < radius_;
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      return PolygonOverlaps(outline_, convex);
  }
  return false;
}

double Shape::BoundingRadius() const {
  switch (kind_) {
    case ShapeKind::kCircle:
      return radius_;
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      break;
  }
  double r = 0.0;
  for (const Vector2d& q : outline_) {
    r = std::max(r, (q - center_).norm());
  }
  return r;
}

Shape::Circle Shape::BoundingCircle() const {
  switch (kind_) {
    case ShapeKind::kCircle:
      return {center_, radius_};
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      return PolygonBoundingCircle(outline_);
  }
  return {};
}

Polygon Shape::ExtentPoints() const {
  switch (kind_) {
    case ShapeKind::kCircle:
      return {center_ + Vector2d(radius_, 0), center_ - Vector2d(radius_, 0),
              center_ + Vector2d(0, radius_), center_ - Vector2d(0, radius_)};
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      return outline_;
  }
  return {};
}

std::vector<Shape::Circle> Shape::CornerCircles(double margin) const {
  switch (kind_) {
    case ShapeKind::kCircle:
      return {{center_, radius_ + margin}};
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      return ConvexCornerCircles(outline_, margin);
  }
  return {};
}

std::vector<Polygon> Shape::ConvexPieces() const {
  switch (kind_) {
    case ShapeKind::kCircle:
      return {};
    case ShapeKind::kBox:
      return {outline_};
    case ShapeKind::kPolygon:
      // Scenario polygons have always been triangulated, convex or not;
      // keep it so, since the number of fixtures shows in contact counts.
      return Triangulate(outline_);
  }
  return {};
}

ShapeGeometry Shape::Geometry() const {
  ShapeGeometry g;
  switch (kind_) {
    case ShapeKind::kCircle:
      g.shape = "circle";
      g.center = center_;
      g.radius = radius_;
      g.draw.discs.push_back({center_, radius_});
      break;
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      g.shape = "polygon";  // Reports have always written boxes so.
      g.points = outline_;
      g.draw.polygons.push_back(outline_);
      break;
  }
  return g;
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
