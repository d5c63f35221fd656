#include "world/scenario/poisson_disk.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test/test_support.h"
#include "world/geometry/geometry.h"
#include "world/scenario/scenario.h"

namespace povbench {
namespace {

using Eigen::Vector2d;

// Exact edge-to-edge distance between two generated obstacles (circles or
// boxes), from first principles.
double EdgeGap(const Obstacle& oa, const Obstacle& ob) {
  const Shape& a = oa.shape;
  const Shape& b = ob.shape;
  if (a.kind() == ShapeKind::kCircle && b.kind() == ShapeKind::kCircle) {
    return (a.center() - b.center()).norm() - a.radius() - b.radius();
  }
  if (a.kind() == ShapeKind::kCircle) {
    return PointPolygonDistance(a.center(), b.outline()) - a.radius();
  }
  if (b.kind() == ShapeKind::kCircle) {
    return PointPolygonDistance(b.center(), a.outline()) - b.radius();
  }
  double best = INFINITY;
  for (size_t i = 0; i < a.outline().size(); ++i) {
    best = std::min(
        best, SegmentPolygonDistance(a.outline()[i], a.outline()[(i + 1) % 4],
                                     b.outline()));
  }
  return best;
}

PoissonDiskSpec Mixed(double gap, uint64_t seed) {
  PoissonDiskSpec spec;
  spec.seed = seed;
  spec.region_min = {1, 1};
  spec.region_max = {29, 29};
  spec.min_gap = gap;
  GeneratedClass tree;
  tree.class_id = *FindClassId("tree");
  tree.radius = {0.15, 0.35};
  tree.weight = 0.8;
  GeneratedClass rock;
  rock.class_id = *FindClassId("rock");
  rock.shape = GeneratedShape::kBox;
  rock.box_side = {0.4, 0.9};
  rock.height = {0.3, 0.7};
  rock.weight = 0.2;
  spec.classes = {tree, rock};
  return spec;
}

class PoissonDisk : public ::testing::TestWithParam<double> {};

TEST_P(PoissonDisk, HonoursTheGapBetweenEveryPair) {
  const double gap = GetParam();
  const auto obstacles = GeneratePoissonDisk(Mixed(gap, 7), {});
  ASSERT_GT(obstacles.size(), 20u);
  for (size_t i = 0; i < obstacles.size(); ++i) {
    for (size_t j = i + 1; j < obstacles.size(); ++j) {
      ASSERT_GE(EdgeGap(obstacles[i], obstacles[j]), gap - 1e-9)
          << i << " " << j;
    }
    // Inside the region.
    const Obstacle& o = obstacles[i];
    const double r = o.shape.BoundingRadius();
    EXPECT_GE(o.shape.center().x() - r, 1.0 - 1e-9);
    EXPECT_LE(o.shape.center().y() + r, 29.0 + 1e-9);
  }
}

TEST_P(PoissonDisk, PacksTheRegionDensely) {
  // Random probes: a smallest tree fits with the gap at almost none.
  const double gap = GetParam();
  const auto obstacles = GeneratePoissonDisk(Mixed(gap, 11), {});
  int fits = 0;
  const int probes = 4000;
  for (int k = 0; k < probes; ++k) {
    const Vector2d p(2.0 + 26.0 * ((k * 7919) % probes) / probes,
                     2.0 + 26.0 * ((k * 104729) % 3989) / 3989.0);
    bool ok = true;
    for (const Obstacle& o : obstacles) {
      if (o.shape.DistanceTo(p) - 0.15 < gap) {
        ok = false;
        break;
      }
    }
    fits += ok;
  }
  EXPECT_LT(fits, probes / 100) << "a dense packing leaves < 1% of room";
}

INSTANTIATE_TEST_SUITE_P(PaperGaps, PoissonDisk,
                         ::testing::Values(3.0, 2.0, 1.0));

TEST(PoissonDiskSeed, SameSeedSameObstaclesOtherSeedOthers) {
  const auto a = GeneratePoissonDisk(Mixed(2.0, 3), {});
  const auto b = GeneratePoissonDisk(Mixed(2.0, 3), {});
  const auto c = GeneratePoissonDisk(Mixed(2.0, 4), {});
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].shape.center(), b[i].shape.center());
    EXPECT_EQ(a[i].shape.radius(), b[i].shape.radius());
    EXPECT_EQ(a[i].height, b[i].height);
  }
  EXPECT_NE(a[0].shape.center(), c[0].shape.center());
}

TEST(PoissonDiskSeed, KeepsTheGapToExistingObstacles) {
  Obstacle wall;
  wall.shape = Shape::MakeBox({15, 15}, {10, 1}, 0.2);
  const auto made = GeneratePoissonDisk(Mixed(1.5, 5), {wall});
  for (const Obstacle& o : made) {
    EXPECT_GE(EdgeGap(o, wall), 1.5 - 1e-9);
  }
}

TEST(PoissonDiskSeed, PaperEnvironmentsHaveTheirGaps) {
  const double gaps[] = {3.0, 2.5, 2.0, 1.5, 1.0};
  size_t previous = 0;
  for (int k = 1; k <= 5; ++k) {
    const Scenario s = LoadScenario(
        testing::SourcePath("scenarios/env" + std::to_string(k) + ".json"));
    double smallest = INFINITY;
    for (size_t i = 0; i < s.obstacles.size(); ++i) {
      for (size_t j = i + 1; j < s.obstacles.size(); ++j) {
        smallest = std::min(smallest, EdgeGap(s.obstacles[i], s.obstacles[j]));
      }
    }
    EXPECT_GE(smallest, gaps[k - 1] - 1e-9) << "env" << k;
    EXPECT_LT(smallest, gaps[k - 1] + 0.2) << "env" << k << " is packed";
    EXPECT_GT(s.obstacles.size(), previous) << "denser with each env";
    previous = s.obstacles.size();
  }
}

}  // namespace
}  // namespace povbench
