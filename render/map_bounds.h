#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "render/map_style.h"
#include "world/scenario/scenario.h"

namespace povbench {

// What a map cropped to its content shows (`--crop`), in metres: the
// tracks with the footprints at their ends, the start with its heading
// tick, the goal with its success radius, and `margin` more on every side
// (the obstacles near them), within the arena.
Eigen::AlignedBox2d DrawnBounds(const Scenario& scenario,
                                const Eigen::Vector3d& start,
                                const Eigen::Vector2d& goal,
                                const std::vector<MapTrack>& tracks,
                                double margin = 1.5);

}  // namespace povbench
