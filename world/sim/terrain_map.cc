#include "world/sim/terrain_map.h"

#include <algorithm>
#include <cmath>

namespace povbench {

using Eigen::Vector2d;

TerrainMap::TerrainMap(const Scenario& scenario, double cell)
    : ground_class_(scenario.ground_class),
      regions_(scenario.regions),
      origin_(0.0, 0.0),
      cell_(cell) {
  if (regions_.empty()) {
    return;
  }
  nx_ = static_cast<int>(std::ceil(scenario.arena_size.x() / cell_));
  ny_ = static_cast<int>(std::ceil(scenario.arena_size.y() / cell_));
  cells_.assign(static_cast<size_t>(nx_) * ny_, ground_class_);
  for (int y = 0; y < ny_; ++y) {
    for (int x = 0; x < nx_; ++x) {
      const Vector2d lo = origin_ + cell_ * Vector2d(x, y);
      const Vector2d corners[4] = {lo, lo + Vector2d(cell_, 0),
                                   lo + Vector2d(cell_, cell_),
                                   lo + Vector2d(0, cell_)};
      // A cell is pure when its corners agree and no region vertex or edge
      // passes through it.
      const uint8_t first = ExactClassAt(corners[0]);
      bool pure = true;
      for (int k = 1; k < 4 && pure; ++k) {
        pure = ExactClassAt(corners[k]) == first;
      }
      for (const TerrainRegion& r : regions_) {
        if (!pure) {
          break;
        }
        const size_t n = r.polygon.size();
        for (size_t i = 0; i < n && pure; ++i) {
          const Vector2d& a = r.polygon[i];
          const Vector2d& b = r.polygon[(i + 1) % n];
          for (int k = 0; k < 4 && pure; ++k) {
            pure = !SegmentsIntersect(a, b, corners[k], corners[(k + 1) % 4]);
          }
          pure = pure && !(a.x() >= lo.x() && a.x() <= lo.x() + cell_ &&
                           a.y() >= lo.y() && a.y() <= lo.y() + cell_);
        }
      }
      cells_[static_cast<size_t>(y) * nx_ + x] = pure ? first : kMixed;
    }
  }
}

uint8_t TerrainMap::ExactClassAt(const Vector2d& p) const {
  uint8_t id = ground_class_;
  for (const TerrainRegion& r : regions_) {
    if (PointInPolygon(p, r.polygon)) {
      id = r.class_id;
    }
  }
  return id;
}

uint8_t TerrainMap::ClassAt(const Vector2d& p) const {
  if (regions_.empty()) {
    return ground_class_;
  }
  const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
  const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) {
    return ExactClassAt(p);
  }
  const uint8_t id = cells_[static_cast<size_t>(y) * nx_ + x];
  return id == kMixed ? ExactClassAt(p) : id;
}

}  // namespace povbench
