#include "planners/idwa/idwa_planner.h"

#include <stdexcept>

#include "planners/dwa/dwa_params.h"
#include "planners/idwa/image_obstacles.h"
#include "planners/vision/horizon.h"

namespace povbench {

namespace {

// i-DWA's own tuning (planners/idwa/README.md): on image obstacles that
// vanish beyond the depth range and at the edges of the view, speed pays
// more and clearance less than for the full-knowledge DWA.
dwa::DwaConfig IdwaDefaults() {
  dwa::DwaConfig c;
  c.heading_weight = 0.2;
  c.clearance_weight = 0.1;
  c.velocity_weight = 1.0;
  return c;
}

}  // namespace

std::vector<ParamSpec> IdwaPlanner::Params() {
  std::vector<ParamSpec> params = dwa::DwaParams(IdwaDefaults());
  params.push_back(
      ParamSpec::Integer("mask_median", 0, 0, 7,
                         "px radius of a median filter on the mask before "
                         "the horizon, against specks of mis-segmentation "
                         "(0: off, as published)"));
  params.push_back(ParamSpec::Number(
      "memory", 10.0, 0.0, 60.0,
      "s obstacle points that left the view are remembered (0: only what "
      "is in view; the same memory as POVNav's safety_memory)"));
  return params;
}

IdwaPlanner::IdwaPlanner(const ParamValues& params,
                         const PlannerContext& context)
    : context_(context),
      config_(dwa::DwaConfigFrom(params)),
      memory_(params.Number("memory"), kMemoryRange),
      mask_filter_(static_cast<int>(params.Integer("mask_median"))) {}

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
      dwa::Decide(config_, o.robot, o.v, o.omega, o.dt, o.goal_body,
                  o.goal_tolerance, field);
  if (trace != nullptr) {
    dwa::TraceCandidates(config_, decision, trace);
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
