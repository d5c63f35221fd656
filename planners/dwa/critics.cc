#include "planners/dwa/critics.h"

#include <cmath>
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

const std::vector<std::string>& CriticNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const NamedCritic& c : kCritics) {
      out.emplace_back(c.name);
    }
    return out;
  }();
  return names;
}

CriticFn FindCritic(const std::string& name) {
  for (const NamedCritic& c : kCritics) {
    if (name == c.name) {
      return c.score;
    }
  }
  return nullptr;
}

}  // namespace povbench::dwa
