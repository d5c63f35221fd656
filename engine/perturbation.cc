#include "engine/perturbation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/fixed_text.h"

namespace povbench {

PerturbationSpec ParsePerturbation(const JsonNode& node) {
  node.ExpectOnlyKeys({"seed", "start_xy_sigma", "start_yaw_sigma_deg",
                       "v_sigma", "omega_sigma", "latency_jitter"});
  PerturbationSpec spec;
  if (node.Has("seed")) {
    const int seed = node.At("seed").Int();
    if (seed < 0) {
      node.At("seed").Fail("must be >= 0");
    }
    spec.seed = static_cast<uint64_t>(seed);
  }
  auto read = [&](const char* key, double limit, double* out) {
    if (node.Has(key)) {
      const JsonNode v = node.At(key);
      *out = v.Number();
      if (*out < 0.0 || *out > limit) {
        v.Fail("must be within [0, " + Rounded(limit) + "]");
      }
    }
  };
  // The limits keep a perturbation small against the scenario's scale.
  read("start_xy_sigma", 1.0, &spec.start_xy_sigma);
  read("start_yaw_sigma_deg", 45.0, &spec.start_yaw_sigma_deg);
  read("v_sigma", 1.0, &spec.v_sigma);
  read("omega_sigma", 1.0, &spec.omega_sigma);
  read("latency_jitter", 1.0, &spec.latency_jitter);
  return spec;
}

nlohmann::json ToJson(const PerturbationSpec& spec) {
  return {{"seed", spec.seed},
          {"start_xy_sigma", spec.start_xy_sigma},
          {"start_yaw_sigma_deg", spec.start_yaw_sigma_deg},
          {"v_sigma", spec.v_sigma},
          {"omega_sigma", spec.omega_sigma},
          {"latency_jitter", spec.latency_jitter}};
}

TrialPerturbation::TrialPerturbation(const PerturbationSpec& spec, bool active,
                                     uint64_t seed)
    : spec_(spec),
      active_(active),
      rng_(DeriveSeed(seed, {HashString("perturbation")})) {}

Pose2 TrialPerturbation::Start(const Pose2& start) {
  if (!active_) {
    return start;
  }
  Pose2 p = start;
  p.x += spec_.start_xy_sigma * rng_.Normal();
  p.y += spec_.start_xy_sigma * rng_.Normal();
  p.yaw += spec_.start_yaw_sigma_deg * std::numbers::pi / 180.0 * rng_.Normal();
  return p;
}

Action TrialPerturbation::Actuate(const Action& command,
                                  const RobotSpec& robot) {
  if (!active_ || (spec_.v_sigma == 0.0 && spec_.omega_sigma == 0.0)) {
    return command;
  }
  Action a = command;
  a.v = std::clamp(a.v + spec_.v_sigma * rng_.Normal(), -robot.v_max,
                   robot.v_max);
  a.omega = std::clamp(a.omega + spec_.omega_sigma * rng_.Normal(),
                       -robot.omega_max, robot.omega_max);
  return a;
}

int TrialPerturbation::DelaySteps(double physics_dt) {
  if (!active_ || spec_.latency_jitter == 0.0) {
    return 0;
  }
  const int most =
      static_cast<int>(std::floor(spec_.latency_jitter / physics_dt + 1e-9));
  return rng_.UniformInt(most + 1);
}

}  // namespace povbench
