#include "planners/motion/obstacle_field.h"

#include <algorithm>
#include <cmath>
#include <ranges>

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
        best = std::min(
            best, FootprintPointDistanceBelow(pose, hx, hy, points_[i], best));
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

// The least of `best` and the distances of the candidates `ids`, stopping
// at the first contact (0): `skip(i, best)` tells a candidate that cannot
// be nearer than the best so far, `distance(i, best)` measures one (or
// returns a value not below `best` when it cannot beat it).
template <typename Ids, typename Skip, typename Distance>
double NearestUntilContact(const Ids& ids, double best, Skip skip,
                           Distance distance) {
  for (const auto i : ids) {
    if (skip(i, best)) {
      continue;
    }
    best = std::min(best, distance(i, best));
    if (best == 0.0) {
      break;
    }
  }
  return best;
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
    const double best = NearestUntilContact(
        near_, cap,
        [&](int i, double so_far) {
          // A point farther from the centre than the circumscribed radius
          // plus the best so far cannot be nearer to the footprint.
          return (points_[i] - at).squaredNorm() >
                 (circumscribed + so_far) * (circumscribed + so_far);
        },
        [&](int i, double so_far) {
          return FootprintPointDistanceBelow(poses[k], hx, hy, points_[i],
                                             so_far);
        });
    (*out)[k] = best;
    if (best == 0.0) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

ShapeObstacleField::ShapeObstacleField(std::vector<Shape> shapes)
    : shapes_(std::move(shapes)) {
  for (const Shape& s : shapes_) {
    bounds_.push_back(s.BoundingCircle());
  }
}

double ShapeObstacleField::Clearance(const FootprintPose& pose, double hx,
                                     double hy, double cap) const {
  const double reach = std::hypot(hx, hy) + cap;
  const Vector2d at(pose.x, pose.y);
  return NearestUntilContact(
      std::views::iota(size_t{0}, shapes_.size()), cap,
      [&](size_t i, double) {
        return (bounds_[i].center - at).norm() - bounds_[i].radius > reach;
      },
      [&](size_t i, double) {
        return FootprintShapeDistance(pose, hx, hy, shapes_[i]);
      });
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
    const Vector2d& c = bounds_[i].center;
    const double r = bounds_[i].radius;
    if (c.x() + r >= lo.x() && c.x() - r <= hi.x() && c.y() + r >= lo.y() &&
        c.y() - r <= hi.y()) {
      near_.push_back(static_cast<int>(i));
    }
  }
  for (size_t k = 0; k < poses.size(); ++k) {
    const Vector2d at(poses[k].x, poses[k].y);
    const double best = NearestUntilContact(
        near_, cap,
        [&](int i, double so_far) {
          // The bounding circles give a lower bound; skip what cannot be
          // nearer.
          return (bounds_[i].center - at).norm() - bounds_[i].radius -
                     circumscribed >=
                 so_far;
        },
        [&](int i, double) {
          return FootprintShapeDistance(poses[k], hx, hy, shapes_[i]);
        });
    (*out)[k] = best;
    if (best == 0.0) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

}  // namespace povbench::motion
