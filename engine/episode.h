#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "engine/perturbation.h"
#include "engine/wall_limits.h"
#include "planners/api/planner.h"
#include "report/episode_result.h"
#include "world/scenario/scenario.h"
#include "world/sensors/camera_renderer.h"
#include "world/sensors/laser_scanner.h"
#include "world/sensors/odometry.h"
#include "world/sensors/segmentation.h"
#include "world/sim/pairs.h"
#include "world/sim/terrain_map.h"

namespace povbench {

// Everything one episode depends on. Its result depends only on these
// (and not on threads, order or shards): the random stream comes from
// `seed`, which the run derives from the suite seed, scenario and pair.
struct EpisodeSetup {
  const Scenario* scenario = nullptr;
  const TerrainMap* terrain = nullptr;
  // The camera's precomputed tables, shared by the scenario's episodes;
  // null: the episode builds its own.
  std::shared_ptr<const CameraTables> camera_tables;
  EpisodePair pair;
  std::string planner_name;
  SegmentationSpec segmentation;
  OdometrySpec odometry;
  uint64_t seed = 0;
  // The trial of the pair (0 when the scenario runs one), and whether its
  // start and commands are perturbed (only when it runs several).
  int repeat = 0;
  bool perturbed = false;
  PerturbationSpec perturbation;
  bool record_trajectory = false;
  // Stops the episode early (its result is then discarded by the run).
  const std::atomic<bool>* cancel = nullptr;
  // Wall-clock limits (the suite's `limits`); passing one ends the episode
  // as planner_timeout.
  WallLimits limits;
  // Called after every planner call returns: the isolating worker's
  // heartbeat (engine/episode_worker.h). Optional.
  std::function<void()> on_act;
};

// Called at every control tick when set (for renders and videos), after
// the planner has acted. The trace is filled only when a callback is set.
struct TickView {
  int tick = 0;
  double time = 0.0;
  Pose2 pose;
  const Observation* observation = nullptr;
  const CameraFrame* frame = nullptr;  // Null when the planner needs none.
  const PlannerTrace* trace = nullptr;
  Action action;
  double clearance = 0.0;  // m, footprint to the nearest obstacle.
};
using TickCallback = std::function<void(const TickView&)>;

// The result of an episode before it starts: its key and reference length.
EpisodeResult UnstartedEpisode(const EpisodeSetup& setup);

// The reasons of planner_timeout episodes (`took_s` <= 0: still running).
std::string CallLimitReason(const WallLimits& limits, double took_s);
std::string EpisodeLimitReason(const WallLimits& limits);

// Runs one episode: a fresh world at the pair's start; at the control rate,
// the camera (only what the planner needs), the segmentation model, the
// navigability mask, the goal through odometry, and the planner's action,
// checked (finite, within limits) and applied at the physics rate; ends on
// success, collision, timeout, stuck, planner_error or planner_timeout
// (report/outcome.h lists them). Compute time is measured around the
// planner call alone.
EpisodeResult RunEpisode(const EpisodeSetup& setup, Planner& planner,
                         const TickCallback& on_tick = nullptr);

}  // namespace povbench
