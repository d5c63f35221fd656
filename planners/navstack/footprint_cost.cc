#include "planners/navstack/footprint_cost.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace povbench::navstack {

using Eigen::Vector2d;
using Eigen::Vector2i;

double FootprintCostAt(const Costmap& map, const Vector2d& c, double yaw,
                       const Vector2d& footprint) {
  if (!map.Contains(c)) {
    return -1.0;
  }
  const Vector2d half = 0.5 * footprint;
  // Far from every lethal cell the outline has no cost: skip walking it.
  if (map.ObstacleDistanceAt(c) >
      half.norm() + map.spec().inflation_radius + map.spec().resolution) {
    return map.CostAt(c);
  }
  const Eigen::Rotation2Dd r(yaw);
  const Vector2d corners[4] = {c + r * Vector2d(half.x(), half.y()),
                               c + r * Vector2d(-half.x(), half.y()),
                               c + r * Vector2d(-half.x(), -half.y()),
                               c + r * Vector2d(half.x(), -half.y())};
  double worst = map.CostAt(c);
  const double step = map.spec().resolution;
  for (int e = 0; e < 4; ++e) {
    const Vector2d& a = corners[e];
    const Vector2d& b = corners[(e + 1) % 4];
    const int n = static_cast<int>(std::ceil((b - a).norm() / step));
    for (int i = 0; i <= n; ++i) {
      const Vector2i cell =
          map.CellOf(a + (b - a) * (static_cast<double>(i) / n));
      if (!map.Holds(cell)) {
        return -1.0;
      }
      const uint8_t cost = map.cost(cell.x(), cell.y());
      if (cost == kLethalCost) {
        return -1.0;
      }
      worst = std::max(worst, static_cast<double>(cost));
    }
  }
  return worst;
}

}  // namespace povbench::navstack
