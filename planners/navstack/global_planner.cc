#include "planners/navstack/global_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace povbench::navstack {

using Eigen::Vector2d;
using Eigen::Vector2i;

namespace {

// NavFn's weights: a cell of cost c costs (COST_NEUTRAL + COST_FACTOR c) per
// cell length, in units of COST_NEUTRAL.
double StepWeight(uint8_t cost) {
  return (50.0 + 0.8 * cost) / 50.0;
}

}  // namespace

std::vector<Vector2d> GlobalPlanner::Plan(const Costmap& map,
                                          const Vector2d& start,
                                          const Vector2d& goal) {
  expanded_ = 0;
  const int cols = map.cols();
  const int rows = map.rows();
  const Vector2i s = map.CellOf(start);
  const Vector2i t = map.CellOf(goal);
  auto inside = [&](const Vector2i& c) {
    return c.x() >= 0 && c.y() >= 0 && c.x() < cols && c.y() < rows;
  };
  if (!inside(s) || !inside(t) || map.cost(t.x(), t.y()) >= kInscribedCost) {
    return {};
  }
  const size_t n = static_cast<size_t>(cols) * rows;
  g_.assign(n, std::numeric_limits<float>::infinity());
  parent_.assign(n, -1);
  closed_.assign(n, 0);
  const int source = s.y() * cols + s.x();
  const int target = t.y() * cols + t.x();
  auto heuristic = [&](int i) {
    return std::hypot(i % cols - t.x(), i / cols - t.y());
  };
  using Entry = std::pair<double, int>;  // f, cell
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g_[source] = 0.0f;
  open.push({heuristic(source), source});
  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed_[i]) {
      continue;
    }
    closed_[i] = 1;
    ++expanded_;
    if (i == target) {
      break;
    }
    const int x = i % cols;
    const int y = i / cols;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= cols || ny >= rows) {
        continue;
      }
      const int j = ny * cols + nx;
      const uint8_t cost = map.cost(nx, ny);
      if (closed_[j] || cost >= kInscribedCost) {
        continue;
      }
      const double step = (k < 4 ? 1.0 : std::sqrt(2.0)) * StepWeight(cost);
      const double g = g_[i] + step;
      if (g < g_[j]) {
        g_[j] = static_cast<float>(g);
        parent_[j] = i;
        open.push({g + heuristic(j), j});
      }
    }
  }
  if (!closed_[target]) {
    return {};
  }
  std::vector<Vector2d> path{goal};
  for (int i = parent_[target]; i >= 0 && i != source; i = parent_[i]) {
    path.push_back(map.CenterOf(i % cols, i / cols));
  }
  path.push_back(start);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace povbench::navstack
