#include "world/sim/shortest_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "world/sim/circle_math.h"

namespace povbench {

using Eigen::Vector2d;

namespace {

using circle_math::AngleOf;
using circle_math::CcwSweep;
using circle_math::OnCircle;

// Free-space tests accept touching within this tolerance: tangent segments
// touch their circles exactly, up to rounding.
constexpr double kEpsilon = 1e-7;
constexpr double kArcStep = 0.01;  // m

}  // namespace

ShortestPathPlanner::ShortestPathPlanner(const Scenario& scenario,
                                         double radius)
    : radius_(radius),
      walls_(scenario.walls),
      arena_size_(scenario.arena_size) {
  for (const Obstacle& o : scenario.obstacles) {
    if (!o.is_moving()) {
      obstacles_.push_back(o);
    }
  }
  // Circles: grown discs, and vertex circles at convex polygon corners.
  for (const Obstacle& o : obstacles_) {
    for (const Shape::Circle& c : o.shape.CornerCircles(radius_)) {
      circles_.push_back({c.center, c.radius});
    }
  }
  // Grid over the obstacles' bounding boxes grown by the radius.
  Vector2d lo(0.0, 0.0);
  Vector2d hi = arena_size_;
  for (const Obstacle& o : obstacles_) {
    const double b = o.shape.BoundingRadius() + radius_;
    lo = lo.cwiseMin(o.shape.center() - Vector2d(b, b));
    hi = hi.cwiseMax(o.shape.center() + Vector2d(b, b));
  }
  grid_origin_ = lo;
  grid_nx_ =
      std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / grid_cell_)));
  grid_ny_ =
      std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / grid_cell_)));
  grid_.resize(static_cast<size_t>(grid_nx_) * grid_ny_);
  for (size_t k = 0; k < obstacles_.size(); ++k) {
    const Obstacle& o = obstacles_[k];
    const double b = o.shape.BoundingRadius() + radius_;
    const Vector2d c = o.shape.center();
    const int x0 = std::clamp(
        static_cast<int>((c.x() - b - lo.x()) / grid_cell_), 0, grid_nx_ - 1);
    const int x1 = std::clamp(
        static_cast<int>((c.x() + b - lo.x()) / grid_cell_), 0, grid_nx_ - 1);
    const int y0 = std::clamp(
        static_cast<int>((c.y() - b - lo.y()) / grid_cell_), 0, grid_ny_ - 1);
    const int y1 = std::clamp(
        static_cast<int>((c.y() + b - lo.y()) / grid_cell_), 0, grid_ny_ - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        grid_[static_cast<size_t>(y) * grid_nx_ + x].push_back(
            static_cast<int>(k));
      }
    }
  }
  BuildGraph();
}

template <typename Visit>
bool ShortestPathPlanner::EveryCellAlong(const Vector2d& a, const Vector2d& b,
                                         Visit visit) const {
  // Cells the segment passes through (Amanatides-Woo traversal), from a to
  // b; stops at the first cell that `visit` rejects.
  const Vector2d pa = (a - grid_origin_) / grid_cell_;
  const Vector2d pb = (b - grid_origin_) / grid_cell_;
  int x = static_cast<int>(std::floor(pa.x()));
  int y = static_cast<int>(std::floor(pa.y()));
  const int x_end = static_cast<int>(std::floor(pb.x()));
  const int y_end = static_cast<int>(std::floor(pb.y()));
  const Vector2d d = pb - pa;
  const int step_x = d.x() > 0 ? 1 : -1;
  const int step_y = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double t_dx = d.x() != 0.0 ? std::abs(1.0 / d.x()) : inf;
  const double t_dy = d.y() != 0.0 ? std::abs(1.0 / d.y()) : inf;
  double t_x = d.x() != 0.0
                   ? ((step_x > 0 ? (x + 1 - pa.x()) : (pa.x() - x)) * t_dx)
                   : inf;
  double t_y = d.y() != 0.0
                   ? ((step_y > 0 ? (y + 1 - pa.y()) : (pa.y() - y)) * t_dy)
                   : inf;
  for (int guard = 0; guard < 100000; ++guard) {
    if (x >= 0 && y >= 0 && x < grid_nx_ && y < grid_ny_ &&
        !visit(grid_[static_cast<size_t>(y) * grid_nx_ + x])) {
      return false;
    }
    if (x == x_end && y == y_end) {
      break;
    }
    if (t_x < t_y) {
      if (t_x > 1.0)
        break;
      t_x += t_dx;
      x += step_x;
    } else {
      if (t_y > 1.0)
        break;
      t_y += t_dy;
      y += step_y;
    }
  }
  return true;
}

void ShortestPathPlanner::ObstacleStamps::NextSegment() {
  if (++current_ == 0) {  // Wrapped: forget every stamp.
    std::fill(stamps_.begin(), stamps_.end(), 0);
    current_ = 1;
  }
}

bool ShortestPathPlanner::ObstacleStamps::FirstVisit(int k) {
  if (stamps_[k] == current_) {
    return false;
  }
  stamps_[k] = current_;
  return true;
}

bool ShortestPathPlanner::SegmentFree(const Vector2d& a, const Vector2d& b,
                                      ObstacleStamps* tested) const {
  if (walls_) {
    for (const Vector2d& p : {a, b}) {
      if (p.x() < radius_ - kEpsilon || p.y() < radius_ - kEpsilon ||
          p.x() > arena_size_.x() - radius_ + kEpsilon ||
          p.y() > arena_size_.y() - radius_ + kEpsilon) {
        return false;
      }
    }
  }
  // An obstacle within the radius of the segment has its grown box in a
  // cell the segment passes through. The cells are tested in order from a
  // and the test ends at the first obstacle that blocks: in a forest most
  // bitangents are blocked near their start. An obstacle in several cells
  // is tested once.
  tested->NextSegment();
  return EveryCellAlong(a, b, [&](const std::vector<int>& cell) {
    for (int k : cell) {
      if (tested->FirstVisit(k) &&
          obstacles_[k].shape.SegmentDistance(a, b) < radius_ - kEpsilon) {
        return false;
      }
    }
    return true;
  });
}

double ShortestPathPlanner::PointClearanceMargin(const Vector2d& p) const {
  // Distance to the nearest obstacle or wall minus the radius.
  double best = std::numeric_limits<double>::infinity();
  if (walls_) {
    best = std::min(
        {p.x(), p.y(), arena_size_.x() - p.x(), arena_size_.y() - p.y()});
  }
  const int x =
      static_cast<int>(std::floor((p.x() - grid_origin_.x()) / grid_cell_));
  const int y =
      static_cast<int>(std::floor((p.y() - grid_origin_.y()) / grid_cell_));
  if (x >= 0 && y >= 0 && x < grid_nx_ && y < grid_ny_) {
    for (int k : grid_[static_cast<size_t>(y) * grid_nx_ + x]) {
      best = std::min(best, obstacles_[k].shape.DistanceTo(p));
    }
  }
  return best - radius_;
}

bool ShortestPathPlanner::IsFree(const Vector2d& p) const {
  return PointClearanceMargin(p) >= -kEpsilon;
}

bool ShortestPathPlanner::ArcFree(int circle, double from, double to) const {
  const Circle& c = circles_[circle];
  const double sweep = CcwSweep(from, to);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(sweep * c.radius / kArcStep)));
  for (int i = 1; i < steps; ++i) {
    if (!IsFree(OnCircle(c.center, c.radius, from + sweep * i / steps))) {
      return false;
    }
  }
  return true;
}

void ShortestPathPlanner::BuildGraph() {
  const int n = static_cast<int>(circles_.size());
  circle_nodes_.assign(n, {});
  auto add_node = [&](int circle, double angle) {
    angle = std::atan2(std::sin(angle), std::cos(angle));
    const Circle& c = circles_[circle];
    nodes_.push_back({circle, angle, OnCircle(c.center, c.radius, angle)});
    adjacency_.emplace_back();
    circle_nodes_[circle].push_back(static_cast<int>(nodes_.size()) - 1);
    return static_cast<int>(nodes_.size()) - 1;
  };
  auto add_edge = [&](int a, int b, double length, double sweep) {
    adjacency_[a].push_back({b, length, sweep});
    adjacency_[b].push_back({a, length, -sweep});
    ++edge_count_;
  };
  ObstacleStamps tested(obstacles_.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Circle& a = circles_[i];
      const Circle& b = circles_[j];
      const Vector2d d = b.center - a.center;
      const double dist = d.norm();
      const double base = AngleOf(d);
      // Outer tangents (same side), then inner (crossing).
      for (int inner = 0; inner < 2; ++inner) {
        const double num = inner ? a.radius + b.radius : a.radius - b.radius;
        if (dist <= std::abs(num) + 1e-12) {
          continue;
        }
        const double beta = std::acos(num / dist);
        for (double sign : {1.0, -1.0}) {
          const double angle_a = base + sign * beta;
          const double angle_b = inner ? angle_a + std::numbers::pi : angle_a;
          const Vector2d pa = OnCircle(a.center, a.radius, angle_a);
          const Vector2d pb = OnCircle(b.center, b.radius, angle_b);
          if (!IsFree(pa) || !IsFree(pb) || !SegmentFree(pa, pb, &tested)) {
            continue;
          }
          add_edge(add_node(i, angle_a), add_node(j, angle_b), (pb - pa).norm(),
                   0.0);
        }
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    std::vector<int>& list = circle_nodes_[i];
    std::sort(list.begin(), list.end(),
              [&](int x, int y) { return nodes_[x].angle < nodes_[y].angle; });
    const size_t m = list.size();
    if (m < 2) {
      continue;
    }
    for (size_t k = 0; k < m; ++k) {
      const int from = list[k];
      const int to = list[(k + 1) % m];
      const double sweep = CcwSweep(nodes_[from].angle, nodes_[to].angle);
      if (ArcFree(i, nodes_[from].angle, nodes_[to].angle)) {
        add_edge(from, to, sweep * circles_[i].radius, sweep);
      }
    }
  }
}

}  // namespace povbench
