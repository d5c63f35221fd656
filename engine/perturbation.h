#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "common/json_node.h"
#include "common/random.h"
#include "planners/api/observation.h"
#include "world/geometry/pose2.h"
#include "world/geometry/robot_spec.h"

namespace povbench {

// The small seeded perturbations that make the K trials of a pair
// different (a suite's "perturbation" object; docs/formats.md). They apply
// only when a scenario runs more than one repeat: with one, an episode is
// exactly what it was before repeats existed.
struct PerturbationSpec {
  // Keys the perturbations apart from the pairs: another seed gives other
  // trials of the same pairs (`--seed` still redraws the pairs).
  uint64_t seed = 0;
  double start_xy_sigma = 0.02;      // m, per axis
  double start_yaw_sigma_deg = 1.0;  // degrees
  double v_sigma = 0.0;              // m/s added to each command
  double omega_sigma = 0.0;          // rad/s added to each command
  // Each command takes effect up to this long after its frame (uniform, in
  // physics steps, at most one control period less one step); the previous
  // command holds meanwhile.
  double latency_jitter = 0.0;  // s
};

// Throws InputError naming the key (unknown keys, negative values).
PerturbationSpec ParsePerturbation(const JsonNode& node);
nlohmann::json ToJson(const PerturbationSpec& spec);

// One trial's perturbations, drawn from a stream of its own (derived from
// the episode's seed) so that they do not shift the sensors' draws.
class TrialPerturbation {
 public:
  // `active` false: every method returns its input unchanged.
  TrialPerturbation(const PerturbationSpec& spec, bool active, uint64_t seed);

  Pose2 Start(const Pose2& start);
  // The command with actuation noise, within the robot's limits.
  Action Actuate(const Action& command, const RobotSpec& robot);
  // Physics steps the command waits before it takes effect.
  int DelaySteps(double physics_dt);

 private:
  PerturbationSpec spec_;
  bool active_;
  Rng rng_;
};

}  // namespace povbench
