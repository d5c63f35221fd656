#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "planners/api/observation.h"
#include "world/sensors/camera_model.h"

namespace povbench {

// Camera frames recorded at the starts of the first pairs of a paper
// environment (the robot facing its goal), as planners receive them: the
// labels, mask and depth, and the goal in the body frame.
struct RecordedFrame {
  cv::Mat labels;
  cv::Mat mask;
  cv::Mat depth;
  Eigen::Vector2d goal_body;
};

struct RecordedFrames {
  CameraModel camera;
  RobotSpec robot;
  std::vector<RecordedFrame> frames;
};

// `width` and `height` 0 keep the scenarios' camera size; others change
// only the image size (the field of view stays).
RecordedFrames RecordFrames(const std::vector<std::string>& envs,
                            int per_env = 16, int width = 0, int height = 0);

// An observation of frame i (the views are shared, not copied).
Observation ObservationOf(const RecordedFrames& recorded, size_t i);

}  // namespace povbench
