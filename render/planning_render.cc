#include "render/planning_render.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "render/label_image.h"

namespace povbench {

namespace {

cv::Scalar Bgr(const TraceColor& c) {
  return cv::Scalar(c.b, c.g, c.r);
}

// Image point of a trace point: as is in the image frame; through the
// ground calibration in the body frame (nullopt when not in front).
std::optional<cv::Point2d> ToImage(const Eigen::Vector2d& p, TraceFrame frame,
                                   const Observation& obs) {
  if (frame == TraceFrame::kImage) {
    return cv::Point2d(p.x(), p.y());
  }
  if (obs.camera == nullptr) {
    return std::nullopt;
  }
  const auto pixel = obs.camera->ProjectGround(p);
  if (!pixel) {
    return std::nullopt;
  }
  return cv::Point2d(pixel->x(), pixel->y());
}

// Colour of a candidate arc's score in [0, 1]: red (worst) to green.
cv::Scalar ScoreColour(double score) {
  const double s = std::clamp(score, 0.0, 1.0);
  return cv::Scalar(0, 255 * s, 255 * (1.0 - s));
}

void DrawTrace(const PlannerTrace& trace, const Observation& obs,
               cv::Mat* canvas) {
  for (const TracePolyline& line : trace.lines) {
    std::vector<cv::Point> points;
    for (const Eigen::Vector2d& p : line.points) {
      if (const auto q = ToImage(p, line.frame, obs)) {
        if (std::abs(q->x) < 1e5 && std::abs(q->y) < 1e5) {
          points.emplace_back(static_cast<int>(std::lround(q->x)),
                              static_cast<int>(std::lround(q->y)));
        }
      }
    }
    if (points.size() < 2) {
      continue;
    }
    const cv::Scalar colour =
        std::isnan(line.score) ? Bgr(line.color) : ScoreColour(line.score);
    cv::polylines(*canvas, points, false, colour, line.thickness, cv::LINE_AA);
  }
  for (const TracePoint& point : trace.points) {
    if (const auto q = ToImage(point.point, point.frame, obs)) {
      cv::circle(*canvas, *q, point.radius, Bgr(point.color), cv::FILLED,
                 cv::LINE_AA);
    }
  }
}

}  // namespace

cv::Mat RenderPlanningImage(const cv::Mat& labels, const Observation& obs,
                            const PlannerTrace& trace) {
  cv::Mat base = !trace.image.empty() ? trace.image : obs.mask;
  // A planner that uses no image still gets a canvas of the camera's size,
  // where its body-frame trace is drawn through the calibration.
  const cv::Size size = !labels.empty()         ? labels.size()
                        : obs.camera != nullptr ? cv::Size(obs.camera->width(),
                                                           obs.camera->height())
                                                : cv::Size(640, 480);
  cv::Mat planning;
  if (base.empty()) {
    planning = cv::Mat(size, CV_8UC3, cv::Scalar(40, 40, 40));
  } else {
    // Navigable pixels light grey, the rest dark.
    cv::Mat shaded;
    base.convertTo(shaded, CV_8U, 150.0 / 255.0, 60.0);
    cv::cvtColor(shaded, planning, cv::COLOR_GRAY2BGR);
  }
  DrawTrace(trace, obs, &planning);
  int y = 18;
  for (const auto& [key, value] : trace.notes) {
    cv::putText(planning, key + ": " + value, {8, y}, cv::FONT_HERSHEY_SIMPLEX,
                0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    y += 18;
  }
  for (const auto& [key, value] : trace.scalars) {
    char text[96];
    std::snprintf(text, sizeof(text), "%s: %.3f", key.c_str(), value);
    cv::putText(planning, text, {8, y}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    y += 16;
  }
  cv::Mat view = labels.empty() ? cv::Mat(size, CV_8UC3, cv::Scalar(0))
                                : ColorizeLabels(labels);
  cv::Mat out;
  cv::hconcat(view, planning, out);
  return out;
}

}  // namespace povbench
