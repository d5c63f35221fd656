#include "world/sim/shortest_path.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <unordered_map>

namespace povbench {

using Eigen::Vector2d;

namespace {

// Free-space tests accept touching within this tolerance: tangent segments
// touch their circles exactly, up to rounding.
constexpr double kEpsilon = 1e-7;
constexpr double kArcStep = 0.01;  // m

double AngleOf(const Vector2d& v) {
  return std::atan2(v.y(), v.x());
}

Vector2d OnCircle(const Vector2d& c, double r, double angle) {
  return c + r * Vector2d(std::cos(angle), std::sin(angle));
}

// Counter-clockwise sweep from `from` to `to`, in [0, 2 pi).
double CcwSweep(double from, double to) {
  double d = std::fmod(to - from, 2.0 * std::numbers::pi);
  if (d < 0.0) {
    d += 2.0 * std::numbers::pi;
  }
  return d;
}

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

std::vector<int> ShortestPathPlanner::ObstaclesAlong(const Vector2d& a,
                                                     const Vector2d& b) const {
  // Cells the segment passes through (Amanatides-Woo traversal); an
  // obstacle within the radius of the segment has its grown box in one.
  std::vector<int> found;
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
    if (x >= 0 && y >= 0 && x < grid_nx_ && y < grid_ny_) {
      for (int k : grid_[static_cast<size_t>(y) * grid_nx_ + x]) {
        found.push_back(k);
      }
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
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

bool ShortestPathPlanner::SegmentFree(const Vector2d& a,
                                      const Vector2d& b) const {
  if (walls_) {
    for (const Vector2d& p : {a, b}) {
      if (p.x() < radius_ - kEpsilon || p.y() < radius_ - kEpsilon ||
          p.x() > arena_size_.x() - radius_ + kEpsilon ||
          p.y() > arena_size_.y() - radius_ + kEpsilon) {
        return false;
      }
    }
  }
  for (int k : ObstaclesAlong(a, b)) {
    if (obstacles_[k].shape.SegmentDistance(a, b) < radius_ - kEpsilon) {
      return false;
    }
  }
  return true;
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
          if (!IsFree(pa) || !IsFree(pb) || !SegmentFree(pa, pb)) {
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

std::optional<ShortestPathPlanner::SearchResult> ShortestPathPlanner::Search(
    const Vector2d& start, const Vector2d& goal) const {
  if (!IsFree(start) || !IsFree(goal)) {
    return std::nullopt;
  }
  if (SegmentFree(start, goal)) {
    return SearchResult{
        (goal - start).norm(), {{-1, 0.0, start}, {-1, 0.0, goal}}, {0.0}};
  }
  // Temporary nodes: start, goal, and their tangent points on each circle.
  const int base = static_cast<int>(nodes_.size());
  std::vector<Node> extra_nodes = {{-1, 0.0, start}, {-1, 0.0, goal}};
  std::unordered_map<int, std::vector<Edge>> extra;
  auto add_edge = [&](int a, int b, double length, double sweep) {
    extra[a].push_back({b, length, sweep});
    extra[b].push_back({a, length, -sweep});
  };
  std::unordered_map<int, std::vector<int>> temp_on_circle;
  for (int end = 0; end < 2; ++end) {
    const Vector2d& p = end == 0 ? start : goal;
    for (int i = 0; i < static_cast<int>(circles_.size()); ++i) {
      const Circle& c = circles_[i];
      const Vector2d d = p - c.center;
      const double dist = d.norm();
      if (dist <= c.radius + 1e-12) {
        continue;
      }
      const double beta = std::acos(c.radius / dist);
      for (double sign : {1.0, -1.0}) {
        const double angle = std::atan2(std::sin(AngleOf(d) + sign * beta),
                                        std::cos(AngleOf(d) + sign * beta));
        const Vector2d t = OnCircle(c.center, c.radius, angle);
        if (!IsFree(t) || !SegmentFree(p, t)) {
          continue;
        }
        extra_nodes.push_back({i, angle, t});
        const int id = base + static_cast<int>(extra_nodes.size()) - 1;
        temp_on_circle[i].push_back(id);
        add_edge(base + end, id, (t - p).norm(), 0.0);
      }
    }
  }
  auto node_at = [&](int id) -> const Node& {
    return id < base ? nodes_[id] : extra_nodes[id - base];
  };
  // Join each temporary tangent point to its angular neighbours on its
  // circle, among the permanent and temporary points.
  for (auto& [circle, temps] : temp_on_circle) {
    std::vector<int> all = circle_nodes_[circle];
    all.insert(all.end(), temps.begin(), temps.end());
    std::sort(all.begin(), all.end(), [&](int x, int y) {
      return node_at(x).angle < node_at(y).angle;
    });
    const size_t m = all.size();
    if (m < 2) {
      continue;
    }
    for (size_t k = 0; k < m; ++k) {
      const int from = all[k];
      const int to = all[(k + 1) % m];
      if (from < base && to < base) {
        continue;  // A permanent arc, already in the graph.
      }
      const double a0 = node_at(from).angle;
      const double a1 = node_at(to).angle;
      if (ArcFree(circle, a0, a1)) {
        const double sweep = CcwSweep(a0, a1);
        add_edge(from, to, sweep * circles_[circle].radius, sweep);
      }
    }
  }
  // Dijkstra from the start (id base) to the goal (id base + 1).
  const int total = base + static_cast<int>(extra_nodes.size());
  std::vector<double> dist(total, std::numeric_limits<double>::infinity());
  std::vector<int> prev(total, -1);
  std::vector<double> arrive_sweep(total, 0.0);
  using QueueItem = std::pair<double, int>;
  std::priority_queue<QueueItem, std::vector<QueueItem>, std::greater<>> queue;
  dist[base] = 0.0;
  queue.push({0.0, base});
  auto relax = [&](int from, const Edge& e) {
    const double nd = dist[from] + e.length;
    if (nd < dist[e.to]) {
      dist[e.to] = nd;
      prev[e.to] = from;
      arrive_sweep[e.to] = e.sweep;
      queue.push({nd, e.to});
    }
  };
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) {
      continue;
    }
    if (u == base + 1) {
      break;
    }
    if (u < base) {
      for (const Edge& e : adjacency_[u]) {
        relax(u, e);
      }
    }
    if (auto it = extra.find(u); it != extra.end()) {
      for (const Edge& e : it->second) {
        relax(u, e);
      }
    }
  }
  if (!std::isfinite(dist[base + 1])) {
    return std::nullopt;
  }
  SearchResult result{dist[base + 1], {}, {}};
  for (int v = base + 1; v != -1; v = prev[v]) {
    result.nodes.push_back(node_at(v));
    if (prev[v] != -1) {
      result.sweeps.push_back(arrive_sweep[v]);
    }
  }
  std::reverse(result.nodes.begin(), result.nodes.end());
  std::reverse(result.sweeps.begin(), result.sweeps.end());
  return result;
}

std::optional<double> ShortestPathPlanner::Length(const Vector2d& start,
                                                  const Vector2d& goal) const {
  const auto result = Search(start, goal);
  if (!result) {
    return std::nullopt;
  }
  return result->length;
}

std::optional<std::vector<Vector2d>> ShortestPathPlanner::Path(
    const Vector2d& start, const Vector2d& goal) const {
  const auto result = Search(start, goal);
  if (!result) {
    return std::nullopt;
  }
  std::vector<Vector2d> points;
  const std::vector<Node>& nodes = result->nodes;
  for (size_t i = 0; i < nodes.size(); ++i) {
    points.push_back(nodes[i].point);
    if (i + 1 < nodes.size() && result->sweeps[i] != 0.0) {
      const Circle& c = circles_[nodes[i].circle];
      const double sweep = result->sweeps[i];
      const int steps =
          std::max(2, static_cast<int>(std::abs(sweep) * c.radius / 0.05));
      for (int k = 1; k < steps; ++k) {
        points.push_back(
            OnCircle(c.center, c.radius, nodes[i].angle + sweep * k / steps));
      }
    }
  }
  return points;
}

}  // namespace povbench
