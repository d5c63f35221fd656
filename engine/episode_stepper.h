#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/episode.h"
#include "engine/episode_meter.h"
#include "world/sensors/navigability_mask.h"
#include "world/sim/world.h"

namespace povbench {

// One episode, tick by tick, for whoever decides the actions: RunEpisode
// (a planner) and the Python environment (a learner). Both drive the same
// code, so an episode stepped from outside ends exactly as the harness's.
//
// Made at the pair's start and sensed for the first control tick. At each
// tick: read observation(), then either Command(action) (checked: finite,
// within limits; false and planner_error when refused) and RunToNextTick()
// (physics until the next tick or the end), or EndWithPlannerError().
// `setup` must outlive the stepper.
class EpisodeStepper {
 public:
  EpisodeStepper(const EpisodeSetup& setup, const PlannerNeeds& needs);
  ~EpisodeStepper();
  EpisodeStepper(const EpisodeStepper&) = delete;
  EpisodeStepper& operator=(const EpisodeStepper&) = delete;

  bool done() const { return done_; }
  // This tick's observation (images only as `needs` asks); valid until
  // RunToNextTick().
  const Observation& observation() const { return obs_; }
  // The camera's frame of this tick; null when `needs` asks for no image.
  const CameraFrame* frame() const { return renderer_ ? &frame_ : nullptr; }
  int tick() const { return tick_; }
  // Pose and clearance when this tick was sensed.
  const Pose2& tick_pose() const { return tick_pose_; }
  double tick_clearance() const { return tick_clearance_; }
  // The robot now, and the distance (m) from its body origin to the goal.
  Pose2 pose() const { return world_.robot_pose(); }
  double goal_distance() const { return meter_.goal_distance(); }
  const Scenario& scenario() const { return scenario_; }
  const EpisodeSetup& setup() const { return setup_; }

  // Records the planner's compute time of this tick's decision.
  void RecordCompute(double wall_ms, double cpu_ms);
  // The decision of this tick; false (and the episode ends as
  // planner_error) when it is not finite or beyond the robot's limits.
  bool Command(const Action& action);
  // Physics under the command until the next control tick (sensed) or the
  // end of the episode (success, collision, timeout, stuck, cancelled).
  void RunToNextTick();
  void EndWithPlannerError(std::string reason);
  // The planner's call ran beyond the suite's limits.call_s: the decision
  // counts as an action, the episode ends as planner_timeout.
  void EndWithPlannerTimeout(std::string reason);

  // The result so far (the final one once done()).
  EpisodeResult Result() const;

 private:
  void Finish(Outcome outcome, std::string reason);
  bool Cancelled() const;
  // Beyond the suite's limits.episode_s of wall-clock time.
  bool PastWallLimit() const;
  void BeginTick();
  void Sense();
  void PhysicsStep();

  const EpisodeSetup& setup_;
  const Scenario& scenario_;
  TrialPerturbation perturbation_;
  const Pose2 start_;
  World world_;
  Rng rng_;
  Odometry odometry_;
  SegmentationModel segmentation_;
  const NavigabilityMasker masker_;
  const PlannerNeeds needs_;
  const CameraModel camera_;
  const double control_dt_;
  const int steps_per_tick_;
  EpisodeMeter meter_;
  EpisodeResult result_;
  std::unique_ptr<CameraRenderer> renderer_;
  CameraFrame frame_;
  std::unique_ptr<LaserScanner> laser_;
  LaserScan scan_;
  Observation obs_;
  std::vector<Shape> reference_;
  std::vector<double> wall_ms_, cpu_ms_;
  Pose2 tick_pose_;
  double tick_clearance_ = 0.0;
  Action pending_;  // The command with actuation noise, waiting its latency.
  Action applied_;  // What the wheels do now.
  int delay_steps_ = 0;
  const std::chrono::steady_clock::time_point began_ =
      std::chrono::steady_clock::now();
  bool done_ = false;
  int tick_ = 0;
};

}  // namespace povbench
