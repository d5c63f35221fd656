#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace povbench {

// What a planner may record about one decision, for renders: polylines and
// points in image pixels or in the body frame, named scalars, and an
// optional image of its own (POVNav's navigability image). Planners fill it
// only when handed a non-null trace, so recording costs nothing otherwise.
enum class TraceFrame { kImage, kBody };

struct TraceColor {
  uint8_t r = 255, g = 255, b = 255;
};

struct TracePolyline {
  std::string name;
  TraceFrame frame = TraceFrame::kImage;
  std::vector<Eigen::Vector2d> points;
  TraceColor color;
  int thickness = 1;
  // Optional score in [0, 1] (candidate arcs) or NaN.
  double score = std::numeric_limits<double>::quiet_NaN();
};

struct TracePoint {
  std::string name;
  TraceFrame frame = TraceFrame::kImage;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  TraceColor color;
  int radius = 3;
};

struct PlannerTrace {
  std::vector<TracePolyline> lines;
  std::vector<TracePoint> points;
  std::map<std::string, double> scalars;
  std::map<std::string, std::string> notes;
  cv::Mat image;  // Optional, CV_8U, same size as the camera image.

  void Clear() {
    lines.clear();
    points.clear();
    scalars.clear();
    notes.clear();
    image.release();
  }
};

}  // namespace povbench
