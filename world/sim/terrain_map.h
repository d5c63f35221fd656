#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "world/scenario/scenario.h"

namespace povbench {

// The ground class at any point: the default ground class, overwritten by
// terrain regions in the order given (a later region wins where they
// overlap). A grid answers most look-ups in O(1); cells that a region
// boundary crosses fall back to exact point-in-polygon tests, so class
// boundaries are exact, not quantised to the grid.
class TerrainMap {
 public:
  explicit TerrainMap(const Scenario& scenario, double cell = 0.1);

  uint8_t ClassAt(const Eigen::Vector2d& p) const;
  bool has_regions() const { return !regions_.empty(); }
  uint8_t ground_class() const { return ground_class_; }

 private:
  static constexpr uint8_t kMixed = 255;

  uint8_t ExactClassAt(const Eigen::Vector2d& p) const;

  uint8_t ground_class_;
  std::vector<TerrainRegion> regions_;
  Eigen::Vector2d origin_;
  double cell_;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<uint8_t> cells_;  // Class id, or kMixed.
};

}  // namespace povbench
