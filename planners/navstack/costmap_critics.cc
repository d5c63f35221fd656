#include "planners/navstack/costmap_critics.h"

#include <algorithm>

#include "planners/navstack/footprint_cost.h"
#include "planners/navstack/local_planner.h"
#include "planners/navstack/map_grid.h"

namespace povbench::navstack {

using Eigen::Vector2d;
using Eigen::Vector2i;

double MapGridCritic::DistanceAt(const Vector2d& p) const {
  const Vector2i c = map_->CellOf(p);
  if (!map_->Holds(c)) {
    return kImpossible;
  }
  const int d = distance_[static_cast<size_t>(c.y()) * map_->cols() + c.x()];
  return d < 0 ? kImpossible : d;
}

void MapGridCritic::Measure(const CostmapContext& context,
                            const std::vector<Vector2i>& seeds) {
  map_ = context.map;
  GridDistances(*map_, seeds, &distance_, *context.robot_cells);
}

void GoalDistanceCritic::Prepare(const CostmapContext& context) {
  Measure(context, {context.map->CellOf(context.local_goal)});
}

namespace {

class PathDistanceCritic final : public MapGridCritic {
 public:
  using MapGridCritic::MapGridCritic;

  void Prepare(const CostmapContext& context) override {
    Measure(context, *context.plan_cells);
  }
};

class ObstacleCostCritic final : public CostmapCritic {
 public:
  ObstacleCostCritic(std::string name, double scale,
                     const LocalPlannerSpec& spec)
      : CostmapCritic(std::move(name), scale, motion::PoseFold::kMax),
        footprint_(spec.footprint) {}

  void Prepare(const CostmapContext& context) override { map_ = context.map; }

  double ScorePose(const motion::FootprintPose& pose) const override {
    const Vector2d center(pose.x, pose.y);
    const double footprint =
        FootprintCostAt(*map_, center, pose.yaw, footprint_);
    if (footprint < 0.0) {
      return kHits;
    }
    return std::max(footprint, static_cast<double>(map_->CostAt(center)));
  }

 private:
  Eigen::Vector2d footprint_;  // m, the padded footprint's length, width.
  const Costmap* map_ = nullptr;
};

using Row = CostmapCriticRow;

// The one list of nav-stack's critics, in base_local_planner's order of
// its sum pdist path_dist + gdist goal_dist + occdist occ_cost. Their
// weights' parameters are declared from here (navstack_planner.cc).
constexpr Row kCritics[] = {
    Row::Of<PathDistanceCritic>(
        "path_distance", &LocalPlannerSpec::pdist_scale, "pdist_scale",
        "weight of the distance from the global path (cells)"),
    Row::Of<GoalDistanceCritic>(
        "goal_distance", &LocalPlannerSpec::gdist_scale, "gdist_scale",
        "weight of the distance from the local goal (cells)"),
    Row::Of<ObstacleCostCritic>(
        "obstacle_cost", &LocalPlannerSpec::occdist_scale, "occdist_scale",
        "weight of the largest footprint cost (0-252)"),
};

}  // namespace

std::span<const CostmapCriticRow> CostmapCriticTable() {
  return kCritics;
}

}  // namespace povbench::navstack
