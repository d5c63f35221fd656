#include "planners/dwa/critics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace povbench::dwa {

namespace {

struct NamedCritic {
  const char* name;
  CriticFn score;
};

// The one list of critics, by name.
constexpr NamedCritic kCritics[] = {
    {"heading", &HeadingCritic},
    {"clearance", &ClearanceCritic},
    {"velocity", &VelocityCritic},
};

// base_local_planner's, which need a costmap.
constexpr NamedCritic kCostmapCritics[] = {
    {"path_distance", &PathDistanceCritic},
    {"goal_distance", &GoalDistanceCritic},
    {"obstacle_cost", &ObstacleCostCritic},
};

constexpr double kVeto = -std::numeric_limits<double>::infinity();

template <size_t N>
std::vector<std::string> NamesOf(const NamedCritic (&critics)[N]) {
  std::vector<std::string> out;
  for (const NamedCritic& c : critics) {
    out.emplace_back(c.name);
  }
  return out;
}

}  // namespace

double HeadingCritic(const Trajectory& t, const CriticContext& context) {
  const motion::FootprintPose& end = t.poses->back();
  const Eigen::Vector2d& goal = context.goal;
  const double to_goal = std::atan2(goal.y() - end.y, goal.x() - end.x);
  const double error =
      std::remainder(to_goal - end.yaw, 2.0 * std::numbers::pi);
  return 1.0 - std::abs(error) / std::numbers::pi;
}

double ClearanceCritic(const Trajectory& t, const CriticContext& /*context*/) {
  return t.clearance;
}

double VelocityCritic(const Trajectory& t, const CriticContext& context) {
  return context.v_max > 0.0 ? t.v / context.v_max : 0.0;
}

double PathDistanceCritic(const Trajectory& t, const CriticContext& context) {
  if (context.costmap == nullptr) {
    return 0.0;
  }
  const motion::FootprintPose& end = t.poses->back();
  return -context.costmap->PathDistance(end.x, end.y);
}

double GoalDistanceCritic(const Trajectory& t, const CriticContext& context) {
  if (context.costmap == nullptr) {
    return 0.0;
  }
  const motion::FootprintPose& end = t.poses->back();
  return -context.costmap->GoalDistance(end.x, end.y);
}

double ObstacleCostCritic(const Trajectory& t, const CriticContext& context) {
  if (context.costmap == nullptr) {
    return 0.0;
  }
  double worst = 0.0;
  for (const motion::FootprintPose& p : *t.poses) {
    const double cost = context.costmap->FootprintCost(p);
    if (cost < 0.0) {
      return kVeto;
    }
    worst = std::max(worst, cost);
  }
  return -worst;
}

const std::vector<std::string>& CriticNames() {
  static const std::vector<std::string> names = NamesOf(kCritics);
  return names;
}

const std::vector<std::string>& CostmapCriticNames() {
  static const std::vector<std::string> names = NamesOf(kCostmapCritics);
  return names;
}

CriticFn FindCritic(const std::string& name) {
  for (const NamedCritic& c : kCritics) {
    if (name == c.name) {
      return c.score;
    }
  }
  for (const NamedCritic& c : kCostmapCritics) {
    if (name == c.name) {
      return c.score;
    }
  }
  return nullptr;
}

}  // namespace povbench::dwa
