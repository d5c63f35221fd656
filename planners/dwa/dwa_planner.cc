#include "planners/dwa/dwa_planner.h"

#include <stdexcept>

namespace povbench {

const ConfigTable<DwaFullConfig>& DwaFullConfig::Table() {
  using C = DwaFullConfig;
  static const ConfigTable<C> table =
      ConfigTable<C>()
          .Include(&C::dwa, dwa::DwaConfig::Table())
          .Number("radius", &C::radius, 0.5, 100.0,
                  "m: true obstacles within this distance are known "
                  "(default: the camera's depth range)");
  return table;
}

std::vector<VariantSpec> DwaPlanner::DefaultVariants() {
  return {{"dwa-full"}};
}

DwaPlanner::DwaPlanner(const Config& config, const PlannerContext& context)
    : context_(context),
      config_((config.Validate(), config)),
      critics_(dwa::MakeCritics(config.dwa)) {}

PlannerNeeds DwaPlanner::needs() const {
  PlannerNeeds n;
  n.reference_obstacles = true;
  n.reference_radius = config_.radius;
  return n;
}

Action DwaPlanner::Act(const Observation& o, PlannerTrace* trace) {
  if (o.reference_obstacles == nullptr) {
    throw std::runtime_error("dwa needs the reference obstacles");
  }
  const motion::ShapeObstacleField field(*o.reference_obstacles);
  const dwa::DwaDecision decision =
      dwa::Decide(config_.dwa, &critics_, o.robot, o.v, o.omega, o.dt,
                  o.goal_body, o.goal_tolerance, field);
  if (trace != nullptr) {
    dwa::TraceCandidates(config_.dwa, decision, trace);
  }
  return decision.action;
}

}  // namespace povbench
