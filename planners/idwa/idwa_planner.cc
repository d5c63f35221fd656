#include "planners/idwa/idwa_planner.h"

#include <stdexcept>

#include "planners/idwa/image_obstacles.h"
#include "planners/vision/horizon.h"

namespace povbench {

const ConfigTable<IdwaConfig>& IdwaConfig::Table() {
  using C = IdwaConfig;
  static const ConfigTable<C> table =
      ConfigTable<C>()
          .Include(&C::dwa, dwa::DwaConfig::Table())
          .Include(&C::mask, MaskFilterConfig::Table())
          .Number("memory", &C::memory, 0.0, 60.0,
                  "addition: s obstacle points that left the view are "
                  "remembered (0: only what is in view, the paper's i-DWA; "
                  "the same memory as POVNav+'s safety_memory)");
  return table;
}

std::vector<VariantSpec> IdwaPlanner::DefaultVariants() {
  // i-dwa: the paper's baseline. i-dwa+: with povbench's memory of the
  // obstacle points that left the view, and the weights its own tuning grid
  // chose on the tuning maps (scenarios/suites/tuning.json).
  return {{"i-dwa"},
          {"i-dwa+",
           {{"memory", 10.0},
            {"heading_weight", 0.35},
            {"clearance_weight", 0.3},
            {"sim_time", 2.0}}}};
}

IdwaPlanner::IdwaPlanner(const Config& config, const PlannerContext& context)
    : context_(context),
      config_((config.Validate(), config)),
      critics_(dwa::MakeCritics(config.dwa)),
      memory_(config.memory, kMemoryRange),
      mask_filter_(config.mask.mask_median) {}

PlannerNeeds IdwaPlanner::needs() const {
  PlannerNeeds n;
  n.mask = true;
  n.depth = true;
  return n;
}

Action IdwaPlanner::Act(const Observation& o, PlannerTrace* trace) {
  if (o.mask.empty() || o.depth.empty()) {
    throw std::runtime_error("i-DWA needs the mask and the depth image");
  }
  VisualHorizon(mask_filter_.Apply(o.mask), &psi_);
  std::vector<Eigen::Vector2d> points =
      idwa::ImageObstaclePoints(psi_, o.depth, context_.camera);
  memory_.Update(o.v, o.omega, o.dt, points, context_.camera);
  memory_.AppendOutOfView(&points);
  const motion::PointObstacleField field(std::move(points));
  const dwa::DwaDecision decision =
      dwa::Decide(config_.dwa, &critics_, o.robot, o.v, o.omega, o.dt,
                  o.goal_body, o.goal_tolerance, field);
  if (trace != nullptr) {
    dwa::TraceCandidates(config_.dwa, decision, trace);
    for (const Eigen::Vector2d& p : field.points()) {
      trace->points.push_back(
          {"obstacle", TraceFrame::kBody, p, {255, 60, 0}, 2});
    }
    trace->scalars["obstacle_points"] =
        static_cast<double>(field.points().size());
  }
  return decision.action;
}

}  // namespace povbench
