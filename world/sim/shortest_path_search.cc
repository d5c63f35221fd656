#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>

#include "world/sim/circle_math.h"
#include "world/sim/shortest_path.h"

namespace povbench {

using circle_math::AngleOf;
using circle_math::CcwSweep;
using circle_math::OnCircle;
using Eigen::Vector2d;

// The graph's temporary part for one query: the start (id base), the goal
// (base + 1), their tangent points on the circles, and the edges that join
// them to the permanent graph.
struct ShortestPathPlanner::QueryGraph {
  explicit QueryGraph(size_t obstacles) : tested(obstacles) {}

  int base = 0;
  std::vector<Node> nodes;
  std::unordered_map<int, std::vector<Edge>> edges;
  std::unordered_map<int, std::vector<int>> on_circle;
  ObstacleStamps tested;  // For its segment tests.

  void AddEdge(int a, int b, double length, double sweep) {
    edges[a].push_back({b, length, sweep});
    edges[b].push_back({a, length, -sweep});
  }
};

const ShortestPathPlanner::Node& ShortestPathPlanner::NodeAt(
    const QueryGraph& g, int id) const {
  return id < g.base ? nodes_[id] : g.nodes[id - g.base];
}

void ShortestPathPlanner::AddEndTangents(QueryGraph* g) const {
  for (int end = 0; end < 2; ++end) {
    const Vector2d p = g->nodes[end].point;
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
        if (!IsFree(t) || !SegmentFree(p, t, &g->tested)) {
          continue;
        }
        g->nodes.push_back({i, angle, t});
        const int id = g->base + static_cast<int>(g->nodes.size()) - 1;
        g->on_circle[i].push_back(id);
        g->AddEdge(g->base + end, id, (t - p).norm(), 0.0);
      }
    }
  }
}

void ShortestPathPlanner::JoinTemporaryArcs(QueryGraph* g) const {
  // Each temporary tangent point joins its angular neighbours on its
  // circle, among the permanent and temporary points.
  for (auto& [circle, temps] : g->on_circle) {
    std::vector<int> all = circle_nodes_[circle];
    all.insert(all.end(), temps.begin(), temps.end());
    std::sort(all.begin(), all.end(), [&](int x, int y) {
      return NodeAt(*g, x).angle < NodeAt(*g, y).angle;
    });
    const size_t m = all.size();
    if (m < 2) {
      continue;
    }
    for (size_t k = 0; k < m; ++k) {
      const int from = all[k];
      const int to = all[(k + 1) % m];
      if (from < g->base && to < g->base) {
        continue;  // A permanent arc, already in the graph.
      }
      const double a0 = NodeAt(*g, from).angle;
      const double a1 = NodeAt(*g, to).angle;
      if (ArcFree(circle, a0, a1)) {
        const double sweep = CcwSweep(a0, a1);
        g->AddEdge(from, to, sweep * circles_[circle].radius, sweep);
      }
    }
  }
}

std::optional<ShortestPathPlanner::SearchResult> ShortestPathPlanner::Dijkstra(
    const QueryGraph& g) const {
  const int base = g.base;
  const int total = base + static_cast<int>(g.nodes.size());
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
    if (auto it = g.edges.find(u); it != g.edges.end()) {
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
    result.nodes.push_back(NodeAt(g, v));
    if (prev[v] != -1) {
      result.sweeps.push_back(arrive_sweep[v]);
    }
  }
  std::reverse(result.nodes.begin(), result.nodes.end());
  std::reverse(result.sweeps.begin(), result.sweeps.end());
  return result;
}

std::optional<ShortestPathPlanner::SearchResult> ShortestPathPlanner::Search(
    const Vector2d& start, const Vector2d& goal) const {
  if (!IsFree(start) || !IsFree(goal)) {
    return std::nullopt;
  }
  QueryGraph g(obstacles_.size());
  if (SegmentFree(start, goal, &g.tested)) {
    return SearchResult{
        (goal - start).norm(), {{-1, 0.0, start}, {-1, 0.0, goal}}, {0.0}};
  }
  g.base = static_cast<int>(nodes_.size());
  g.nodes = {{-1, 0.0, start}, {-1, 0.0, goal}};
  AddEndTangents(&g);
  JoinTemporaryArcs(&g);
  return Dijkstra(g);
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
