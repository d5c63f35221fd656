#pragma once

#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "report/episode_result.h"
#include "world/scenario/scenario.h"

namespace povbench {

// Within this distance of an obstacle or wall the footprint counts as a
// near miss (the near_miss_s metric).
inline constexpr double kNearMissDistance = 0.2;  // m

// What an episode measures as it runs, apart from the planner's compute
// time: the path driven and the part of it off the navigable set, the
// least clearance, the near-miss time, the velocities for jerk, and the
// progress window of the stuck rule. The engine feeds it at control ticks
// and physics steps; Finish() writes the metrics into the result.
class EpisodeMeter {
 public:
  EpisodeMeter(const EpisodeSpec& episodes, const Eigen::Vector2d& start,
               const Eigen::Vector2d& goal, double control_dt);

  // At a control tick, before the planner acts.
  void OnTick(double clearance, double v, double omega);
  // After a physics step that moved the body origin to `position`.
  void OnStep(const Eigen::Vector2d& position, bool on_navigable);
  double goal_distance() const { return goal_distance_; }
  // At the end of a control period: why the robot is stuck (the best
  // distance to the goal improved by less than stuck_progress over the last
  // stuck_window seconds), or nullopt.
  std::optional<std::string> Stuck(double time);

  // The metrics, given the clearance at the end of the episode.
  void Finish(double final_clearance, EpisodeResult* result) const;

 private:
  const EpisodeSpec& episodes_;
  Eigen::Vector2d goal_;
  double control_dt_;
  Eigen::Vector2d previous_;
  double path_length_ = 0.0;
  double nonnavigable_ = 0.0;
  double goal_distance_;
  double best_distance_;
  double min_clearance_;
  double near_miss_ = 0.0;
  std::vector<double> v_series_;
  std::vector<double> omega_series_;
  std::deque<std::pair<double, double>> progress_;  // (time, best distance)
};

}  // namespace povbench
