#include "engine/episode.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <optional>

#include "engine/compute_timer.h"
#include "engine/episode_meter.h"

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
    return "the planner returned a non-finite action (v=" +
           std::to_string(a.v) + ", omega=" + std::to_string(a.omega) + ")";
  }
  constexpr double kSlack = 1e-9;
  if (std::abs(a.v) > r.v_max + kSlack) {
    return "the planner returned v=" + std::to_string(a.v) +
           " beyond v_max=" + std::to_string(r.v_max);
  }
  if (std::abs(a.omega) > r.omega_max + kSlack) {
    return "the planner returned omega=" + std::to_string(a.omega) +
           " beyond omega_max=" + std::to_string(r.omega_max);
  }
  return std::nullopt;
}

}  // namespace

EpisodeResult UnstartedEpisode(const EpisodeSetup& setup) {
  EpisodeResult result;
  result.scenario = setup.scenario->name;
  result.pair = setup.pair.index;
  result.repeat = setup.repeat;
  result.planner = setup.planner_name;
  result.optimal_length_m = setup.pair.optimal_length;
  return result;
}

namespace {

// One episode in progress: the world, the sensors and the planner, driven
// tick by tick (see RunEpisode).
class EpisodeRun {
 public:
  EpisodeRun(const EpisodeSetup& setup, Planner& planner,
             const TickCallback& on_tick)
      : setup_(setup),
        scenario_(*setup.scenario),
        planner_(planner),
        on_tick_(on_tick),
        perturbation_(setup.perturbation, setup.perturbed, setup.seed),
        start_(perturbation_.Start({setup.pair.start.x(), setup.pair.start.y(),
                                    setup.pair.start.z()})),
        world_(scenario_, start_),
        rng_(setup.seed),
        odometry_(setup.odometry, start_, setup.pair.goal, &rng_),
        segmentation_(setup.segmentation, scenario_.navigable,
                      scenario_.ground_class),
        needs_(planner.needs()),
        camera_(scenario_.camera),
        control_dt_(1.0 / scenario_.robot.control_rate),
        steps_per_tick_(static_cast<int>(std::lround(
            scenario_.robot.physics_rate / scenario_.robot.control_rate))),
        meter_(scenario_.episodes, start_.xy(), setup.pair.goal, control_dt_),
        result_(UnstartedEpisode(setup)) {
    if (needs_.camera()) {
      renderer_ = std::make_unique<CameraRenderer>(camera_);
    }
    obs_.camera = &camera_;
    obs_.goal_tolerance = scenario_.episodes.goal_tolerance;
    obs_.robot = scenario_.robot;
    obs_.dt = control_dt_;
  }

  EpisodeResult Run() {
    while (!done_) {
      if (setup_.cancel != nullptr &&
          setup_.cancel->load(std::memory_order_relaxed)) {
        Finish(Outcome::kTimeout, "cancelled");
        break;
      }
      if (world_.steps() % steps_per_tick_ == 0 && !ControlTick()) {
        break;
      }
      PhysicsStep();
    }
    return Result();
  }

 private:
  void Finish(Outcome outcome, std::string reason) {
    result_.outcome = outcome;
    result_.reason = std::move(reason);
    done_ = true;
  }

  // Sense: the camera (only what the planner needs), the segmentation
  // model, the mask, the goal through odometry, reference geometry.
  void Sense() {
    obs_.time = world_.time();
    obs_.v = world_.measured_v();
    obs_.omega = world_.measured_omega();
    obs_.goal_body = odometry_.GoalInBody();
    if (renderer_) {
      renderer_->Render(world_, *setup_.terrain, &frame_,
                        FrameParts{.depth = needs_.depth});
      const cv::Mat& labels = segmentation_.Apply(frame_.labels, &rng_);
      obs_.labels = needs_.labels ? labels : cv::Mat();
      if (needs_.mask) {
        NavigabilityMask(labels, scenario_.navigable, &obs_.mask);
      }
      obs_.depth = needs_.depth ? frame_.depth : cv::Mat();
    }
    if (needs_.reference_obstacles) {
      reference_ = ReferenceObstacles(world_, needs_.reference_radius);
      obs_.reference_obstacles = &reference_;
    }
  }

  // The planner's action, timed; false when it threw.
  bool Decide(PlannerTrace* trace) {
    ComputeTimer timer;
    try {
      timer.Start();
      action_ = planner_.Act(obs_, trace);
      wall_ms_.push_back(timer.WallMs());
      result_.compute_hist.Add(wall_ms_.back());
      cpu_ms_.push_back(timer.CpuMs());
      result_.compute_cpu_hist.Add(cpu_ms_.back());
    } catch (const std::exception& e) {
      Finish(Outcome::kPlannerError,
             std::string("the planner threw: ") + e.what());
      return false;
    } catch (...) {
      Finish(Outcome::kPlannerError,
             "the planner threw a non-standard exception");
      return false;
    }
    ++result_.actions;
    if (auto why = CheckAction(action_, obs_.robot)) {
      Finish(Outcome::kPlannerError, *why);
      return false;
    }
    pending_ = perturbation_.Actuate(action_, obs_.robot);
    // At most until the next command, which would replace this one.
    delay_steps_ =
        std::min(perturbation_.DelaySteps(1.0 / scenario_.robot.physics_rate),
                 steps_per_tick_ - 1);
    if (delay_steps_ == 0) {
      applied_ = pending_;
    }
    return true;
  }

  // A control tick: sense, decide, check; false when the episode ended.
  bool ControlTick() {
    const Pose2 pose = world_.robot_pose();
    const double clearance = world_.Clearance();
    Sense();
    if (setup_.record_trajectory) {
      result_.trajectory.push_back(
          {world_.time(), pose.x, pose.y, pose.yaw, obs_.v, obs_.omega});
    }
    meter_.OnTick(clearance, obs_.v, obs_.omega);
    if (on_tick_) {
      trace_.Clear();
    }
    if (!Decide(on_tick_ ? &trace_ : nullptr)) {
      return false;
    }
    if (on_tick_) {
      on_tick_({tick_, world_.time(), pose, &obs_,
                renderer_ ? &frame_ : nullptr, &trace_, action_, clearance});
    }
    ++tick_;
    return true;
  }

  // A physics step under the action, then the end conditions.
  void PhysicsStep() {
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
      Finish(Outcome::kCollision, "contact with an obstacle at t=" +
                                      std::to_string(world_.time()) + " s");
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

  EpisodeResult Result() {
    result_.time_s = world_.time();
    meter_.Finish(world_.Clearance(), &result_);
    if (scenario_.barn) {
      result_.barn_score = BarnScore(scenario_.barn->reference_length_m,
                                     result_.success(), result_.time_s);
    }
    result_.compute_ms = SummarizeTimes(std::move(wall_ms_));
    result_.compute_cpu_ms = SummarizeTimes(std::move(cpu_ms_));
    return std::move(result_);
  }

  const EpisodeSetup& setup_;
  const Scenario& scenario_;
  Planner& planner_;
  const TickCallback& on_tick_;
  TrialPerturbation perturbation_;
  const Pose2 start_;
  World world_;
  Rng rng_;
  Odometry odometry_;
  SegmentationModel segmentation_;
  const PlannerNeeds needs_;
  const CameraModel camera_;
  const double control_dt_;
  const int steps_per_tick_;
  EpisodeMeter meter_;
  EpisodeResult result_;
  std::unique_ptr<CameraRenderer> renderer_;
  CameraFrame frame_;
  Observation obs_;
  std::vector<Shape> reference_;
  PlannerTrace trace_;
  std::vector<double> wall_ms_, cpu_ms_;
  Action action_;   // The planner's command.
  Action pending_;  // ... with actuation noise, waiting out its latency.
  Action applied_;  // What the wheels do now.
  int delay_steps_ = 0;
  bool done_ = false;
  int tick_ = 0;
};

}  // namespace

EpisodeResult RunEpisode(const EpisodeSetup& setup, Planner& planner,
                         const TickCallback& on_tick) {
  return EpisodeRun(setup, planner, on_tick).Run();
}

}  // namespace povbench
