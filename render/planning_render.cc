#include "render/planning_render.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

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

// The unit of a built-in planner's scalar, by name; names a planner of
// another origin uses get a unit from their suffix (_px, _m, _s, _rad).
std::string ScalarUnit(const std::string& name) {
  static const std::map<std::string, std::string> kUnits = {
      {"theta", "rad"},
      {"phi", "rad"},
      {"dphi_dt", "rad/s"},
      {"lambda_px", "px"},
      {"hog_f1", "rad"},
      {"hog_f2", "px"},
      {"safety_scale", "x"},
      {"candidates", "arcs"},
      {"rejected_collision", "arcs"},
      {"obstacle_points", "points"}};
  if (const auto it = kUnits.find(name); it != kUnits.end()) {
    return it->second;
  }
  for (const char* suffix : {"_px", "_m", "_s", "_rad"}) {
    const std::string s(suffix);
    if (name.size() > s.size() &&
        name.compare(name.size() - s.size(), s.size(), s) == 0) {
      return s.substr(1);
    }
  }
  return "";
}

// "name: value unit", a whole number without decimals (a count is 231,
// not 231.000).
std::string ScalarText(const std::string& name, double value) {
  char number[64];
  if (std::isfinite(value) && value == std::round(value) &&
      std::abs(value) < 1e9) {
    std::snprintf(number, sizeof(number), "%.0f", value);
  } else {
    std::snprintf(number, sizeof(number), "%.3f", value);
  }
  const std::string unit = ScalarUnit(name);
  return name + ": " + number + (unit.empty() ? "" : " " + unit);
}

// One legend entry: a mark drawn as the trace draws it, and its name.
struct LegendEntry {
  std::string name;
  cv::Scalar colour;
  bool line = false;
};

std::vector<LegendEntry> LegendEntries(const PlannerTrace& trace) {
  std::vector<LegendEntry> entries;
  const auto add = [&](const std::string& name, cv::Scalar colour, bool line) {
    for (const LegendEntry& e : entries) {
      if (e.name == name) {
        return;
      }
    }
    entries.push_back({name, colour, line});
  };
  bool scored = false;
  for (const TracePolyline& l : trace.lines) {
    if (std::isnan(l.score)) {
      add(l.name, Bgr(l.color), true);
    } else {
      scored = true;
    }
  }
  for (const TracePoint& p : trace.points) {
    add(p.name, Bgr(p.color), false);
  }
  if (scored) {
    add("arcs: green best .. red worst score", ScoreColour(1.0), true);
  }
  return entries;
}

// A strip under the planning images: every mark of the trace named, and
// what the shading means.
cv::Mat Legend(const PlannerTrace& trace, int width, bool shaded) {
  std::vector<LegendEntry> entries = LegendEntries(trace);
  if (shaded) {
    entries.push_back({"light: navigable, dark: not", {150, 150, 150}, false});
  }
  const int row_height = 20;
  const int per_row = std::max(1, width / 260);
  // At least three rows, so that the images of one episode keep one size
  // while marks come and go (a video's frames must).
  const int rows =
      std::max(3, (static_cast<int>(entries.size()) + per_row - 1) / per_row);
  cv::Mat legend(rows * row_height + 6, width, CV_8UC3, cv::Scalar(30, 30, 30));
  for (size_t i = 0; i < entries.size(); ++i) {
    const int x = 8 + static_cast<int>(i % per_row) * (width / per_row);
    const int y = 14 + static_cast<int>(i / per_row) * row_height;
    if (entries[i].line) {
      cv::line(legend, {x, y - 4}, {x + 18, y - 4}, entries[i].colour, 2,
               cv::LINE_AA);
    } else {
      cv::circle(legend, {x + 9, y - 4}, 5, entries[i].colour, cv::FILLED,
                 cv::LINE_AA);
    }
    cv::putText(legend, entries[i].name, {x + 24, y}, cv::FONT_HERSHEY_SIMPLEX,
                0.42, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return legend;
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
    cv::putText(planning, ScalarText(key, value), {8, y},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
    y += 16;
  }
  cv::Mat view = labels.empty() ? cv::Mat(size, CV_8UC3, cv::Scalar(0))
                                : ColorizeLabels(labels);
  cv::Mat images;
  cv::hconcat(view, planning, images);
  cv::Mat out;
  cv::vconcat(images, Legend(trace, images.cols, !base.empty()), out);
  return out;
}

}  // namespace povbench
