#include "planners/motion/obstacle_field.h"

#include <algorithm>
#include <cmath>

namespace povbench::motion {

using Eigen::Vector2d;

PointObstacleField::PointObstacleField(std::vector<Vector2d> points,
                                       double cell)
    : points_(std::move(points)), cell_(cell) {
  if (points_.empty()) {
    return;
  }
  Vector2d lo = points_.front();
  Vector2d hi = points_.front();
  for (const Vector2d& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  origin_ = lo;
  nx_ = static_cast<int>((hi.x() - lo.x()) / cell_) + 1;
  ny_ = static_cast<int>((hi.y() - lo.y()) / cell_) + 1;
  cells_.resize(static_cast<size_t>(nx_) * ny_);
  for (size_t i = 0; i < points_.size(); ++i) {
    const int x = static_cast<int>((points_[i].x() - lo.x()) / cell_);
    const int y = static_cast<int>((points_[i].y() - lo.y()) / cell_);
    cells_[static_cast<size_t>(y) * nx_ + x].push_back(static_cast<int>(i));
  }
}

double PointObstacleField::Clearance(const FootprintPose& pose, double hx,
                                     double hy, double cap) const {
  if (points_.empty()) {
    return cap;
  }
  // Points farther than circumscribed radius + cap from the centre cannot
  // be nearer than cap to the footprint.
  const double reach = std::hypot(hx, hy) + cap;
  const int x0 = std::max(
      0, static_cast<int>(std::floor((pose.x - reach - origin_.x()) / cell_)));
  const int x1 = std::min(
      nx_ - 1,
      static_cast<int>(std::floor((pose.x + reach - origin_.x()) / cell_)));
  const int y0 = std::max(
      0, static_cast<int>(std::floor((pose.y - reach - origin_.y()) / cell_)));
  const int y1 = std::min(
      ny_ - 1,
      static_cast<int>(std::floor((pose.y + reach - origin_.y()) / cell_)));
  double best = cap;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      for (int i : cells_[static_cast<size_t>(y) * nx_ + x]) {
        best = std::min(best, FootprintPointDistance(pose, hx, hy, points_[i]));
        if (best == 0.0) {
          return 0.0;
        }
      }
    }
  }
  return best;
}

namespace {

// The poses' bounding box grown by `reach`.
void ArcBox(const std::vector<FootprintPose>& poses, double reach, Vector2d* lo,
            Vector2d* hi) {
  *lo = Vector2d(poses.front().x, poses.front().y);
  *hi = *lo;
  for (const FootprintPose& p : poses) {
    *lo = lo->cwiseMin(Vector2d(p.x, p.y));
    *hi = hi->cwiseMax(Vector2d(p.x, p.y));
  }
  *lo -= Vector2d(reach, reach);
  *hi += Vector2d(reach, reach);
}

}  // namespace

int PointObstacleField::Clearances(const std::vector<FootprintPose>& poses,
                                   double hx, double hy, double cap,
                                   std::vector<double>* out) const {
  out->assign(poses.size(), cap);
  if (points_.empty() || poses.empty()) {
    return -1;
  }
  Vector2d lo, hi;
  ArcBox(poses, std::hypot(hx, hy) + cap, &lo, &hi);
  near_.clear();
  const int x0 =
      std::max(0, static_cast<int>(std::floor((lo.x() - origin_.x()) / cell_)));
  const int x1 = std::min(
      nx_ - 1, static_cast<int>(std::floor((hi.x() - origin_.x()) / cell_)));
  const int y0 =
      std::max(0, static_cast<int>(std::floor((lo.y() - origin_.y()) / cell_)));
  const int y1 = std::min(
      ny_ - 1, static_cast<int>(std::floor((hi.y() - origin_.y()) / cell_)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      for (int i : cells_[static_cast<size_t>(y) * nx_ + x]) {
        near_.push_back(i);
      }
    }
  }
  const double circumscribed = std::hypot(hx, hy);
  for (size_t k = 0; k < poses.size(); ++k) {
    const Vector2d at(poses[k].x, poses[k].y);
    double best = cap;
    for (int i : near_) {
      // A point farther from the centre than the circumscribed radius plus
      // the best so far cannot be nearer to the footprint.
      if ((points_[i] - at).squaredNorm() >
          (circumscribed + best) * (circumscribed + best)) {
        continue;
      }
      best =
          std::min(best, FootprintPointDistance(poses[k], hx, hy, points_[i]));
      if (best == 0.0) {
        break;
      }
    }
    (*out)[k] = best;
    if (best == 0.0) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

ShapeObstacleField::ShapeObstacleField(std::vector<ReferenceObstacle> shapes)
    : shapes_(std::move(shapes)) {
  for (const ReferenceObstacle& s : shapes_) {
    if (s.is_circle) {
      centres_.push_back(s.center);
      radii_.push_back(s.radius);
      continue;
    }
    Vector2d c = Vector2d::Zero();
    for (const Vector2d& p : s.polygon) {
      c += p;
    }
    c /= static_cast<double>(std::max<size_t>(1, s.polygon.size()));
    double r = 0.0;
    for (const Vector2d& p : s.polygon) {
      r = std::max(r, (p - c).norm());
    }
    centres_.push_back(c);
    radii_.push_back(r);
  }
}

double ShapeObstacleField::Clearance(const FootprintPose& pose, double hx,
                                     double hy, double cap) const {
  const double reach = std::hypot(hx, hy) + cap;
  const Vector2d at(pose.x, pose.y);
  double best = cap;
  for (size_t i = 0; i < shapes_.size(); ++i) {
    if ((centres_[i] - at).norm() - radii_[i] > reach) {
      continue;
    }
    const ReferenceObstacle& s = shapes_[i];
    const double d =
        s.is_circle ? FootprintCircleDistance(pose, hx, hy, s.center, s.radius)
                    : FootprintPolygonDistance(pose, hx, hy, s.polygon);
    best = std::min(best, d);
    if (best == 0.0) {
      return 0.0;
    }
  }
  return best;
}

int ShapeObstacleField::Clearances(const std::vector<FootprintPose>& poses,
                                   double hx, double hy, double cap,
                                   std::vector<double>* out) const {
  out->assign(poses.size(), cap);
  if (shapes_.empty() || poses.empty()) {
    return -1;
  }
  const double circumscribed = std::hypot(hx, hy);
  Vector2d lo, hi;
  ArcBox(poses, circumscribed + cap, &lo, &hi);
  near_.clear();
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const Vector2d& c = centres_[i];
    const double r = radii_[i];
    if (c.x() + r >= lo.x() && c.x() - r <= hi.x() && c.y() + r >= lo.y() &&
        c.y() - r <= hi.y()) {
      near_.push_back(static_cast<int>(i));
    }
  }
  for (size_t k = 0; k < poses.size(); ++k) {
    const Vector2d at(poses[k].x, poses[k].y);
    double best = cap;
    for (int i : near_) {
      // The bounding circles give a lower bound; skip what cannot be nearer.
      if ((centres_[i] - at).norm() - radii_[i] - circumscribed >= best) {
        continue;
      }
      const ReferenceObstacle& s = shapes_[i];
      best = std::min(
          best,
          s.is_circle
              ? FootprintCircleDistance(poses[k], hx, hy, s.center, s.radius)
              : FootprintPolygonDistance(poses[k], hx, hy, s.polygon));
      if (best == 0.0) {
        break;
      }
    }
    (*out)[k] = best;
    if (best == 0.0) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

}  // namespace povbench::motion
