#pragma once

#include <Eigen/Core>

#include "planners/navstack/costmap.h"

namespace povbench::navstack {

// base_local_planner's footprint cost of the rectangle `footprint`
// (length, width) centred at `center` turned by `yaw`, in the map's frame:
// the largest cost on its outline (sampled every cell) and at its centre
// (the trajectory's occ_cost adds the centre cell), or -1 when the outline
// meets a lethal cell or leaves the map (CostmapModel::footprintCost
// checks the outline only: cells inside it, the centre's too, may be
// inscribed or lethal).
double FootprintCostAt(const Costmap& map, const Eigen::Vector2d& center,
                       double yaw, const Eigen::Vector2d& footprint);

}  // namespace povbench::navstack
