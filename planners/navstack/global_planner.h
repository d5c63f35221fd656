#pragma once

#include <vector>

#include <Eigen/Core>

#include "planners/navstack/costmap.h"

namespace povbench::navstack {

// The global planner: A* over the global costmap's 8-connected cells, a
// step costing its length times (50 + 0.8 cost) / 50 as NavFn weighs cells
// (COST_NEUTRAL 50, COST_FACTOR 0.8), inscribed and lethal cells closed
// except the robot's own (NavFn clears the robot's cell). With NavFn's
// weights the Euclidean distance stays an admissible heuristic, so the
// path is the cheapest, as NavFn's Dijkstra would find.
class GlobalPlanner {
 public:
  // The path from `start` to `goal` as cell centres (start and goal
  // themselves first and last), or empty when the goal is unreachable or
  // outside the map.
  std::vector<Eigen::Vector2d> Plan(const Costmap& map,
                                    const Eigen::Vector2d& start,
                                    const Eigen::Vector2d& goal);
  int expanded() const { return expanded_; }  // Cells, last Plan().

 private:
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<uint8_t> closed_;
  int expanded_ = 0;
};

}  // namespace povbench::navstack
