#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "world/sensors/camera_model.h"

namespace povbench::idwa {

// i-DWA's obstacles (Chen et al., RA-L 2023): the non-navigable pixel just
// above the visual horizon of every column (the bottom pixel of a column
// closed at the bottom), back-projected to the body frame through the
// camera model with its depth. Pixels without a depth return (beyond
// depth_range, or sky) give nothing, so i-DWA sees nothing farther than the
// depth sensor does. Points closer than `merge` to one already kept are
// dropped.
std::vector<Eigen::Vector2d> ImageObstaclePoints(const std::vector<int>& psi,
                                                 const cv::Mat& depth,
                                                 const CameraModel& camera,
                                                 double merge = 0.05);

}  // namespace povbench::idwa
