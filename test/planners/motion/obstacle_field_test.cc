// The obstacle fields' clearances along arcs are exactly the least
// distance over every obstacle and pose, however the fields prune (by cell, box
// and circle, and for points from the previous pose's nearest) and whichever
// arcs they answered before.
#include "planners/motion/obstacle_field.h"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "planners/motion/arc.h"

namespace povbench::motion {
namespace {

using Eigen::Vector2d;

constexpr double kHx = 0.3;
constexpr double kHy = 0.25;
constexpr double kCap = 1.5;
constexpr int kSteps = 20;

// Arcs of a DWA's window, neighbouring commands one after the other.
std::vector<std::vector<FootprintPose>> Arcs() {
  std::vector<std::vector<FootprintPose>> arcs;
  for (double v : {0.1, 0.4, 0.8, 1.2}) {
    for (double omega = -1.2; omega <= 1.2001; omega += 0.2) {
      std::vector<FootprintPose> poses;
      for (int k = 1; k <= kSteps; ++k) {
        poses.push_back(ArcPose(v, omega, 0.1 * k));
      }
      arcs.push_back(poses);
    }
  }
  return arcs;
}

// What ClearanceAlong must give: the least of the cap and every
// obstacle's distance over the poses up to the first in contact, and that
// pose. Every arc is asked whole and cut short at each length, so that the
// contact and the pose that sets the least fall anywhere along it.
template <typename DistanceFn>
void ExpectLeastDistances(const ObstacleField& field, size_t obstacles,
                          DistanceFn distance) {
  std::vector<std::vector<FootprintPose>> arcs;
  for (const std::vector<FootprintPose>& arc : Arcs()) {
    for (int n = kSteps; n >= 1; --n) {
      arcs.emplace_back(arc.begin(), arc.begin() + n);
    }
  }
  int contacts = 0;
  int below_cap = 0;
  // Twice, the second time in the reverse order: a field keeps scratch
  // (the cells or shapes near an arc) from one call to the next, and no
  // answer may depend on which arc came before.
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t a = 0; a < arcs.size(); ++a) {
      const ArcClearance got = field.ClearanceAlong(arcs[a], kHx, kHy, kCap);
      ArcClearance expected{kCap, -1};
      for (size_t k = 0; k < arcs[a].size() && expected.contact < 0; ++k) {
        for (size_t i = 0; i < obstacles; ++i) {
          expected.least = std::min(expected.least, distance(arcs[a][k], i));
        }
        if (expected.least == 0.0) {
          expected.contact = static_cast<int>(k);
        }
      }
      ASSERT_EQ(got.least, expected.least) << "arc " << a;
      ASSERT_EQ(got.contact, expected.contact) << "arc " << a;
      contacts += got.contact >= 0;
      below_cap += got.least > 0.0 && got.least < kCap;
    }
    std::reverse(arcs.begin(), arcs.end());
  }
  // The scene exercises both: arcs that stop at a contact, and arcs whose
  // clearance an obstacle sets short of contact.
  EXPECT_GT(contacts, 100) << below_cap;
  EXPECT_GT(below_cap, 300) << contacts;
}

TEST(PointObstacleField, ClearanceAlongIsTheLeastOverAllPointsAndPoses) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-0.5, 4.0), y(-3.0, 3.0);
  std::vector<Vector2d> points;
  for (int i = 0; i < 60; ++i) {
    points.emplace_back(x(rng), y(rng));
  }
  // Points far from the robot, which the cells must pass over.
  points.emplace_back(-30.0, 12.0);
  const PointObstacleField field(points);
  ExpectLeastDistances(
      field, points.size(), [&](const FootprintPose& pose, size_t i) {
        return FootprintPointDistance(pose, kHx, kHy, points[i]);
      });
}

TEST(ShapeObstacleField, ClearanceAlongIsTheLeastOverAllShapesAndPoses) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.3, 5.0), y(-3.0, 3.0);
  std::uniform_real_distribution<double> size(0.05, 0.4), turn(0.0, 3.0);
  std::vector<Shape> shapes;
  for (int i = 0; i < 30; ++i) {
    shapes.push_back(Shape::MakeCircle({x(rng), y(rng)}, size(rng)));
    shapes.push_back(Shape::MakeBox({x(rng), y(rng)},
                                    {2.0 * size(rng), size(rng)}, turn(rng)));
  }
  // A long wall, whose bounding circle excludes nothing but its box does.
  shapes.push_back(Shape::MakeBox({2.0, 3.6}, {12.0, 0.2}, 0.0));
  const ShapeObstacleField field(shapes);
  ExpectLeastDistances(
      field, shapes.size(), [&](const FootprintPose& pose, size_t i) {
        return FootprintShapeDistance(pose, kHx, kHy, shapes[i]);
      });
}

}  // namespace
}  // namespace povbench::motion
