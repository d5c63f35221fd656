#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "planners/povnav/planning_frame.h"

namespace povbench::povnav::authors {

// The HOG of the POVNav authors' public code (README.md in this folder):
// no visual horizon and no Pareto step, an argmin over the raw mask.

// A mask pixel is navigable when its value is >= 128, like povbench's
// horizon (masks hold 255/0). Pixels outside the image are not: a
// footprint that leaves the image is not known to be free.
bool Navigable(const cv::Mat& mask, int u, int v);

// The code's angle of the image point (x, y) seen from the start pixel
// p^s = (u_s, v_s): atan2(dx, dy) with dx = x - u_s (right) and
// dy = v_s - y (up), so 0 straight up and positive to the right. Every
// point of the image has dy >= 0, so the angles lie in [-pi/2, pi/2] and
// their differences never need wrapping.
double ImageAngle(const PlanningFrame& frame, double x, double y);

struct HogParams {
  double w1 = 1.0;      // per radian of f1
  double w2 = 100.0;    // per pixel row between the pixel and the POG
  int half_width = 10;  // px: the fixed footprint's half width
};

// The HOG: the pixel (u, v) minimising
//   w1 |angle(p) - angle(pog)| + w2 |pog_row - v|
// over every navigable pixel of `mask` (CV_8U) whose neighbours
// half_width columns to the left and right on its row are navigable.
// `pog` is the POG's image point; pog_row = floor(pog.y) clamped to the
// image. Angles are ImageAngle() of the pixel centre and of `pog`. Ties go
// to the first pixel in row-major order (top row first, then leftmost).
// nullopt when no pixel qualifies.
std::optional<cv::Point> FindHog(const cv::Mat& mask,
                                 const Eigen::Vector2d& pog,
                                 const HogParams& params);

}  // namespace povbench::povnav::authors
