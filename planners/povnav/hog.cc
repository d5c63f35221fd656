#include "planners/povnav/hog.h"

#include <limits>
#include <numbers>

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

}  // namespace povbench::povnav
