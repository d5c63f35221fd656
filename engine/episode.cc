#include "engine/episode.h"

#include <cmath>
#include <deque>
#include <exception>
#include <limits>
#include <memory>
#include <optional>

#include "engine/compute_timer.h"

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

// Root mean square of the second difference of a series over dt^2.
double JerkRms(const std::vector<double>& series, double dt) {
  if (series.size() < 3) {
    return 0.0;
  }
  double sum = 0.0;
  for (size_t i = 2; i < series.size(); ++i) {
    const double j =
        (series[i] - 2.0 * series[i - 1] + series[i - 2]) / (dt * dt * dt);
    sum += j * j;
  }
  return std::sqrt(sum / (series.size() - 2));
}

}  // namespace

EpisodeResult UnstartedEpisode(const EpisodeSetup& setup) {
  EpisodeResult result;
  result.scenario = setup.scenario->name;
  result.pair = setup.pair.index;
  result.planner = setup.planner_name;
  result.optimal_length_m = setup.pair.optimal_length;
  return result;
}

EpisodeResult RunEpisode(const EpisodeSetup& setup, Planner& planner,
                         const TickCallback& on_tick) {
  const Scenario& scenario = *setup.scenario;
  const RobotSpec& robot = scenario.robot;
  EpisodeResult result = UnstartedEpisode(setup);

  const Pose2 start{setup.pair.start.x(), setup.pair.start.y(),
                    setup.pair.start.z()};
  World world(scenario, start);
  Rng rng(setup.seed);
  Odometry odometry(setup.odometry, start, setup.pair.goal, &rng);
  SegmentationModel segmentation(setup.segmentation, scenario.navigable,
                                 scenario.ground_class);

  const PlannerNeeds needs = planner.needs();
  const CameraModel camera(scenario.camera);
  std::unique_ptr<CameraRenderer> renderer;
  if (needs.camera()) {
    renderer = std::make_unique<CameraRenderer>(camera);
  }
  CameraFrame frame;
  Observation obs;
  obs.camera = &camera;
  obs.goal_tolerance = scenario.episodes.goal_tolerance;
  obs.robot = robot;
  const double control_dt = 1.0 / robot.control_rate;
  obs.dt = control_dt;
  const int steps_per_tick =
      static_cast<int>(std::lround(robot.physics_rate / robot.control_rate));
  std::vector<Shape> reference;
  PlannerTrace trace;

  std::vector<double> wall_ms, cpu_ms, v_series, omega_series;
  std::deque<std::pair<double, double>> progress;  // (time, best distance)
  double best_distance = (setup.pair.goal - start.xy()).norm();
  double min_clearance = std::numeric_limits<double>::infinity();
  Action action;
  Pose2 previous = start;
  bool done = false;
  int tick = 0;
  auto finish = [&](Outcome outcome, std::string reason) {
    result.outcome = outcome;
    result.reason = std::move(reason);
    done = true;
  };

  while (!done) {
    if (setup.cancel != nullptr &&
        setup.cancel->load(std::memory_order_relaxed)) {
      finish(Outcome::kTimeout, "cancelled");
      break;
    }
    if (world.steps() % steps_per_tick == 0) {
      // A control tick: sense, decide, check.
      const Pose2 pose = world.robot_pose();
      const double clearance = world.Clearance();
      min_clearance = std::min(min_clearance, clearance);
      obs.time = world.time();
      obs.v = world.measured_v();
      obs.omega = world.measured_omega();
      obs.goal_body = odometry.GoalInBody();
      if (renderer) {
        renderer->Render(world, *setup.terrain, &frame);
        const cv::Mat& labels = segmentation.Apply(frame.labels, &rng);
        obs.labels = needs.labels ? labels : cv::Mat();
        if (needs.mask) {
          NavigabilityMask(labels, scenario.navigable, &obs.mask);
        }
        obs.depth = needs.depth ? frame.depth : cv::Mat();
      }
      if (needs.reference_obstacles) {
        reference = ReferenceObstacles(world, needs.reference_radius);
        obs.reference_obstacles = &reference;
      }
      if (setup.record_trajectory) {
        result.trajectory.push_back(
            {world.time(), pose.x, pose.y, pose.yaw, obs.v, obs.omega});
      }
      v_series.push_back(obs.v);
      omega_series.push_back(obs.omega);
      PlannerTrace* trace_ptr = nullptr;
      if (on_tick) {
        trace.Clear();
        trace_ptr = &trace;
      }
      ComputeTimer timer;
      try {
        timer.Start();
        action = planner.Act(obs, trace_ptr);
        wall_ms.push_back(timer.WallMs());
        result.compute_hist.Add(wall_ms.back());
        cpu_ms.push_back(timer.CpuMs());
        result.compute_cpu_hist.Add(cpu_ms.back());
      } catch (const std::exception& e) {
        finish(Outcome::kPlannerError,
               std::string("the planner threw: ") + e.what());
        break;
      } catch (...) {
        finish(Outcome::kPlannerError,
               "the planner threw a non-standard exception");
        break;
      }
      ++result.actions;
      if (auto why = CheckAction(action, obs.robot)) {
        finish(Outcome::kPlannerError, *why);
        break;
      }
      if (on_tick) {
        on_tick({tick, world.time(), pose, &obs, renderer ? &frame : nullptr,
                 &trace, action, clearance});
      }
      ++tick;
    }

    world.Step(action.v, action.omega);
    const Pose2 pose = world.robot_pose();
    odometry.Update(pose);
    const double moved = (pose.xy() - previous.xy()).norm();
    result.path_length_m += moved;
    if (!scenario.navigable[setup.terrain->ClassAt(pose.xy())]) {
      result.nonnavigable_m += moved;
    }
    previous = pose;
    const double distance = (setup.pair.goal - pose.xy()).norm();
    best_distance = std::min(best_distance, distance);

    if (world.touching()) {
      result.collisions = world.contacts_begun();
      finish(Outcome::kCollision, "contact with an obstacle at t=" +
                                      std::to_string(world.time()) + " s");
    } else if (distance <= scenario.episodes.goal_tolerance) {
      finish(Outcome::kSuccess, "");
    } else if (world.time() >= scenario.episodes.time_limit - 1e-9) {
      finish(Outcome::kTimeout, "");
    } else if (world.steps() % steps_per_tick == 0) {
      // Stuck: the best distance has not improved by stuck_progress over
      // the last stuck_window seconds.
      progress.emplace_back(world.time(), best_distance);
      const double window = scenario.episodes.stuck_window;
      while (progress.size() > 1 &&
             progress[1].first <= world.time() - window) {
        progress.pop_front();
      }
      if (world.time() >= window &&
          progress.front().first <= world.time() - window + 1e-9 &&
          progress.front().second - best_distance <
              scenario.episodes.stuck_progress) {
        finish(Outcome::kStuck,
               "less than " + std::to_string(scenario.episodes.stuck_progress) +
                   " m of progress in " + std::to_string(window) + " s");
      }
    }
  }

  result.time_s = world.time();
  result.final_distance_m = (setup.pair.goal - world.robot_pose().xy()).norm();
  result.min_clearance_m = std::min(min_clearance, world.Clearance());
  result.spl = result.success()
                   ? result.optimal_length_m /
                         std::max(result.path_length_m, result.optimal_length_m)
                   : 0.0;
  if (scenario.barn) {
    result.extra["barn_score"] = BarnScore(scenario.barn->reference_length_m,
                                           result.success(), result.time_s);
  }
  result.jerk_rms = JerkRms(v_series, control_dt);
  result.angular_jerk_rms = JerkRms(omega_series, control_dt);
  result.compute_ms = SummarizeTimes(std::move(wall_ms));
  result.compute_cpu_ms = SummarizeTimes(std::move(cpu_ms));
  return result;
}

}  // namespace povbench
