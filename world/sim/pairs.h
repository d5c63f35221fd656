#pragma once

#include <vector>

#include <Eigen/Core>

#include "world/scenario/scenario.h"
#include "world/sim/shortest_path.h"

namespace povbench {

// A start/goal pair with its reference length: the shortest path of the
// robot's inscribed disc, never infinite (unreachable pairs are rejected).
struct EpisodePair {
  int index = 0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // x, y, yaw.
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double optimal_length = 0.0;
};

// The scenario's explicit pairs, or `episodes.pairs` pairs drawn from
// `episodes.seed`: start and goal uniform in the arena with at least
// `episodes.clearance` (and never less than the footprint's circumscribed
// radius plus 5 cm) to every obstacle, straight-line distance within
// [min_distance, max_distance], start yaw uniform, and a collision-free
// path between them. Pair k is the same whatever the number of pairs
// asked for. Throws InputError when the constraints cannot be met.
std::vector<EpisodePair> MakePairs(const Scenario& scenario,
                                   const ShortestPathPlanner& planner);

// The clearance a start or goal must have in `scenario`.
double RequiredPairClearance(const Scenario& scenario);

}  // namespace povbench
