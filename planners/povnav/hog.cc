#include "planners/povnav/hog.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace povbench::povnav {

double HogCost(const Eigen::Vector2d& p, double f1, const Eigen::Vector2d& pog,
               double diagonal, const HogWeights& weights,
               const std::optional<Eigen::Vector2d>& previous) {
  double cost = weights.w1 * f1 / std::numbers::pi +
                weights.w2 * (pog - p).norm() / diagonal;
  if (previous && weights.w_persist > 0.0) {
    cost += weights.w_persist * (*previous - p).norm() / diagonal;
  }
  return cost;
}

std::optional<size_t> SelectHog(
    const std::vector<HorizonPixel>& pixels,
    const std::vector<size_t>& candidates, const Eigen::Vector2d& pog,
    double diagonal, const HogWeights& weights,
    const std::optional<Eigen::Vector2d>& previous) {
  std::optional<size_t> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (size_t i : candidates) {
    const double cost =
        HogCost(pixels[i].p, pixels[i].f1, pog, diagonal, weights, previous);
    if (cost < best_cost) {
      best_cost = cost;
      best = i;
    }
  }
  return best;
}

namespace {

// Distance from `q` to the segment {(x, y) : x in [x_lo, x_hi]} of the
// planning frame.
double DistanceToColumn(const Eigen::Vector2d& q, double y, double x_lo,
                        double x_hi) {
  return std::hypot(std::clamp(q.x(), x_lo, x_hi) - q.x(), y - q.y());
}

// A lower bound of HogCost over column u's pixels of I^N, whose
// planning-frame points are (x, y) for x in [x_lo, x_hi]. Along the column
// the bearing atan2(y, x) is monotone (x > 0), so the pixels span one arc
// of bearings; the deviation from the goal is 0 when the arc holds the goal
// bearing, else least at one of its ends (the circular distance to a point
// outside an arc is least at an end).
double ColumnBound(const Eigen::Vector2d& bottom, const Eigen::Vector2d& top,
                   double goal_angle, const Eigen::Vector2d& pog,
                   double diagonal, const HogWeights& w,
                   const std::optional<Eigen::Vector2d>& previous) {
  const double a = PlanningAngle(bottom);
  const double b = PlanningAngle(top);
  const double goal = std::remainder(goal_angle, 2.0 * std::numbers::pi);
  double f1 = 0.0;
  if (bottom.x() > 0.0 && (goal < std::min(a, b) || goal > std::max(a, b))) {
    f1 = std::min(Deviation(bottom, goal_angle), Deviation(top, goal_angle));
  }
  const double y = bottom.y();
  double bound =
      w.w1 * f1 / std::numbers::pi +
      w.w2 * DistanceToColumn(pog, y, bottom.x(), top.x()) / diagonal;
  if (previous && w.w_persist > 0.0) {
    bound += w.w_persist * DistanceToColumn(*previous, y, bottom.x(), top.x()) /
             diagonal;
  }
  // Rounding in the exact costs may land a hair below the bound.
  return bound - 1e-12;
}

}  // namespace

std::optional<HorizonPixel> BestPixelOfImage(
    const std::vector<int>& psi, const PlanningFrame& frame, double goal_angle,
    const Eigen::Vector2d& pog, const HogWeights& weights,
    const std::optional<Eigen::Vector2d>& previous,
    const std::function<bool(const Eigen::Vector2d&)>& eligible) {
  const int h = frame.height;
  const double diagonal = frame.Diagonal();
  std::vector<std::pair<double, int>> bounds;
  for (int u = 0; u < static_cast<int>(psi.size()); ++u) {
    if (psi[u] < h) {
      bounds.emplace_back(
          ColumnBound(frame.FromPixel(u, h - 1), frame.FromPixel(u, psi[u]),
                      goal_angle, pog, diagonal, weights, previous),
          u);
    }
  }
  std::sort(bounds.begin(), bounds.end());
  std::optional<HorizonPixel> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const auto& [bound, u] : bounds) {
    if (bound > best_cost) {
      break;
    }
    for (int v = psi[u]; v < h; ++v) {
      const Eigen::Vector2d p = frame.FromPixel(u, v);
      if (!eligible(p)) {
        continue;
      }
      const double f1 = Deviation(p, goal_angle);
      const double cost = HogCost(p, f1, pog, diagonal, weights, previous);
      const bool before =
          best && (v < best->v || (v == best->v && u < best->u));
      if (cost < best_cost || (cost == best_cost && before)) {
        best = HorizonPixel{u, v, p, f1, Distance(p)};
        best_cost = cost;
      }
    }
  }
  return best;
}

}  // namespace povbench::povnav
