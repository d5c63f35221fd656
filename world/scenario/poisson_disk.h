#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "world/scenario/scenario.h"

namespace povbench {

// What a generator places: a spec of what to draw, not a shape (the drawn
// obstacle's Shape is a circle or a box, ShapeKind). Its own list, since
// generators place only these two of the kinds.
enum class GeneratedShape { kCircle, kBox };

// One kind of obstacle a generator places: a circle of radius in `radius`
// or a box with sides in `box_side` (random yaw), of height in `height`.
struct GeneratedClass {
  uint8_t class_id = 0;
  double weight = 1.0;
  GeneratedShape shape = GeneratedShape::kCircle;
  Eigen::Vector2d radius{0.2, 0.5};
  Eigen::Vector2d box_side{0.3, 0.8};
  Eigen::Vector2d height{2.0, 4.0};
};

// `poisson_disk`: Bridson's sampling with variable sizes, where min_gap is
// the edge-to-edge gap between any two obstacles (boxes count by their
// bounding circle, so their true gap is never smaller). Candidates are
// drawn in the annulus [gap, 2 gap] beyond a placed obstacle's edge, and a
// final pass of random darts fills what the front missed, so the region
// ends densely packed: no further obstacle of the smallest size fits
// anywhere but by luck of the last darts.
struct PoissonDiskSpec {
  uint64_t seed = 1;
  Eigen::Vector2d region_min{0.0, 0.0};
  Eigen::Vector2d region_max{30.0, 30.0};
  double min_gap = 2.0;
  std::vector<GeneratedClass> classes;
  int attempts = 30;      // Bridson's k.
  int fill_darts = 4000;  // Random darts after the front stops.
  int max_count = 20000;  // Safety bound.
};

// Obstacles placed inside the region, every one at least min_gap from the
// others and from `existing`. Deterministic in the spec.
std::vector<Obstacle> GeneratePoissonDisk(
    const PoissonDiskSpec& spec, const std::vector<Obstacle>& existing);

}  // namespace povbench
