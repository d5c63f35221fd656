#include "engine/episode_stepper.h"

#include <algorithm>
#include <cmath>

#include "common/fixed_text.h"

namespace povbench {

namespace {

// Reference geometry for planners that ask for it, in the body frame.
std::vector<Shape> ReferenceObstacles(const World& world, double radius) {
  const Pose2 pose = world.robot_pose();
  std::vector<Shape> out;
  for (const ObstaclePiece& piece : world.ObstaclesNear(pose.xy(), radius)) {
    out.push_back(piece.shape.InFrameOf(pose));
  }
  return out;
}

// Why an action is refused, or nullopt.
std::optional<std::string> CheckAction(const Action& a, const RobotSpec& r) {
  if (!std::isfinite(a.v) || !std::isfinite(a.omega)) {
    return "the planner returned a non-finite action (v=" + Rounded(a.v) +
           ", omega=" + Rounded(a.omega) + ")";
  }
  constexpr double kSlack = 1e-9;
  if (std::abs(a.v) > r.v_max + kSlack) {
    return "the planner returned v=" + Rounded(a.v) +
           " beyond v_max=" + Rounded(r.v_max);
  }
  if (std::abs(a.omega) > r.omega_max + kSlack) {
    return "the planner returned omega=" + Rounded(a.omega) +
           " beyond omega_max=" + Rounded(r.omega_max);
  }
  return std::nullopt;
}

}  // namespace

EpisodeStepper::EpisodeStepper(const EpisodeSetup& setup,
                               const PlannerNeeds& needs)
    : setup_(setup),
      scenario_(*setup.scenario),
      perturbation_(setup.perturbation, setup.perturbed, setup.seed),
      start_(perturbation_.Start(
          {setup.pair.start.x(), setup.pair.start.y(), setup.pair.start.z()})),
      world_(scenario_, start_),
      rng_(setup.seed),
      odometry_(setup.odometry, start_, setup.pair.goal, &rng_),
      segmentation_(setup.segmentation, scenario_.navigable,
                    scenario_.ground_class),
      masker_(scenario_.navigable),
      needs_(needs),
      camera_(scenario_.camera),
      control_dt_(1.0 / scenario_.robot.control_rate),
      steps_per_tick_(static_cast<int>(std::lround(
          scenario_.robot.physics_rate / scenario_.robot.control_rate))),
      meter_(scenario_.episodes, start_.xy(), setup.pair.goal, control_dt_),
      result_(UnstartedEpisode(setup)) {
  if (needs_.camera()) {
    const bool shared = setup.camera_tables != nullptr &&
                        setup.camera_tables->spec == scenario_.camera;
    renderer_ = shared ? std::make_unique<CameraRenderer>(setup.camera_tables)
                       : std::make_unique<CameraRenderer>(scenario_.camera);
  }
  if (needs_.laser) {
    laser_ = std::make_unique<LaserScanner>(scenario_.laser);
  }
  obs_.camera = &camera_;
  obs_.goal_tolerance = scenario_.episodes.goal_tolerance;
  obs_.robot = scenario_.robot;
  obs_.dt = control_dt_;
  if (Cancelled()) {
    Finish(Outcome::kTimeout, "cancelled");
  } else {
    BeginTick();
  }
}

EpisodeStepper::~EpisodeStepper() = default;

void EpisodeStepper::Finish(Outcome outcome, std::string reason) {
  result_.outcome = outcome;
  result_.reason = std::move(reason);
  done_ = true;
}

bool EpisodeStepper::Cancelled() const {
  return setup_.cancel != nullptr &&
         setup_.cancel->load(std::memory_order_relaxed);
}

// A control tick's first half: where the robot is, what it senses, and the
// measures taken at ticks.
void EpisodeStepper::BeginTick() {
  tick_pose_ = world_.robot_pose();
  tick_clearance_ = world_.Clearance();
  Sense();
  if (setup_.record_trajectory) {
    result_.trajectory.push_back({world_.time(), tick_pose_.x, tick_pose_.y,
                                  tick_pose_.yaw, obs_.v, obs_.omega});
  }
  meter_.OnTick(tick_clearance_, obs_.v, obs_.omega);
}

// Sense: the camera (only what the planner needs), the segmentation
// model, the mask, the goal through odometry, the laser, reference
// geometry.
void EpisodeStepper::Sense() {
  obs_.time = world_.time();
  obs_.v = world_.measured_v();
  obs_.omega = world_.measured_omega();
  obs_.goal_body = odometry_.GoalInBody();
  obs_.odometry = odometry_.believed();
  if (renderer_) {
    renderer_->Render(world_, *setup_.terrain, &frame_,
                      FrameParts{.depth = needs_.depth});
    const cv::Mat& labels = segmentation_.Apply(frame_.labels, &rng_);
    obs_.labels = needs_.labels ? labels : cv::Mat();
    if (needs_.mask) {
      masker_.Apply(labels, &obs_.mask);
    }
    obs_.depth = needs_.depth ? frame_.depth : cv::Mat();
  }
  if (laser_) {
    // After the segmentation model: the laser's draws come last, so that
    // a planner without it keeps the stream it had.
    laser_->Scan(world_, &rng_, &scan_);
    obs_.scan = &scan_;
  }
  if (needs_.reference_obstacles) {
    reference_ = ReferenceObstacles(world_, needs_.reference_radius);
    obs_.reference_obstacles = &reference_;
  }
}

void EpisodeStepper::RecordCompute(double wall_ms, double cpu_ms) {
  wall_ms_.push_back(wall_ms);
  result_.compute_hist.Add(wall_ms);
  cpu_ms_.push_back(cpu_ms);
  result_.compute_cpu_hist.Add(cpu_ms);
}

bool EpisodeStepper::Command(const Action& action) {
  ++result_.actions;
  if (auto why = CheckAction(action, obs_.robot)) {
    Finish(Outcome::kPlannerError, *why);
    return false;
  }
  pending_ = perturbation_.Actuate(action, obs_.robot);
  // At most until the next command, which would replace this one.
  delay_steps_ =
      std::min(perturbation_.DelaySteps(1.0 / scenario_.robot.physics_rate),
               steps_per_tick_ - 1);
  if (delay_steps_ == 0) {
    applied_ = pending_;
  }
  return true;
}

void EpisodeStepper::EndWithPlannerError(std::string reason) {
  Finish(Outcome::kPlannerError, std::move(reason));
}

void EpisodeStepper::EndWithPlannerTimeout(std::string reason) {
  ++result_.actions;
  Finish(Outcome::kPlannerTimeout, std::move(reason));
}

bool EpisodeStepper::PastWallLimit() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                       began_)
             .count() > setup_.limits.episode_s;
}

void EpisodeStepper::RunToNextTick() {
  ++tick_;
  while (!done_) {
    if (Cancelled()) {
      Finish(Outcome::kTimeout, "cancelled");
      return;
    }
    PhysicsStep();
    if (!done_ && world_.steps() % steps_per_tick_ == 0) {
      if (Cancelled()) {
        Finish(Outcome::kTimeout, "cancelled");
        return;
      }
      if (PastWallLimit()) {
        Finish(Outcome::kPlannerTimeout, EpisodeLimitReason(setup_.limits));
        return;
      }
      BeginTick();
      return;
    }
  }
}

// A physics step under the action, then the end conditions.
void EpisodeStepper::PhysicsStep() {
  world_.Step(applied_.v, applied_.omega);
  if (delay_steps_ > 0 && --delay_steps_ == 0) {
    applied_ = pending_;  // The delayed command holds from the next step.
  }
  const Pose2 pose = world_.robot_pose();
  odometry_.Update(pose);
  meter_.OnStep(pose.xy(),
                scenario_.navigable[setup_.terrain->ClassAt(pose.xy())]);
  const EpisodeSpec& e = scenario_.episodes;
  if (world_.touching()) {
    result_.collisions = world_.contacts_begun();
    Finish(Outcome::kCollision,
           "contact with an obstacle at t=" + Rounded(world_.time()) + " s");
  } else if (meter_.goal_distance() <= e.goal_tolerance) {
    Finish(Outcome::kSuccess, "");
  } else if (world_.time() >= e.time_limit - 1e-9) {
    Finish(Outcome::kTimeout, "");
  } else if (world_.steps() % steps_per_tick_ == 0) {
    if (auto why = meter_.Stuck(world_.time())) {
      Finish(Outcome::kStuck, *why);
    }
  }
}

EpisodeResult EpisodeStepper::Result() const {
  EpisodeResult result = result_;
  result.time_s = world_.time();
  meter_.Finish(world_.Clearance(), &result);
  if (scenario_.barn) {
    result.barn_score = BarnScore(scenario_.barn->reference_length_m,
                                  result.success(), result.time_s);
  }
  result.compute_ms = SummarizeTimes(wall_ms_);
  result.compute_cpu_ms = SummarizeTimes(cpu_ms_);
  return result;
}

}  // namespace povbench
