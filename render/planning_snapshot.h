#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "planners/api/observation.h"
#include "planners/api/trace.h"
#include "world/geometry/robot_spec.h"
#include "world/geometry/shape.h"
#include "world/sensors/laser_scan.h"

namespace povbench {

// What a planning panel draws of one control tick, kept past the tick (the
// observation's views and camera are the episode's): a video holds one per
// tick and planner, so the images are kept PNG-compressed.
class PlanningSnapshot {
 public:
  // `labels`: the camera's label view (CV_8U class ids), empty when the
  // planner needs no camera. A planner with an image (labels, the mask or
  // its own) has its trace's body-frame marks projected into it through
  // the camera's calibration now (those behind it dropped); one without
  // keeps them in the body frame, for the top-down view.
  PlanningSnapshot(const cv::Mat& labels, const Observation& obs,
                   const PlannerTrace& trace);

  // Whether the planner saw an image (else: the top-down view).
  bool has_camera() const { return has_camera_; }
  // The camera image's size (640 x 480 without a camera).
  cv::Size image_size() const { return image_size_; }
  cv::Mat labels() const;
  // The planner's own image or the navigability mask (CV_8U), or empty.
  cv::Mat base() const;
  bool has_base() const { return !base_png_.empty(); }
  const PlannerTrace& trace() const { return trace_; }
  const std::optional<LaserScan>& scan() const { return scan_; }
  // Obstacles near the robot in the body frame (full-knowledge planners).
  const std::vector<Shape>& obstacles() const { return obstacles_; }
  const RobotSpec& robot() const { return robot_; }
  const Eigen::Vector2d& goal_body() const { return goal_body_; }

 private:
  bool has_camera_ = false;
  cv::Size image_size_;
  std::vector<uchar> labels_png_;
  std::vector<uchar> base_png_;
  PlannerTrace trace_;  // Without its image (that is base_png_).
  std::optional<LaserScan> scan_;
  std::vector<Shape> obstacles_;
  RobotSpec robot_;
  Eigen::Vector2d goal_body_ = Eigen::Vector2d::Zero();
};

}  // namespace povbench
