#pragma once

#include <opencv2/core.hpp>

#include "world/sensors/laser_scan.h"

namespace povbench {

// A top-down picture of one scan in the robot's frame (forward up): the
// robot at the centre, every beam's return as a dot and the ray to it
// faint, out to `radius` metres at `pixels_per_metre`.
cv::Mat DrawLaserScan(const LaserScan& scan, double radius = 6.0,
                      double pixels_per_metre = 50.0);

}  // namespace povbench
