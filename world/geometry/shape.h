#pragma once

#include <vector>

#include <Eigen/Core>

#include "common/scenario_geometry.h"
#include "world/geometry/geometry.h"
#include "world/geometry/pose2.h"

namespace povbench {

// The kinds of obstacle shape, in the style of Box2D's b2ShapeType. Every
// place that tells shapes apart switches on the kind with no `default:`,
// so that -Wswitch (an error here, CMakeLists.txt) names each place a new
// kind must be handled.
enum class ShapeKind {
  kCircle,   // centre, radius.
  kBox,      // a 4-point polygon, one convex piece for Box2D.
  kPolygon,  // a simple counter-clockwise polygon.
};

// The one obstacle shape of povbench: a circle (centre, radius) or a simple
// counter-clockwise polygon (outline); a box is a 4-point polygon. Scenario
// obstacles, the world's convex pieces and the planners' reference
// obstacles are all Shapes, so that "circle or polygon" is decided here.
//
// Every shape has a reference point, center(): a circle's centre, a box's
// centre, and for other polygons their vertex mean unless the maker gives
// one (the world gives Box2D's centroid). A moving obstacle's motion moves
// its reference point.
//
// A new kind of shape (say, a capsule) is a ShapeKind, its maker and the
// cases of the switches in shape.cc, the Box2D fixtures
// (world/sim/world.cc) and the footprint distance of the planners
// (planners/motion/footprint_distance.cc); the compiler names each. Readers
// of reports and the renders draw it from Drawing() (docs/architecture.md).
class Shape {
 public:
  struct Circle {
    Eigen::Vector2d center;
    double radius;
  };

  // A circle of radius 0 at the origin.
  Shape() = default;

  static Shape MakeCircle(const Eigen::Vector2d& center, double radius);
  // The box of `size` centred at `center` turned by `yaw` (BoxCorners()).
  static Shape MakeBox(const Eigen::Vector2d& center,
                       const Eigen::Vector2d& size, double yaw);
  // A simple counter-clockwise polygon; reference point the vertex mean.
  static Shape MakePolygon(Polygon outline);
  // The same with a given reference point.
  static Shape MakePolygon(Polygon outline, const Eigen::Vector2d& reference);

  ShapeKind kind() const { return kind_; }
  const Eigen::Vector2d& center() const { return center_; }
  double radius() const { return radius_; }            // 0 for polygons.
  const Polygon& outline() const { return outline_; }  // Empty for circles.

  // Distance from a point to the filled shape: 0 inside.
  double DistanceTo(const Eigen::Vector2d& p) const;
  // For the shortest path's segment test: a polygon's distance from the
  // segment ab (0 when they meet); a circle's centre's distance from it
  // minus the radius, negative when the segment passes through the circle.
  double SegmentDistance(const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) const;
  // Whether the shape and a filled convex polygon (a footprint) overlap:
  // a circle must reach strictly into it, a polygon may just touch it.
  bool Overlaps(const Polygon& convex) const;

  // Radius of the smallest circle about center() that holds the shape.
  double BoundingRadius() const;
  // A circle that holds the shape: the circle itself, or about a polygon's
  // vertex mean (which may differ from center()).
  Circle BoundingCircle() const;
  // Points whose bounding box is the shape's, for inside-the-arena checks:
  // the outline, or the four extreme points of a circle.
  Polygon ExtentPoints() const;
  // The circles about which a disc of `margin` turns when it goes round
  // the shape: the circle grown by the margin, or a circle of the margin
  // about every convex corner.
  std::vector<Circle> CornerCircles(double margin) const;
  // Convex pieces of at most 8 vertices, for Box2D: a box is one piece,
  // another polygon its ear-clipping triangles; empty for circles.
  std::vector<Polygon> ConvexPieces() const;

  // The shape as reports hold it (common/scenario_geometry.h): its kind's
  // keys, and the discs and polygons every reader draws it from.
  ShapeGeometry Geometry() const;

  // This shape seen in the frame of `frame` (points given in its parent
  // frame), the reference point with it.
  Shape InFrameOf(const Pose2& frame) const;

 private:
  ShapeKind kind_ = ShapeKind::kCircle;
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double radius_ = 0.0;
  Polygon outline_;
};

}  // namespace povbench
