#include "world/sim/pairs.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/input_error.h"
#include "common/random.h"

namespace povbench {

using Eigen::Vector2d;

double RequiredPairClearance(const Scenario& scenario) {
  return std::max(scenario.episodes.clearance,
                  scenario.robot.CircumscribedRadius() + 0.05);
}

namespace {

// Clearance to static obstacles, walls and moving obstacles where they
// start.
double Clearance(const Scenario& s, const Vector2d& p) {
  double c = s.StaticClearance(p);
  for (const Obstacle& o : s.obstacles) {
    if (o.is_moving()) {
      c = std::min(c, o.shape.DistanceTo(p));
    }
  }
  return c;
}

}  // namespace

std::vector<EpisodePair> MakePairs(const Scenario& s,
                                   const ShortestPathPlanner& planner) {
  std::vector<EpisodePair> out;
  if (!s.pairs.empty()) {
    for (size_t i = 0; i < s.pairs.size(); ++i) {
      const StartGoal& p = s.pairs[i];
      const auto length = planner.Length(p.start.head<2>(), p.goal);
      if (!length) {
        throw InputError(s.file, "pairs[" + std::to_string(i) + "]",
                         "no collision-free path joins start and goal");
      }
      out.push_back({static_cast<int>(i), p.start, p.goal, *length});
    }
    return out;
  }
  const EpisodeSpec& e = s.episodes;
  const double clearance = RequiredPairClearance(s);
  Rng rng(DeriveSeed(e.seed, {HashString("pairs")}));
  auto draw_point = [&]() {
    return Vector2d(rng.Uniform(clearance, s.arena_size.x() - clearance),
                    rng.Uniform(clearance, s.arena_size.y() - clearance));
  };
  constexpr int kTries = 20000;
  for (int k = 0; k < e.pairs; ++k) {
    bool found = false;
    for (int t = 0; t < kTries && !found; ++t) {
      const Vector2d start = draw_point();
      const Vector2d goal = draw_point();
      const double yaw = rng.Uniform(-std::numbers::pi, std::numbers::pi);
      const double distance = (goal - start).norm();
      if (distance < e.min_distance || distance > e.max_distance ||
          Clearance(s, start) < clearance || Clearance(s, goal) < clearance) {
        continue;
      }
      const auto length = planner.Length(start, goal);
      if (!length) {
        continue;  // Unreachable: draw again.
      }
      out.push_back({k, {start.x(), start.y(), yaw}, goal, *length});
      found = true;
    }
    if (!found) {
      throw InputError(s.file, "episodes",
                       "could not draw pair " + std::to_string(k) + " in " +
                           std::to_string(kTries) +
                           " tries: no free, reachable start and goal at "
                           "the given clearance and distance bounds");
    }
  }
  return out;
}

}  // namespace povbench
