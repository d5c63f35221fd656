// The obstacle fields' clearances along arcs are exactly the least
// distance over every obstacle, however the fields prune (by cell, box and
// circle, and for points from the previous pose's nearest) and whichever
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

// What Clearances must give: per pose the least of the cap and every
// obstacle's distance, up to the first pose in contact.
template <typename DistanceFn>
void ExpectLeastDistances(const ObstacleField& field, size_t obstacles,
                          DistanceFn distance) {
  std::vector<std::vector<FootprintPose>> arcs = Arcs();
  int contacts = 0;
  int below_cap = 0;
  // Twice, the second time in the reverse order, so that each arc starts
  // from what other arcs left.
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t a = 0; a < arcs.size(); ++a) {
      std::vector<double> got;
      const int contact = field.Clearances(arcs[a], kHx, kHy, kCap, &got);
      int expected_contact = -1;
      for (int k = 0; k < kSteps && expected_contact < 0; ++k) {
        double least = kCap;
        for (size_t i = 0; i < obstacles; ++i) {
          least = std::min(least, distance(arcs[a][k], i));
        }
        ASSERT_EQ(got[k], least) << "arc " << a << " pose " << k;
        below_cap += least < kCap;
        if (least == 0.0) {
          expected_contact = k;
        }
      }
      ASSERT_EQ(contact, expected_contact) << "arc " << a;
      contacts += contact >= 0;
    }
    std::reverse(arcs.begin(), arcs.end());
  }
  // The scene exercises both: arcs that stop at a contact, and poses
  // whose clearance an obstacle sets.
  EXPECT_GT(contacts, 10) << below_cap;
  EXPECT_GT(below_cap, 500);
}

TEST(PointObstacleField, ClearancesAreTheLeastDistanceOverAllPoints) {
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

TEST(ShapeObstacleField, ClearancesAreTheLeastDistanceOverAllShapes) {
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
