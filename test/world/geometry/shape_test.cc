#include "world/geometry/shape.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace povbench {
namespace {

using Eigen::Vector2d;

constexpr double kTight = 1e-12;

Shape UnitSquare() {
  return Shape::MakePolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
}

TEST(Shape, DistanceFromAPointToAUnitSquare) {
  const Shape square = UnitSquare();
  EXPECT_NEAR(square.DistanceTo({0.5, 0.5}), 0.0, kTight);  // Inside.
  EXPECT_NEAR(square.DistanceTo({2.0, 0.5}), 1.0, kTight);  // Off an edge.
  // Off the corner (1, 1) by (3, 4): a 3-4-5 triangle.
  EXPECT_NEAR(square.DistanceTo({4.0, 5.0}), 5.0, kTight);
  EXPECT_NEAR(square.DistanceTo({-0.25, 0.5}), 0.25, kTight);
}

TEST(Shape, DistanceFromAPointToACircle) {
  const Shape circle = Shape::MakeCircle({1, 2}, 0.5);
  EXPECT_NEAR(circle.DistanceTo({4, 6}), 5.0 - 0.5, kTight);
  EXPECT_EQ(circle.DistanceTo({1.1, 2.1}), 0.0);  // Inside: 0, not < 0.
}

TEST(Shape, PolygonReferencePointIsTheVertexMean) {
  EXPECT_NEAR((UnitSquare().center() - Vector2d(0.5, 0.5)).norm(), 0, kTight);
  const Shape triangle = Shape::MakePolygon({{0, 0}, {3, 0}, {0, 3}});
  EXPECT_NEAR((triangle.center() - Vector2d(1, 1)).norm(), 0, kTight);
}

TEST(Shape, BoundingRadiusOfATriangle) {
  // About the vertex mean (1, 1): the corners are sqrt(2), sqrt(5) and
  // sqrt(5) away.
  const Shape triangle = Shape::MakePolygon({{0, 0}, {3, 0}, {0, 3}});
  EXPECT_NEAR(triangle.BoundingRadius(), std::sqrt(5.0), kTight);
  const Shape::Circle c = triangle.BoundingCircle();
  EXPECT_NEAR((c.center - Vector2d(1, 1)).norm(), 0.0, kTight);
  EXPECT_NEAR(c.radius, std::sqrt(5.0), kTight);
  EXPECT_EQ(Shape::MakeCircle({2, 2}, 0.7).BoundingRadius(), 0.7);
}

TEST(Shape, BoxIsAFourPointPolygonAboutItsCentre) {
  const Shape box = Shape::MakeBox({2, 1}, {4, 2}, 0.0);
  EXPECT_NE(box.kind(), ShapeKind::kCircle);
  ASSERT_EQ(box.outline().size(), 4u);
  EXPECT_EQ(box.center(), Vector2d(2, 1));
  // Half diagonal of a 4 x 2 box.
  EXPECT_NEAR(box.BoundingRadius(), std::sqrt(5.0), kTight);
  EXPECT_NEAR(box.DistanceTo({2, 5}), 3.0, kTight);
  EXPECT_EQ(box.ConvexPieces().size(), 1u);
}

TEST(Shape, BoxInTheFrameOfAPose) {
  // A 2 x 1 box at (3, 4) turned by 90 degrees seen from a pose at (3, 2)
  // facing +y (yaw 90 degrees): straight ahead 2 m, unturned.
  const double quarter = std::numbers::pi / 2;
  const Shape box = Shape::MakeBox({3, 4}, {2, 1}, quarter);
  const Shape seen = box.InFrameOf(Pose2{3, 2, quarter});
  EXPECT_NEAR((seen.center() - Vector2d(2, 0)).norm(), 0.0, kTight);
  double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY,
         max_y = -INFINITY;
  for (const Vector2d& p : seen.outline()) {
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y());
    max_y = std::max(max_y, p.y());
  }
  EXPECT_NEAR(min_x, 1.0, 1e-12);
  EXPECT_NEAR(max_x, 3.0, 1e-12);
  EXPECT_NEAR(min_y, -0.5, 1e-12);
  EXPECT_NEAR(max_y, 0.5, 1e-12);
  // A circle keeps its radius.
  const Shape circle = Shape::MakeCircle({1, 0}, 0.3).InFrameOf({1, 0, 1.0});
  EXPECT_NEAR(circle.center().norm(), 0.0, kTight);
  EXPECT_EQ(circle.radius(), 0.3);
}

TEST(Shape, ExtentPointsOfACircleSpanItsBoundingBox) {
  const Polygon points = Shape::MakeCircle({1, 2}, 0.5).ExtentPoints();
  ASSERT_EQ(points.size(), 4u);
  double min_x = INFINITY, max_y = -INFINITY;
  for (const Vector2d& p : points) {
    min_x = std::min(min_x, p.x());
    max_y = std::max(max_y, p.y());
  }
  EXPECT_EQ(min_x, 0.5);
  EXPECT_EQ(max_y, 2.5);
  EXPECT_EQ(UnitSquare().ExtentPoints().size(), 4u);
}

TEST(Shape, SegmentDistance) {
  EXPECT_NEAR(UnitSquare().SegmentDistance({-1, 3}, {2, 3}), 2.0, kTight);
  EXPECT_EQ(UnitSquare().SegmentDistance({-1, 0.5}, {2, 0.5}), 0.0);
  const Shape circle = Shape::MakeCircle({0, 0}, 1.0);
  EXPECT_NEAR(circle.SegmentDistance({-5, 3}, {5, 3}), 2.0, kTight);
  // Through the centre: the depth, negative.
  EXPECT_NEAR(circle.SegmentDistance({-5, 0}, {5, 0}), -1.0, kTight);
}

TEST(Shape, OverlapsAFootprint) {
  const Polygon footprint = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(Shape::MakeCircle({1.2, 0.5}, 0.3).Overlaps(footprint));
  EXPECT_FALSE(Shape::MakeCircle({1.5, 0.5}, 0.3).Overlaps(footprint));
  // A small polygon wholly inside the footprint.
  EXPECT_TRUE(Shape::MakePolygon({{0.4, 0.4}, {0.6, 0.4}, {0.5, 0.6}})
                  .Overlaps(footprint));
  EXPECT_FALSE(
      Shape::MakePolygon({{2, 2}, {3, 2}, {2.5, 3}}).Overlaps(footprint));
}

TEST(Shape, CornerCirclesAtConvexCornersOnly) {
  // An L of six corners, one of them reflex (at (1, 1)).
  const Shape l =
      Shape::MakePolygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  const auto circles = l.CornerCircles(0.25);
  EXPECT_EQ(circles.size(), 5u);
  for (const Shape::Circle& c : circles) {
    EXPECT_EQ(c.radius, 0.25);
    EXPECT_NE(c.center, Vector2d(1, 1));
  }
  const auto grown = Shape::MakeCircle({3, 3}, 1.0).CornerCircles(0.25);
  ASSERT_EQ(grown.size(), 1u);
  EXPECT_EQ(grown[0].radius, 1.25);
}

TEST(Shape, ConcavePolygonBecomesTriangles) {
  const Shape l =
      Shape::MakePolygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_EQ(l.ConvexPieces().size(), 4u);  // n - 2 ears.
  EXPECT_TRUE(Shape::MakeCircle({0, 0}, 1).ConvexPieces().empty());
}

}  // namespace
}  // namespace povbench
