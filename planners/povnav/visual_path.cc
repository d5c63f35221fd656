#include "planners/povnav/visual_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace povbench::povnav {

std::optional<VisualPath> PlanVisualPath(const FreeSpace& free,
                                         const PlanningFrame& frame, int hog_u,
                                         int hog_v,
                                         const std::vector<int>& half_width) {
  if (!free.Reachable(hog_v, hog_u)) {
    return std::nullopt;
  }
  const int h = free.height();
  const int s = free.max_shift();
  // The ideal line, in column units: from p^s (u_s, v_s) to the HOG's
  // centre, as a function of the row centre.
  const double hog_cu = hog_u + 0.5;
  const double hog_cv = hog_v + 0.5;
  auto ideal = [&](int v) {
    const double t = (frame.v_s - (v + 0.5)) / (frame.v_s - hog_cv);
    return frame.u_s + t * (hog_cu - frame.u_s) - 0.5;
  };
  std::vector<int> columns(h - hog_v);
  int u = hog_u;
  columns[0] = u;
  for (int v = hog_v + 1; v < h; ++v) {
    const double target = ideal(v);
    int best = -1;
    double best_gap = std::numeric_limits<double>::infinity();
    for (const Interval* it = free.ReachBegin(v); it != free.ReachEnd(v);
         ++it) {
      const int lo = std::max(it->lo, u - s);
      const int hi = std::min(it->hi, u + s);
      if (lo > hi) {
        continue;
      }
      const int pick =
          std::clamp(static_cast<int>(std::lround(target)), lo, hi);
      const double gap = std::abs(pick - target);
      if (gap < best_gap) {
        best_gap = gap;
        best = pick;
      }
    }
    // Every reachable column has a reachable one below it within the shift.
    u = best;
    columns[v - hog_v] = u;
  }
  VisualPath path;
  path.points.emplace_back(frame.u_s, frame.v_s);
  for (int v = h - 1; v >= hog_v; --v) {
    const int c = columns[v - hog_v];
    path.rows.push_back(v);
    path.columns.push_back(c);
    path.points.emplace_back(c + 0.5, v + 0.5);
    path.left.emplace_back(c + 0.5 - half_width[v], v + 0.5);
    path.right.emplace_back(c + 0.5 + half_width[v], v + 0.5);
  }
  return path;
}

}  // namespace povbench::povnav
