#include "planners/povnav/pareto.h"

#include <algorithm>
#include <limits>

namespace povbench::povnav {

std::vector<size_t> ParetoOptimal(const std::vector<Objectives>& points) {
  // The objectives sorted with their indices, not the indices alone: the
  // comparisons then read adjacent memory. Which points are in the front
  // does not depend on the order of equal keys.
  struct Keyed {
    double f1;
    double f2;
    size_t index;
  };
  std::vector<Keyed> order(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    order[i] = {points[i].f1, points[i].f2, i};
  }
  std::sort(order.begin(), order.end(), [](const Keyed& a, const Keyed& b) {
    if (a.f1 != b.f1) {
      return a.f1 < b.f1;
    }
    return a.f2 > b.f2;
  });
  std::vector<size_t> front;
  // Best f2 among points with strictly smaller f1 than the current group.
  double best_before = -std::numeric_limits<double>::infinity();
  size_t i = 0;
  while (i < order.size()) {
    // A group of equal f1; its first member has the group's largest f2.
    size_t j = i;
    const double f1 = order[i].f1;
    const double group_best = order[i].f2;
    while (j < order.size() && order[j].f1 == f1) {
      // Dominated by a smaller f1 with f2 at least as large, or by a
      // member of its own group with a larger f2.
      if (order[j].f2 == group_best && order[j].f2 > best_before) {
        front.push_back(order[j].index);
      }
      ++j;
    }
    best_before = std::max(best_before, group_best);
    i = j;
  }
  std::sort(front.begin(), front.end());
  return front;
}

}  // namespace povbench::povnav
