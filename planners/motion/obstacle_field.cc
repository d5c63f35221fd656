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
  // The points by cell (a stable counting sort), and each cell's box.
  const size_t cells = static_cast<size_t>(nx_) * ny_;
  std::vector<uint32_t> cell_of(points_.size());
  cell_begin_.assign(cells + 1, 0);
  for (size_t i = 0; i < points_.size(); ++i) {
    const int x = static_cast<int>((points_[i].x() - lo.x()) / cell_);
    const int y = static_cast<int>((points_[i].y() - lo.y()) / cell_);
    cell_of[i] = static_cast<uint32_t>(static_cast<size_t>(y) * nx_ + x);
    ++cell_begin_[cell_of[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) {
    cell_begin_[c + 1] += cell_begin_[c];
  }
  by_cell_.resize(points_.size());
  cell_lo_.assign(cells, Vector2d::Zero());
  cell_hi_.assign(cells, Vector2d::Zero());
  std::vector<uint32_t> next(cell_begin_.begin(), cell_begin_.end() - 1);
  for (size_t i = 0; i < points_.size(); ++i) {
    const uint32_t c = cell_of[i];
    const bool first = next[c] == cell_begin_[c];
    cell_lo_[c] = first ? points_[i] : cell_lo_[c].cwiseMin(points_[i]);
    cell_hi_[c] = first ? points_[i] : cell_hi_[c].cwiseMax(points_[i]);
    by_cell_[next[c]++] = points_[i];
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
  const CellRange cells = CellsOf(Vector2d(pose.x - reach, pose.y - reach),
                                  Vector2d(pose.x + reach, pose.y + reach));
  double best = cap;
  for (int y = cells.y0; y <= cells.y1; ++y) {
    for (int x = cells.x0; x <= cells.x1; ++x) {
      const size_t c = static_cast<size_t>(y) * nx_ + x;
      for (uint32_t i = cell_begin_[c]; i < cell_begin_[c + 1]; ++i) {
        best =
            std::min(best, FootprintPointDistance(pose, hx, hy, by_cell_[i]));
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
// returns a value not below `best` when it cannot beat it). `*nearest`
// becomes the candidate that gave the least, when one did.
template <typename Ids, typename Skip, typename Distance, typename Id>
double NearestUntilContact(const Ids& ids, double best, Skip skip,
                           Distance distance, Id* nearest) {
  for (const auto i : ids) {
    if (skip(i, best)) {
      continue;
    }
    const double d = distance(i, best);
    if (d < best) {
      best = d;
      *nearest = i;
    }
    if (best == 0.0) {
      break;
    }
  }
  return best;
}

// The same, when which candidate gave the least does not matter.
template <typename Ids, typename Skip, typename Distance>
double NearestUntilContact(const Ids& ids, double best, Skip skip,
                           Distance distance) {
  std::ranges::range_value_t<Ids> nearest{};
  return NearestUntilContact(ids, best, skip, distance, &nearest);
}

// Along an arc the nearest obstacle of one pose is most often the nearest
// of the next, so each pose measures the previous pose's nearest first:
// its bound then starts near its final value, and the tests that follow
// pass most of the rest. The least is the same whatever the order the
// candidates are measured in, so the answer does not change. (Measured:
// i-DWA's action about 10 % faster. The shape field gains nothing from
// it on the paper's maps and loses a third among ten circles, where most
// poses have nothing in reach.)
template <typename Id>
class WarmStart {
 public:
  static constexpr Id kNone = static_cast<Id>(-1);

  // The bound a pose starts from: `bound` (the arc's least so far), or
  // the previous nearest's distance, measured by `distance(i, bound)`,
  // where that is below it.
  template <typename Distance>
  double Begin(double bound, Distance distance) {
    nearest = kNone;
    if (previous_ == kNone) {
      return bound;
    }
    const double d = distance(previous_, bound);
    if (d < bound) {
      nearest = previous_;
      return d;
    }
    return bound;
  }
  // After the pose: `nearest` is its nearest, kNone when none was below
  // the bound it started from; then the one before stays the guess.
  void End() {
    if (nearest != kNone) {
      previous_ = nearest;
    }
  }

  Id nearest = kNone;  // This pose's nearest so far.

 private:
  Id previous_ = kNone;  // The previous pose's nearest.
};

}  // namespace

ArcClearance PointObstacleField::ClearanceAlong(
    const std::vector<FootprintPose>& poses, double hx, double hy,
    double cap) const {
  ArcClearance arc{cap, -1};
  if (points_.empty() || poses.empty()) {
    return arc;
  }
  Vector2d lo, hi;
  ArcBox(poses, std::hypot(hx, hy) + cap, &lo, &hi);
  GatherNearCells(lo, hi);
  const double circumscribed = std::hypot(hx, hy);
  WarmStart<uint32_t> warm;
  for (size_t k = 0; k < poses.size(); ++k) {
    const Vector2d at(poses[k].x, poses[k].y);
    auto distance = [&](uint32_t i, double so_far) {
      return FootprintPointDistanceBelow(poses[k], hx, hy, by_cell_[i], so_far);
    };
    double best = warm.Begin(arc.least, distance);
    for (const uint32_t c : near_cells_) {
      // A point farther from the centre than the circumscribed radius plus
      // the best so far cannot be nearer to the footprint. The cell's box
      // holds its points, so its gap from the centre is below every point's
      // distance (rounding included: both are the same monotone arithmetic)
      // and passing the cell passes only points that the test per point
      // would pass.
      const double reach = (circumscribed + best) * (circumscribed + best);
      const Vector2d gap(
          std::max({cell_lo_[c].x() - at.x(), at.x() - cell_hi_[c].x(), 0.0}),
          std::max({cell_lo_[c].y() - at.y(), at.y() - cell_hi_[c].y(), 0.0}));
      if (gap.squaredNorm() > reach) {
        continue;
      }
      best = NearestUntilContact(
          std::views::iota(cell_begin_[c], cell_begin_[c + 1]), best,
          [&](uint32_t i, double so_far) {
            return (by_cell_[i] - at).squaredNorm() >
                   (circumscribed + so_far) * (circumscribed + so_far);
          },
          distance, &warm.nearest);
      if (best == 0.0) {
        break;
      }
    }
    warm.End();
    arc.least = best;
    if (best == 0.0) {
      arc.contact = static_cast<int>(k);
      return arc;
    }
  }
  return arc;
}

PointObstacleField::CellRange PointObstacleField::CellsOf(
    const Vector2d& lo, const Vector2d& hi) const {
  auto cell = [&](double at, double origin) {
    return static_cast<int>(std::floor((at - origin) / cell_));
  };
  return {std::max(0, cell(lo.x(), origin_.x())),
          std::min(nx_ - 1, cell(hi.x(), origin_.x())),
          std::max(0, cell(lo.y(), origin_.y())),
          std::min(ny_ - 1, cell(hi.y(), origin_.y()))};
}

void PointObstacleField::GatherNearCells(const Vector2d& lo,
                                         const Vector2d& hi) const {
  near_cells_.clear();
  const CellRange cells = CellsOf(lo, hi);
  for (int y = cells.y0; y <= cells.y1; ++y) {
    for (int x = cells.x0; x <= cells.x1; ++x) {
      const size_t c = static_cast<size_t>(y) * nx_ + x;
      if (cell_begin_[c] < cell_begin_[c + 1]) {
        near_cells_.push_back(static_cast<uint32_t>(c));
      }
    }
  }
}

ShapeObstacleField::ShapeObstacleField(std::vector<Shape> shapes)
    : shapes_(std::move(shapes)) {
  for (const Shape& s : shapes_) {
    bounds_.push_back(s.BoundingCircle());
    Box box{bounds_.back().center - Vector2d::Constant(bounds_.back().radius),
            bounds_.back().center + Vector2d::Constant(bounds_.back().radius),
            false};
    switch (s.kind()) {
      case ShapeKind::kCircle:
        break;
      case ShapeKind::kBox:
      case ShapeKind::kPolygon:
        if (!s.outline().empty()) {
          box = {s.outline().front(), s.outline().front(), true};
          for (const Vector2d& p : s.outline()) {
            box.lo = box.lo.cwiseMin(p);
            box.hi = box.hi.cwiseMax(p);
          }
        }
        break;
    }
    boxes_.push_back(box);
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

ArcClearance ShapeObstacleField::ClearanceAlong(
    const std::vector<FootprintPose>& poses, double hx, double hy,
    double cap) const {
  ArcClearance arc{cap, -1};
  if (shapes_.empty() || poses.empty()) {
    return arc;
  }
  const double circumscribed = std::hypot(hx, hy);
  Vector2d lo, hi;
  ArcBox(poses, circumscribed + cap, &lo, &hi);
  near_.clear();
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const Box& b = boxes_[i];
    if (b.hi.x() >= lo.x() && b.lo.x() <= hi.x() && b.hi.y() >= lo.y() &&
        b.lo.y() <= hi.y()) {
      near_.push_back(static_cast<int>(i));
    }
  }
  for (size_t k = 0; k < poses.size(); ++k) {
    const Vector2d at(poses[k].x, poses[k].y);
    arc.least = NearestUntilContact(
        near_, arc.least,
        [&](int i, double so_far) {
          // The bounding circle gives a lower bound of the distance from
          // the centre; so does a polygon's box, the tighter one for a
          // long wall. A circle's box is never tighter than its circle, so
          // a circle takes the one square root.
          if ((bounds_[i].center - at).norm() - bounds_[i].radius -
                  circumscribed >=
              so_far) {
            return true;
          }
          const Box& b = boxes_[i];
          if (!b.of_polygon) {
            return false;
          }
          const Vector2d gap(
              std::max({b.lo.x() - at.x(), at.x() - b.hi.x(), 0.0}),
              std::max({b.lo.y() - at.y(), at.y() - b.hi.y(), 0.0}));
          return gap.norm() - circumscribed >= so_far;
        },
        [&](int i, double so_far) {
          return FootprintShapeDistance(poses[k], hx, hy, shapes_[i], so_far);
        });
    if (arc.least == 0.0) {
      arc.contact = static_cast<int>(k);
      return arc;
    }
  }
  return arc;
}

}  // namespace povbench::motion
