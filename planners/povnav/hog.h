#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "planners/povnav/objectives.h"
#include "planners/povnav/planning_frame.h"

namespace povbench::povnav {

// Stage 4b: the Horizon Optic Goal (paper eq. 5): among the candidate
// pixels, the one minimising w1 f1(p) / pi + w2 |p^g - p| / diagonal. Both
// terms are normalised to [0, 1] (f1 by pi, the distance to the POG by the
// image diagonal) so that the weights trade like against like, unlike the
// authors' code, which adds radians to pixels.
//
// An optional third term, w_persist |p - p_prev| / diagonal, keeps the HOG
// near where the previous tick's HOG is predicted to be now (`previous`,
// in the planning frame). The paper picks the HOG afresh every frame
// (w_persist = 0); at a symmetric dead end that makes it flip from side to
// side, so povbench's default keeps a little persistence.
struct HogWeights {
  double w1 = 1.0;
  double w2 = 1.0;
  double w_persist = 0.0;
};

double HogCost(const Eigen::Vector2d& p, double f1, const Eigen::Vector2d& pog,
               double diagonal, const HogWeights& weights,
               const std::optional<Eigen::Vector2d>& previous = std::nullopt);

// The index (into `pixels`) of the cheapest of `candidates`; ties go to
// the earliest candidate. nullopt when there is none.
std::optional<size_t> SelectHog(
    const std::vector<HorizonPixel>& pixels,
    const std::vector<size_t>& candidates, const Eigen::Vector2d& pog,
    double diagonal, const HogWeights& weights,
    const std::optional<Eigen::Vector2d>& previous = std::nullopt);

// Eq. 5's argmin over every pixel of I^N (rows psi(u) to H - 1 of every
// column), the reading without the Pareto step. `eligible` may exclude
// pixels (by their planning-frame point). Exact: each column's cost is
// bounded from below (its f1 by the arc of bearings it spans, its distances
// by the nearest point of its segment), and columns are searched in order
// of their bound until no bound can beat the best pixel found. Ties: the
// higher row, then the left column. nullopt when no pixel is eligible.
std::optional<HorizonPixel> BestPixelOfImage(
    const std::vector<int>& psi, const PlanningFrame& frame, double goal_angle,
    const Eigen::Vector2d& pog, const HogWeights& weights,
    const std::optional<Eigen::Vector2d>& previous,
    const std::function<bool(const Eigen::Vector2d&)>& eligible);

}  // namespace povbench::povnav
