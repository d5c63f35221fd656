#include "planners/navstack/costmap.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace povbench::navstack {

using Eigen::Vector2d;
using Eigen::Vector2i;

Costmap::Costmap(const CostmapSpec& spec, double size, const Vector2d& center)
    : spec_(spec) {
  const int n =
      std::max(1, static_cast<int>(std::lround(size / spec.resolution)));
  origin_ = center - Vector2d::Constant(0.5 * n * spec.resolution);
  obstacles_ = cv::Mat::zeros(n, n, CV_8U);
  cost_ = cv::Mat::zeros(n, n, CV_8U);
  distance_ = cv::Mat(n, n, CV_32F, cv::Scalar(1e6f));
}

double Costmap::ObstacleDistanceAt(const Vector2d& p) const {
  const Vector2i c = CellOf(p);
  if (c.x() < 0 || c.y() < 0 || c.x() >= cols() || c.y() >= rows()) {
    return 0.0;
  }
  return distance_.at<float>(c.y(), c.x()) * spec_.resolution;
}

Vector2d Costmap::CenterOf(int col, int row) const {
  return origin_ + spec_.resolution * Vector2d(col + 0.5, row + 0.5);
}

void Costmap::ClearRay(const Vector2d& from, const Vector2d& to,
                       bool* changed) {
  const Vector2i a = CellOf(from);
  const Vector2i b = CellOf(to);
  cv::LineIterator it(obstacles_, cv::Point(a.x(), a.y()),
                      cv::Point(b.x(), b.y()), 8);
  // The cell of the return itself stays: marking decides it.
  const bool ends_inside =
      b.x() >= 0 && b.y() >= 0 && b.x() < cols() && b.y() < rows();
  const int n = ends_inside ? it.count - 1 : it.count;
  for (int i = 0; i < n; ++i, ++it) {
    if (**it != 0) {
      **it = 0;
      *changed = true;
    }
  }
}

bool Costmap::Update(const Pose2& pose, const LaserScan& scan) {
  const Vector2d sensor = pose.Apply(Vector2d(scan.spec.mount_forward, 0.0));
  bool changed = false;
  const int beams = static_cast<int>(scan.ranges.size());
  // Clearing first, then marking, as costmap_2d's obstacle layer does, so
  // that a beam never clears another's return of this scan.
  for (int k = 0; k < beams; ++k) {
    const double r = scan.ranges[k];
    if (std::isnan(r)) {
      continue;
    }
    const double a = pose.yaw + scan.spec.angle(k);
    const double reach = std::min(r, spec_.raytrace_range);
    ClearRay(sensor, sensor + reach * Vector2d(std::cos(a), std::sin(a)),
             &changed);
  }
  for (int k = 0; k < beams; ++k) {
    const double r = scan.ranges[k];
    if (!(r < spec_.obstacle_range)) {
      continue;  // NaN, no return, or too far to trust.
    }
    const double a = pose.yaw + scan.spec.angle(k);
    const Vector2i c = CellOf(sensor + r * Vector2d(std::cos(a), std::sin(a)));
    if (c.x() >= 0 && c.y() >= 0 && c.x() < cols() && c.y() < rows()) {
      uint8_t& cell = obstacles_.at<uint8_t>(c.y(), c.x());
      changed = changed || cell == 0;
      cell = 255;
    }
  }
  return changed;
}

void Costmap::Inflate(const Vector2d& center, double radius) {
  const cv::Rect all(0, 0, cols(), rows());
  cv::Rect inner = all;
  if (radius > 0.0) {
    const Vector2i lo = CellOf(center - Vector2d::Constant(radius));
    const Vector2i hi = CellOf(center + Vector2d::Constant(radius));
    inner = cv::Rect(lo.x(), lo.y(), hi.x() - lo.x() + 1, hi.y() - lo.y() + 1) &
            all;
  }
  if (inner.empty()) {
    return;
  }
  // Obstacles up to the inflation radius outside the window still reach
  // into it: measure distances on a padded window.
  const int pad =
      static_cast<int>(std::ceil(spec_.inflation_radius / spec_.resolution)) +
      1;
  const cv::Rect outer =
      cv::Rect(inner.x - pad, inner.y - pad, inner.width + 2 * pad,
               inner.height + 2 * pad) &
      all;
  cv::Mat free = obstacles_(outer) == 0;
  cv::Mat distance;  // Cells to the nearest lethal cell's centre.
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double res = spec_.resolution;
  // costmap_2d inflates out to a whole number of cells.
  const double reach_cells =
      std::ceil(spec_.inflation_radius / res - 1e-9) + 1e-6;
  for (int row = inner.y; row < inner.y + inner.height; ++row) {
    const float* d = distance.ptr<float>(row - outer.y) + (inner.x - outer.x);
    uint8_t* out = cost_.ptr<uint8_t>(row) + inner.x;
    float* kept = distance_.ptr<float>(row) + inner.x;
    for (int i = 0; i < inner.width; ++i) {
      kept[i] = d[i];
      const double m = d[i] * res;
      uint8_t c = kFreeCost;
      if (d[i] == 0.0f) {
        c = kLethalCost;
      } else if (m <= spec_.inscribed_radius) {
        c = kInscribedCost;
      } else if (d[i] <= reach_cells) {
        c = static_cast<uint8_t>(252.0 *
                                 std::exp(-spec_.cost_scaling_factor *
                                          (m - spec_.inscribed_radius)));
      }
      out[i] = c;
    }
  }
}

void Costmap::Recentre(const Vector2d& center) {
  const double res = spec_.resolution;
  const Vector2d wanted = center - Vector2d::Constant(0.5 * cols() * res);
  const int dx =
      static_cast<int>(std::lround((wanted.x() - origin_.x()) / res));
  const int dy =
      static_cast<int>(std::lround((wanted.y() - origin_.y()) / res));
  if (dx == 0 && dy == 0) {
    return;
  }
  cv::Mat moved = cv::Mat::zeros(obstacles_.size(), CV_8U);
  const cv::Rect all(0, 0, cols(), rows());
  const cv::Rect kept = cv::Rect(dx, dy, cols(), rows()) & all;  // Old cells.
  if (!kept.empty()) {
    obstacles_(kept).copyTo(moved(kept - cv::Point(dx, dy)));
  }
  obstacles_ = moved;
  cost_ = cv::Mat::zeros(obstacles_.size(), CV_8U);
  distance_ = cv::Mat(obstacles_.size(), CV_32F, cv::Scalar(1e6f));
  origin_ += res * Vector2d(dx, dy);
}

void Costmap::ResetBeyond(const Vector2d& center, double distance) {
  const Vector2i lo = CellOf(center - Vector2d::Constant(distance));
  const Vector2i hi = CellOf(center + Vector2d::Constant(distance));
  const cv::Rect keep =
      cv::Rect(lo.x(), lo.y(), hi.x() - lo.x() + 1, hi.y() - lo.y() + 1) &
      cv::Rect(0, 0, cols(), rows());
  cv::Mat kept = cv::Mat::zeros(obstacles_.size(), CV_8U);
  if (!keep.empty()) {
    obstacles_(keep).copyTo(kept(keep));
  }
  obstacles_ = kept;
}

}  // namespace povbench::navstack
