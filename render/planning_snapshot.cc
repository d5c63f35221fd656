#include "render/planning_snapshot.h"

#include <cmath>

#include <opencv2/imgcodecs.hpp>

namespace povbench {

namespace {

// Fast over small: a video's thousands of snapshots are compressed once
// and read once.
std::vector<uchar> Png(const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!image.empty()) {
    cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 1});
  }
  return bytes;
}

cv::Mat FromPng(const std::vector<uchar>& bytes) {
  return bytes.empty() ? cv::Mat() : cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
}

// The image point of a body-frame point, if it is in front of the camera
// and not absurdly far outside the image.
std::optional<Eigen::Vector2d> Project(const CameraModel& camera,
                                       const Eigen::Vector2d& body) {
  const auto pixel = camera.ProjectGround(body);
  if (!pixel || std::abs(pixel->x()) > 1e5 || std::abs(pixel->y()) > 1e5) {
    return std::nullopt;
  }
  return Eigen::Vector2d(pixel->x(), pixel->y());
}

// The trace with every body-frame mark in image pixels.
PlannerTrace InImage(const PlannerTrace& trace, const CameraModel& camera) {
  PlannerTrace out = trace;
  out.image.release();
  for (TracePolyline& line : out.lines) {
    if (line.frame == TraceFrame::kBody) {
      std::vector<Eigen::Vector2d> points;
      for (const Eigen::Vector2d& p : line.points) {
        if (const auto q = Project(camera, p)) {
          points.push_back(*q);
        }
      }
      line.points = std::move(points);
      line.frame = TraceFrame::kImage;
    }
  }
  std::vector<TracePoint> points;
  for (TracePoint p : out.points) {
    if (p.frame == TraceFrame::kBody) {
      const auto q = Project(camera, p.point);
      if (!q) {
        continue;
      }
      p.point = *q;
      p.frame = TraceFrame::kImage;
    }
    points.push_back(p);
  }
  out.points = std::move(points);
  return out;
}

}  // namespace

PlanningSnapshot::PlanningSnapshot(const cv::Mat& labels,
                                   const Observation& obs,
                                   const PlannerTrace& trace)
    : labels_png_(Png(labels)),
      base_png_(Png(!trace.image.empty() ? trace.image : obs.mask)),
      robot_(obs.robot),
      goal_body_(obs.goal_body) {
  // A planner that looks at no image (a full-knowledge or a laser planner
  // is handed the camera's model all the same) gets the top-down view.
  has_camera_ = !labels_png_.empty() || !base_png_.empty();
  image_size_ = !labels.empty() ? labels.size()
                : obs.camera != nullptr
                    ? cv::Size(obs.camera->width(), obs.camera->height())
                    : cv::Size(640, 480);
  trace_ = has_camera_ && obs.camera != nullptr ? InImage(trace, *obs.camera)
                                                : trace;
  trace_.image.release();
  if (obs.scan != nullptr) {
    scan_ = *obs.scan;
  }
  if (obs.reference_obstacles != nullptr) {
    obstacles_ = *obs.reference_obstacles;
  }
}

cv::Mat PlanningSnapshot::labels() const {
  return FromPng(labels_png_);
}

cv::Mat PlanningSnapshot::base() const {
  return FromPng(base_png_);
}

}  // namespace povbench
