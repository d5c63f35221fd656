#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "planners/navstack/costmap.h"

namespace povbench::navstack {

// base_local_planner's MapGrid: distances in cells over the local costmap.

// The cells of `footprint` (length, width) centred at `pose`, filled:
// MapGrid's cells "within the robot", which its distances may cross
// whatever their cost. CV_8U, 255 inside.
cv::Mat RobotCells(const Costmap& map, const Pose2& pose,
                   const Eigen::Vector2d& footprint);

// Distances in 4-neighbour steps from the seed cells through cells below
// the inscribed cost or within `robot` (MapGrid's; a seed counts whatever
// its cost, as MapGrid's path cells do), -1 where unreachable.
void GridDistances(const Costmap& map,
                   const std::vector<Eigen::Vector2i>& seeds,
                   std::vector<int>* distance,
                   const cv::Mat& robot = cv::Mat());

}  // namespace povbench::navstack
