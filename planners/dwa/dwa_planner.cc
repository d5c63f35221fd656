#include "planners/dwa/dwa_planner.h"

#include <stdexcept>

namespace povbench {

namespace dwa {

std::vector<ParamSpec> DwaParams(const DwaConfig& d) {
  return {
      ParamSpec::Integer("v_samples", d.v_samples, 1, 101,
                         "linear velocity samples across the window"),
      ParamSpec::Integer("omega_samples", d.omega_samples, 1, 201,
                         "angular velocity samples across the window"),
      ParamSpec::Number("sim_time", d.sim_time, 0.2, 10.0,
                        "s, how far ahead each arc is rolled out"),
      ParamSpec::Number("sim_dt", d.sim_dt, 0.01, 1.0, "s, roll-out time step"),
      ParamSpec::Number("heading_weight", d.heading_weight, 0.0, 100.0,
                        "alpha: weight of facing the goal at the arc's end"),
      ParamSpec::Number("clearance_weight", d.clearance_weight, 0.0, 100.0,
                        "beta: weight of the distance to obstacles on the arc"),
      ParamSpec::Number("velocity_weight", d.velocity_weight, 0.0, 100.0,
                        "gamma: weight of forward speed"),
      ParamSpec::Number("clearance_cap", d.clearance_cap, 0.1, 20.0,
                        "m: clearance counted when no obstacle is nearer"),
      ParamSpec::Number("margin", d.margin, 0.0, 1.0,
                        "m added around the footprint for contact"),
      ParamSpec::Number("turn_rate", d.turn_rate, 0.05, 1.0,
                        "fraction of omega_max when no arc is admissible"),
  };
}

DwaConfig DwaConfigFrom(const ParamValues& p) {
  DwaConfig c;
  c.v_samples = p.Integer("v_samples");
  c.omega_samples = p.Integer("omega_samples");
  c.sim_time = p.Number("sim_time");
  c.sim_dt = p.Number("sim_dt");
  c.heading_weight = p.Number("heading_weight");
  c.clearance_weight = p.Number("clearance_weight");
  c.velocity_weight = p.Number("velocity_weight");
  c.clearance_cap = p.Number("clearance_cap");
  c.margin = p.Number("margin");
  c.turn_rate = p.Number("turn_rate");
  return c;
}

}  // namespace dwa

std::vector<ParamSpec> DwaPlanner::Params() {
  std::vector<ParamSpec> params = dwa::DwaParams();
  params.push_back(ParamSpec::Number(
      "radius", 6.0, 0.5, 100.0,
      "m: true obstacles within this distance are known (default: the "
      "camera's depth range)"));
  return params;
}

DwaPlanner::DwaPlanner(const ParamValues& params, const PlannerContext& context)
    : context_(context),
      config_(dwa::DwaConfigFrom(params)),
      radius_(params.Number("radius")) {}

PlannerNeeds DwaPlanner::needs() const {
  PlannerNeeds n;
  n.reference_obstacles = true;
  n.reference_radius = radius_;
  return n;
}

Action DwaPlanner::Act(const Observation& o, PlannerTrace* trace) {
  if (o.reference_obstacles == nullptr) {
    throw std::runtime_error("dwa needs the reference obstacles");
  }
  const motion::ShapeObstacleField field(*o.reference_obstacles);
  const dwa::DwaDecision decision =
      dwa::Decide(config_, o.robot, o.v, o.omega, o.dt, o.goal_body,
                  o.goal_tolerance, field);
  if (trace != nullptr) {
    dwa::TraceCandidates(config_, decision, trace);
  }
  return decision.action;
}

}  // namespace povbench
