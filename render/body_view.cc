#include "render/body_view.h"

#include <algorithm>
#include <cmath>

#include "common/scenario_geometry.h"
#include "world/geometry/geometry.h"

namespace povbench {

namespace {

constexpr double kAhead = 6.0;    // m shown ahead of the robot.
constexpr double kRobotAt = 0.8;  // Of the height, from the top.
const Rgb kBackground{40, 40, 40};
const Rgb kBeam{75, 75, 85};
const Rgb kReturn{230, 60, 50};
const Rgb kObstacle{150, 120, 90};
const Rgb kFootprint{90, 200, 90};

// Body frame (x forward, y left) to the canvas (up, left).
struct BodyToCanvas {
  cv::Point2d robot;
  double k;  // px per m

  cv::Point2d operator()(const Eigen::Vector2d& p) const {
    return {robot.x - p.y() * k, robot.y - p.x() * k};
  }
  std::vector<cv::Point2d> operator()(
      const std::vector<Eigen::Vector2d>& points) const {
    std::vector<cv::Point2d> out;
    for (const Eigen::Vector2d& p : points) {
      out.push_back((*this)(p));
    }
    return out;
  }
};

Rgb FromTrace(const TraceColor& c) {
  return {c.r, c.g, c.b};
}

void DrawScan(Canvas& canvas, const BodyToCanvas& to, const LaserScan& scan,
              double reach, double unit) {
  const Eigen::Vector2d sensor(scan.spec.mount_forward, 0.0);
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (std::isnan(r)) {
      continue;
    }
    const double a = scan.spec.angle(static_cast<int>(i));
    const Eigen::Vector2d ray(std::cos(a), std::sin(a));
    const bool hit = std::isfinite(r) && r <= reach;
    const Eigen::Vector2d end = sensor + (hit ? r : reach) * ray;
    canvas.Line(to(sensor), to(end), {kBeam, unit});
    if (hit) {
      canvas.Disc(to(end), 2.0 * unit, kReturn);
    }
  }
}

void DrawObstacles(Canvas& canvas, const BodyToCanvas& to,
                   const std::vector<Shape>& obstacles) {
  for (const Shape& shape : obstacles) {
    const ShapeDrawing drawing = shape.Geometry().draw;
    for (const Disc& d : drawing.discs) {
      canvas.Disc(to(d.center), d.radius * to.k, kObstacle);
    }
    for (const PointList& p : drawing.polygons) {
      canvas.Polygon(to(p), kObstacle);
    }
  }
}

void DrawTrace(Canvas& canvas, const BodyToCanvas& to,
               const PlannerTrace& trace, double unit) {
  for (const TracePolyline& line : trace.lines) {
    if (line.frame == TraceFrame::kBody) {
      const Rgb colour = std::isnan(line.score) ? FromTrace(line.color)
                                                : ScoreColour(line.score);
      canvas.Polyline(to(line.points), false,
                      {colour, std::max(1.0, line.thickness * unit)});
    }
  }
  for (const TracePoint& p : trace.points) {
    if (p.frame == TraceFrame::kBody) {
      canvas.Disc(to(p.point), p.radius * unit, FromTrace(p.color));
    }
  }
}

}  // namespace

void DrawBodyView(Canvas& canvas, const cv::Rect2d& where,
                  const PlanningSnapshot& s, double unit) {
  canvas.FillRect(where, kBackground);
  canvas.Clip(where);
  const double k = kRobotAt * where.height / kAhead;
  const BodyToCanvas to{
      {where.x + 0.5 * where.width, where.y + kRobotAt * where.height}, k};
  // Farther than the view's corners is out of sight.
  const double reach = std::hypot(where.width, where.height) / k;
  DrawObstacles(canvas, to, s.obstacles());
  if (s.scan()) {
    DrawScan(canvas, to, *s.scan(), reach, unit);
  }
  DrawTrace(canvas, to, s.trace(), unit);
  const Eigen::Vector2d goal = s.goal_body();
  if (goal.norm() > 1e-9) {
    const Eigen::Vector2d shown = goal * std::min(1.0, reach / goal.norm());
    canvas.Line(to(Eigen::Vector2d::Zero()), to(shown),
                {kGoalColour, 2.0 * unit, 6.0 * unit});
    canvas.Circle(to(goal), std::max(4.0 * unit, 0.3 * k),
                  {kGoalColour, 2.0 * unit});
  }
  canvas.Polyline(
      to(BoxCorners(Eigen::Vector2d::Zero(), s.robot().footprint, 0.0)), true,
      {kFootprint, 2.0 * unit});
  canvas.ResetClip();
}

std::vector<TraceLegendEntry> BodyViewLegend(const PlanningSnapshot& s) {
  std::vector<TraceLegendEntry> entries;
  if (s.scan()) {
    entries.push_back({"laser returns", kReturn, false});
  }
  if (!s.obstacles().empty()) {
    entries.push_back({"obstacles it knows", kObstacle, false});
  }
  entries.push_back({"robot (top down, forward up)", kFootprint, true});
  entries.push_back({"goal bearing", kGoalColour, true});
  return entries;
}

}  // namespace povbench
