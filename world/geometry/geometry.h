#pragma once

#include <vector>

#include <Eigen/Core>

namespace povbench {

// Plain 2-D geometry on polygons given as vertex lists (no repeated closing
// vertex). Orientation-agnostic unless a function says otherwise.

using Polygon = std::vector<Eigen::Vector2d>;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
double SignedArea(const Polygon& polygon);  // > 0 for counter-clockwise.
Polygon CounterClockwise(Polygon polygon);

// True when no two non-adjacent edges touch and adjacent edges meet only at
// their shared vertex (a simple polygon).
bool IsSimplePolygon(const Polygon& polygon);
bool IsConvex(const Polygon& polygon);
bool PointInPolygon(const Eigen::Vector2d& p, const Polygon& polygon);
bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c, const Eigen::Vector2d& d);

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b);
double SegmentSegmentDistance(const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b,
                              const Eigen::Vector2d& c,
                              const Eigen::Vector2d& d);
// Distance from a point to a filled polygon: 0 inside.
double PointPolygonDistance(const Eigen::Vector2d& p, const Polygon& polygon);
// Distance from a segment to a filled polygon: 0 when they intersect.
double SegmentPolygonDistance(const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b, const Polygon& polygon);

// The corners of a box of `size` centred at `center` and rotated by `yaw`,
// counter-clockwise.
Polygon BoxCorners(const Eigen::Vector2d& center, const Eigen::Vector2d& size,
                   double yaw);

// Splits a simple polygon into triangles (ear clipping), for Box2D, whose
// polygons must be convex. Each triangle is counter-clockwise.
std::vector<Polygon> Triangulate(const Polygon& polygon);

// Angle wrapped to (-pi, pi].
double WrapAngle(double angle);

}  // namespace povbench
